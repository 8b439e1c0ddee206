// Manual operation in the main window, offscreen: MDI validated from where the machine stands
// (refused out of reach, with the reason and column), its history, jog increments and jogs
// towards a limit, the machine keeping its position between runs, Home all, the jog keys and
// the editor, and the active-codes line.

#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/reach.h"
#include "quiet_prompter.h"
#include "ui/analysis.h"
#include "ui/dro_panel.h"
#include "ui/editor/program_editor.h"
#include "ui/jog_panel.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/mdi_panel.h"
#include "ui/modal_state_bar.h"
#include "ui/program_document.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>

using namespace hexamill;
using hexamill::test::QuietPrompter;
using namespace hexamill::ui;

namespace {

/// A shown window, homed (MDI moves and programs are refused on a machine not homed) unless
/// `homed` is false.
std::unique_ptr<MainWindow> makeWindow(bool homed = true)
{
    auto w = std::make_unique<MainWindow>(nullptr, std::make_unique<QuietPrompter>());
    w->runControls()->setSpeed(0.0); // as fast as possible
    w->show();
    if (homed) {
        w->manual()->homeAll();
        if (!QTest::qWaitFor([&] { return w->manual()->homed() && !w->simulation()->busy(); },
                             30000))
            qWarning("the window is not homed");
    }
    return w;
}

/// The read-out's commanded value of an axis [mm or deg].
double dro(MainWindow &w, int axis)
{
    return w.dro()->axisText(axis, false).toDouble();
}

bool standing(MainWindow &w)
{
    return w.manual()->running() == ManualControl::Kind::None && !w.simulation()->busy();
}

/// Runs an MDI line through the panel, as the operator would, and waits until it has moved.
bool mdi(MainWindow &w, const QString &line)
{
    w.mdi()->line()->setText(line);
    QTest::keyClick(w.mdi()->line(), Qt::Key_Return);
    if (w.manual()->running() == ManualControl::Kind::None)
        return w.mdi()->message().isEmpty(); // refused, or nothing to move
    return QTest::qWaitFor([&] { return standing(w); }, 30000);
}

bool jog(MainWindow &w, int axis, int sign)
{
    emit w.jog()->jogPressed(axis, sign);
    emit w.jog()->jogReleased(axis);
    return QTest::qWaitFor([&] { return standing(w); }, 30000);
}

bool waitForAnalysis(MainWindow &w)
{
    return QTest::qWaitFor([&] { return !w.analysis()->running() && w.analysisResult(); }, 60000);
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

} // namespace

class TestManual : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void mdiRefusesOutOfReachWithTheReason();
    void mdiRefusesBadWordsWithTheColumn();
    void mdiRunsAndKeepsItsModalState();
    void mdiHistory();
    void jogIncrementsMoveByExactlyTheIncrement();
    void jogTowardsALimitStopsBeforeIt();
    void continuousJogStopsAtTheLimitAndOnRelease();
    void positionKeptAcrossTwoRuns();
    void resetDoesNotJumpHome();
    void homeAll();
    void jogKeysOnlyOutsideTheEditor();
    void manualDisabledWhileAProgramRuns();
    void modalLineShowsTheCodesThatRan();
};

void TestManual::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_manual"));
}

void TestManual::init()
{
    QSettings().clear();
}

void TestManual::mdiRefusesOutOfReachWithTheReason()
{
    auto w = makeWindow();
    // Z900 is far above the stroke of every leg: refused before anything moves.
    w->mdi()->line()->setText(QStringLiteral("G0 Z900"));
    QTest::keyClick(w->mdi()->line(), Qt::Key_Return);
    QCOMPARE(w->manual()->running(), ManualControl::Kind::None);
    QVERIFY2(w->mdi()->message().contains(QStringLiteral("stroke")),
             qPrintable(w->mdi()->message()));
    QVERIFY(w->mdi()->message().startsWith(QStringLiteral("Column ")));
    QCOMPARE(w->mdi()->line()->text(), QStringLiteral("G0 Z900")); // kept to be corrected
    QVERIFY(w->mdi()->history().isEmpty());
    QCOMPARE(w->manual()->pose().position.z(), defaultMachine().home.position.z());
    // From 5 mm below home the same small move up is fine: validated from where it stands.
    QVERIFY(mdi(*w, QStringLiteral("G1 Z495 F600")));
    QVERIFY(mdi(*w, QStringLiteral("G91 G1 Z8 F600")));
    QCOMPARE(dro(*w, 2), 503.0);
    // ... but not 10 mm more: 513 is above the stroke minimum's reach (about 511.5).
    w->mdi()->line()->setText(QStringLiteral("G1 Z10"));
    QTest::keyClick(w->mdi()->line(), Qt::Key_Return);
    QVERIFY2(w->mdi()->message().contains(QStringLiteral("stroke")),
             qPrintable(w->mdi()->message()));
    QCOMPARE(dro(*w, 2), 503.0);
}

void TestManual::mdiRefusesBadWordsWithTheColumn()
{
    auto w = makeWindow();
    w->mdi()->line()->setText(QStringLiteral("G1 X1 F100 G2"));
    QTest::keyClick(w->mdi()->line(), Qt::Key_Return);
    QVERIFY(w->mdi()->message().startsWith(QStringLiteral("Column ")));
    const int column = w->mdi()->message().section(QLatin1Char(' '), 1, 1).chopped(1).toInt();
    QVERIFY2(column > 1, qPrintable(w->mdi()->message()));
    QCOMPARE(w->mdi()->line()->cursorPosition(), column - 1);
    QCOMPARE(w->manual()->running(), ManualControl::Kind::None);
}

void TestManual::mdiRunsAndKeepsItsModalState()
{
    auto w = makeWindow();
    QVERIFY(mdi(*w, QStringLiteral("G91 F300")));
    QVERIFY(w->manual()->modal().incremental);
    QVERIFY(mdi(*w, QStringLiteral("G1 X5")));
    QCOMPARE(dro(*w, 0), 5.0);
    QVERIFY(mdi(*w, QStringLiteral("X5")));
    QCOMPARE(dro(*w, 0), 10.0);
    QCOMPARE(w->manual()->position()[0], 10.0);
    QVERIFY(mdi(*w, QStringLiteral("G90 G0 X0")));
    QCOMPARE(dro(*w, 0), 0.0);
}

void TestManual::mdiHistory()
{
    {
        auto w = makeWindow();
        QVERIFY(mdi(*w, QStringLiteral("G0 X1")));
        QVERIFY(mdi(*w, QStringLiteral("G0 X2")));
        QVERIFY(mdi(*w, QStringLiteral("G0 X2"))); // kept once
        QCOMPARE(w->mdi()->history(),
                 (QStringList{QStringLiteral("G0 X1"), QStringLiteral("G0 X2")}));
        QLineEdit *line = w->mdi()->line();
        line->setText(QStringLiteral("G0 Y"));
        QTest::keyClick(line, Qt::Key_Up);
        QCOMPARE(line->text(), QStringLiteral("G0 X2"));
        QTest::keyClick(line, Qt::Key_Up);
        QCOMPARE(line->text(), QStringLiteral("G0 X1"));
        QTest::keyClick(line, Qt::Key_Up); // stays at the oldest
        QCOMPARE(line->text(), QStringLiteral("G0 X1"));
        QTest::keyClick(line, Qt::Key_Down);
        QTest::keyClick(line, Qt::Key_Down);
        QCOMPARE(line->text(), QStringLiteral("G0 Y")); // back to what was typed
    }
    // Kept between sessions.
    MdiPanel again;
    QCOMPARE(again.history(), (QStringList{QStringLiteral("G0 X1"), QStringLiteral("G0 X2")}));
}

void TestManual::jogIncrementsMoveByExactlyTheIncrement()
{
    auto w = makeWindow();
    for (double step : {0.01, 0.1, 1.0, 10.0}) {
        w->jog()->setLinearIncrement(step);
        const double before = dro(*w, 0);
        QVERIFY(jog(*w, 0, +1));
        QCOMPARE(dro(*w, 0), std::round((before + step) * 1000.0) / 1000.0);
        const double y = dro(*w, 1);
        QVERIFY(jog(*w, 1, -1));
        QCOMPARE(dro(*w, 1), std::round((y - step) * 1000.0) / 1000.0);
    }
    // The rotary steps 200 mm below home (near home a few degrees reach the joint limits),
    // each towards the side with room for it.
    QVERIFY(mdi(*w, QStringLiteral("G53 G0 X0 Y0 Z300 A0 B0 C0")));
    const MachineModel m = defaultMachine();
    for (double step : {0.1, 1.0, 5.0}) {
        w->jog()->setAngularIncrement(step);
        for (int axis : {3, 4, 5}) {
            Vector6d up = Vector6d::Zero();
            up[axis] = 1.0;
            const double room
                = validate::reachAlong(m, m.toolOffset, w->manual()->pose(), up, degToRad(step))
                      .distance;
            const int sign = room >= degToRad(step) ? +1 : -1;
            if (sign < 0)
                QVERIFY(
                    validate::reachAlong(m, m.toolOffset, w->manual()->pose(), -up, degToRad(step))
                        .distance
                    >= degToRad(step));
            const double before = dro(*w, axis);
            QVERIFY(jog(*w, axis, sign));
            QCOMPARE(dro(*w, axis), std::round((before + sign * step) * 1000.0) / 1000.0);
        }
    }
    // The machine's own record agrees with the read-out.
    for (int axis = 0; axis < 6; ++axis)
        QCOMPARE(std::round(w->manual()->position()[std::size_t(axis)] * 1000.0) / 1000.0,
                 dro(*w, axis));
}

void TestManual::jogTowardsALimitStopsBeforeIt()
{
    auto w = makeWindow();
    const MachineModel m = defaultMachine();
    const double home = m.home.position.z();
    // Up from home the legs shorten: the stroke minimum (490 mm; 500.17 at home) is about
    // 11.5 mm up. The first 10 mm step runs in full, the second stops short of the limit,
    // the third cannot move at all and says why.
    w->jog()->setLinearIncrement(10.0);
    QVERIFY(jog(*w, 2, +1));
    QCOMPARE(dro(*w, 2), home + 10.0);
    QVERIFY(jog(*w, 2, +1));
    const double z = dro(*w, 2);
    QVERIFY2(z > home + 10.0 && z < home + 20.0, qPrintable(QString::number(z)));
    const LegVector legs = inverseKinematics(m, w->manual()->pose());
    QVERIFY(legs.minCoeff() >= m.actuators[0].strokeMinMm);
    QVERIFY(legs.minCoeff() < m.actuators[0].strokeMinMm + 0.05); // up to the limit
    QVERIFY(validate::checkPose(m, m.toolOffset, w->manual()->pose()).ok());
    QString error;
    QVERIFY(!w->manual()->jog(2, 10.0, false, &error));
    QVERIFY2(error.contains(QStringLiteral("stroke minimum")), qPrintable(error));
    QCOMPARE(dro(*w, 2), z);
    // Away from the limit it moves again.
    QVERIFY(jog(*w, 2, -1));
    QCOMPARE(dro(*w, 2), std::round((z - 10.0) * 1000.0) / 1000.0);
}

void TestManual::continuousJogStopsAtTheLimitAndOnRelease()
{
    auto w = makeWindow();
    const MachineModel m = defaultMachine();
    w->jog()->setLinearIncrement(0.0); // continuous
    // Held until it stops by itself: at the limit, inside it.
    emit w->jog()->jogPressed(2, +1);
    QVERIFY(w->manual()->running() == ManualControl::Kind::Jog);
    QVERIFY(QTest::qWaitFor([&] { return standing(*w); }, 30000));
    emit w->jog()->jogReleased(2);
    QVERIFY(validate::checkPose(m, m.toolOffset, w->manual()->pose()).ok());
    const double top = dro(*w, 2);
    QVERIFY(top > m.home.position.z() + 5.0);
    // A jog released early stops on the way, where the read-out says.
    w->runControls()->setSpeed(1.0);
    emit w->jog()->jogPressed(2, -1);
    QTest::qWait(300);
    emit w->jog()->jogReleased(2);
    QVERIFY(QTest::qWaitFor([&] { return standing(*w); }, 30000));
    const double stopped = dro(*w, 2);
    QVERIFY2(stopped < top - 0.5 && stopped > top - 100.0, qPrintable(QString::number(stopped)));
    QCOMPARE(std::round(w->manual()->position()[2] * 1000.0) / 1000.0, stopped);
}

void TestManual::positionKeptAcrossTwoRuns()
{
    QTemporaryDir dir;
    const QString path
        = writeProgram(dir, QStringLiteral("step.nc"), "G91 G1 X10 F1200\nG90\nM2\n");
    auto w = makeWindow();
    // (Near home the workspace is a few mm wide, too small for three runs: down into it.)
    QVERIFY(mdi(*w, QStringLiteral("G0 Z300")));
    QVERIFY(w->openFile(path));
    QVERIFY(waitForAnalysis(*w));
    QTRY_VERIFY(w->programReady());
    QCOMPARE(w->analysisResult()->report.program->start[2], 300.0);
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Finished,
                             30000);
    QTRY_COMPARE(dro(*w, 0), 10.0);
    QCOMPARE(w->manual()->position()[0], 10.0);
    // Reset: the machine stays at X10, the program is validated again from there and runs
    // from there.
    w->runControls()->reset()->trigger();
    QTRY_VERIFY2_WITH_TIMEOUT(w->programReady(), qPrintable(w->notReadyReason()), 30000);
    QCOMPARE(w->analysisResult()->report.program->start[0], 10.0);
    QCOMPARE(dro(*w, 0), 10.0);
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Finished,
                             30000);
    QTRY_COMPARE(dro(*w, 0), 20.0);
    // A jog between runs: the next run starts from the jogged position too.
    w->runControls()->reset()->trigger();
    QTRY_VERIFY2_WITH_TIMEOUT(w->programReady(), qPrintable(w->notReadyReason()), 30000);
    w->jog()->setLinearIncrement(1.0);
    QVERIFY(jog(*w, 1, +1));
    QTRY_VERIFY2_WITH_TIMEOUT(w->programReady(), qPrintable(w->notReadyReason()), 30000);
    QCOMPARE(w->analysisResult()->report.program->start[1], 1.0);
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Finished,
                             30000);
    QTRY_COMPARE(dro(*w, 0), 30.0);
    QCOMPARE(dro(*w, 1), 1.0);
}

void TestManual::resetDoesNotJumpHome()
{
    QTemporaryDir dir;
    const QString path
        = writeProgram(dir, QStringLiteral("away.nc"), "G1 X20 Y-10 Z300 F1200\nM0\nG1 X30\nM2\n");
    auto w = makeWindow();
    QVERIFY(w->openFile(path));
    QVERIFY(waitForAnalysis(*w));
    QTRY_VERIFY(w->programReady());
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Held, 30000);
    QTRY_COMPARE(dro(*w, 0), 20.0);
    w->runControls()->reset()->trigger();

    QTRY_VERIFY2_WITH_TIMEOUT(w->programReady(), qPrintable(w->notReadyReason()), 30000);
    QCOMPARE(dro(*w, 0), 20.0);
    QCOMPARE(dro(*w, 1), -10.0);
    // (Held at the end of the move: within a hair of it.)
    QVERIFY(std::abs(w->manual()->position()[0] - 20.0) < 1e-6);
    QCOMPARE(w->analysisResult()->report.program->start[0], w->manual()->position()[0]);
}

void TestManual::homeAll()
{
    auto w = makeWindow(false);
    QVERIFY(!w->manual()->homed());
    QVERIFY(w->jog()->homedText().contains(QStringLiteral("NOT HOMED")));
    w->jog()->setLinearIncrement(10.0);
    QVERIFY(jog(*w, 0, +1));
    QVERIFY(jog(*w, 1, +1));
    QCOMPARE(dro(*w, 0), 10.0);
    w->jog()->homeButton()->click();
    QVERIFY(QTest::qWaitFor([&] { return standing(*w); }, 30000));
    QTRY_VERIFY(w->manual()->homed());
    QCOMPARE(w->jog()->homedText(), QStringLiteral("Homed"));
    QCOMPARE(dro(*w, 0), 0.0);
    QCOMPARE(dro(*w, 1), 0.0);
    QCOMPARE(dro(*w, 2), defaultMachine().home.position.z());
}

void TestManual::jogKeysOnlyOutsideTheEditor()
{
    auto w = makeWindow();
    w->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w.get()));
    w->document()->textDocument()->setPlainText(QStringLiteral("G0 X1\nG0 X2\n"));
    w->jog()->setLinearIncrement(1.0);
    // Focus in the editor: the arrow moves the cursor, not the machine.
    w->editor()->setFocus();
    QTRY_VERIFY(w->editor()->hasFocus());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);
    QCOMPARE(w->manual()->running(), ManualControl::Kind::None);
    QCOMPARE(dro(*w, 0), 0.0);
    // Focus elsewhere (a jog button takes none; the window itself): Right jogs X+.
    w->setFocus();
    w->jog()->button(0, 1)->clearFocus();
    QWidget *target = QApplication::focusWidget() ? QApplication::focusWidget() : w.get();
    QVERIFY(!qobject_cast<ProgramEditor *>(target));
    QTest::keyClick(target, Qt::Key_Right);
    QVERIFY(QTest::qWaitFor([&] { return standing(*w); }, 30000));
    QCOMPARE(dro(*w, 0), 1.0);
    QTest::keyClick(target, Qt::Key_PageUp);
    QVERIFY(QTest::qWaitFor([&] { return standing(*w); }, 30000));
    QCOMPARE(dro(*w, 2), defaultMachine().home.position.z() + 1.0);
}

void TestManual::manualDisabledWhileAProgramRuns()
{
    QTemporaryDir dir;
    const QString path
        = writeProgram(dir, QStringLiteral("long.nc"), "G1 X20 F600\nM0\nG1 X0\nM2\n");
    auto w = makeWindow();
    QVERIFY(w->openFile(path));
    QVERIFY(waitForAnalysis(*w));
    QTRY_VERIFY(w->programReady());
    QVERIFY(w->mdi()->line()->isEnabled());
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Held, 30000);
    QVERIFY(!w->mdi()->line()->isEnabled());
    QVERIFY(!w->jog()->button(0, 1)->isEnabled());
    QString error;
    QVERIFY(!w->manual()->runMdi(QStringLiteral("G0 X1"), &error));
    QVERIFY(!error.isEmpty());
    w->runControls()->stop()->trigger();
    QTRY_VERIFY(w->mdi()->line()->isEnabled());
}

void TestManual::modalLineShowsTheCodesThatRan()
{
    auto w = makeWindow();
    QVERIFY(w->modalBar()->codes().contains(QStringLiteral("G54")));
    QVERIFY(w->modalBar()->codes().contains(QStringLiteral("G21 G90 G94")));
    // Through MDI.
    QVERIFY(mdi(*w, QStringLiteral("G55 G20 G91")));
    QString codes = w->modalBar()->codes();
    QVERIFY2(codes.contains(QStringLiteral("G55")) && codes.contains(QStringLiteral("G20"))
                 && codes.contains(QStringLiteral("G91")),
             qPrintable(codes));
    QVERIFY(mdi(*w, QStringLiteral("G54 G21 G90")));
    // Through a program: the state of the line executing, then what it left.
    QTemporaryDir dir;
    const QString path = writeProgram(dir, QStringLiteral("modal.nc"),
                                      "G55 G20 G91\nS9000 M3\nG1 X0.2 F20\nM0\nG1 X0.2\nM2\n");
    QVERIFY(w->openFile(path));
    QVERIFY(waitForAnalysis(*w));
    QTRY_VERIFY(w->programReady());
    w->runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Held, 30000);
    codes = w->modalBar()->codes();
    QVERIFY2(codes.contains(QStringLiteral("G1 G17 G20 G91 G94 G55")), qPrintable(codes));
    const QString values = w->modalBar()->values();
    QVERIFY2(values.contains(QStringLiteral("S 9000 M3")), qPrintable(values));
    // Held at M0: the feed in effect is the last move's.
    QVERIFY2(values.contains(QStringLiteral("F 20.00 in/min")), qPrintable(values));
    // (Held at the M0 after line 3's move: the last sample is still that move's.)
    QVERIFY2(QRegularExpression(QStringLiteral("Line [34] of 6")).match(values).hasMatch(),
             qPrintable(values));
    w->runControls()->resume()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->simulation()->status().state == control::MachineState::Finished,
                             30000);
    // What the program left carries over to MDI (as in LinuxCNC).
    QTRY_VERIFY(w->manual()->modal().coordSystem == 1);
    QVERIFY(w->manual()->modal().inch);
}

QTEST_MAIN(TestManual)
#include "tst_manual.moc"
