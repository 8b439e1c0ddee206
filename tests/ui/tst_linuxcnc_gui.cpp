// The main window driving LinuxCNC (issue 18 item 2) against the fake linuxcncrsh of
// tests/linuxcnc, offscreen: connect, the consistency refusal, an invalid program never
// sent, Cycle Start / Feed Hold / Resume / Stop / feed override as their rsh commands, the
// DRO and the charts fed by LinuxCNC's polls, LinuxCNC's errors in the diagnostics panel, a
// dropped link shown as disconnected, the passwords never in QSettings, and MDI and jog sent
// to LinuxCNC (validated from its pose first) with the simulation-only controls disabled.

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
#include "ui/jog_panel.h"
#include "ui/linuxcnc_backend.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/mdi_panel.h"
#include "ui/password_store.h"
#include "ui/program_session.h"
#include "ui/run_controls.h"
#include "ui/settings/linuxcnc_dialog.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardItemModel>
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

/// The requests that change something (`set ...`) after the login, in order.
QStringList setsAfterLogin(const FakeRshServer &server)
{
    QStringList out;
    for (const QString &r : server.received)
        if (r.startsWith(QStringLiteral("set ")) && !r.startsWith(QStringLiteral("set echo"))
            && !r.startsWith(QStringLiteral("set verbose"))
            && !r.startsWith(QStringLiteral("set enable")))
            out << r;
    return out;
}

/// Connected to the fake, estop off and machine on, its configuration Ready.
bool connectReady(MainWindow &w, FakeRshServer &server)
{
    w.connectLinuxcnc(connectionTo(server));
    if (!QTest::qWaitFor([&] { return w.linuxcnc()->link() == LinuxcncBackend::Link::Ready; },
                         5000))
        return false;
    w.backend()->machineOn();
    return QTest::qWaitFor(
        [&] { return w.linuxcnc()->manualRefusal().isEmpty() && w.mdi()->line()->isEnabled(); },
        3000);
}

/// Types `command` into the MDI line and presses Enter.
void enterMdi(MainWindow &w, const QString &command)
{
    w.mdi()->line()->setText(command);
    QTest::keyClick(w.mdi()->line(), Qt::Key_Return);
}

std::array<double, 6> homePose()
{
    const Pose &h = defaultMachine().home;
    return {h.position.x(),         h.position.y(),         h.position.z(),
            radToDeg(h.angles.x()), radToDeg(h.angles.y()), radToDeg(h.angles.z())};
}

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
    void mdiRunsOnLinuxcnc();
    void mdiRefusedSendsNothing();
    void jogRunsOnLinuxcnc();
    void dropDuringMdiNotResent();
    void simulationOnlyControlsDisabled();
    void validatesFromLinuxcncPose();
    void refusesWhenMovedAfterValidation();
    void showsLinuxcncRunTimes();
    void checksRefusedConfigurationAgain();
    void refusesOtherOffsets();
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

/// MDI while connected goes to LinuxCNC (`set mode mdi`, `set mdi LINE`), validated from
/// LinuxCNC's pose; the simulated machine does not move. The panel shows it running, then
/// done once LinuxCNC is idle again; a modal-only line (G91) carries over to the next one.
void TestLinuxcncGui::mdiRunsOnLinuxcnc()
{
    FakeRshServer server;
    matchHome(server);
    server.mdiPolls = 6;
    Window win;
    MainWindow &w = *win.w;
    const Pose simBefore = w.manual()->pose();
    QVERIFY(connectReady(w, server));
    std::array<double, 6> target = homePose();
    target[0] += 1.0;
    server.mdiPose = target;
    const qsizetype before = setsAfterLogin(server).size();
    enterMdi(w, QStringLiteral("G1 X1 F600"));
    QTRY_COMPARE(server.count(QStringLiteral("set mdi")), 1);
    QCOMPARE(setsAfterLogin(server).mid(before),
             (QStringList{QStringLiteral("set mode mdi"), QStringLiteral("set mdi G1 X1 F600")}));
    QVERIFY2(w.mdi()->message().contains(QStringLiteral("Running on LinuxCNC")),
             qPrintable(w.mdi()->message()));
    QCOMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::Mdi);
    // While it runs, another command is refused and not sent.
    enterMdi(w, QStringLiteral("G1 X0"));
    QVERIFY2(w.mdi()->message().contains(QStringLiteral("still running")),
             qPrintable(w.mdi()->message()));
    QTRY_VERIFY_WITH_TIMEOUT(w.mdi()->message().startsWith(QStringLiteral("Done on LinuxCNC")),
                             3000);
    QCOMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::None);
    QCOMPARE(server.count(QStringLiteral("set mdi")), 1);
    QCOMPARE(w.mdi()->history().constLast(), QStringLiteral("G1 X1 F600"));
    // A modal-only line goes too, and what it sets is used to validate the next one: from
    // X1 in G91, "G1 X-1" ends at X0, not at X-1.
    enterMdi(w, QStringLiteral("G91"));
    QTRY_COMPARE(server.count(QStringLiteral("set mdi G91")), 1);
    QTRY_VERIFY_WITH_TIMEOUT(w.mdi()->message().startsWith(QStringLiteral("Done on LinuxCNC")),
                             3000);
    QVERIFY(w.manual()->modal().incremental);
    server.mdiPose = homePose();
    enterMdi(w, QStringLiteral("G1 X-1"));
    QTRY_COMPARE(server.count(QStringLiteral("set mdi G1 X-1")), 1);
    QTRY_VERIFY_WITH_TIMEOUT(w.mdi()->message() == QStringLiteral("Done on LinuxCNC: G1 X-1"),
                             3000);
    // The simulated machine never moved, nor ran anything.
    QVERIFY(!w.simulation()->busy());
    QVERIFY((w.manual()->pose().toVector() - simBefore.toVector()).norm() < 1e-12);
    QCOMPARE(w.diagnosticsPanel()->model()->count(Severity::Error), 0);
}

/// An MDI line HexaMill refuses (out of reach from LinuxCNC's pose, a syntax error, LinuxCNC
/// not homed, a program running on LinuxCNC) sends nothing to LinuxCNC.
void TestLinuxcncGui::mdiRefusedSendsNothing()
{
    FakeRshServer server;
    matchHome(server);
    server.runPolls = 100000;
    Window win;
    MainWindow &w = *win.w;
    QVERIFY(connectReady(w, server));
    enterMdi(w, QStringLiteral("G0 X900"));
    QTRY_VERIFY(!w.mdi()->message().isEmpty());
    QVERIFY2(w.mdi()->message().startsWith(QStringLiteral("Column ")),
             qPrintable(w.mdi()->message()));
    enterMdi(w, QStringLiteral("G1 X1 Q"));
    QVERIFY2(w.mdi()->message().startsWith(QStringLiteral("Column ")),
             qPrintable(w.mdi()->message()));
    // Validated from LinuxCNC's pose, not the simulated machine's: 1 mm is in reach from
    // home, but not from where LinuxCNC stands now (far down in Z).
    server.pose[2] -= 400.0;
    QTest::qWait(150);
    enterMdi(w, QStringLiteral("G91 G1 X1 F600"));
    QVERIFY2(!w.mdi()->message().isEmpty() && !w.mdi()->message().contains("LinuxCNC"),
             qPrintable(w.mdi()->message()));
    server.pose = homePose();
    QTRY_COMPARE(w.linuxcnc()->lcncStatus().pose[2], homePose()[2]);
    // A program runs on LinuxCNC: MDI is refused.
    QTemporaryDir dir;
    QVERIFY(openAndValidate(w, writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram)));
    QTRY_VERIFY(w.runControls()->cycleStart()->isEnabled());
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY2(w.linuxcnc()->lcncStatus().program == linuxcnc::ProgramStatus::Running,
                 qPrintable(w.statusBar()->currentMessage() + QLatin1Char('|')
                            + setsAfterLogin(server).join(QLatin1Char('|'))));
    QTRY_VERIFY(!w.mdi()->line()->isEnabled());
    QVERIFY2(w.mdi()->toolTip().contains(QStringLiteral("program")),
             qPrintable(w.mdi()->toolTip()));
    emit w.mdi()->commandEntered(QStringLiteral("G1 X0.5 F600")); // (even if sent anyway)
    QVERIFY(w.mdi()->message().contains(QStringLiteral("program")));
    emit w.runControls()->stop()->triggered();
    QTRY_VERIFY(!w.linuxcnc()->running());
    // Not homed: refused, saying so.
    server.homed = false;
    w.disconnectLinuxcnc();
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Checking, 5000);
    QTRY_VERIFY(!w.mdi()->line()->isEnabled());
    QVERIFY2(w.mdi()->toolTip().contains(QStringLiteral("not homed")),
             qPrintable(w.mdi()->toolTip()));
    emit w.mdi()->commandEntered(QStringLiteral("G1 X0.5 F600"));
    QVERIFY(w.mdi()->message().contains(QStringLiteral("not homed")));
    QTest::qWait(100);
    QCOMPARE(server.count(QStringLiteral("set mdi")), 0);
    QCOMPARE(server.count(QStringLiteral("set mode mdi")), 0);
    QVERIFY(!w.simulation()->busy());
}

/// A jog while connected is LinuxCNC's world jog by one increment (teleop), shortened first
/// to HexaMill's limits; continuous jogging is not offered.
void TestLinuxcncGui::jogRunsOnLinuxcnc()
{
    FakeRshServer server;
    matchHome(server);
    Window win;
    MainWindow &w = *win.w;
    const Pose simBefore = w.manual()->pose();
    JogPanel *jog = w.jog();
    jog->setLinearIncrement(0.0); // continuous before connecting
    QVERIFY(connectReady(w, server));
    // No continuous jog: the entries are disabled, with the reason.
    for (QComboBox *box : {jog->linearIncrementBox(), jog->angularIncrementBox()}) {
        QVERIFY(box->currentData().toDouble() > 0.0);
        const auto *item = qobject_cast<QStandardItemModel *>(box->model())->item(0);
        QVERIFY(!item->isEnabled());
        QVERIFY2(item->toolTip().contains(QStringLiteral("LinuxCNC")), qPrintable(item->toolTip()));
    }
    jog->setLinearIncrement(1.0);
    jog->setAngularIncrement(1.0);
    const double x0 = server.pose[0];
    const qsizetype before = setsAfterLogin(server).size();
    QTest::mouseClick(jog->button(0, 1), Qt::LeftButton);
    QTRY_COMPARE(server.count(QStringLiteral("set jog_incr")), 1);
    QCOMPARE(setsAfterLogin(server).mid(before),
             (QStringList{QStringLiteral("set mode manual"), QStringLiteral("set teleop_enable on"),
                          QStringLiteral("set jog_incr X 600.000 1.000000")}));
    QTRY_COMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::None);
    QCOMPARE(server.pose[0], x0 + 1.0);
    // A negative rotary jog: the speed carries the sign.
    QTest::mouseClick(jog->button(4, -1), Qt::LeftButton);
    QTRY_COMPARE(server.count(QStringLiteral("set jog_incr B -600.000 1.000000")), 1);
    QTRY_COMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::None);
    // 10 mm up runs into a limit near home: shortened by HexaMill before it is sent.
    jog->setLinearIncrement(10.0);
    QTest::mouseClick(jog->button(2, 1), Qt::LeftButton);
    QTRY_COMPARE(server.count(QStringLiteral("set jog_incr Z")), 1);
    const QString z = server.received.filter(QStringLiteral("set jog_incr Z")).constFirst();
    const double incr = z.split(QLatin1Char(' ')).constLast().toDouble();
    QVERIFY2(incr > 0.0 && incr < 10.0, qPrintable(z));
    QTRY_COMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::None);
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("stopped short")),
             qPrintable(w.statusBar()->currentMessage()));
    // At the limit now: refused, nothing sent.
    QTest::qWait(100);
    QTest::mouseClick(jog->button(2, 1), Qt::LeftButton);
    QTest::qWait(200);
    QCOMPARE(server.count(QStringLiteral("set jog_incr Z")), 1);
    QVERIFY2(w.statusBar()->currentMessage().contains(QStringLiteral("cannot move further")),
             qPrintable(w.statusBar()->currentMessage()));
    QVERIFY(!w.simulation()->busy());
    QVERIFY((w.manual()->pose().toVector() - simBefore.toVector()).norm() < 1e-12);
    // Back to the simulation: continuous jog again.
    w.disconnectLinuxcnc();
    QVERIFY(qobject_cast<QStandardItemModel *>(jog->linearIncrementBox()->model())
                ->item(0)
                ->isEnabled());
}

/// The link drops as `set mdi` arrives: the panel says so, the line is not sent again, not
/// even after reconnecting, and the simulated machine does not take over.
void TestLinuxcncGui::dropDuringMdiNotResent()
{
    FakeRshServer server;
    matchHome(server);
    Window win;
    MainWindow &w = *win.w;
    QVERIFY(connectReady(w, server));
    server.setFault(FakeRshServer::Fault::Close, "set mdi");
    enterMdi(w, QStringLiteral("G1 X1 F600"));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Offline, 1000);
    QCOMPARE(w.linuxcnc()->manualRunning(), LinuxcncBackend::Manual::None);
    QVERIFY2(w.mdi()->message().contains(QStringLiteral("dropped")),
             qPrintable(w.mdi()->message()));
    server.setFault(FakeRshServer::Fault::None);
    QVERIFY(connectReady(w, server));
    QTest::qWait(300);
    QCOMPARE(server.count(QStringLiteral("set mdi")), 1);
    QCOMPARE(server.connections, 2);
    QVERIFY(!w.simulation()->busy());
}

/// While connected, what only the simulation does (single block, step, reset, its speed) is
/// disabled and says why; MDI and jog say why they wait (not homed) while Home all works.
void TestLinuxcncGui::simulationOnlyControlsDisabled()
{
    FakeRshServer server;
    matchHome(server);
    server.homed = false;
    Window win;
    MainWindow &w = *win.w;
    RunControls *run = w.runControls();
    const QString resetTip = run->reset()->toolTip();
    w.connectLinuxcnc(connectionTo(server));
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Checking, 5000);
    for (QAction *a : {run->singleBlock(), run->step(), run->reset()}) {
        QVERIFY2(!a->isEnabled(), qPrintable(a->text()));
        QVERIFY2(a->toolTip().contains(QStringLiteral("LinuxCNC")), qPrintable(a->toolTip()));
    }
    if (QComboBox *speed = run->speedBox()) {
        QVERIFY(!speed->isEnabled());
        QVERIFY(speed->toolTip().contains(QStringLiteral("LinuxCNC")));
    }
    // Not homed: no MDI, no jog (LinuxCNC's world jog needs a homed machine), with the reason.
    QTRY_VERIFY(!w.jog()->button(0, 1)->isEnabled());
    QVERIFY(!w.mdi()->line()->isEnabled());
    QVERIFY2(w.jog()->toolTip().contains(QStringLiteral("not homed")),
             qPrintable(w.jog()->toolTip()));
    QVERIFY(w.jog()->homedText().contains(QStringLiteral("NOT HOMED")));
    // Machine on: Home all is available (it goes to LinuxCNC); the jog still waits.
    w.backend()->machineOn();
    QTRY_VERIFY(w.jog()->homeButton()->isEnabled());
    QVERIFY(!w.jog()->button(0, 1)->isEnabled());
    QTest::mouseClick(w.jog()->homeButton(), Qt::LeftButton);
    QTRY_COMPARE(server.count(QStringLiteral("set home -1")), 1);
    QTRY_COMPARE_WITH_TIMEOUT(w.linuxcnc()->link(), LinuxcncBackend::Link::Ready, 3000);
    QTRY_VERIFY(w.jog()->button(0, 1)->isEnabled());
    QVERIFY(w.mdi()->line()->isEnabled());
    QCOMPARE(w.jog()->homedText(), QStringLiteral("Homed"));
    QVERIFY(!w.simulation()->busy());
    // Disconnected: the simulation's controls come back with their own tips.
    w.disconnectLinuxcnc();
    QCOMPARE(run->reset()->toolTip(), resetTip);
    if (QComboBox *speed = run->speedBox())
        QVERIFY(speed->isEnabled());
    QVERIFY(run->singleBlock()->isEnabled());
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
/// LinuxCNC applies offsets other than HexaMill validated with (another active system, another
/// origin, a tool length offset): Cycle Start and an MDI move are refused, naming the system
/// or axis and both values, and nothing is sent; once both agree, they run (issue 18).
void TestLinuxcncGui::refusesOtherOffsets()
{
    FakeRshServer server;
    matchHome(server);
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("ok.nc"), kValidProgram);
    Window win;
    MainWindow &w = *win.w;
    QVERIFY(connectReady(w, server));
    QVERIFY(openAndValidate(w, path));
    QTRY_VERIFY2(w.runControls()->cycleStart()->isEnabled(), qPrintable(w.notReadyReason()));
    const auto nothingSent = [&] {
        return server.count(QStringLiteral("set mode auto")) == 0
               && server.count(QStringLiteral("set open")) == 0
               && server.count(QStringLiteral("set run")) == 0
               && server.count(QStringLiteral("set mode mdi")) == 0
               && server.count(QStringLiteral("set mdi")) == 0;
    };
    const auto refused = [&](const QStringList &words) {
        const qsizetype asked = server.count(QStringLiteral("get pos_offset"));
        w.statusBar()->clearMessage();
        w.runControls()->cycleStart()->trigger();
        if (!QTest::qWaitFor([&] { return !w.statusBar()->currentMessage().isEmpty(); }, 3000))
            return QStringLiteral("Cycle Start: no message");
        const QString run = w.statusBar()->currentMessage();
        const QString last = w.mdi()->message(); // (each case refuses with another message)
        enterMdi(w, QStringLiteral("G91 G1 X0.5 F600"));
        if (!QTest::qWaitFor(
                [&] {
                    return w.mdi()->message() != last
                           && w.mdi()->message().contains(QStringLiteral("Not sent"));
                },
                3000))
            return QStringLiteral("MDI: ") + w.mdi()->message();
        const QString mdi = w.mdi()->message();
        QTest::qWait(200);
        for (const QString &word : words)
            if (!run.contains(word) || !mdi.contains(word))
                return QStringLiteral("'%1' missing: %2 | %3").arg(word, run, mdi);
        if (server.count(QStringLiteral("get pos_offset")) < asked + 2)
            return QStringLiteral("the offsets were not read before each");
        return nothingSent() ? QString()
                             : QStringLiteral("sent: ") + setsAfterLogin(server).join('|');
    };
    // Another active system.
    server.coordSystem = "G55";
    QString why = refused({QStringLiteral("G55"), QStringLiteral("G54")});
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QTRY_COMPARE(w.dro()->systemText(), QStringLiteral("G54 · LinuxCNC G55"));
    // Another origin in X.
    server.coordSystem = "G54";
    server.posOffset[0] = 5.0;
    why = refused({QStringLiteral("G54"), QStringLiteral("X"), QStringLiteral("5.0000"),
                   QStringLiteral("0.0000"), QStringLiteral("Work Offsets")});
    QVERIFY2(why.isEmpty(), qPrintable(why));
    // A tool length offset HexaMill does not have.
    server.posOffset[0] = 0.0;
    server.toolLengthZ = 2.5;
    why = refused({QStringLiteral("tool length"), QStringLiteral("G43"), QStringLiteral("G49")});
    QVERIFY2(why.isEmpty(), qPrintable(why));
    // The same offsets on both sides: the program and the MDI move run.
    server.toolLengthZ = 0.0;
    server.posOffset[0] = 5.0;
    ProgramSession::WorkOffsets table = w.session()->workOffsets();
    table[0][0] = 5.0;
    w.setWorkOffsets(table, w.session()->g92());
    QTRY_VERIFY_WITH_TIMEOUT(w.analysisResult()
                                 && std::abs(w.analysisResult()->workOffset[0] - 5.0) < 1e-9
                                 && w.runControls()->cycleStart()->isEnabled(),
                             20000);
    w.runControls()->cycleStart()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set run")), 1, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(!w.linuxcnc()->running(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->manualRefusal().isEmpty(), 3000);
    std::array<double, 6> target = homePose();
    target[0] += 0.5;
    server.mdiPose = target;
    enterMdi(w, QStringLiteral("G91 G1 X0.5 F600"));
    QTRY_COMPARE_WITH_TIMEOUT(server.count(QStringLiteral("set mdi G91 G1 X0.5 F600")), 1, 3000);
}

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

    // MDI through LinuxCNC, a tilted pose too: each line validated from LinuxCNC's pose, then
    // LinuxCNC's joints at the end against HexaMill's IK of the commanded pose (≤ 1e-3 mm).
    const auto worstAgainstIk = [&](const std::array<double, 6> &p) {
        const auto &st = w.linuxcnc()->lcncStatus();
        const LegVector l = inverseKinematics(
            defaultMachine(),
            Pose{{p[0], p[1], p[2]}, {degToRad(p[3]), degToRad(p[4]), degToRad(p[5])}});
        double worst = 0.0;
        for (int i = 0; i < 6; ++i) {
            worst = std::max(worst, std::abs(st.joints[std::size_t(i)] - l[i]));
            worst = std::max(worst, std::abs(st.pose[std::size_t(i)] - p[std::size_t(i)]));
        }
        return worst;
    };
    const auto h = homePose();
    struct MdiCase
    {
        QString line;
        std::array<double, 6> pose;
    };
    const MdiCase cases[] = {
        {QStringLiteral("G90 G1 X1 Y-1 F300"), {1, -1, h[2], 0, 0, 0}},
        {QStringLiteral("G1 Z%1 A0.5 B-0.4").arg(h[2] - 1.0), {1, -1, h[2] - 1.0, 0.5, -0.4, 0}},
        {QStringLiteral("G21 G55"), {1, -1, h[2] - 1.0, 0.5, -0.4, 0}}, // modal only
        // (A move in another system goes on a line after it: its offsets are compared once
        // it is active on LinuxCNC.)
        {QStringLiteral("G54"), {1, -1, h[2] - 1.0, 0.5, -0.4, 0}},
        {QStringLiteral("G0 X0 Y0 Z%1 A0 B0 C0").arg(h[2]), h},
    };
    for (const MdiCase &c : cases) {
        QTRY_VERIFY_WITH_TIMEOUT(w.mdi()->line()->isEnabled(), 5000);
        enterMdi(w, c.line);
        // (A move is sent once LinuxCNC's offsets are read and agree.)
        QTRY_VERIFY2_WITH_TIMEOUT(
            w.mdi()->message().startsWith(QStringLiteral("Running on LinuxCNC")),
            qPrintable(c.line + QStringLiteral(": ") + w.mdi()->message()), 3000);
        QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->manualRunning() == LinuxcncBackend::Manual::None,
                                 30000);
        QVERIFY2(w.mdi()->message().startsWith(QStringLiteral("Done on LinuxCNC")),
                 qPrintable(c.line + QStringLiteral(": ") + w.mdi()->message()));
        QTest::qWait(100); // (the next poll)
        const double worst = worstAgainstIk(c.pose);
        qInfo("MDI '%s': |LinuxCNC - IK of the target| %.2e mm", qPrintable(c.line), worst);
        QVERIFY(worst <= 1e-3);
    }
    // A jog: LinuxCNC's world jog by one increment (teleop), then its joints against the IK.
    w.jog()->setLinearIncrement(1.0);
    w.jog()->setAngularIncrement(1.0);
    const struct
    {
        int axis, sign;
    } jogs[] = {{0, 1}, {3, -1}, {3, 1}, {0, -1}};
    std::array<double, 6> at = h;
    for (const auto &j : jogs) {
        QTRY_VERIFY_WITH_TIMEOUT(w.jog()->button(j.axis, j.sign)->isEnabled(), 5000);
        QTest::mouseClick(w.jog()->button(j.axis, j.sign), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.linuxcnc()->manualRunning() != LinuxcncBackend::Manual::Jog,
                                 20000);
        QTest::qWait(100);
        at[std::size_t(j.axis)] += j.sign * 1.0;
        const double worst = worstAgainstIk(at);
        qInfo("jog axis %d by %+d: |LinuxCNC - IK of the target| %.2e mm (%s)", j.axis, j.sign,
              worst, qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(worst <= 1e-3);
    }
    // LinuxCNC's offsets against HexaMill's: G55 with X5 set on LinuxCNC by MDI refuses a
    // move (LinuxCNC does not move) until HexaMill's G55 has the same origin.
    const auto mdiDone = [&](const QString &line) {
        if (!QTest::qWaitFor([&] { return w.mdi()->line()->isEnabled(); }, 5000))
            return QStringLiteral("MDI not available: ") + w.mdi()->toolTip();
        const QString last = w.mdi()->message(); // (a refusal comes after a reading)
        enterMdi(w, line);
        if (!QTest::qWaitFor(
                [&] {
                    const QString now = w.mdi()->message();
                    return now != last
                           && (now.startsWith(QStringLiteral("Done on LinuxCNC"))
                               || now.contains(QStringLiteral("Not sent")));
                },
                30000))
            return line + QStringLiteral(": ") + w.mdi()->message();
        QTest::qWait(100);
        return w.mdi()->message();
    };
    QString m = mdiDone(QStringLiteral("G55"));
    QVERIFY2(m.startsWith(QStringLiteral("Done")), qPrintable(m));
    m = mdiDone(QStringLiteral("G10 L2 P2 X5"));
    QVERIFY2(m.startsWith(QStringLiteral("Done")), qPrintable(m));
    const auto before = w.linuxcnc()->lcncStatus().pose;
    m = mdiDone(QStringLiteral("G91 G1 X0.5 F300"));
    qInfo("LinuxCNC in G55 with X5, HexaMill's G55 at 0: '%s'", qPrintable(m));
    QVERIFY2(m.contains(QStringLiteral("Not sent")) && m.contains(QStringLiteral("G55"))
                 && m.contains(QStringLiteral("5.0000")) && m.contains(QStringLiteral("0.0000")),
             qPrintable(m));
    QTest::qWait(300);
    QCOMPARE(w.linuxcnc()->lcncStatus().pose, before);
    QTRY_VERIFY2(w.dro()->systemText().contains(QStringLiteral("LinuxCNC G55")),
                 qPrintable(w.dro()->systemText()));
    ProgramSession::WorkOffsets table = w.session()->workOffsets();
    table[1][0] += 5.0;
    w.setWorkOffsets(table, w.session()->g92());
    m = mdiDone(QStringLiteral("G91 G1 X0.5 F300"));
    QVERIFY2(m.startsWith(QStringLiteral("Done")), qPrintable(m));
    QVERIFY(std::abs(w.linuxcnc()->lcncStatus().pose[0] - before[0] - 0.5) < 1e-3);
    for (const char *line : {"G1 X-0.5", "G10 L2 P2 X0", "G90 G54"}) {
        m = mdiDone(QString::fromLatin1(line));
        QVERIFY2(m.startsWith(QStringLiteral("Done")), qPrintable(m));
    }
    QCOMPARE(w.diagnosticsPanel()->model()->count(Severity::Error), 0);
    w.disconnectLinuxcnc();
}

QTEST_MAIN(TestLinuxcncGui)
#include "tst_linuxcnc_gui.moc"
