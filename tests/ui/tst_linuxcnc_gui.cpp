// The main window driving LinuxCNC (issue 18 item 2) against the fake linuxcncrsh of
// tests/linuxcnc, offscreen: connect, the consistency refusal, an invalid program never
// sent, Cycle Start / Feed Hold / Resume / Stop / feed override as their rsh commands, the
// DRO and the charts fed by LinuxCNC's polls, LinuxCNC's errors in the diagnostics panel, a
// dropped link shown as disconnected, and the passwords never in QSettings.

#include "fake_rsh_server.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "quiet_prompter.h"
#include "ui/analysis.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/format.h"
#include "ui/linuxcnc_backend.h"
#include "ui/main_window.h"
#include "ui/password_store.h"
#include "ui/run_controls.h"
#include "ui/settings/linuxcnc_dialog.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

/// The fake LinuxCNC standing at the built-in machine's home with the joints HexaMill's IK
/// gives there: its configuration "matches".
void matchHome(FakeRshServer &server)
{
    const MachineModel &m = defaultMachine();
    const LegVector l = inverseKinematics(m, m.home);
    for (int i = 0; i < 6; ++i)
        server.joints[std::size_t(i)] = l[i];
    const Pose &h = m.home;
    server.pose = {h.position.x(),         h.position.y(),         h.position.z(),
                   radToDeg(h.angles.x()), radToDeg(h.angles.y()), radToDeg(h.angles.z())};
}

LinuxcncConnection connectionTo(const FakeRshServer &server)
{
    LinuxcncConnection c;
    c.rsh.host = QStringLiteral("127.0.0.1");
    c.rsh.port = server.port();
    return c;
}

QString writeProgram(QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(text);
    return path;
}

struct Window
{
    test::QuietPrompter *prompter = new test::QuietPrompter;
    std::unique_ptr<MainWindow> w
        = std::make_unique<MainWindow>(nullptr, std::unique_ptr<Prompter>(prompter));
};

bool openAndValidate(MainWindow &w, const QString &path)
{
    return w.openFile(path)
           && QTest::qWaitFor([&] { return !w.analysis()->running() && w.analysisResult(); },
                              20000);
}

/// A valid move near home (the workspace around home is small).
const QByteArray kValidProgram = "G91 G1 X1 F600\nG90\nM2\n";

/// `pose` moved by `dx` mm in X, with HexaMill's IK of it as the joints (a "matching" LinuxCNC
/// standing there).
void placeAt(const MachineModel &m, double dx, std::array<double, 6> &pose,
             std::array<double, 6> &joints)
{
    Pose p = m.home;
    p.position.x() += dx;
    const LegVector l = inverseKinematics(m, p);
    for (int i = 0; i < 6; ++i)
        joints[std::size_t(i)] = l[i];
    pose = {p.position.x(),         p.position.y(),         p.position.z(),
            radToDeg(p.angles.x()), radToDeg(p.angles.y()), radToDeg(p.angles.z())};
}

/// The X of the start the shown validation is from.
double validatedStartX(MainWindow &w)
{
    const auto r = w.analysisResult();
    return r && r->report.program ? r->report.program->start[0] : NAN;
}

void maybeScreenshot(QWidget *widget, const char *name)
{
    const QString dir = qEnvironmentVariable("HEXAMILL_SCREENSHOT_DIR");
    if (!dir.isEmpty())
        widget->grab().save(QDir(dir).filePath(QString::fromLatin1(name) + QStringLiteral(".png")));
}

} // namespace

class TestLinuxcncGui : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void connectsAndShowsLinuxcnc();
    void refusesMismatchedConfiguration();
    void refusesInvalidProgram();
    void runControlsMapToRshCommands();
    void linuxcncErrorInDiagnostics();
    void dropShownAsDisconnected();
    void passwordsNeverInSettings();
    void validatesFromLinuxcncPose();
    void refusesWhenMovedAfterValidation();
    void showsLinuxcncRunTimes();
    void checksRefusedConfigurationAgain();
    void realLinuxcnc();
};

void TestLinuxcncGui::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_linuxcnc_gui"));
}

void TestLinuxcncGui::init()
{
    QSettings().clear();
}

void TestLinuxcncGui::connectsAndShowsLinuxcnc()
{
    FakeRshServer server;
    matchHome(server);
    Window win;
    MainWindow &w = *win.w;
    QCOMPARE(w.backend(), static_cast<MachineBackend *>(w.findChild<SimulationBackend *>()));
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QCOMPARE(w.backend(), static_cast<MachineBackend *>(w.linuxcnc()));
    QVERIFY(win.prompter->warnings.isEmpty());
    // The read-out follows LinuxCNC's polls (≥ 20 Hz: 40 ms).
    const double z = server.pose[2];
    QTRY_COMPARE(w.dro()->axisText(2, true).toDouble(), std::round(z * 1000.0) / 1000.0);
    QTRY_COMPARE(w.dro()->legText(0).toDouble(), std::round(server.joints[0] * 1000.0) / 1000.0);
    const int before = w.linuxcnc()->lcnc().polls();
    QTest::qWait(500);
    QVERIFY2(w.linuxcnc()->lcnc().polls() - before >= 10,
             qPrintable(QString::number(w.linuxcnc()->lcnc().polls() - before)));
    // Machine ▸ LinuxCNC: Estop Reset and Machine On sends both.
    w.backend()->machineOn();
    QTRY_COMPARE(server.count(QStringLiteral("set machine on")), 1);
    QCOMPARE(server.count(QStringLiteral("set estop off")), 1);
    QTRY_VERIFY(w.linuxcnc()->machineStatus().state == MachineStatus::State::Idle);
    w.disconnectLinuxcnc();
    QCOMPARE(w.linuxcnc()->link(), LinuxcncBackend::Link::Offline);
    QCOMPARE(w.backend(), static_cast<MachineBackend *>(w.findChild<SimulationBackend *>()));
}

void TestLinuxcncGui::refusesMismatchedConfiguration()
{
    FakeRshServer server;
    matchHome(server);
    server.joints[3] += 0.05; // 0.05 mm off: another configuration
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram);
    Window win;
    MainWindow &w = *win.w;
    QVERIFY(openAndValidate(w, path));
    QVERIFY(w.programReady());
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Refused, 5000);
    QTRY_COMPARE(win.prompter->warnings.size(), 1);
    QVERIFY2(win.prompter->warnings[0].contains(QStringLiteral("does not match the machine file")),
             qPrintable(win.prompter->warnings[0]));
    QVERIFY(win.prompter->warnings[0].contains(QStringLiteral("joint 3")));
    QVERIFY(!w.runControls()->cycleStart()->isEnabled());
    w.runControls()->cycleStart()->trigger();
    emit w.runControls()->cycleStart()->triggered(); // (even if a stale button sent it)
    QTest::qWait(200);
    QCOMPARE(server.count(QStringLiteral("set open")), 0);
    QCOMPARE(server.count(QStringLiteral("set run")), 0);
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("refuses")),
             qPrintable(w.statusBar()->currentMessage()));
}

void TestLinuxcncGui::refusesInvalidProgram()
{
    FakeRshServer server;
    matchHome(server);
    QTemporaryDir dir;
    // Out of the machine's reach: a valid G-code line, an invalid program on this machine.
    const QString path = writeProgram(dir, QStringLiteral("far.nc"), "G90 G1 X900 F600\nM2\n");
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QVERIFY(openAndValidate(w, path));
    QVERIFY(!w.programReady());
    QVERIFY(!w.runControls()->cycleStart()->isEnabled());
    emit w.runControls()->cycleStart()->triggered();
    QTest::qWait(200);
    QCOMPARE(server.count(QStringLiteral("set open")), 0);
    QCOMPARE(server.count(QStringLiteral("set mode auto")), 0);
    QCOMPARE(server.count(QStringLiteral("set run")), 0);
    QVERIFY2(w.statusBar()->currentMessage().contains(
                 QStringLiteral("refuses to send the program to LinuxCNC")),
             qPrintable(w.statusBar()->currentMessage()));
}

void TestLinuxcncGui::runControlsMapToRshCommands()
{
    FakeRshServer server;
    matchHome(server);
    server.runPolls = 100000; // runs until Stop
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram);
    Window win;
    MainWindow &w = *win.w;
    LinuxcncConnection c = connectionTo(server);
    c.localFolder = dir.path();
    c.remoteFolder = QStringLiteral("/home/cnc/nc_files");
    w.connectLinuxcnc(c);
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QVERIFY(openAndValidate(w, path));
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    w.runControls()->cycleStart()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set run")), 1, 3000);
    // Mode auto, the program under its mapped path, a check that LinuxCNC opened it, run.
    const QStringList sets = [&] {
        QStringList out;
        for (const QString &r : server.received)
            if (r.startsWith(QStringLiteral("set ")) || r == QStringLiteral("get program"))
                out << r;
        return out;
    }();
    const qsizetype at = sets.indexOf(QStringLiteral("set mode auto"));
    QVERIFY2(at >= 0, qPrintable(sets.join(QLatin1Char('|'))));
    QCOMPARE(sets.mid(at, 4),
             (QStringList{QStringLiteral("set mode auto"),
                          QStringLiteral("set open /home/cnc/nc_files/ok.nc"),
                          QStringLiteral("get program"), QStringLiteral("set run")}));
    // LinuxCNC's executing line (the fake says 3) and its joints on the charts.
    QTRY_VERIFY(w.linuxcnc()->running());
    QTRY_VERIFY(w.charts()->sampleCount() >= 3);
    QTRY_COMPARE(w.lineLabelText(), QStringLiteral("Line 3"));
    maybeScreenshot(&w, "linuxcnc-running");
    // LinuxCNC's homing, not the simulated machine's, in the status bar.
    const auto *homedLabel = w.findChild<QLabel *>(QStringLiteral("StatusHomed"));
    QVERIFY(homedLabel);
    QVERIFY(homedLabel->isHidden());
    w.runControls()->setFeedOverride(0.8);
    QTRY_COMPARE(server.count(QStringLiteral("set feed_override 80")), 1);
    QTRY_VERIFY(w.runControls()->feedHold()->isEnabled());
    w.runControls()->feedHold()->trigger();
    QTRY_COMPARE(server.count(QStringLiteral("set pause")), 1);
    emit w.runControls()->resume()->triggered();
    QTRY_COMPARE(server.count(QStringLiteral("set resume")), 1);
    emit w.runControls()->stop()->triggered();
    QTRY_COMPARE(server.count(QStringLiteral("set abort")), 1);
    QTRY_VERIFY(!w.linuxcnc()->running());
    // Nothing was sent twice, and the simulation never ran.
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    QCOMPARE(server.count(QStringLiteral("set open")), 1);
    QVERIFY(!w.simulation()->busy());
}

void TestLinuxcncGui::linuxcncErrorInDiagnostics()
{
    FakeRshServer server;
    matchHome(server);
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    server.setFault(FakeRshServer::Fault::Error, "get error");
    DiagnosticsModel *model = w.diagnosticsPanel()->model();
    auto found = [&] {
        for (int r = 0; r < model->rowCount(); ++r) {
            const Diagnostic &d = model->diagnostic(r);
            if (d.code == "linuxcnc.error" && d.severity == Severity::Error
                && d.message.find("fake joint 2 following error") != std::string::npos)
                return true;
        }
        return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(found(), 3000);
    QCOMPARE(model->count(Severity::Error), 1);
    // Kept when a program is validated again.
    QTemporaryDir dir;
    QVERIFY(openAndValidate(w, writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram)));
    QVERIFY(found());
}

void TestLinuxcncGui::dropShownAsDisconnected()
{
    FakeRshServer server;
    matchHome(server);
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    server.setFault(FakeRshServer::Fault::Close, "get program_status");
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Offline, 1000);
    QVERIFY2(server.faultClock.elapsed() < 1000,
             qPrintable(QString::number(server.faultClock.elapsed())));
    QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("disconnected")));
    QCOMPARE(server.connections, 1); // never reconnects on its own
    QTest::qWait(300);
    QCOMPARE(server.connections, 1);
}

void TestLinuxcncGui::passwordsNeverInSettings()
{
    const QString connectPw = QStringLiteral("c0nnectSecret42");
    const QString enablePw = QStringLiteral("en4bleSecret42");
    PasswordStore store;
    LinuxcncDialog dialog(&store);
    LinuxcncConnection c;
    c.rsh.host = QStringLiteral("cnc-mill.example");
    c.rsh.port = 5008;
    c.rsh.connectPassword = connectPw;
    c.rsh.enablePassword = enablePw;
    c.localFolder = QStringLiteral("/tmp/nc");
    c.remoteFolder = QStringLiteral("/home/cnc/nc");
    dialog.setConnection(c);
    // A host that is not this computer: the clear-text warning.
    QVERIFY(dialog.warningLabel()->text().contains(QStringLiteral("clear text")));
    maybeScreenshot(&dialog, "linuxcnc-dialog");
    bool stored = false;
    QString error;
    dialog.store([&](const QString &e) {
        stored = true;
        error = e;
    });
    // (The keyring may be absent here: then the error says so, and still nothing is in
    // QSettings.)
    QTRY_VERIFY_WITH_TIMEOUT(stored, 10000);
    qInfo("keyring: %s", error.isEmpty() ? "stored" : qPrintable(error));
    QSettings settings;
    settings.sync();
    for (const QString &key : settings.allKeys()) {
        const QString value = settings.value(key).toString();
        QVERIFY2(!value.contains(connectPw) && !value.contains(enablePw), qPrintable(key));
    }
    QFile file(settings.fileName());
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(settings.fileName()));
    const QByteArray bytes = file.readAll();
    QVERIFY(bytes.contains("cnc-mill.example"));
    QVERIFY(!bytes.contains(connectPw.toUtf8()));
    QVERIFY(!bytes.contains(enablePw.toUtf8()));
    // What is kept comes back (without the passwords).
    const LinuxcncConnection back = LinuxcncDialog::loadSettings();
    QCOMPARE(back.rsh.host, c.rsh.host);
    QCOMPARE(back.rsh.port, c.rsh.port);
    QCOMPARE(back.remoteFolder, c.remoteFolder);
    QCOMPARE(LinuxcncConnection(back).mapPath(QStringLiteral("/tmp/nc/a/b.nc")),
             QStringLiteral("/home/cnc/nc/a/b.nc"));
    QCOMPARE(back.mapPath(QStringLiteral("/tmp/ncx/b.nc")), QStringLiteral("/tmp/ncx/b.nc"));
}

/// Issue 18: while connected, a program is validated from LinuxCNC's pose, and again when
/// LinuxCNC comes to rest elsewhere (never on every poll, never while it runs): a program that
/// ends away from its start runs a second time.
void TestLinuxcncGui::validatesFromLinuxcncPose()
{
    FakeRshServer server;
    matchHome(server);
    const MachineModel &m = defaultMachine();
    server.runPolls = 30;
    server.moveAtRunEnd = true; // the program moves X by +1 mm: it ends there
    placeAt(m, 1.0, server.endPose, server.endJoints);
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram);
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QVERIFY(openAndValidate(w, path));
    QVERIFY(std::abs(validatedStartX(w) - m.home.position.x()) < 1e-5);
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    // At rest where it was validated from: not validated again, whatever the polls.
    QSignalSpy shown(&w, &MainWindow::analysisShown);
    QTest::qWait(300);
    QCOMPARE(shown.size(), 0);
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->running(), 3000);
    // Moved while the program runs (LinuxCNC's pose changes all the time then): nothing is
    // validated until it ends.
    placeAt(m, 0.5, server.pose, server.joints);
    QTRY_VERIFY_WITH_TIMEOUT(!w.linuxcnc()->running(), 5000);
    QCOMPARE(shown.size(), 0);
    QCOMPARE(server.count(QStringLiteral("set run")), 1);
    // At rest at X+1: validated from there, once.
    QTRY_COMPARE_WITH_TIMEOUT(shown.size(), 1, 5000);
    QVERIFY(std::abs(validatedStartX(w) - (m.home.position.x() + 1.0)) < 1e-5);
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    QTest::qWait(300);
    QCOMPARE(shown.size(), 1);
    // The second Cycle Start is sent (before: refused, "LinuxCNC stands elsewhere").
    server.moveAtRunEnd = false;
    w.runControls()->cycleStart()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set run")), 2, 3000);
    QCOMPARE(server.count(QStringLiteral("set open")), 2);
    QTRY_VERIFY_WITH_TIMEOUT(!w.linuxcnc()->running(), 5000);
    // Disconnected: validated again from where the simulated machine stands (home).
    w.disconnectLinuxcnc();
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(validatedStartX(w) - m.home.position.x()) < 1e-9, 5000);
}

/// A LinuxCNC that moved after the program was validated (and before it came to rest there)
/// is refused: the program would start elsewhere than validated. Once it stands still the
/// program is validated from there and runs.
void TestLinuxcncGui::refusesWhenMovedAfterValidation()
{
    FakeRshServer server;
    matchHome(server);
    const MachineModel &m = defaultMachine();
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram);
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QVERIFY(openAndValidate(w, path));
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    // Someone moves LinuxCNC (another screen, a jog): Cycle Start at the first poll there.
    placeAt(m, -0.5, server.pose, server.joints);
    bool pressed = false;
    QMetaObject::Connection c = connect(w.linuxcnc(), &LinuxcncBackend::sampleReady, this, [&] {
        if (!pressed && std::abs(w.linuxcnc()->pose()[0] - server.pose[0]) < 1e-9) {
            pressed = true;
            QVERIFY(!w.linuxcnc()->atRest());
            emit w.runControls()->cycleStart()->triggered();
        }
    });
    QTRY_VERIFY_WITH_TIMEOUT(pressed, 3000);
    disconnect(c);
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("stands elsewhere")),
             qPrintable(w.statusBar()->currentMessage()));
    QCOMPARE(server.count(QStringLiteral("set mode auto")), 0);
    QCOMPARE(server.count(QStringLiteral("set run")), 0);
    // Then validated from where it stands, and sent.
    QTRY_VERIFY_WITH_TIMEOUT(std::abs(validatedStartX(w) - (m.home.position.x() - 0.5)) < 1e-5,
                             5000);
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    w.runControls()->cycleStart()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set run")), 1, 3000);
}

/// Elapsed and remaining time while LinuxCNC runs (issue 18): elapsed by the wall clock since
/// `set run` without the feed hold, remaining from HexaMill's plan at LinuxCNC's position;
/// in the status bar (and the read-out's run box) as the simulated run shows them.
void TestLinuxcncGui::showsLinuxcncRunTimes()
{
    FakeRshServer server;
    matchHome(server);
    const MachineModel &m = defaultMachine();
    server.runPolls = 100000; // until Stop
    QTemporaryDir dir;
    // 1 mm at F60: about 1 s planned.
    const QString path = writeProgram(dir, QStringLiteral("slow.nc"), "G91 G1 X1 F60\nG90\nM2\n");
    Window win;
    MainWindow &w = *win.w;
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 5000);
    QVERIFY(openAndValidate(w, path));
    const double planned = w.analysisResult()->trajectory->duration();
    QVERIFY2(planned > 0.9 && planned < 2.0, qPrintable(QString::number(planned)));
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->running(), 3000);
    const auto *timeLabel = w.findChild<QLabel *>(QStringLiteral("StatusTime"));
    QVERIFY(timeLabel);
    auto times = [&] { return w.linuxcnc()->runnerStatus(true); };
    // LinuxCNC stands at the start: the whole plan remains; the clock runs.
    QTRY_VERIFY_WITH_TIMEOUT(times().metrics.cycleTimeS > 0.3, 3000);
    QCOMPARE(times().duration, planned);
    QVERIFY2(times().duration - times().plannedTime > planned - 0.05,
             qPrintable(QString::number(times().plannedTime)));
    QTRY_VERIFY2(timeLabel->text().endsWith(QStringLiteral(" left")),
                 qPrintable(timeLabel->text()));
    // Feed hold: the elapsed time stops.
    w.runControls()->feedHold()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->lcncStatus().program, linuxcnc::ProgramStatus::Paused,
                              2000);
    QTest::qWait(100);
    const double atHold = times().metrics.cycleTimeS;
    const QString heldText = timeLabel->text();
    QTest::qWait(600);
    QCOMPARE(times().metrics.cycleTimeS, atHold);
    QCOMPARE(timeLabel->text(), heldText);
    QVERIFY2(heldText.startsWith(formatDuration(atHold)), qPrintable(heldText));
    // Resumed, and LinuxCNC's joints at the end of the move: nothing remains; the clock runs on
    // from where it stopped (not counting the hold).
    QElapsedTimer resumed;
    resumed.start();
    w.runControls()->resume()->trigger();
    placeAt(m, 1.0, server.pose, server.joints);
    QTRY_VERIFY_WITH_TIMEOUT(times().duration - times().plannedTime < 0.02, 3000);
    QTRY_VERIFY2_WITH_TIMEOUT(times().metrics.cycleTimeS > atHold + 0.2,
                              qPrintable(QStringLiteral("%1 after %2 at the hold, state %3, %4")
                                             .arg(times().metrics.cycleTimeS)
                                             .arg(atHold)
                                             .arg(int(times().state))
                                             .arg(server.count(QStringLiteral("set resume")))),
                              3000);
    QVERIFY2(times().metrics.cycleTimeS < atHold + double(resumed.elapsed()) / 1000.0 + 0.1,
             qPrintable(QString::number(times().metrics.cycleTimeS)));
    QTRY_VERIFY2(timeLabel->text().endsWith(QStringLiteral("/ 0:00.0 left")),
                 qPrintable(timeLabel->text()));
    // Stop: "stopped at line 3 after ..., not finished", as the simulation says it.
    w.runControls()->stop()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!w.linuxcnc()->running(), 3000);
    QCOMPARE(times().state, control::MachineState::Finished);
    QVERIFY(times().aborted);
    QTRY_VERIFY2(timeLabel->text().contains(QStringLiteral("not finished")),
                 qPrintable(timeLabel->text()));
}

/// A refused configuration is checked again without reconnecting (Machine ▸ LinuxCNC: Check
/// the Configuration Again), e.g. after LinuxCNC's HAL was corrected.
void TestLinuxcncGui::checksRefusedConfigurationAgain()
{
    FakeRshServer server;
    matchHome(server);
    server.joints[3] += 0.05;
    Window win;
    MainWindow &w = *win.w;
    auto *again = w.findChild<QAction *>(QStringLiteral("CheckLinuxcncAgain"));
    QVERIFY(again);
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Refused, 5000);
    QTRY_VERIFY(again->isEnabled());
    // Still off: refused again (and said again).
    again->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(win.prompter->warnings.size(), 2, 3000);
    QCOMPARE(w.linuxcnc()->link(), LinuxcncBackend::Link::Refused);
    matchHome(server);
    QTest::qWait(100);
    again->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 3000);
    QVERIFY(w.linuxcnc()->refusal().isEmpty());
    QCOMPARE(server.connections, 1); // without reconnecting
    QCOMPARE(win.prompter->warnings.size(), 2);
}

/// On the real LinuxCNC that tests/linuxcnc/check_gui.py starts (HEXAMILL_LINUXCNC_PORT, the
/// program in HEXAMILL_LINUXCNC_PROGRAM, which ends HEXAMILL_LINUXCNC_PROGRAM_DX mm in X away
/// from its start): the operator's whole flow, twice - the second run from where the first
/// ended, validated from there. Skipped without it.
void TestLinuxcncGui::realLinuxcnc()
{
    const int port = qEnvironmentVariableIntValue("HEXAMILL_LINUXCNC_PORT");
    const QString program = qEnvironmentVariable("HEXAMILL_LINUXCNC_PROGRAM");
    const double dx
        = qEnvironmentVariable("HEXAMILL_LINUXCNC_PROGRAM_DX", QStringLiteral("0")).toDouble();
    if (port <= 0 || program.isEmpty())
        QSKIP("no LinuxCNC: run by tests/linuxcnc/check_gui.py (ctest -R linuxcnc_gui)");
    Window win;
    MainWindow &w = *win.w;
    LinuxcncConnection c;
    c.rsh.host = QStringLiteral("127.0.0.1");
    c.rsh.port = quint16(port);
    w.connectLinuxcnc(c);
    QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->link() == LinuxcncBackend::Link::Checking
                                 || w.linuxcnc()->link() == LinuxcncBackend::Link::Ready,
                             15000);
    w.backend()->machineOn();
    QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->lcncStatus().machineOn, 10000);
    QString error;
    QVERIFY2(w.backend()->homeAll(&error), qPrintable(error));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 20000);
    QVERIFY(openAndValidate(w, program));
    const Pose &home = defaultMachine().home;
    QElapsedTimer clock;
    int polls = 0;
    double runS = 0.0;
    for (int run = 0; run < 2; ++run) {
        // Validated from where LinuxCNC stands: home, then where the first run ended.
        const double startX = home.position.x() + run * dx;
        QTRY_VERIFY2_WITH_TIMEOUT(std::abs(validatedStartX(w) - startX) < 1e-3
                                      && w.runControls()->cycleStart()->isEnabled(),
                                  qPrintable(QStringLiteral("run %1: validated from X %2, %3")
                                                 .arg(run + 1)
                                                 .arg(validatedStartX(w))
                                                 .arg(w.notReadyReason())),
                                  10000);
        w.runControls()->cycleStart()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(
            w.linuxcnc()->lcncStatus().program == linuxcnc::ProgramStatus::Running, 10000);
        clock.start();
        const int pollsBefore = w.linuxcnc()->lcnc().polls();
        QSignalSpy ended(w.linuxcnc(), &LinuxcncBackend::runEnded);
        if (run == 0) {
            QTest::qWait(1000);
            w.runControls()->feedHold()->trigger();
            QTRY_VERIFY_WITH_TIMEOUT(
                w.linuxcnc()->lcncStatus().program == linuxcnc::ProgramStatus::Paused, 5000);
            // Held: the joints stand still, and so does the elapsed time.
            const auto held = w.linuxcnc()->lcncStatus().joints;
            const double elapsed = w.linuxcnc()->runnerStatus(true).metrics.cycleTimeS;
            QTest::qWait(500);
            for (int i = 0; i < 6; ++i)
                QVERIFY(std::abs(w.linuxcnc()->lcncStatus().joints[std::size_t(i)]
                                 - held[std::size_t(i)])
                        < 1e-4);
            QCOMPARE(w.linuxcnc()->runnerStatus(true).metrics.cycleTimeS, elapsed);
            QTRY_VERIFY(w.runControls()->resume()->isEnabled());
            w.runControls()->resume()->trigger();
            QTRY_VERIFY_WITH_TIMEOUT(
                w.linuxcnc()->lcncStatus().program == linuxcnc::ProgramStatus::Running, 5000);
        }
        QTRY_VERIFY_WITH_TIMEOUT(!w.linuxcnc()->running(), 30000);
        polls += w.linuxcnc()->lcnc().polls() - pollsBefore;
        runS += double(clock.elapsed()) / 1000.0;
        QCOMPARE(ended.size(), 1);
        const auto metrics = ended[0][0].value<control::Metrics>();
        const control::RunnerStatus times = w.linuxcnc()->runnerStatus(true);
        qInfo("run %d: LinuxCNC ran the program in %.2f s (elapsed %.2f s without the hold, "
              "HexaMill planned %.2f s); max |planned leg - joint| %.4f mm over %llu polls",
              run + 1, metrics.cycleTimeS, times.metrics.cycleTimeS, times.duration,
              metrics.overall.maxAbsErrorMm, static_cast<unsigned long long>(metrics.samples));
        QVERIFY(metrics.samples > 20);
        QVERIFY(metrics.overall.maxAbsErrorMm < 0.05);
        QCOMPARE(times.state, control::MachineState::Finished);
        QVERIFY(!times.aborted);
        QCOMPARE(w.diagnosticsPanel()->model()->count(Severity::Error), 0);
        // Where the program ends, as the DRO shows.
        const double endX = home.position.x() + (run + 1) * dx;
        QVERIFY2(std::abs(w.linuxcnc()->lcncStatus().pose[0] - endX) < 1e-3,
                 qPrintable(QString::number(w.linuxcnc()->lcncStatus().pose[0])));
        QVERIFY(std::abs(w.linuxcnc()->lcncStatus().pose[2] - home.position.z()) < 1e-3);
        QTRY_COMPARE(w.dro()->axisText(0, true).toDouble(), std::round(endX * 1000) / 1000);
    }
    // (check_gui.py asserts the rate.)
    qInfo("polled at %.1f Hz during the runs", polls / runS);
    w.disconnectLinuxcnc();
}

QTEST_MAIN(TestLinuxcncGui)
#include "tst_linuxcnc_gui.moc"
