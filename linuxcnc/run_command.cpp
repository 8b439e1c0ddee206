#include "linuxcnc/run_command.h"

#include "cli/args.h"
#include "cli/commands.h"
#include "hexamill/control/metrics_json.h"
#include "hexamill/validate/validator.h"
#include "linuxcnc/consistency.h"
#include "linuxcnc/following.h"
#include "linuxcnc/linuxcnc_machine.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

namespace hexamill::linuxcnc {

const char *const kRunHelp
    = R"(  hexamill run FILE --linuxcnc [HOST:]PORT [--machine F] [--timeout S] [--max-time S] [--json]
        validates FILE, then runs it on LinuxCNC through linuxcncrsh (HOST defaults to
        localhost; LinuxCNC opens the same absolute path): estop off, machine on, home if
        needed, a check that LinuxCNC's configuration matches the machine file, run to the
        end polled at 25 Hz; prints simulate's metrics with LinuxCNC's joints against the
        planned legs. --timeout: one reply [s] (0.9); --max-time: the whole run [s].
        Passwords from HEXAMILL_RSH_CONNECT_PW / HEXAMILL_RSH_ENABLE_PW (EMC / EMCTOO)
        exit 0; 1 refused program, LinuxCNC error or mismatch, disconnect or timeout; 2 usage
)";

bool parseHostPort(const std::string &text, std::string &host, unsigned &port)
{
    std::string portText = text;
    host = "localhost";
    if (!text.empty() && text.front() == '[') {
        const auto close = text.find("]:");
        if (close == std::string::npos)
            return false;
        host = text.substr(1, close - 1);
        portText = text.substr(close + 2);
    } else if (const auto colon = text.rfind(':'); colon != std::string::npos) {
        if (text.find(':') != colon)
            return false; // a bare IPv6 address needs brackets
        host = text.substr(0, colon);
        portText = text.substr(colon + 1);
    }
    const auto value = cli::parseNumber(portText);
    if (host.empty() || !value || *value < 1 || *value > 65535 || *value != double(long(*value)))
        return false;
    port = unsigned(*value);
    return true;
}

bool isLocalHost(const std::string &host)
{
    return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

namespace {

struct RunOptions
{
    std::string file; ///< absolute
    std::string machineName;
    RshSettings rsh;
    double maxTimeS = 0.0;
    bool json = false;
};

/// The run as a chain of asynchronous steps on LinuxCNC; finish() ends the event loop.
class LinuxcncRun
{
public:
    LinuxcncRun(const MachineModel &machine, const motion::Trajectory &plan,
                const RunOptions &options, std::ostream &err)
        : m_machine(machine)
        , m_plan(plan)
        , m_options(options)
        , m_err(err)
    {
        QObject::connect(&m_lcnc, &LinuxcncMachine::ready, &m_lcnc, [this] { onReady(); });
        QObject::connect(
            &m_lcnc, &LinuxcncMachine::linkDown, &m_lcnc, [this](const QString &reason) {
                finish(cli::ExitCode::Failure, "LinuxCNC disconnected: " + reason.toStdString());
            });
        QObject::connect(&m_lcnc, &LinuxcncMachine::statusUpdated, &m_lcnc,
                         [this](const LinuxcncStatus &s) { onStatus(s); });
        QObject::connect(&m_lcnc, &LinuxcncMachine::linuxcncMessage, &m_lcnc,
                         [this](bool error, const QString &text) { onMessage(error, text); });
    }

    cli::ExitCode exec()
    {
        m_clock.start();
        m_lcnc.connectToServer(m_options.rsh);
        m_loop.exec();
        m_lcnc.disconnectFromServer();
        return m_result;
    }

    const std::vector<RunSample> &samples() const { return m_samples; }
    double cycleTimeS() const { return m_cycleTimeS; }
    const LinuxcncStatus &finalStatus() const { return m_lcnc.status(); }
    int polls() const { return m_runPolls; }

private:
    enum class Phase { Login, BringUp, WaitMachineOn, WaitHomed, Opening, Running, Done };

    void onReady()
    {
        m_phase = Phase::BringUp;
        // Messages queued before we came are not this run's: shown, not fatal.
        m_stale = true;
        m_lcnc.drainMessages([this] {
            m_stale = false;
            step(
                "estop off", [this](auto done) { m_lcnc.estopOff(done); },
                [this] {
                    step(
                        "machine on", [this](auto done) { m_lcnc.machineOn(done); },
                        [this] {
                            m_phase = Phase::WaitMachineOn;
                            m_lcnc.startPolling(40);
                        });
                });
        });
    }

    /// Sends one command; a NAK ends the run, an ACK continues with `then`.
    template<typename Send, typename Then>
    void step(const char *what, Send send, Then then)
    {
        send([this, what, then](bool ok, const QString &reply) {
            if (m_phase == Phase::Done)
                return;
            if (!ok) {
                finish(cli::ExitCode::Failure,
                       std::string("LinuxCNC refused 'set ") + what + "'"
                           + (reply.isEmpty() ? "" : ": " + reply.toStdString()));
                return;
            }
            then();
        });
    }

    void onStatus(const LinuxcncStatus &s)
    {
        if (m_phase != Phase::Running && m_clock.elapsed() > 60'000 + m_runStartMs) {
            finish(cli::ExitCode::Failure, "LinuxCNC did not get ready within 60 s");
            return;
        }
        switch (m_phase) {
        case Phase::WaitMachineOn:
            if (!s.machineOn)
                return;
            if (s.allHomed()) {
                checkAndOpen(s);
                return;
            }
            m_phase = Phase::WaitHomed;
            step(
                "mode manual", [this](auto d) { m_lcnc.setMode(QStringLiteral("manual"), d); },
                [this] {
                    step(
                        "home -1", [this](auto d) { m_lcnc.homeAll(d); }, [] {});
                });
            return;
        case Phase::WaitHomed:
            if (s.allHomed())
                checkAndOpen(s);
            return;
        case Phase::Running:
            onRunning(s);
            return;
        default:
            return;
        }
    }

    void checkAndOpen(const LinuxcncStatus &s)
    {
        m_phase = Phase::Opening;
        const std::string where
            = m_options.rsh.host.toStdString() + ":" + std::to_string(m_options.rsh.port);
        const ConsistencyCheck c
            = checkConsistency(m_machine, s.joints, s.pose, m_options.machineName, where);
        if (!c.ok) {
            finish(cli::ExitCode::Failure, c.message);
            return;
        }
        m_err << "LinuxCNC at " << where << " matches " << m_options.machineName
              << " (worst joint differs by " << c.worstDiffMm << " mm)\n";
        const QString file = QString::fromStdString(m_options.file);
        step(
            "mode auto", [this](auto d) { m_lcnc.setMode(QStringLiteral("auto"), d); },
            [=, this] {
                step(
                    "open", [this, file](auto d) { m_lcnc.openProgram(file, d); },
                    [this, file] { confirmOpened(file); });
            });
    }

    void confirmOpened(const QString &file)
    {
        m_lcnc.get(QStringLiteral("program"), [this, file](const RshReply &r) {
            if (m_phase == Phase::Done)
                return;
            if (r.reply.mid(8) != file) {
                finish(cli::ExitCode::Failure, "LinuxCNC opened '" + r.reply.toStdString()
                                                   + "', not " + file.toStdString());
                return;
            }
            // Sent once; if the link drops now, the run is over (never sent again).
            step(
                "run", [this](auto d) { m_lcnc.run(d); },
                [this] {
                    m_phase = Phase::Running;
                    m_runStartMs = m_clock.elapsed();
                    m_runStartS = m_lcnc.status().pollTimeS;
                });
        });
    }

    void onRunning(const LinuxcncStatus &s)
    {
        ++m_runPolls;
        const double t = s.pollTimeS - m_runStartS;
        if (s.program == ProgramStatus::Running || s.program == ProgramStatus::Paused) {
            m_seenRunning = true;
            if (s.programLine > 0)
                m_samples.push_back(RunSample{t, s.programLine, s.joints, s.pose});
        } else if (s.program == ProgramStatus::Idle && (m_seenRunning || m_runPolls > 25)) {
            m_cycleTimeS = t;
            m_lcnc.stopPolling();
            // The end can come with an error (LinuxCNC aborts the program on one): read them.
            m_lcnc.drainMessages([this] { checkEnd(); });
            m_phase = Phase::Opening; // no more samples
            return;
        }
        if (m_options.maxTimeS > 0 && t > m_options.maxTimeS) {
            m_lcnc.abort({});
            finish(cli::ExitCode::Failure, "the run took longer than --max-time "
                                               + std::to_string(m_options.maxTimeS)
                                               + " s; sent LinuxCNC abort");
        }
    }

    /// Idle is also where an abort from elsewhere (another GUI, a limit) leaves LinuxCNC:
    /// the run counts as complete only at the planned end.
    void checkEnd()
    {
        motion::TrajectorySample end;
        motion::TrajectoryCursor cursor;
        m_plan.sample(m_plan.duration(), end, cursor);
        const LinuxcncStatus &s = m_lcnc.status();
        double worst = 0.0;
        for (int i = 0; i < kLegCount; ++i)
            worst = std::max(worst, std::abs(s.joints[std::size_t(i)] - end.length[i]));
        if (worst > kConsistencyToleranceMm) {
            finish(cli::ExitCode::Failure,
                   "LinuxCNC stopped before the end of the program (last line "
                       + std::to_string(m_samples.empty() ? 0 : m_samples.back().line)
                       + "): its joints are up to " + std::to_string(worst)
                       + " mm from the planned end");
            return;
        }
        finish(cli::ExitCode::Ok, {});
    }

    void onMessage(bool error, const QString &text)
    {
        if (m_stale || !error) {
            m_err << "LinuxCNC" << (m_stale ? " (earlier)" : "") << ": " << text.toStdString()
                  << '\n';
            return;
        }
        if (m_phase == Phase::Running)
            m_lcnc.abort({}); // stop what may still move; it is not a retry of anything
        finish(cli::ExitCode::Failure, "LinuxCNC error: " + text.toStdString());
    }

    void finish(cli::ExitCode code, const std::string &message)
    {
        if (m_phase == Phase::Done)
            return;
        m_phase = Phase::Done;
        m_result = code;
        if (!message.empty())
            m_err << "hexamill run: " << message << '\n';
        m_lcnc.stopPolling();
        // Let an abort go out before the loop ends and the link closes.
        const bool flush = m_lcnc.client().state() == RshClient::State::Ready
                           && m_lcnc.client().pendingRequests() > 0;
        QTimer::singleShot(flush ? 100 : 0, &m_loop, &QEventLoop::quit);
    }

    const MachineModel &m_machine;
    const motion::Trajectory &m_plan;
    RunOptions m_options;
    std::ostream &m_err;
    LinuxcncMachine m_lcnc;
    QEventLoop m_loop;
    QElapsedTimer m_clock;
    Phase m_phase = Phase::Login;
    cli::ExitCode m_result = cli::ExitCode::Failure;
    std::vector<RunSample> m_samples;
    bool m_stale = false;
    bool m_seenRunning = false;
    int m_runPolls = 0;
    qint64 m_runStartMs = 0;
    double m_runStartS = 0.0;
    double m_cycleTimeS = 0.0;
};

QString envOr(const char *name, const char *fallback)
{
    const char *v = std::getenv(name);
    return QString::fromUtf8(v && *v ? v : fallback);
}

std::string poseText(const std::array<double, 6> &p)
{
    char buf[200];
    std::snprintf(buf, sizeof buf, "X%.4f Y%.4f Z%.4f A%.4f B%.4f C%.4f", p[0], p[1], p[2], p[3],
                  p[4], p[5]);
    return buf;
}

void printResults(const MachineModel &machine, const LinuxcncRun &run, const PlannedLegPath &plan,
                  const RunOptions &o, std::ostream &out)
{
    const control::Metrics m = linuxcncMetrics(machine, plan, run.samples(), run.cycleTimeS());
    const auto &pose = run.finalStatus().pose;
    const double rateHz = run.cycleTimeS() > 0 ? run.polls() / run.cycleTimeS() : 0.0;
    if (o.json) {
        nlohmann::json j = nlohmann::json::parse(control::metricsToJson(m, {}, false, o.file));
        j.erase("maxVoltageV"); // LinuxCNC's drives do not report one
        j["machine"] = "linuxcnc";
        j["linuxcnc"] = {{"host", o.rsh.host.toStdString()},
                         {"port", o.rsh.port},
                         {"polls", run.polls()},
                         {"pollRateHz", rateHz},
                         {"finalPose", pose},
                         {"matching", "nearest planned leg lengths on the executing line"}};
        out << j.dump(2) << '\n';
        return;
    }
    out << control::metricsToText(m, {}, {"LinuxCNC polls", "LinuxCNC's drives"});
    char buf[160];
    std::snprintf(buf, sizeof buf, "LinuxCNC: %d polls at %.1f Hz, final pose ", run.polls(),
                  rateHz);
    out << buf << poseText(pose) << '\n';
}

} // namespace

cli::ExitCode runOnLinuxcnc(const std::vector<std::string> &tokens, std::ostream &out,
                            std::ostream &err)
{
    std::string error;
    const auto args = cli::parseArgs(tokens,
                                     {{"--linuxcnc", 1, 1},
                                      {"--machine", 1, 1},
                                      {"--timeout", 1, 1},
                                      {"--max-time", 1, 1},
                                      {"--json", 0, 0}},
                                     error);
    if (!args || args->positional.size() != 1 || !args->has("--linuxcnc")) {
        err << "hexamill run: " << (args ? "expected FILE --linuxcnc [HOST:]PORT" : error)
            << " (see hexamill --help)\n";
        return cli::ExitCode::Usage;
    }
    RunOptions o;
    std::string host;
    unsigned port = 0;
    if (!parseHostPort(args->values("--linuxcnc")->front(), host, port)) {
        err << "hexamill run: --linuxcnc needs [HOST:]PORT, got '"
            << args->values("--linuxcnc")->front() << "'\n";
        return cli::ExitCode::Usage;
    }
    double timeoutS = 0.9;
    if (const auto *t = args->values("--timeout"))
        if (!cli::parseNumbers(*t, &timeoutS, 1, "run", "--timeout S", err) || timeoutS <= 0)
            return cli::ExitCode::Usage;
    if (const auto *t = args->values("--max-time"))
        if (!cli::parseNumbers(*t, &o.maxTimeS, 1, "run", "--max-time S", err) || o.maxTimeS <= 0)
            return cli::ExitCode::Usage;
    auto machine = cli::machineFromArgs(*args, err);
    if (!machine)
        return cli::ExitCode::Usage;
    o.machineName = args->has("--machine") ? args->values("--machine")->front()
                                           : "the built-in machine (paper.json)";
    std::error_code ec;
    const std::filesystem::path path = std::filesystem::absolute(args->positional.front(), ec);
    o.file = path.lexically_normal().string();
    if (ec || !std::filesystem::is_regular_file(path, ec)) {
        err << "hexamill run: cannot read " << args->positional.front() << '\n';
        return cli::ExitCode::Usage;
    }
    if (o.file.find_first_of(" \t") != std::string::npos) {
        err << "hexamill run: linuxcncrsh's `set open` takes a path without spaces: " << o.file
            << '\n';
        return cli::ExitCode::Usage;
    }

    gcode::ParseOptions po = validate::parseOptionsFor(*machine, gcode::Position{});
    po.fileName = args->positional.front();
    const validate::Validation validation = validate::validateFile(o.file, *machine, po, {});
    if (!validation.report.valid() || !validation.trajectory) {
        for (const Diagnostic &d : validation.report.diagnostics)
            if (d.severity == Severity::Error)
                err << formatDiagnostic(d) << '\n';
        err << "hexamill run: " << po.fileName
            << " is not valid on this machine; nothing was sent to LinuxCNC\n";
        return cli::ExitCode::Failure;
    }
    if (o.maxTimeS <= 0)
        o.maxTimeS = 3.0 * validation.trajectory->duration() + 60.0;

    if (!isLocalHost(host))
        err << "hexamill run: warning: linuxcncrsh sends its passwords in clear text; " << host
            << " is not this computer, so anyone on the network between can read them\n";
    o.rsh.host = QString::fromStdString(host);
    o.rsh.port = quint16(port);
    o.rsh.replyTimeoutMs = int(timeoutS * 1000.0 + 0.5);
    o.rsh.connectPassword = envOr("HEXAMILL_RSH_CONNECT_PW", "EMC");
    o.rsh.enablePassword = envOr("HEXAMILL_RSH_ENABLE_PW", "EMCTOO");
    o.json = args->has("--json");

    std::unique_ptr<QCoreApplication> app;
    if (!QCoreApplication::instance()) {
        static int argc = 1;
        static char name[] = "hexamill";
        static char *argv[] = {name, nullptr};
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    const PlannedLegPath plan(*validation.trajectory);
    LinuxcncRun run(*machine, *validation.trajectory, o, err);
    const cli::ExitCode code = run.exec();
    if (code == cli::ExitCode::Ok)
        printResults(*machine, run, plan, o, out);
    return code;
}

} // namespace hexamill::linuxcnc
