// Coordinates on the operator's screen, offscreen (issue 16, items 1 and 2): the read-out's
// work/machine toggle, distance to go and coordinate system; the Work Offsets page feeding
// validation and its touch-off; Place's offset proposed and stored with the program; Cycle
// Start and MDI moves refused on a machine that is not homed.

#include "hexamill/validate/validator.h"
#include "quiet_prompter.h"
#include "ui/analysis.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/format.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/mdi_panel.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/settings/work_offsets_dialog.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <cmath>

using namespace hexamill;
using hexamill::test::QuietPrompter;
using namespace hexamill::ui;

namespace {

struct CoordsWindow
{
    QuietPrompter *prompter = new QuietPrompter(QMessageBox::No);
    MainWindow w{nullptr, std::unique_ptr<Prompter>(prompter)};

    explicit CoordsWindow(bool homed = true)
    {
        w.runControls()->setSpeed(0.0);
        w.show();
        if (homed)
            w.manual()->homeAll(); // at home already: at once
    }
};

QString writeProgram(QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(text);
    return path;
}

bool analysed(MainWindow &w)
{
    return QTest::qWaitFor([&] { return !w.analysis()->running() && w.analysisResult(); }, 60000);
}

bool standing(MainWindow &w)
{
    return w.manual()->running() == ManualControl::Kind::None && !w.simulation()->busy();
}

bool mdi(MainWindow &w, const QString &line)
{
    w.mdi()->line()->setText(line);
    QTest::keyClick(w.mdi()->line(), Qt::Key_Return);
    return QTest::qWaitFor([&] { return standing(w); }, 30000) && w.mdi()->message().isEmpty();
}

double shown(MainWindow &w, int axis)
{
    return w.dro()->axisText(axis, false).toDouble();
}

QString statusText(MainWindow &w, const char *name)
{
    const auto *label = w.findChild<QLabel *>(QLatin1String(name));
    return label ? label->text() : QStringLiteral("<no %1>").arg(QLatin1String(name));
}

/// The machine X of the first move's end in the analysed program.
double firstMoveEndX(MainWindow &w)
{
    const auto &program = *w.analysisResult()->report.program;
    for (const gcode::Command &c : program.commands)
        if (c.isMotion())
            return c.end[0];
    return std::nan("");
}

} // namespace

class TestCoords : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void toggleShowsWorkAndMachine();
    void distanceToGoFallsDuringARun();
    void editedG55MovesTheValidatedPath();
    void touchOffMakesTheWorkValueZero();
    void workOffsetsPageInInches();
    void placeProposesAndIsStoredWithTheProgram();
    void unhomedCycleStartAndMdiAreRefused();
};

void TestCoords::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_coords"));
}

void TestCoords::init()
{
    QSettings().clear();
}

void TestCoords::toggleShowsWorkAndMachine()
{
    CoordsWindow cw;
    MainWindow &w = cw.w;
    QVERIFY(w.manual()->homed());
    w.setWorkOffset({10.0, -5.0, 20.0, 0.0, 0.0, 3.0});
    const Pose home = defaultMachine().home;
    // Work coordinates: machine minus the G54 origin.
    w.dro()->workButton()->click();
    QVERIFY(w.dro()->workCoordinates());
    QCOMPARE(shown(w, 0), home.position.x() - 10.0);
    QCOMPARE(shown(w, 1), home.position.y() + 5.0);
    QCOMPARE(shown(w, 2), home.position.z() - 20.0);
    QCOMPARE(shown(w, 5), -3.0);
    QCOMPARE(w.dro()->systemText(), QStringLiteral("G54"));
    // Machine coordinates: the pose itself.
    w.dro()->machineButton()->click();
    QVERIFY(!w.dro()->workCoordinates());
    QCOMPARE(shown(w, 0), home.position.x());
    QCOMPARE(shown(w, 2), home.position.z());
    QCOMPARE(w.dro()->axisText(2, true).toDouble(), home.position.z());
    // G92 on the page adds to it, and is named beside the toggle.
    w.dro()->workButton()->click();
    WorkOffsetsDialog *page = w.workOffsetsPage();
    page->field(WorkOffsetsDialog::kG92Row, 2)->setValue(2.5);
    page->applyButton()->click();
    QCOMPARE(shown(w, 2), home.position.z() - 22.5);
    QCOMPARE(w.dro()->systemText(), QStringLiteral("G54 + G92"));
    // MDI G55 (origin zero): the read-out follows the system MDI moves in.
    QVERIFY(mdi(w, QStringLiteral("G55")));
    QCOMPARE(w.dro()->systemText(), QStringLiteral("G55 + G92"));
    QCOMPARE(shown(w, 2), home.position.z() - 2.5);
}

void TestCoords::distanceToGoFallsDuringARun()
{
    QTemporaryDir dir;
    const QString path
        = writeProgram(dir, QStringLiteral("line.nc"), "G21 G90 G54\nG1 X20 F600\nG1 X0\nM2\n");
    CoordsWindow cw;
    MainWindow &w = cw.w;
    QVERIFY(w.openFile(path));
    QVERIFY(analysed(w));
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady(), 60000);
    QCOMPARE(w.dro()->toGoText(0), QStringLiteral("0.000")); // at rest: nothing to go
    w.runControls()->setSpeed(1.0);                          // real time: 2 s per move
    w.runControls()->cycleStart()->trigger();
    QList<double> toGo;
    QVERIFY(QTest::qWaitFor(
        [&] {
            const double v = w.dro()->toGoText(0).toDouble();
            if (w.simulation()->status().state == control::MachineState::Running && v > 0.0
                && v < 20.0 && (toGo.isEmpty() || v != toGo.back()))
                toGo << v;
            return toGo.size() >= 4;
        },
        20000));
    for (qsizetype i = 1; i < toGo.size(); ++i)
        QVERIFY2(toGo[i] < toGo[i - 1],
                 qPrintable(QStringLiteral("%1 after %2").arg(toGo[i]).arg(toGo[i - 1])));
    QTRY_COMPARE_WITH_TIMEOUT(w.simulation()->status().state, control::MachineState::Finished,
                              30000);
    for (int axis = 0; axis < 6; ++axis)
        QCOMPARE(w.dro()->toGoText(axis), QStringLiteral("0.000"));
}

void TestCoords::editedG55MovesTheValidatedPath()
{
    QTemporaryDir dir;
    const QString path
        = writeProgram(dir, QStringLiteral("g55.nc"), "G21 G90 G55\nG1 X10 F600\nM2\n");
    CoordsWindow cw;
    MainWindow &w = cw.w;
    QVERIFY(w.openFile(path));
    QVERIFY(analysed(w));
    QCOMPARE(firstMoveEndX(w), 10.0);
    // G55 edited on the page (G54 stays zero): validated again, the path moves with it.
    WorkOffsetsDialog *page = w.workOffsetsPage();
    page->field(1, 0)->setValue(5.0);
    page->field(1, 2)->setValue(-10.0);
    QVERIFY(page->applyButton()->isEnabled());
    QSignalSpy shownSpy(&w, &MainWindow::analysisShown);
    page->applyButton()->click();
    QVERIFY(shownSpy.wait(60000));
    QCOMPARE(firstMoveEndX(w), 15.0);
    QVERIFY2(
        w.diagnosticsPanel()->summaryText().contains(QStringLiteral("Work offset G55 X5 Z-10")),
        qPrintable(w.diagnosticsPanel()->summaryText()));
    QCOMPARE(statusText(w, "StatusWorkOffset"),
             QStringLiteral("<b style='color:#b06000'>Work offset G55 X5 Z-10</b>"));
    QVERIFY(w.session()->workOffset() == gcode::Position{}); // G54 untouched
    // Kept with the machine: a new window has it.
    MainWindow other(nullptr, std::make_unique<QuietPrompter>(QMessageBox::No));
    QCOMPARE(other.session()->workOffsets()[1][0], 5.0);
}

void TestCoords::touchOffMakesTheWorkValueZero()
{
    CoordsWindow cw;
    MainWindow &w = cw.w;
    QVERIFY(mdi(w, QStringLiteral("G53 G1 X12 Y-4 F900")));
    w.dro()->workButton()->click();
    QCOMPARE(shown(w, 0), 12.0);
    WorkOffsetsDialog *page = w.workOffsetsPage();
    // "This point is X0 in G54", through the page's controls.
    page->touchAxis()->setCurrentIndex(0);
    page->touchValue()->setValue(0.0);
    page->touchSystem()->setCurrentIndex(0);
    page->touchButton()->click();
    QCOMPARE(w.dro()->axisText(0, false), QStringLiteral("0.000"));
    QCOMPARE(w.session()->workOffset()[0], 12.0);
    // Z is 5 above the stock top.
    page->touchAxis()->setCurrentIndex(2);
    page->touchValue()->setValue(5.0);
    page->touchButton()->click();
    QCOMPARE(shown(w, 2), 5.0);
    QCOMPARE(w.dro()->axisText(1, false).toDouble(), -4.0); // Y untouched
    // In G55, with G92 in force: the offset keeps G92 out of it, the work value reads Y0.
    page->field(WorkOffsetsDialog::kG92Row, 1)->setValue(1.0);
    page->applyButton()->click();
    page->touchAxis()->setCurrentIndex(1);
    page->touchValue()->setValue(0.0);
    page->touchSystem()->setCurrentIndex(1);
    page->touchButton()->click();
    QCOMPARE(w.session()->workOffsets()[1][1], -5.0);
    QVERIFY(mdi(w, QStringLiteral("G55")));
    QCOMPARE(w.dro()->axisText(1, false), QStringLiteral("0.000"));
}

void TestCoords::workOffsetsPageInInches()
{
    // With the read-out in inches the page shows and takes inches (it showed mm only); what
    // it hands back stays mm, and a value nobody edited keeps its exact mm.
    WorkOffsetsDialog page;
    WorkOffsetsDialog::Table table{};
    table[1] = {25.4, 10.0, -3.0, 0.0, 0.0, 30.0}; // G55
    page.setOffsets(table, {}, 1, QString());
    page.setMachinePosition({100.0, 0.0, 500.0, 0.0, 0.0, 0.0});
    page.setInches(true);
    QCOMPARE(page.field(1, 0)->value(), 1.0);
    QCOMPARE(page.field(1, 0)->suffix(), QStringLiteral(" in"));
    QCOMPARE(page.field(1, 5)->value(), 30.0); // degrees stay degrees
    QCOMPARE(page.field(1, 5)->suffix(), QStringLiteral(" °"));
    QCOMPARE(page.table()[1][1], 10.0); // not 0.3937 in back to 9.99998 mm
    page.field(1, 1)->setValue(2.0);    // typed in inches
    QCOMPARE(page.table()[1][1], 50.8);
    QCOMPARE(page.table()[1][0], 25.4);
    // Touch off "X = 1 in in G55" at machine X 100 mm: origin 100 - 25.4 = 74.6 mm.
    QSignalSpy applied(&page, &WorkOffsetsDialog::applied);
    page.touchOff(1, 0, 1.0);
    QCOMPARE(applied.count(), 1);
    QCOMPARE(page.table()[1][0], 100.0 - 25.4);
    page.setInches(false);
    QCOMPARE(page.field(1, 0)->value(), 74.6);
    QCOMPARE(page.field(1, 0)->suffix(), QStringLiteral(" mm"));
    QCOMPARE(page.field(1, 1)->value(), 50.8);
}

void TestCoords::placeProposesAndIsStoredWithTheProgram()
{
    QTemporaryDir dir;
    QFile square(
        QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc"));
    QVERIFY(square.open(QIODevice::ReadOnly));
    const QString path = writeProgram(dir, QStringLiteral("square.nc"), square.readAll());
    const QString other
        = writeProgram(dir, QStringLiteral("other.nc"), "G21 G90\nG1 X1 F600\nM2\n");
    CoordsWindow cw;
    MainWindow &w = cw.w;
    QVERIFY(w.openFile(path));
    QVERIFY(analysed(w));
    QAction *place = nullptr;
    for (QAction *a : w.findChildren<QAction *>())
        if (a->text() == QStringLiteral("&Place on the Machine…"))
            place = a;
    QVERIFY(place);
    // No: nothing changes, nothing is stored.
    cw.prompter->answer = QMessageBox::No;
    place->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!cw.prompter->questions.isEmpty() || !cw.prompter->warnings.isEmpty(),
                             60000);
    QVERIFY2(cw.prompter->warnings.isEmpty(), qPrintable(cw.prompter->warnings.join('\n')));
    QCOMPARE(cw.prompter->questions.size(), 1);
    QVERIFY2(cw.prompter->questions.back().contains(QStringLiteral("square.nc")),
             qPrintable(cw.prompter->questions.back()));
    QVERIFY(w.session()->workOffset() == gcode::Position{});
    QVERIFY(!w.session()->programPlacement());
    const QString key
        = ProgramSession::placementKey(QString(), QFileInfo(path).canonicalFilePath());
    QVERIFY(!QSettings().contains(key));
    // Yes: used as G54, stored with the program, validated again.
    cw.prompter->answer = QMessageBox::Yes;
    QSignalSpy shownSpy(&w, &MainWindow::analysisShown);
    place->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(cw.prompter->questions.size(), 2, 60000);
    const gcode::Position placed = w.session()->workOffset();
    QVERIFY(placed != gcode::Position{});
    QVERIFY(QSettings().contains(key));
    QTRY_VERIFY_WITH_TIMEOUT(shownSpy.count() > 0, 60000);
    QVERIFY(analysed(w));
    QVERIFY2(w.analysisResult()->workOffset == placed, "validated with the placement");
    // One margin by one definition (issue 16 item 7: Place said 112.59 mm, the validation then
    // 10.17 mm): what the question named is what the validation at the placement shows.
    const validate::Summary &summary = w.analysisResult()->report.summary;
    const QString margin = QStringLiteral("%1 mm (actuator %2, line %3)")
                               .arg(summary.worstStrokeMarginMm, 0, 'f', 2)
                               .arg(summary.worstStrokeLeg + 1)
                               .arg(summary.worstStrokeLine);
    QVERIFY2(
        cw.prompter->questions.back().contains(QStringLiteral("smallest stroke margin ") + margin),
        qPrintable(cw.prompter->questions.back() + QStringLiteral(" / ") + margin));
    QVERIFY2(w.diagnosticsPanel()->summaryText().contains(QStringLiteral("Smallest stroke margin: ")
                                                          + margin),
             qPrintable(w.diagnosticsPanel()->summaryText()));
    // Another program: the machine's own G54 (zero), not the placement.
    QVERIFY(w.openFile(other));
    QVERIFY(w.session()->workOffset() == gcode::Position{});
    QCOMPARE(statusText(w, "StatusWorkOffset"), QStringLiteral("Work offset none"));
    // The placed program again (a new window: after a restart too): its offset is back, shown.
    MainWindow again(nullptr, std::make_unique<QuietPrompter>(QMessageBox::No));
    again.manual()->homeAll();
    QVERIFY(again.openFile(path));
    QVERIFY(again.session()->workOffset() == placed);
    QCOMPARE(statusText(again, "StatusWorkOffset"),
             QStringLiteral("<b style='color:#b06000'>%1</b>")
                 .arg(workOffsetText(placed).toHtmlEscaped()));
    QVERIFY(analysed(again));
    QVERIFY(again.analysisResult()->workOffset == placed);
    QVERIFY(
        again.diagnosticsPanel()->summaryText().contains(workOffsetText(placed).toHtmlEscaped()));
}

void TestCoords::unhomedCycleStartAndMdiAreRefused()
{
    CoordsWindow cw(false);
    MainWindow &w = cw.w;
    QVERIFY(!w.manual()->homed());
    QVERIFY(statusText(w, "StatusHomed").contains(QStringLiteral("NOT HOMED")));
    QVERIFY(w.openFile(
        QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc")));
    QVERIFY(analysed(w));
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady(), 60000); // valid and loaded, but ...
    QAction *start = w.runControls()->cycleStart();
    QVERIFY(!start->isEnabled());
    QVERIFY2(start->toolTip().contains(QStringLiteral("not homed")), qPrintable(start->toolTip()));
    QVERIFY(!w.runControls()->step()->isEnabled());
    start->trigger(); // (a disabled action does nothing)
    QCOMPARE(w.simulation()->status().state, control::MachineState::Idle);
    // MDI: a move is refused with the reason; a modal code alone is fine.
    w.mdi()->line()->setText(QStringLiteral("G1 X1 F100"));
    QTest::keyClick(w.mdi()->line(), Qt::Key_Return);
    QCOMPARE(w.manual()->running(), ManualControl::Kind::None);
    QVERIFY2(w.mdi()->message().contains(QStringLiteral("not homed")),
             qPrintable(w.mdi()->message()));
    QVERIFY(mdi(w, QStringLiteral("G21")));
    // Jogging works unhomed (as LinuxCNC's joint mode).
    QVERIFY(w.manual()->jog(0, 1.0, false));
    QTRY_VERIFY_WITH_TIMEOUT(standing(w), 30000);
    QCOMPARE(w.manual()->position()[0], 1.0);
    // Home all: Cycle Start runs.
    QVERIFY(w.manual()->homeAll());
    QTRY_VERIFY_WITH_TIMEOUT(w.manual()->homed(), 30000);
    QVERIFY(statusText(w, "StatusHomed").isEmpty());
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady() && start->isEnabled(), 60000);
    start->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.simulation()->status().state != control::MachineState::Idle, 20000);
}

QTEST_MAIN(TestCoords)
#include "tst_coords.moc"
