// The linuxcncrsh client against a fake linuxcncrsh that misbehaves on purpose (issue 18
// item 5): a dropped or hung link is reported within 1 s, nothing is re-sent, over-long and
// garbage lines end the link, slow replies time out; the consistency check and `hexamill run`.

#include "fake_rsh_server.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/validator.h"
#include "linuxcnc/consistency.h"
#include "linuxcnc/following.h"
#include "linuxcnc/linuxcnc_machine.h"
#include "linuxcnc/rsh_client.h"
#include "linuxcnc/run_command.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <sstream>

using namespace hexamill;
using namespace hexamill::linuxcnc;

namespace {

std::array<double, 6> homeJoints()
{
    const MachineModel &m = defaultMachine();
    const LegVector l = inverseKinematics(m, m.home);
    std::array<double, 6> out{};
    for (int i = 0; i < 6; ++i)
        out[std::size_t(i)] = l[i];
    return out;
}

std::array<double, 6> homePose()
{
    const Pose &h = defaultMachine().home;
    return {h.position.x(),         h.position.y(),         h.position.z(),
            radToDeg(h.angles.x()), radToDeg(h.angles.y()), radToDeg(h.angles.z())};
}

RshSettings settingsFor(const FakeRshServer &server, int timeoutMs = 900, int loginMs = 10000)
{
    RshSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = server.port();
    s.replyTimeoutMs = timeoutMs;
    s.loginTimeoutMs = loginMs;
    return s;
}

struct CliRun
{
    cli::ExitCode code;
    std::string out, err;
};

} // namespace

class TestLinuxcncClient : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void loginAndGet();
    void wrongPasswords();
    void commandsSendTheirLines();
    void socketClosedReportedFast();
    void hangReportedWithinOneSecond();
    void slowRepliesWithinTimeout();
    void overlongLineRejected();
    void garbageAndUnaskedLines();
    void noResendAfterDrop();
    void pollingRate();
    void pipelinedPollIsOneRoundTrip();
    void faultsMidPipelinedPoll();
    void consistencyCheck();
    void followingMatchesThePlan();
    void runHappyPath();
    void runRefusesMismatchedConfiguration();
    void runStoppedBeforeTheEnd();
    void runRefusesInvalidProgram();
    void runStopsOnLinuxcncError();
    void runReportsHang();
    void hostPort();
    void remoteHostWarning();
    void binaryRunsIt();

private:
    CliRun runCli(FakeRshServer &server, const QByteArray &program,
                  const std::vector<std::string> &extra = {});
    QTemporaryDir m_dir;
};

void TestLinuxcncClient::init()
{
    QVERIFY(m_dir.isValid());
}

CliRun TestLinuxcncClient::runCli(FakeRshServer &server, const QByteArray &program,
                                  const std::vector<std::string> &extra)
{
    const std::string file = (m_dir.path() + QStringLiteral("/prog.nc")).toStdString();
    std::ofstream(file, std::ios::binary) << program.toStdString();
    std::vector<std::string> args{file, "--linuxcnc", "127.0.0.1:" + std::to_string(server.port())};
    args.insert(args.end(), extra.begin(), extra.end());
    std::ostringstream out, err;
    const cli::ExitCode code = runOnLinuxcnc(args, out, err);
    return {code, out.str(), err.str()};
}

void TestLinuxcncClient::loginAndGet()
{
    FakeRshServer server;
    server.joints = homeJoints();
    RshClient client;
    QSignalSpy ready(&client, &RshClient::ready);
    QSignalSpy down(&client, &RshClient::linkDown);
    client.connectToServer(settingsFor(server));
    QVERIFY2(ready.wait(2000), down.isEmpty() ? "" : qPrintable(down[0][0].toString()));
    QCOMPARE(client.state(), RshClient::State::Ready);
    // The login: hello, echo off, verbose on, enable, in that order.
    QCOMPARE(server.received.size(), 4);
    QVERIFY(server.received[0].startsWith(QLatin1String("hello EMC ")));
    QCOMPARE(server.received[1], QStringLiteral("set echo off"));
    QCOMPARE(server.received[2], QStringLiteral("set verbose on"));
    QCOMPARE(server.received[3], QStringLiteral("set enable EMCTOO"));

    RshReply joints, nak, ack;
    client.get(QStringLiteral("joint_pos"), [&](const RshReply &r) { joints = r; });
    client.get(QStringLiteral("bogus"), [&](const RshReply &r) { nak = r; });
    client.set(QStringLiteral("mode auto"), [&](const RshReply &r) { ack = r; });
    QTRY_VERIFY_WITH_TIMEOUT(!ack.reply.isEmpty(), 2000);
    double v[6];
    QVERIFY(parseNumbers(joints, v, 6));
    QCOMPARE(v[0], std::round(homeJoints()[0] * 1e6) / 1e6);
    QVERIFY(!nak.ok);
    QCOMPARE(nak.reply, QStringLiteral("GET BOGUS NAK"));
    QVERIFY(ack.ok);
    QCOMPARE(client.state(), RshClient::State::Ready);
}

void TestLinuxcncClient::wrongPasswords()
{
    FakeRshServer server;
    RshClient client;
    QSignalSpy down(&client, &RshClient::linkDown);
    QStringList log;
    connect(&client, &RshClient::traffic, this, [&](bool, const QString &l) { log << l; });
    RshSettings s = settingsFor(server);
    s.enablePassword = QStringLiteral("secret-enable");
    client.connectToServer(s);
    QVERIFY(down.wait(2000));
    QVERIFY(down.front().front().toString().contains(QLatin1String("enable password")));
    s.enablePassword = QStringLiteral("EMCTOO");
    s.connectPassword = QStringLiteral("secret-connect");
    client.connectToServer(s);
    QVERIFY(down.wait(2000));
    QVERIFY(down.back().front().toString().contains(QLatin1String("connect password")));
    // Passwords never reach the log (nor the reasons).
    for (const QString &l : log + QStringList{down[0][0].toString(), down[1][0].toString()})
        QVERIFY2(!l.contains(QLatin1String("secret")), qPrintable(l));

    // A machine whose login failed is destroyed cleanly, polling or not.
    for (int polling = 0; polling < 2; ++polling) {
        auto machine = std::make_unique<LinuxcncMachine>();
        QSignalSpy machineDown(machine.get(), &LinuxcncMachine::linkDown);
        machine->connectToServer(s);
        if (polling)
            machine->startPolling(10);
        QVERIFY(machineDown.wait(2000));
        machine.reset();
        QTest::qWait(50);
    }
}

void TestLinuxcncClient::commandsSendTheirLines()
{
    FakeRshServer server;
    LinuxcncMachine machine;
    QSignalSpy ready(&machine, &LinuxcncMachine::ready);
    machine.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(2000));
    QStringList acks;
    const auto record = [&](bool ok, const QString &reply) {
        acks << (ok ? QStringLiteral("ok ") : QStringLiteral("refused ")) + reply;
    };
    machine.estopOff(record);
    machine.machineOn(record);
    machine.setMode(QStringLiteral("mdi"), record);
    machine.mdi(QStringLiteral("G0 X1"), record);
    machine.setMode(QStringLiteral("auto"), record);
    machine.run(record); // nothing open yet: LinuxCNC says NAK
    machine.openProgram(QStringLiteral("/tmp/x.nc"), record);
    machine.run(record);
    machine.pause(record);
    machine.resume(record);
    machine.setFeedOverride(80.4, record);
    machine.abort(record);
    QTRY_COMPARE_WITH_TIMEOUT(acks.size(), 12, 2000);
    const QStringList sent = server.received.mid(4);
    QCOMPARE(sent,
             (QStringList{QStringLiteral("set estop off"), QStringLiteral("set machine on"),
                          QStringLiteral("set mode mdi"), QStringLiteral("set mdi G0 X1"),
                          QStringLiteral("set mode auto"), QStringLiteral("set run"),
                          QStringLiteral("set open /tmp/x.nc"), QStringLiteral("set run"),
                          QStringLiteral("set pause"), QStringLiteral("set resume"),
                          QStringLiteral("set feed_override 80"), QStringLiteral("set abort")}));
    QCOMPARE(acks[5], QStringLiteral("refused SET RUN NAK"));
    QCOMPARE(acks[7], QStringLiteral("ok SET RUN ACK"));
    QCOMPARE(acks.filter(QStringLiteral("refused")).size(), 1);
}

void TestLinuxcncClient::socketClosedReportedFast()
{
    FakeRshServer server;
    server.joints = homeJoints();
    LinuxcncMachine machine;
    QSignalSpy ready(&machine, &LinuxcncMachine::ready);
    QSignalSpy down(&machine, &LinuxcncMachine::linkDown);
    machine.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(2000));
    server.setFault(FakeRshServer::Fault::Close, "get program_status");
    machine.startPolling(40);
    QVERIFY(down.wait(2000));
    QVERIFY(server.faultFired);
    QVERIFY2(server.faultClock.elapsed() < 1000, QByteArray::number(server.faultClock.elapsed()));
    QVERIFY(down.front().front().toString().contains(QLatin1String("closed")));
    QCOMPARE(machine.client().state(), RshClient::State::Disconnected);
}

void TestLinuxcncClient::hangReportedWithinOneSecond()
{
    FakeRshServer server;
    server.joints = homeJoints();
    LinuxcncMachine machine;
    QSignalSpy ready(&machine, &LinuxcncMachine::ready);
    QSignalSpy down(&machine, &LinuxcncMachine::linkDown);
    machine.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(2000));
    machine.startPolling(40);
    QTRY_VERIFY_WITH_TIMEOUT(machine.polls() >= 3, 2000);
    // The peer stops answering from the next request on (its socket stays open).
    server.setFault(FakeRshServer::Fault::Hang, "get");
    QVERIFY(down.wait(3000));
    QVERIFY(server.faultFired);
    const qint64 ms = server.faultClock.elapsed();
    QVERIFY2(ms < 1000 && ms >= 850, QByteArray::number(ms));
    QVERIFY(down.front().front().toString().contains(QLatin1String("no reply")));
}

void TestLinuxcncClient::slowRepliesWithinTimeout()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.setFault(FakeRshServer::Fault::Slow);
    server.delayMs = 300;
    RshClient client;
    QSignalSpy ready(&client, &RshClient::ready);
    QSignalSpy down(&client, &RshClient::linkDown);
    client.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(3000)); // four requests of 300 ms each
    RshReply reply;
    client.get(QStringLiteral("joint_pos"), [&](const RshReply &r) { reply = r; });
    QTRY_VERIFY_WITH_TIMEOUT(reply.ok, 2000);
    QCOMPARE(down.size(), 0);

    // Slower than the timeout: a fault. The login has a timeout of its own (a LinuxCNC that
    // has just started is slow to answer it), the requests after it the short one.
    server.delayMs = 700;
    RshClient strict;
    QSignalSpy strictReady(&strict, &RshClient::ready);
    QSignalSpy strictDown(&strict, &RshClient::linkDown);
    strict.connectToServer(settingsFor(server, 500, 1000));
    QVERIFY(strictReady.wait(5000));
    QElapsedTimer clock;
    clock.start();
    strict.get(QStringLiteral("joint_pos"));
    QVERIFY(strictDown.wait(3000));
    QVERIFY2(clock.elapsed() < 1000, QByteArray::number(clock.elapsed()));
    QVERIFY(strictDown.front().front().toString().contains(QLatin1String("within 500 ms")));

    server.delayMs = 1200;
    RshClient slowLogin;
    QSignalSpy slowDown(&slowLogin, &RshClient::linkDown);
    clock.restart();
    slowLogin.connectToServer(settingsFor(server, 500, 1000));
    QVERIFY(slowDown.wait(3000));
    QVERIFY2(clock.elapsed() >= 950 && clock.elapsed() < 1500, QByteArray::number(clock.elapsed()));
    QVERIFY2(slowDown.front().front().toString().contains(
                 QLatin1String("no reply to 'hello ***** hexamill 1.0' within 1000 ms")),
             qPrintable(slowDown.front().front().toString()));
}

void TestLinuxcncClient::overlongLineRejected()
{
    FakeRshServer server;
    RshClient client;
    QSignalSpy ready(&client, &RshClient::ready);
    QSignalSpy down(&client, &RshClient::linkDown);
    // (A reply timeout far above the time to send the line: under load the 0.9 s default
    // once ran out first, while the fake server was still writing its 64 MiB.)
    RshSettings s = settingsFor(server, 20000);
    s.maxLineBytes = 4096;
    client.connectToServer(s);
    QVERIFY(ready.wait(2000));
    server.longLineBytes = 64 << 20; // 64 MiB without a line end
    server.setFault(FakeRshServer::Fault::LongLine, "get joint_pos");
    bool answered = false, ok = true;
    client.get(QStringLiteral("joint_pos"), [&](const RshReply &r) {
        answered = true;
        ok = r.ok;
    });
    QVERIFY(down.wait(20000));
    QVERIFY2(down.front().front().toString().contains(QLatin1String("longer than 4096")),
             qPrintable(down.front().front().toString()));
    QVERIFY(answered);
    QVERIFY(!ok);
    QCOMPARE(client.state(), RshClient::State::Disconnected);
    QCOMPARE(client.pendingRequests(), 0);
}

void TestLinuxcncClient::garbageAndUnaskedLines()
{
    for (const auto fault : {FakeRshServer::Fault::Garbage, FakeRshServer::Fault::Unasked}) {
        FakeRshServer server;
        RshClient client;
        QSignalSpy ready(&client, &RshClient::ready);
        QSignalSpy down(&client, &RshClient::linkDown);
        client.connectToServer(settingsFor(server));
        QVERIFY(ready.wait(2000));
        server.setFault(fault, "get joint_pos");
        client.get(QStringLiteral("joint_pos"));
        QVERIFY(down.wait(2000));
        const QString reason = down.front().front().toString();
        QVERIFY2(reason.contains(fault == FakeRshServer::Fault::Garbage
                                     ? QLatin1String("garbage")
                                     : QLatin1String("does not answer")),
                 qPrintable(reason));
    }
}

void TestLinuxcncClient::noResendAfterDrop()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    server.setFault(FakeRshServer::Fault::Close, "set run");
    const CliRun r = runCli(server, "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n");
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("disconnected") != std::string::npos, r.err.c_str());
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    QCOMPARE(server.count(QStringLiteral("set open")), 1);

    // A reconnect (on request) logs in and sends nothing else by itself.
    const int before = int(server.received.size());
    LinuxcncMachine machine;
    QSignalSpy ready(&machine, &LinuxcncMachine::ready);
    machine.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(2000));
    QTest::qWait(1200);
    QCOMPARE(int(server.received.size()), before + 4);
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    QCOMPARE(server.count(QStringLiteral("set open")), 1);
    QCOMPARE(server.connections, 2);
}

void TestLinuxcncClient::pollingRate()
{
    FakeRshServer server;
    server.joints = homeJoints();
    LinuxcncMachine machine;
    QSignalSpy ready(&machine, &LinuxcncMachine::ready);
    machine.connectToServer(settingsFor(server));
    QVERIFY(ready.wait(2000));
    QSignalSpy updates(&machine, &LinuxcncMachine::statusUpdated);
    machine.startPolling(40);
    QTest::qWait(1000);
    machine.stopPolling();
    QVERIFY2(updates.size() >= 20, QByteArray::number(updates.size()));
    QVERIFY(std::abs(machine.status().joints[2] - homeJoints()[2]) < 1e-6);
    QVERIFY(machine.status().allHomed());
}

/// A poll's requests go out together (pipelineDepth) and are matched in order: with every
/// reply 100 ms late a poll takes ~100 ms, not 11 × 100 ms; one at a time (depth 1) it does.
void TestLinuxcncClient::pipelinedPollIsOneRoundTrip()
{
    for (const int depth : {16, 1}) {
        FakeRshServer server;
        server.joints = homeJoints();
        server.pose = homePose();
        LinuxcncMachine machine;
        QSignalSpy ready(&machine, &LinuxcncMachine::ready);
        QSignalSpy down(&machine, &LinuxcncMachine::linkDown);
        RshSettings s = settingsFor(server);
        s.pipelineDepth = depth;
        machine.connectToServer(s);
        QVERIFY(ready.wait(2000));
        server.delayMs = 100;
        server.setFault(FakeRshServer::Fault::Slow);
        QSignalSpy updates(&machine, &LinuxcncMachine::statusUpdated);
        machine.startPolling(40);
        QTest::qWait(1500);
        machine.stopPolling();
        QCOMPARE(down.size(), 0);
        qInfo("pipeline depth %d: %lld polls in 1.5 s at 100 ms per reply", depth,
              static_cast<long long>(updates.size()));
        if (depth > 1) {
            QVERIFY2(updates.size() >= 8, QByteArray::number(updates.size()));
            // Each snapshot is whole and right (every reply matched to its request).
            QVERIFY(std::abs(machine.status().joints[5] - homeJoints()[5]) < 1e-6);
            QVERIFY(std::abs(machine.status().pose[2] - homePose()[2]) < 1e-6);
            QVERIFY(machine.status().allHomed());
            QCOMPARE(machine.status().program, ProgramStatus::Idle);
        } else {
            QVERIFY2(updates.size() <= 2, QByteArray::number(updates.size()));
        }
    }
}

/// The fault rules hold with requests sent ahead: a fault in the middle of a poll ends the
/// link, every request out or queued is answered failed, and no snapshot is made of it.
void TestLinuxcncClient::faultsMidPipelinedPoll()
{
    using Fault = FakeRshServer::Fault;
    const std::pair<Fault, const char *> cases[] = {
        {Fault::Garbage, "garbage"},
        {Fault::LongLine, "longer than 4096"},
        {Fault::Unasked, "does not answer"},
        {Fault::Close, "closed"},
        {Fault::Hang, "no reply to 'get abs_act_pos' within 900 ms"},
    };
    for (const auto &[fault, reason] : cases) {
        FakeRshServer server;
        server.joints = homeJoints();
        server.pose = homePose();
        server.longLineBytes = 1 << 16;
        LinuxcncMachine machine;
        QSignalSpy ready(&machine, &LinuxcncMachine::ready);
        QSignalSpy down(&machine, &LinuxcncMachine::linkDown);
        machine.connectToServer(settingsFor(server));
        QVERIFY(ready.wait(2000));
        machine.startPolling(40);
        QTRY_VERIFY_WITH_TIMEOUT(machine.polls() >= 3, 2000);
        // The 6th of the poll's 11 requests (joint_pos, the 5th, is answered).
        server.setFault(fault, "get abs_act_pos");
        QVERIFY(down.wait(3000));
        const int polls = machine.polls();
        QVERIFY2(down.front().front().toString().contains(QLatin1String(reason)),
                 qPrintable(down.front().front().toString()));
        QCOMPARE(machine.client().pendingRequests(), 0);
        QCOMPARE(machine.client().state(), RshClient::State::Disconnected);
        QTest::qWait(200);
        QCOMPARE(machine.polls(), polls);
        QCOMPARE(server.connections, 1);
    }
}

void TestLinuxcncClient::consistencyCheck()
{
    const MachineModel &m = defaultMachine();
    std::array<double, 6> joints = homeJoints();
    const std::array<double, 6> pose = homePose();
    QVERIFY(checkConsistency(m, joints, pose, "paper.json", "localhost:5007").ok);
    joints[3] += 0.005;
    QVERIFY(checkConsistency(m, joints, pose, "paper.json", "localhost:5007").ok);
    joints[3] += 0.015;
    const ConsistencyCheck c = checkConsistency(m, joints, pose, "paper.json", "localhost:5007");
    QVERIFY(!c.ok);
    QCOMPARE(c.worstJoint, 3);
    QVERIFY(std::abs(c.worstDiffMm - 0.02) < 1e-9);
    QVERIFY(c.message.find("does not match the machine file paper.json") != std::string::npos);
    QVERIFY(c.message.find("localhost:5007") != std::string::npos);
    QVERIFY(c.message.find("joint 3") != std::string::npos);
    QVERIFY(c.message.find("0.0200 mm") != std::string::npos);
    // Another pose than LinuxCNC's joints: refused too.
    std::array<double, 6> moved = pose;
    moved[0] += 1.0;
    QVERIFY(!checkConsistency(m, homeJoints(), moved, "paper.json", "x").ok);
}

void TestLinuxcncClient::followingMatchesThePlan()
{
    const MachineModel &machine = defaultMachine();
    const std::string file = HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc";
    gcode::ParseOptions po = validate::parseOptionsFor(machine, gcode::Position{});
    po.fileName = file;
    const validate::Validation v = validate::validateFile(file, machine, po, {});
    QVERIFY(v.trajectory);
    const PlannedLegPath plan(*v.trajectory);
    // "LinuxCNC" on the planned path but at its own times (every 37.3 ms, off the 1 ms grid),
    // reporting the planned line: the deviation is the chord error only.
    std::vector<RunSample> run;
    motion::TrajectoryCursor cursor;
    for (double t = 0.0; t < v.trajectory->duration(); t += 0.0373) {
        motion::TrajectorySample s;
        v.trajectory->sample(t, s, cursor);
        RunSample r{t, int(s.line), {}, {}};
        for (int k = 0; k < 6; ++k)
            r.joints[std::size_t(k)] = s.length[k];
        r.pose = {s.pose.position.x(),         s.pose.position.y(),
                  s.pose.position.z(),         radToDeg(s.pose.angles.x()),
                  radToDeg(s.pose.angles.y()), radToDeg(s.pose.angles.z())};
        run.push_back(r);
    }
    control::Metrics m = linuxcncMetrics(machine, plan, run, v.trajectory->duration());
    QVERIFY2(m.overall.maxAbsErrorMm < 1e-4, QByteArray::number(m.overall.maxAbsErrorMm));
    QVERIFY2(m.maxTipErrorMm < 1e-3, QByteArray::number(m.maxTipErrorMm));
    QCOMPARE(m.samples, std::uint64_t(run.size()));
    // Leg 3 off by 0.05 mm on one sample in the middle of the square: found, on that leg.
    // (Off the path the nearest planned point moves too, so the figure is a little smaller.)
    run[run.size() / 2].joints[2] += 0.05;
    m = linuxcncMetrics(machine, plan, run, v.trajectory->duration());
    QVERIFY2(m.legs[2].maxAbsErrorMm > 0.03 && m.legs[2].maxAbsErrorMm <= 0.0501,
             QByteArray::number(m.legs[2].maxAbsErrorMm));
    // A sample reporting a wrong line is matched on that line's neighbourhood only: far off.
    run[run.size() / 2].joints[2] -= 0.05;
    run[run.size() / 2].line = 4; // the rapid down, while the sample is on the square
    m = linuxcncMetrics(machine, plan, run, v.trajectory->duration());
    QVERIFY2(m.overall.maxAbsErrorMm > 1.0, QByteArray::number(m.overall.maxAbsErrorMm));
}

void TestLinuxcncClient::runHappyPath()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    server.homed = false;
    const CliRun r = runCli(server, "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n");
    QVERIFY2(r.code == cli::ExitCode::Ok, r.err.c_str());
    QVERIFY2(r.out.find("cycle time:") != std::string::npos, r.out.c_str());
    QVERIFY(r.out.find("tool tip error:") != std::string::npos);
    QVERIFY(r.out.find("LinuxCNC polls") != std::string::npos);
    QVERIFY(r.err.find("matches") != std::string::npos);
    // The bring-up and one program, each command once, in order.
    const QStringList &log = server.received;
    const auto at = [&](const char *what) {
        for (qsizetype i = 0; i < log.size(); ++i)
            if (log[i].startsWith(QLatin1String(what)))
                return i;
        return qsizetype(-1);
    };
    QVERIFY(at("set estop off") > 0);
    QVERIFY(at("set machine on") > at("set estop off"));
    QVERIFY(at("set home -1") > at("set machine on"));
    QVERIFY(at("set mode auto") > at("set home -1"));
    QCOMPARE(server.count(QStringLiteral("set open ")), 1);
    QVERIFY(at("set open /") > at("set mode auto"));
    QVERIFY(log[at("set open /")].endsWith(QLatin1String("/prog.nc")));
    QVERIFY(at("set run") > at("set open /"));
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    QCOMPARE(server.count(QStringLiteral("set abort")), 0);
}

void TestLinuxcncClient::runStoppedBeforeTheEnd()
{
    // The fake's joints stay at home: a program that ends 10 mm lower did not get there.
    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    const CliRun r = runCli(server, "G21 G90\nG01 Z490 F600\nM30\n");
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("stopped before the end of the program") != std::string::npos,
             r.err.c_str());
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
}

void TestLinuxcncClient::runRefusesMismatchedConfiguration()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.joints[4] += 0.5; // a LinuxCNC configured from another machine file
    server.pose = homePose();
    const CliRun r = runCli(server, "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n");
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("does not match the machine file") != std::string::npos, r.err.c_str());
    QVERIFY(r.err.find("joint 4") != std::string::npos);
    QCOMPARE(server.count(QStringLiteral("set open")), 0);
    QCOMPARE(server.count(QStringLiteral("set run")), 0);
}

void TestLinuxcncClient::runRefusesInvalidProgram()
{
    FakeRshServer server;
    // Far out of the workspace: HexaMill's validation refuses it before connecting.
    const CliRun r = runCli(server, "G21 G90\nG01 X900 F600\nM30\n");
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("nothing was sent to LinuxCNC") != std::string::npos, r.err.c_str());
    QCOMPARE(server.connections, 0);
}

void TestLinuxcncClient::runStopsOnLinuxcncError()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    server.runPolls = 1000;
    server.setFault(FakeRshServer::Fault::Error, "set run");
    const CliRun r = runCli(server, "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n");
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("LinuxCNC error: fake joint 2 following error") != std::string::npos,
             r.err.c_str());
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set abort")), 1, 1000);
}

void TestLinuxcncClient::runReportsHang()
{
    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    server.runPolls = 1000;
    server.setFault(FakeRshServer::Fault::Hang, "set run");
    QElapsedTimer clock;
    const CliRun r
        = runCli(server, "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n", {"--timeout", "0.5"});
    QCOMPARE(int(r.code), int(cli::ExitCode::Failure));
    QVERIFY2(r.err.find("no reply to 'set run' within 500 ms") != std::string::npos, r.err.c_str());
    QVERIFY(server.faultClock.elapsed() < 2000);
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
}

void TestLinuxcncClient::hostPort()
{
    std::string host;
    unsigned port = 0;
    QVERIFY(parseHostPort("5007", host, port));
    QCOMPARE(host, std::string("localhost"));
    QCOMPARE(port, 5007u);
    QVERIFY(parseHostPort("cnc.local:6000", host, port));
    QCOMPARE(host, std::string("cnc.local"));
    QCOMPARE(port, 6000u);
    QVERIFY(parseHostPort("[::1]:5007", host, port));
    QCOMPARE(host, std::string("::1"));
    QVERIFY(!parseHostPort("cnc:", host, port));
    QVERIFY(!parseHostPort("cnc:70000", host, port));
    QVERIFY(!parseHostPort("::1:5007", host, port));
    QVERIFY(isLocalHost("127.0.0.1"));
    QVERIFY(isLocalHost("localhost"));
    QVERIFY(!isLocalHost("192.168.1.5"));
}

void TestLinuxcncClient::remoteHostWarning()
{
    const std::string file = (m_dir.path() + QStringLiteral("/prog.nc")).toStdString();
    std::ofstream(file, std::ios::binary) << "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n";
    std::ostringstream out, err;
    // 192.0.2.1 (TEST-NET-1) is never routed: the connect times out.
    const cli::ExitCode code = runOnLinuxcnc({file, "--linuxcnc", "192.0.2.1:5007"}, out, err);
    QCOMPARE(int(code), int(cli::ExitCode::Failure));
    QVERIFY2(err.str().find("clear text") != std::string::npos, err.str().c_str());
    QVERIFY(err.str().find("disconnected") != std::string::npos);
}

void TestLinuxcncClient::binaryRunsIt()
{
    // app/main.cpp registers `run` with the CLI: listed in --help, headless, no display.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    QProcess help;
    help.setProcessEnvironment(env);
    help.start(QStringLiteral(HEXAMILL_BINARY), {QStringLiteral("--help")});
    QVERIFY(help.waitForFinished(30000));
    QVERIFY(help.readAllStandardOutput().contains("hexamill run FILE --linuxcnc [HOST:]PORT"));

    FakeRshServer server;
    server.joints = homeJoints();
    server.pose = homePose();
    const QString file = m_dir.path() + QStringLiteral("/bin.nc");
    std::ofstream(file.toStdString(), std::ios::binary)
        << "G21 G90\nG01 Z490 F600\nG01 Z500\nM30\n";
    QProcess run;
    run.setProcessEnvironment(env);
    QSignalSpy finished(&run, &QProcess::finished);
    run.start(QStringLiteral(HEXAMILL_BINARY),
              {QStringLiteral("run"), file, QStringLiteral("--linuxcnc"),
               QStringLiteral("127.0.0.1:%1").arg(server.port()), QStringLiteral("--json")});
    QVERIFY(finished.wait(30000)); // the fake is served by this event loop meanwhile
    const QByteArray err = run.readAllStandardError();
    QVERIFY2(run.exitCode() == 0, err.constData());
    const QByteArray out = run.readAllStandardOutput();
    QVERIFY2(out.contains("\"machine\": \"linuxcnc\""), out.constData());
    QVERIFY(out.contains("\"pollRateHz\""));
    QCOMPARE(server.count(QStringLiteral("set run")), 1);

    QProcess usage;
    usage.setProcessEnvironment(env);
    usage.start(QStringLiteral(HEXAMILL_BINARY), {QStringLiteral("run"), file});
    QVERIFY(usage.waitForFinished(30000));
    QCOMPARE(usage.exitCode(), 2);
}

QTEST_GUILESS_MAIN(TestLinuxcncClient)
#include "tst_linuxcnc_client.moc"
