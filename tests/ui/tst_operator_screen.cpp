// The operator's screen, offscreen (issue 16): one machine state on every display after
// Reset, Stop is reachable whatever has the focus, keyboard feed override, and words and
// numbers that agree between the banner, the status bar and the panels.

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/validator.h"
#include "quiet_prompter.h"
#include "ui/analysis.h"
#include "ui/application.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/program_editor.h"
#include "ui/format.h"
#include "ui/machine_readout.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/run_panel.h"
#include "ui/simulation_controller.h"
#include "ui/view3d/machine_view3d.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

using namespace hexamill;
using hexamill::test::QuietPrompter;
using namespace hexamill::ui;

namespace {

const QString kSquare
    = QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc");

control::MachineState stateOf(MainWindow &w)
{
    return w.simulation()->status().state;
}

bool stopping(MainWindow &w)
{
    const control::MachineState s = stateOf(w);
    return s == control::MachineState::Stopping || s == control::MachineState::Finished;
}

/// A shown, active main window with the square loaded and ready to run.
struct ReadyWindow
{
    QuietPrompter *prompter = new QuietPrompter;
    MainWindow window{nullptr, std::unique_ptr<Prompter>(prompter)};

    bool open(const QString &path = kSquare)
    {
        window.manual()->homeAll(); // (at home already: at once) programs need a homed machine
        window.show();
        window.activateWindow();
        if (!QTest::qWaitForWindowActive(&window) || !window.openFile(path))
            return false;
        return QTest::qWaitFor([&] { return window.programReady(); }, 60000);
    }
    /// Cycle Start at `speed` times real time; true once the machine moves.
    bool run(double speed)
    {
        window.runControls()->setSpeed(speed);
        window.runControls()->cycleStart()->trigger();
        return QTest::qWaitFor(
            [&] { return window.simulation()->status().state == control::MachineState::Running; },
            20000);
    }
};

/// Every display shows `pose` with `lengths`: the read-out's axes and legs, the 3D machine.
void verifyShownEverywhere(MainWindow &w, const Pose &pose, const LegVector &lengths)
{
    for (int i = 0; i < 3; ++i) {
        QVERIFY2(std::abs(w.dro()->axisText(i, false).toDouble() - pose.position[i]) < 1e-3,
                 qPrintable(w.dro()->axisText(i, false)));
        QVERIFY2(std::abs(w.dro()->axisText(i, true).toDouble() - pose.position[i]) < 1e-3,
                 qPrintable(w.dro()->axisText(i, true)));
        QVERIFY(std::abs(w.view3d()->pose().position[i] - pose.position[i]) < 1e-9);
        QVERIFY(std::abs(w.view3d()->pose().angles[i] - pose.angles[i]) < 1e-9);
    }
    for (int i = 0; i < 6; ++i)
        QVERIFY2(std::abs(w.dro()->legText(i).toDouble() - lengths[i]) < 1e-3,
                 qPrintable(QStringLiteral("leg %1: %2 vs %3")
                                .arg(i + 1)
                                .arg(w.dro()->legText(i))
                                .arg(lengths[i])));
}

} // namespace

class TestOperatorScreen : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void resetShowsOneMachineState();
    void machineChangeShowsHomeEverywhere();
    void escStopsWithAMenuOpen();
    void escStopsFromADialogAndTheEditor();
    void onScreenStopButton();
    void feedOverrideKeys();
    void stopSaysStoppedEverywhere();
    void bannerAndStatusBarShareTheWords();
    void cycleStartAfterTheEndRunsAgain();
    void countsSayHowManyAreShown();
    void newFileClearsTheLastRunAtOnce();
    void noMinusZeroInTheReadout();
    void workOffsetInSight();
    void messageBeforeShowIsNotDrawnOverTheLabels();
};

void TestOperatorScreen::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_operator_screen"));
    installTranslations(QStringLiteral("en")); // English plural forms, as the application
}

void TestOperatorScreen::resetShowsOneMachineState()
{
    // Issue 16: after Reset the 3D machine went home, the read-out and legs kept the old values.
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    const std::shared_ptr<const motion::Trajectory> trajectory = w.simulation()->trajectory();
    QVERIFY(trajectory);
    const Pose start = trajectory->startPose();
    const LegVector startLegs = inverseKinematics(trajectory->geometry(0), start);
    verifyShownEverywhere(w, start, startLegs);

    QVERIFY(rw.run(10.0));
    // Far enough that every display shows another position than the start.
    QTRY_VERIFY_WITH_TIMEOUT(
        std::abs(w.dro()->axisText(2, true).toDouble() - start.position.z()) > 50.0, 30000);
    w.runControls()->stop()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
    // Stopped: the displays agree on where it stopped.
    const Pose stopped = w.readout()->pose();
    QVERIFY(std::abs(stopped.position.z() - start.position.z()) > 50.0);
    verifyShownEverywhere(w, stopped, w.readout()->lengths());

    // Reset: the machine stays where it stopped (it keeps its position between runs), and
    // every display shows that same place.
    w.runControls()->reset()->trigger();
    QTRY_COMPARE(stateOf(w), control::MachineState::Idle);
    const Pose stands = w.manual()->pose();
    QVERIFY(std::abs(stands.position.z() - stopped.position.z()) < 0.05);
    QTRY_VERIFY(w.view3d()->pose().position.z() == stands.position.z());
    verifyShownEverywhere(w, stands, inverseKinematics(w.machine(), stands));
    QCOMPARE(w.charts()->sampleCount(), std::size_t(0));
    QCOMPARE(w.dro()->lineText(), QStringLiteral("–"));
}

void TestOperatorScreen::machineChangeShowsHomeEverywhere()
{
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    QVERIFY(rw.run(10.0));
    QTRY_VERIFY_WITH_TIMEOUT(w.dro()->axisText(2, true).toDouble() < 400.0, 30000);
    w.runControls()->stop()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
    MachineModel other = w.machine();
    other.home.position.z() -= 20.0; // another machine, another home
    QVERIFY(w.setMachine(other, QString()));
    verifyShownEverywhere(w, other.home, inverseKinematics(other, other.home));
    // And once the program is validated for it, its start on the new machine.
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady(), 60000);
    const Pose start = w.simulation()->trajectory()->startPose();
    verifyShownEverywhere(w, start,
                          inverseKinematics(w.simulation()->trajectory()->geometry(0), start));
}

void TestOperatorScreen::escStopsWithAMenuOpen()
{
    // Issue 16: Esc did nothing if a menu had been opened during the run.
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    QVERIFY(rw.run(1.0));
    QAction *fileMenu = w.menuBar()->actions().constFirst();
    w.menuBar()->setActiveAction(fileMenu);
    QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QTRY_VERIFY(stopping(w));
    QTRY_VERIFY(QApplication::activePopupWidget() == nullptr);
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
}

void TestOperatorScreen::escStopsFromADialogAndTheEditor()
{
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    {
        // A dialog in front, its text field focused: Esc stops the run and leaves the
        // dialog open (the operator may still want what is typed there).
        QVERIFY(rw.run(1.0));
        QDialog dialog(&w);
        auto *field = new QLineEdit(&dialog);
        dialog.open();
        dialog.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&dialog));
        field->setFocus();
        QTest::keyClick(field, Qt::Key_Escape);
        QTRY_VERIFY(stopping(w));
        QVERIFY(dialog.isVisible());
        dialog.reject();
        QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
    }
    w.runControls()->reset()->trigger();
    QTRY_VERIFY(w.programReady());
    {
        QVERIFY(rw.run(1.0));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        w.editor()->setFocus();
        QTest::keyClick(w.editor(), Qt::Key_Escape);
        QTRY_VERIFY(stopping(w));
    }
}

void TestOperatorScreen::onScreenStopButton()
{
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    RunPanel *panel = w.runPanel();
    QVERIFY(panel->isVisible());
    QVERIFY(!panel->stopButton()->isEnabled()); // nothing to stop yet
    QVERIFY(panel->startButton()->isEnabled());
    panel->startButton()->click();
    QTRY_COMPARE(stateOf(w), control::MachineState::Running);
    QTRY_VERIFY(panel->stopButton()->isEnabled());
    QCOMPARE(panel->stopButton()->text(), QStringLiteral("STOP"));
    panel->stopButton()->click();
    QTRY_VERIFY(stopping(w));
    QTRY_VERIFY(!panel->stopButton()->isEnabled());
}

void TestOperatorScreen::feedOverrideKeys()
{
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    RunControls *rc = w.runControls();
    // Idle, the editor focused: the keys are text.
    w.editor()->setFocus();
    QTRY_VERIFY(w.editor()->hasFocus());
    const QString before = w.editor()->toPlainText();
    QTest::keyClick(w.editor(), '-');
    QCOMPARE(rc->feedOverride(), 1.0);
    QCOMPARE(w.editor()->toPlainText().size(), before.size() + 1);
    w.editor()->undo();
    QTRY_VERIFY(w.programReady());

    QVERIFY(rw.run(1.0));
    w.editor()->setFocus(); // read-only while it runs
    QTest::keyClick(w.editor(), '-');
    QCOMPARE(rc->feedOverride(), 0.9);
    QTest::keyClick(w.editor(), '-');
    QCOMPARE(rc->feedOverride(), 0.8);
    QTest::keyClick(w.editor(), '=');
    QCOMPARE(rc->feedOverride(), 0.9);
    QTRY_COMPARE(w.simulation()->status().feedOverride, 0.9);
    QTest::keyClick(w.editor(), '0');
    QCOMPARE(rc->feedOverride(), 1.0);
    for (int i = 0; i < 15; ++i)
        QTest::keyClick(w.editor(), '=');
    QCOMPARE(rc->feedOverride(), 2.0); // the slider's end
    QCOMPARE(w.editor()->toPlainText(), before);
    rc->stop()->trigger();
}

namespace {

QString statusText(MainWindow &w, const char *name)
{
    const auto *label = w.findChild<QLabel *>(QLatin1String(name));
    return label ? label->text() : QStringLiteral("<no %1>").arg(QLatin1String(name));
}

} // namespace

void TestOperatorScreen::stopSaysStoppedEverywhere()
{
    // Issue 16: STOPPED in the banner, FINISHED in the status bar, and a cycle time for a run
    // that did not finish.
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    QVERIFY(rw.run(10.0));
    QTRY_VERIFY_WITH_TIMEOUT(w.dro()->lineText().toInt() >= 5, 30000);
    w.runControls()->stop()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
    QVERIFY(w.simulation()->status().aborted);
    QCOMPARE(w.dro()->stateText(), QStringLiteral("STOPPED"));
    QTRY_COMPARE(statusText(w, "StatusState"), QStringLiteral("STOPPED"));
    const QString line = w.dro()->lineText();
    QCOMPARE(statusText(w, "StatusTime").left(16 + line.size()),
             QStringLiteral("stopped at line %1").arg(line));
    QVERIFY(statusText(w, "StatusTime").endsWith(QStringLiteral("not finished")));
    auto *summary = w.charts()->findChildren<QTableWidget *>().constLast();
    QCOMPARE(summary->verticalHeaderItem(2)->text(), QStringLiteral("Time until stopped [s]"));

    // Run to the end: FINISHED everywhere, and a cycle time.
    w.runControls()->reset()->trigger();
    QTRY_COMPARE(stateOf(w), control::MachineState::Idle);
    QTRY_VERIFY(w.programReady());
    w.runControls()->setSpeed(0.0);
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(
        stateOf(w) == control::MachineState::Finished && !w.simulation()->status().aborted, 60000);
    QCOMPARE(w.dro()->stateText(), QStringLiteral("FINISHED"));
    QTRY_COMPARE(statusText(w, "StatusState"), QStringLiteral("FINISHED"));
    QVERIFY(statusText(w, "StatusTime").endsWith(QStringLiteral("left")));
    QCOMPARE(summary->verticalHeaderItem(2)->text(), QStringLiteral("Cycle time [s]"));
}

void TestOperatorScreen::bannerAndStatusBarShareTheWords()
{
    // Issue 16: SINGLE BLOCK in the banner, STEPPING in the status bar.
    DroPanel dro;
    control::RunnerStatus st;
    st.loaded = true;
    for (control::MachineState s :
         {control::MachineState::Idle, control::MachineState::Running,
          control::MachineState::Stepping, control::MachineState::Holding,
          control::MachineState::Held, control::MachineState::Stopping,
          control::MachineState::Alarm, control::MachineState::Finished}) {
        st.state = s;
        dro.setStatus(st);
        QCOMPARE(dro.stateText(), runStateText(s, false, false));
    }
    st.state = control::MachineState::Stepping;
    dro.setStatus(st);
    QCOMPARE(dro.stateText(), QStringLiteral("STEPPING"));
    st.state = control::MachineState::Holding;
    st.frozen = true;
    dro.setStatus(st);
    QCOMPARE(dro.stateText(), QStringLiteral("FEED HOLD (paused)"));
}

void TestOperatorScreen::cycleStartAfterTheEndRunsAgain()
{
    // Issue 16: after M30 Cycle Start stayed disabled until Reset (LinuxCNC runs it again).
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    w.runControls()->setSpeed(0.0);
    w.runControls()->cycleStart()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 60000);
    const std::uint64_t generation = w.simulation()->status().generation;
    QTRY_VERIFY(w.runControls()->cycleStart()->isEnabled());
    QVERIFY(rw.run(1.0));
    QVERIFY(w.simulation()->status().generation > generation); // from the start again
    QTRY_VERIFY(w.simulation()->status().metrics.cycleTimeS > 0.0);
    QVERIFY(w.simulation()->status().plannedTime < 10.0);
    w.runControls()->stop()->trigger();
}

void TestOperatorScreen::countsSayHowManyAreShown()
{
    // Issue 16: "200 errors" on the button, 886 in the summary.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("far.nc"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("G21 G90 G94\n");
    for (int i = 0; i < 300; ++i)
        f.write(i % 2 ? "G0 X900 Y0 Z300\n" : "G0 X-900 Y0 Z300\n");
    f.write("M30\n");
    f.close();
    ReadyWindow rw;
    rw.window.show();
    QVERIFY(rw.window.openFile(path));
    QSignalSpy shown(&rw.window, &MainWindow::analysisShown);
    QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, 60000);
    const auto result = rw.window.analysisResult();
    const validate::Summary &summary = result->report.summary;
    const auto listed = std::size_t(
        std::count_if(result->report.diagnostics.begin(), result->report.diagnostics.end(),
                      [](const Diagnostic &d) { return d.severity == Severity::Error; }));
    QVERIFY2(listed < summary.errors, qPrintable(QString::number(summary.errors)));
    QStringList buttons;
    for (const QAbstractButton *b : rw.window.diagnosticsPanel()->findChildren<QAbstractButton *>())
        buttons << b->text();
    QVERIFY2(
        buttons.contains(QStringLiteral("%1 of %2 errors shown").arg(listed).arg(summary.errors)),
        qPrintable(buttons.join(QStringLiteral(" | "))));
}

void TestOperatorScreen::newFileClearsTheLastRunAtOnce()
{
    // Issue 16: the old path, line and "Remaining" stayed while a new file loaded.
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    QVERIFY(rw.run(10.0));
    QTRY_VERIFY_WITH_TIMEOUT(w.dro()->lineText().toInt() >= 5, 30000);
    w.runControls()->stop()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(stateOf(w), control::MachineState::Finished, 30000);
    QVERIFY(!statusText(w, "StatusLine").isEmpty());
    QVERIFY(!statusText(w, "StatusTime").isEmpty());
    QVERIFY(w.openFile(QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/arcs-helix.nc")));
    // At once, before the new program is validated.
    QVERIFY(w.analysis()->running());
    QVERIFY(!w.simulation()->trajectory());
    QCOMPARE(w.dro()->lineText(), QStringLiteral("–"));
    QCOMPARE(statusText(w, "StatusLine"), QString());
    QTRY_COMPARE(statusText(w, "StatusTime"), QString());
    QCOMPARE(w.charts()->sampleCount(), std::size_t(0));
    // The machine keeps its position: every display shows where it stopped.
    const Pose stands = w.manual()->pose();
    verifyShownEverywhere(w, stands, inverseKinematics(w.machine(), stands));
}

void TestOperatorScreen::noMinusZeroInTheReadout()
{
    // Issue 16: "-0.000" in the DRO.
    DroPanel dro;
    control::ControlSample s;
    s.poseDesired.position = {-0.0002, -0.0, 1.0};
    s.poseDesired.angles = {-1e-9, 0.0, 0.0};
    s.poseActual = s.poseDesired;
    s.lengthActual.fill(500.0);
    s.rateActual.fill(-0.001);
    dro.setSample(s);
    for (int axis = 0; axis < 6; ++axis)
        for (bool actual : {false, true})
            QVERIFY2(!dro.axisText(axis, actual).startsWith(QLatin1Char('-')),
                     qPrintable(dro.axisText(axis, actual)));
    QCOMPARE(dro.axisText(0, true), QStringLiteral("0.000"));
    QCOMPARE(formatFixed(-0.004, 2), QStringLiteral("0.00"));
    QCOMPARE(formatFixed(-0.006, 2), QStringLiteral("-0.01"));
    dro.setInches(true);
    dro.setSample(s);
    QCOMPARE(dro.axisText(0, true), QStringLiteral("0.0000"));
}

void TestOperatorScreen::workOffsetInSight()
{
    // Issue 16: the work offset applied to the program was never shown in the main window.
    ReadyWindow rw;
    QVERIFY(rw.open());
    MainWindow &w = rw.window;
    w.setWorkOffset({});
    QCOMPARE(statusText(w, "StatusWorkOffset"), QStringLiteral("Work offset none"));
    w.setWorkOffset({10.0, 0.0, -5.25, 0.0, -0.0001, 0.0});
    QCOMPARE(statusText(w, "StatusWorkOffset"),
             QStringLiteral("<b style='color:#b06000'>Work offset X10 Z-5.25</b>"));
    QCOMPARE(workOffsetText({0.0, 0.0, 0.0, 0.0, 0.0, 90.0}), QStringLiteral("Work offset C90"));
    // And in the validation summary, once validated with it.
    QTRY_VERIFY_WITH_TIMEOUT(
        w.diagnosticsPanel()->summaryText().contains(QStringLiteral("Work offset X10 Z-5.25")),
        60000);
    w.setWorkOffset({});
    QCOMPARE(statusText(w, "StatusWorkOffset"), QStringLiteral("Work offset none"));
}

void TestOperatorScreen::messageBeforeShowIsNotDrawnOverTheLabels()
{
    // A status message shown before the window (a program from the command line, validated at
    // start) was drawn over the state and time: QStatusBar hides only visible widgets.
    ReadyWindow rw;
    MainWindow &w = rw.window;
    const auto label = [&](const char *name) { return w.findChild<QLabel *>(QLatin1String(name)); };
    w.statusBar()->showMessage(QStringLiteral("Validated in 0.06 s"), 60000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCOMPARE(w.statusBar()->currentMessage(), QStringLiteral("Validated in 0.06 s"));
    for (const char *name : {"StatusState", "StatusLine", "StatusTime"})
        QVERIFY2(label(name) && !label(name)->isVisible(), name);
    // Once the message goes, they are back.
    w.statusBar()->clearMessage();
    for (const char *name : {"StatusState", "StatusLine", "StatusTime"})
        QVERIFY2(label(name)->isVisible(), name);
}

QTEST_MAIN(TestOperatorScreen)
#include "tst_operator_screen.moc"
