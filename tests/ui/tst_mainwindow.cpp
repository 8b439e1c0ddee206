// The operator HMI end to end, offscreen: opening programs (drop, command line), the
// validation panel and jumping to lines, Cycle Start enabled only for valid programs, a full
// run of the paper's square with charts and metrics equal to `hexamill simulate`, random
// hold/resume/step/stop sequences, closing mid-run, unsaved changes, the machine dialog.

#include "hexamill/control/simulation.h"
#include "hexamill/machine/machine_io.h"
#include "hexamill/validate/validator.h"
#include "testutil.h"
#include "ui/analysis.h"
#include "ui/budget/budget_controller.h"
#include "ui/budget/budget_panel.h"
#include "ui/charts/charts_panel.h"
#include "ui/charts/qcustomplot_include.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/large_program_view.h"
#include "ui/editor/program_editor.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/placement_controller.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/run_from_line_controller.h"
#include "ui/settings/machine_dialog.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QScopeGuard>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextDocument>

#include <random>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

/// Answers every prompt at once and records it: questions get Yes, the unsaved-changes
/// warning gets `choice`, number prompts `number`; file dialogs are cancelled.
class FakePrompter final : public Prompter
{
public:
    struct Prompt
    {
        QString kind, title, text;
    };

    QMessageBox::StandardButton choice = QMessageBox::Discard;
    std::optional<int> number; ///< the answer to number prompts (none: cancelled)
    QList<Prompt> prompts;

    /// Prompts with this title so far.
    int count(const QString &title) const
    {
        return int(std::count_if(prompts.begin(), prompts.end(),
                                 [&](const Prompt &p) { return p.title == title; }));
    }

    QMessageBox::StandardButton question(QWidget *, const QString &title, const QString &text,
                                         QMessageBox::StandardButtons,
                                         QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("question"), title, text});
        return QMessageBox::Yes;
    }
    QMessageBox::StandardButton warning(QWidget *, const QString &title, const QString &text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("warning"), title, text});
        return buttons.testFlag(choice) ? choice : QMessageBox::Ok;
    }
    void information(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("information"), title, text});
    }
    void alarm(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("alarm"), title, text});
    }
    void about(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("about"), title, text});
    }
    QString openFileName(QWidget *, const QString &caption, const QString &,
                         const QString &) override
    {
        prompts.append({QStringLiteral("open"), caption, {}});
        return {};
    }
    QString saveFileName(QWidget *, const QString &caption, const QString &,
                         const QString &) override
    {
        prompts.append({QStringLiteral("save"), caption, {}});
        return {};
    }
    std::optional<int> integer(QWidget *, const QString &title, const QString &label, int, int,
                               int) override
    {
        prompts.append({QStringLiteral("integer"), title, label});
        return number;
    }
};

/// A main window whose prompts `fake` answers (owned by the window).
struct TestWindow
{
    FakePrompter *fake;
    MainWindow *window;

    explicit TestWindow(QMessageBox::StandardButton choice = QMessageBox::Discard)
        : fake(new FakePrompter)
        , window(nullptr)
    {
        fake->choice = choice;
        window = new MainWindow(nullptr, std::unique_ptr<Prompter>(fake));
        // Homed (at home already: at once): programs are refused on a machine not homed.
        window->manual()->homeAll();
    }
    ~TestWindow() { delete window; }
    TestWindow(const TestWindow &) = delete;
    TestWindow &operator=(const TestWindow &) = delete;
};

const QString kExamples = QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/");

bool waitForAnalysis(MainWindow &w, int ms = 60000)
{
    QSignalSpy spy(&w, &MainWindow::analysisShown);
    if (!w.analysis()->running() && w.analysisResult())
        return true;
    return spy.wait(ms) || spy.count() > 0;
}

void drop(MainWindow &w, const QString &path)
{
    auto *mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w, &enter);
    QDropEvent dropEvent(QPointF(10, 10), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&w, &dropEvent);
    delete mime;
}

/// The window's action with this (untranslated) text.
QAction *action(MainWindow &w, const QString &text)
{
    for (QAction *a : w.findChildren<QAction *>())
        if (a->text() == text)
            return a;
    return nullptr;
}

control::MachineState state(MainWindow &w)
{
    return w.simulation()->status().state;
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void openByDrop();
    void refuseOtherFiles();
    void largeProgramOpensReadOnly();
    void lineIndexMatchesTheParser();
    void paperProgramIsRejectedAtItsLine();
    void runTheSquareToCompletion();
    void randomRunCommandsNeverDeadlock();
    void closeMidRun();
    void placementAndRunFromLine();
    void sessionReadiness();
    void unsavedChangesPrompt();
    void editingRevalidates();
    void machineDialogRejectsBadValues();
    void machineDialogEditsTheDriveModel();
    void budgetPanelShowsEachEffect();
};

void TestMainWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_mainwindow"));
}

void TestMainWindow::openByDrop()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    drop(w, kExamples + QStringLiteral("paper-square-reachable.nc"));
    QVERIFY(waitForAnalysis(w));
    QCOMPARE(w.document()->displayName(), QStringLiteral("paper-square-reachable.nc"));
    QVERIFY(w.document()->textDocument()->toPlainText().contains(QStringLiteral("Z300")));
    QVERIFY(w.analysisResult()->report.valid());
    QTRY_VERIFY(w.programReady());
    QVERIFY(w.runControls()->cycleStart()->isEnabled());
    // And through the command-line path (openFile).
    QVERIFY(w.openFile(kExamples + QStringLiteral("arcs-helix.nc")));
    QVERIFY(waitForAnalysis(w));
    QCOMPARE(w.document()->displayName(), QStringLiteral("arcs-helix.nc"));
}

void TestMainWindow::largeProgramOpensReadOnly()
{
    // A program over ProgramDocument::kEditableBytes: a square traced many times, with one
    // error (an arc without a centre) near the end and CR LF line ends.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("big.nc"));
    QByteArray text = "G21 G90 G17 G94\r\nG0 X0 Y0 Z300\r\n";
    int lines = 2;
    while (text.size() <= ProgramDocument::kEditableBytes) {
        text += "G1 X75 Y75 F1200 (a comment to make the line longer)\r\nG1 X-75 Y75\r\n"
                "G1 X-75 Y-75\r\nG1 X75 Y-75\r\n";
        lines += 4;
    }
    text += "G2 X0 Y0\r\n"; // no IJK or R
    const int errorLine = ++lines;
    text += "M30\r\n";
    ++lines;
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QCOMPARE(f.write(text), text.size());
    }
    QVERIFY(ProgramDocument::opensReadOnly(path));

    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    drop(w, path);
    QVERIFY(w.document()->isLarge());
    QVERIFY(waitForAnalysis(w));
    // The text arrives from the reader thread (possibly after the analysis).
    QTRY_VERIFY(!w.document()->isLoading());
    LargeProgramView *view = w.largeView();
    QVERIFY(view->isVisible());
    QVERIFY(!w.editor()->isVisible());
    QCOMPARE(view->lineCount(), lines + 1); // and the empty line after the last line end
    QCOMPARE(view->text()->line(1), QStringLiteral("G0 X0 Y0 Z300"));
    QCOMPARE(view->text()->line(errorLine - 1), QStringLiteral("G2 X0 Y0"));
    QVERIFY(!w.document()->isModified());
    QCOMPARE(w.document()->utf8(), text);
    // The analysis found the error at its line; activating it in the list jumps there.
    const validate::Report &r = w.analysisResult()->report;
    QVERIFY(!r.valid());
    bool found = false;
    for (const Diagnostic &d : r.diagnostics)
        found = found || (d.severity == Severity::Error && int(d.line) == errorLine);
    QVERIFY(found);
    QVERIFY(!w.programReady());
    emit w.diagnosticsPanel()->lineActivated(errorLine, 1);
    QCOMPARE(view->currentLine(), errorLine);
    QVERIFY(view->firstVisibleLine() <= errorLine);
    // Keys move the current line; the editor cannot change the program behind the view.
    QTest::keyClick(view, Qt::Key_Up);
    QCOMPARE(view->currentLine(), errorLine - 1);
    QTest::keyClick(view, Qt::Key_Home, Qt::ControlModifier);
    QCOMPARE(view->currentLine(), 1);
    QCOMPARE(view->firstVisibleLine(), 1);
    QVERIFY(w.editor()->isReadOnly());
    // Saving it elsewhere writes the same bytes.
    const QString copy = dir.filePath(QStringLiteral("copy.nc"));
    QString error;
    QVERIFY2(w.document()->save(copy, &error), qPrintable(error));
    QFile c(copy);
    QVERIFY(c.open(QIODevice::ReadOnly));
    QCOMPARE(c.readAll(), text);
    // A small program after it goes back to the editor.
    QVERIFY(w.openFile(kExamples + QStringLiteral("paper-square-reachable.nc")));
    QVERIFY(waitForAnalysis(w));
    QVERIFY(!w.document()->isLarge());
    QVERIFY(w.editor()->isVisible());
    QTRY_VERIFY(w.programReady());
}

void TestMainWindow::lineIndexMatchesTheParser()
{
    // LF, CR LF and lone CR each end a line, as for the parser; a final line end leaves an
    // empty last line; nothing of a line is lost.
    const auto t = LineIndexedText::fromBytes(QByteArray("G0 X1\nG1 X2\r\nG1 X3\rG1 X4\n\nM2"));
    QCOMPARE(t->lineCount(), 6);
    QCOMPARE(t->line(0), QStringLiteral("G0 X1"));
    QCOMPARE(t->line(1), QStringLiteral("G1 X2"));
    QCOMPARE(t->line(2), QStringLiteral("G1 X3"));
    QCOMPARE(t->line(3), QStringLiteral("G1 X4"));
    QCOMPARE(t->line(4), QString());
    QCOMPARE(t->line(5), QStringLiteral("M2"));
    QCOMPARE(t->line(6), QString());
    QCOMPARE(t->longestLine, 5);
    QCOMPARE(LineIndexedText::fromBytes(QByteArray())->lineCount(), 1);
    QCOMPARE(LineIndexedText::fromBytes(QByteArray("M2\n"))->lineCount(), 2);
    const QByteArray utf8 = QStringLiteral("(Fräse ø6)").toUtf8();
    QCOMPARE(LineIndexedText::fromBytes(utf8)->line(0), QStringLiteral("(Fräse ø6)"));
}

void TestMainWindow::refuseOtherFiles()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("drawing.pdf"));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("%PDF-1.4");
    f.close();
    drop(w, pdf);
    QVERIFY(w.document()->filePath().isEmpty());
    QCOMPARE(tw.fake->count(QStringLiteral("Open")), 1); // told why, not opened
    QVERIFY(!MainWindow::isProgramFile(pdf));
    QVERIFY(MainWindow::isProgramFile(QStringLiteral("a.NGC")));
}

void TestMainWindow::paperProgramIsRejectedAtItsLine()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    QVERIFY(w.openFile(kExamples + QStringLiteral("paper-square.nc")));
    QVERIFY(waitForAnalysis(w));
    const validate::Report &r = w.analysisResult()->report;
    QVERIFY(!r.valid());
    // The panel lists the stroke error at the Z200 line.
    DiagnosticsModel *model = w.diagnosticsPanel()->model();
    int row = -1;
    for (int i = 0; i < model->rowCount(); ++i)
        if (model->diagnostic(i).code == "stroke.max") {
            row = i;
            break;
        }
    QVERIFY(row >= 0);
    const int line = int(model->diagnostic(row).line);
    QCOMPARE(w.document()->textDocument()->findBlockByNumber(line - 1).text(),
             QStringLiteral("G00 X0 Y0 Z200"));
    // Start is disabled, with the reason.
    QVERIFY(!w.runControls()->cycleStart()->isEnabled());
    QVERIFY2(w.notReadyReason().contains(QStringLiteral("line %1").arg(line)),
             qPrintable(w.notReadyReason()));
    QVERIFY(w.runControls()->cycleStart()->toolTip().contains(QStringLiteral("disabled")));
    // Double-click (activate) jumps to the line.
    QTableView *view = w.diagnosticsPanel()->view();
    const QModelIndex proxyIndex = w.diagnosticsPanel()->filter()->mapFromSource(
        model->index(row, DiagnosticsModel::MessageColumn));
    emit view->doubleClicked(proxyIndex);
    QCOMPARE(w.editor()->currentLine(), line);
    // Filtering by severity hides errors.
    w.diagnosticsPanel()->filter()->setSeverityVisible(Severity::Error, false);
    QCOMPARE(w.diagnosticsPanel()->filter()->rowCount(),
             model->count(Severity::Warning) + model->count(Severity::Note));
}

void TestMainWindow::runTheSquareToCompletion()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    QVERIFY(w.openFile(kExamples + QStringLiteral("paper-square-reachable.nc")));
    QVERIFY(waitForAnalysis(w));
    QTRY_VERIFY(w.programReady());
    w.runControls()->setSpeed(0.0); // as fast as possible
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(state(w) == control::MachineState::Finished, 120000);
    QTRY_VERIFY(w.simulation()->status().metrics.samples > 0);
    const control::Metrics gui = w.simulation()->status().metrics;

    // The same program through the batch path of `hexamill simulate`.
    const validate::Validation validation = validate::validateFile(
        (kExamples + QStringLiteral("paper-square-reachable.nc")).toStdString(), defaultMachine(),
        validate::parseOptionsFor(defaultMachine()));
    control::SimulationOptions so;
    so.holdAtProgramStops = false;
    control::MachineSimulation batch(defaultMachine(), validation.trajectory, so);
    batch.runToEnd();
    const control::Metrics ref = batch.metrics();
    QCOMPARE(gui.samples, ref.samples);
    QCOMPARE(gui.overall.maxAbsErrorMm, ref.overall.maxAbsErrorMm);
    QCOMPARE(gui.maxTipErrorMm, ref.maxTipErrorMm);
    QCOMPARE(gui.cycleTimeS, ref.cycleTimeS);
    // The charts hold every sample of the run.
    QTRY_COMPARE(w.charts()->sampleCount(), std::size_t(batch.stepCount()));
    // Finished: Cycle Start would run it again (as LinuxCNC); Reset rewinds.
    QVERIFY(w.runControls()->cycleStart()->isEnabled());
    w.runControls()->reset()->trigger();
    QTRY_COMPARE(state(w), control::MachineState::Idle);
    QTRY_VERIFY(w.runControls()->cycleStart()->isEnabled());
}

void TestMainWindow::randomRunCommandsNeverDeadlock()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    QVERIFY(w.openFile(kExamples + QStringLiteral("five-axis-tilt.nc")));
    QVERIFY(waitForAnalysis(w));
    QTRY_VERIFY(w.programReady());
    RunControls *rc = w.runControls();
    std::mt19937 rng(7);
    QAction *actions[] = {rc->cycleStart(), rc->feedHold(), rc->resume(),     rc->step(),
                          rc->stop(),       rc->reset(),    rc->singleBlock()};
    for (int i = 0; i < 400; ++i) {
        QAction *a = actions[rng() % std::size(actions)];
        if (a->isEnabled())
            a->trigger();
        if (rng() % 5 == 0)
            rc->setFeedOverride(double(rng() % 201) / 100.0);
        if (rng() % 7 == 0)
            rc->setSpeed(rng() % 2 ? 0.0 : 10.0);
        QTest::qWait(int(rng() % 3)); // random pacing is part of the sequence under test
    }
    // It always comes back to a sane end: stop, then reset to idle.
    if (rc->singleBlock()->isChecked())
        rc->singleBlock()->trigger();
    if (rc->stop()->isEnabled())
        rc->stop()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(state(w) == control::MachineState::Finished
                                 || state(w) == control::MachineState::Idle
                                 || state(w) == control::MachineState::Alarm,
                             30000);
    rc->reset()->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(state(w), control::MachineState::Idle, 30000);
}

void TestMainWindow::closeMidRun()
{
    auto *fake = new FakePrompter;
    auto *w = new MainWindow(nullptr, std::unique_ptr<Prompter>(fake));
    w->manual()->homeAll();
    QVERIFY(w->openFile(kExamples + QStringLiteral("paper-square-reachable.nc")));
    QVERIFY(waitForAnalysis(*w));
    QTRY_VERIFY(w->programReady());
    w->runControls()->setSpeed(1.0);
    w->runControls()->cycleStart()->trigger();
    QTRY_COMPARE(state(*w), control::MachineState::Running);
    QVERIFY(w->close()); // asks "stop and quit?": the test answers yes
    QCOMPARE(fake->count(QStringLiteral("Quit")), 1);
    delete w; // joins the worker thread mid-run
}

void TestMainWindow::placementAndRunFromLine()
{
    // The controllers off the GUI thread give what the core functions give.
    const QString path = kExamples + QStringLiteral("paper-square-reachable.nc");
    const QByteArray text = QByteArray::fromStdString(test::readFile(path.toStdString()));
    PlacementController placement;
    std::shared_ptr<const PlacementProposal> proposed;
    connect(&placement, &PlacementController::finished, this,
            [&](const std::shared_ptr<const PlacementProposal> &p) { proposed = p; });
    AnalysisInput check;
    check.machine = defaultMachine();
    placement.start(text, check);
    QTRY_VERIFY_WITH_TIMEOUT(proposed != nullptr, 60000);
    QVERIFY(!placement.running());
    const validate::Placement *placed = &proposed->placement;
    const auto direct
        = PlacementController::run(text, defaultMachine(), {}, [](double) { return true; });
    QCOMPARE(placed->found, direct->found);
    QVERIFY(placed->offset == direct->offset);
    QCOMPARE(placed->marginMm, direct->marginMm);
    // And validated there as the analysis validates it with that G54.
    check.text = text;
    check.workOffsets[0] = direct->offset;
    const auto analysed = AnalysisController::run(check, [](double) { return true; });
    QVERIFY(proposed->checked);
    QCOMPARE(proposed->valid, analysed->report.valid());
    QCOMPARE(proposed->strokeMarginMm, analysed->report.summary.worstStrokeMarginMm);
    QCOMPARE(proposed->strokeLine, analysed->report.summary.worstStrokeLine);
    // A cancelled parse gives nothing.
    QVERIFY(!PlacementController::run(text, defaultMachine(), {}, [](double) { return false; }));

    // Through the window: the search, the question (answered yes), the offset used.
    TestWindow tw;
    MainWindow &w = *tw.window;
    // The offset is kept in the settings: the other tests run without one, even if this fails.
    const auto noOffset = qScopeGuard([&w] { w.setWorkOffset({}); });
    QVERIFY(w.openFile(path));
    QVERIFY(waitForAnalysis(w));
    QTRY_VERIFY(w.programReady());
    QAction *place = action(w, QStringLiteral("&Place on the Machine…"));
    QVERIFY(place);
    QSignalSpy shown(&w, &MainWindow::analysisShown);
    place->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(tw.fake->count(QStringLiteral("Place program")), 1, 60000);
    QCOMPARE(tw.fake->prompts.back().kind, QStringLiteral("question"));
    QVERIFY(w.workOffset() == direct->offset);
    // validated again with the offset (it may have been shown already: wait() would miss it)
    QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, 60000);

    // Run from line 5 (the second side of the square): resumed in the background, then run.
    QTRY_VERIFY(w.programReady());
    w.runControls()->setSpeed(0.0);
    tw.fake->number = 5;
    QAction *fromLine = action(w, QStringLiteral("Run from &Line…"));
    QVERIFY(fromLine);
    fromLine->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(state(w) == control::MachineState::Running
                                 || state(w) == control::MachineState::Finished,
                             60000);
    QTRY_VERIFY_WITH_TIMEOUT(state(w) == control::MachineState::Finished, 120000);
    QCOMPARE(tw.fake->count(QStringLiteral("Run from line")), 1); // the number prompt only

    // Synchronously: the resumed program is runnable; a line past the end is not resumed.
    const auto program = w.analysisResult()->report.program;
    const auto resumed
        = RunFromLineController::run(*program, 5, w.machine(), [](double) { return true; });
    QVERIFY(resumed->runnable());
    QVERIFY(resumed->trajectory);
    const auto past
        = RunFromLineController::run(*program, 1000, w.machine(), [](double) { return true; });
    QVERIFY(!past->runnable());
}

void TestMainWindow::sessionReadiness()
{
    using Readiness = ProgramSession::Readiness;
    ProgramSession s;
    QCOMPARE(s.readiness(false), Readiness::NoProgram);
    QCOMPARE(s.readiness(true), Readiness::Validating);
    // A result with an error.
    auto invalid = std::make_shared<AnalysisResult>();
    Diagnostic error;
    error.severity = Severity::Error;
    error.line = 7;
    invalid->report.diagnostics = {error};
    s.textChanged();
    s.analysisRequested();
    s.setResult(invalid);
    QCOMPARE(s.readiness(false), Readiness::Invalid);
    QVERIFY(s.firstError() && s.firstError()->line == 7);
    QCOMPARE(s.readiness(true), Readiness::Validating);
    // A valid one, loaded: ready until the next edit.
    auto valid = std::make_shared<AnalysisResult>();
    valid->report.summary.valid = true;
    s.analysisRequested();
    s.setResult(valid);
    QCOMPARE(s.readiness(false), Readiness::NotLoaded);
    s.setRunLoaded(true);
    QCOMPARE(s.readiness(false), Readiness::Ready);
    QVERIFY(!s.firstError());
    QVERIFY(!s.trajectory());
    s.textChanged();
    QCOMPARE(s.readiness(false), Readiness::Edited);
}

void TestMainWindow::unsavedChangesPrompt()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edit.nc"));
    QVERIFY(QFile::copy(kExamples + QStringLiteral("paper-square-reachable.nc"), path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    TestWindow tw(QMessageBox::Cancel);
    MainWindow &w = *tw.window;
    QVERIFY(w.openFile(path));
    QVERIFY(waitForAnalysis(w));
    w.editor()->moveCursor(QTextCursor::End);
    w.editor()->insertPlainText(QStringLiteral("\n(an edit)"));
    QVERIFY(w.document()->isModified());
    const QString unsaved = QStringLiteral("Unsaved changes");
    const int before = tw.fake->count(unsaved);
    // Cancel keeps the edit: another program is not opened, the window does not close.
    QVERIFY(!w.openFile(kExamples + QStringLiteral("arcs-helix.nc")));
    QCOMPARE(tw.fake->count(unsaved), before + 1);
    QVERIFY(w.document()->textDocument()->toPlainText().contains(QStringLiteral("(an edit)")));
    QVERIFY(!w.close());
    QCOMPARE(tw.fake->count(unsaved), before + 2);
    // Save writes atomically and clears the flag.
    tw.fake->choice = QMessageBox::Save;
    QVERIFY(w.openFile(kExamples + QStringLiteral("arcs-helix.nc")));
    QVERIFY(test::readFile(path.toStdString()).find("(an edit)") != std::string::npos);
}

void TestMainWindow::editingRevalidates()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    QVERIFY(w.openFile(kExamples + QStringLiteral("paper-square-reachable.nc")));
    QVERIFY(waitForAnalysis(w));
    QTRY_VERIFY(w.programReady());
    // Edit the Z300 line to Z200: out of reach. Start is disabled at once (stale), and the
    // re-validation after the pause finds the error.
    QTextDocument *doc = w.document()->textDocument();
    const QString text = doc->toPlainText().replace(QStringLiteral("Z300"), QStringLiteral("Z200"));
    QTextCursor c(doc);
    c.select(QTextCursor::Document);
    c.insertText(text);
    QVERIFY(!w.programReady());
    QVERIFY(!w.runControls()->cycleStart()->isEnabled());
    QSignalSpy spy(&w, &MainWindow::analysisShown);
    QVERIFY(spy.wait(30000));
    QVERIFY(!w.analysisResult()->report.valid());
    QVERIFY(!w.runControls()->cycleStart()->isEnabled());
    // Undo brings it back.
    w.editor()->undo();
    QVERIFY(spy.wait(30000));
    QTRY_VERIFY(w.programReady());
}

void TestMainWindow::machineDialogRejectsBadValues()
{
    MachineDialog d(defaultMachine());
    MachineModel m;
    QVERIFY(d.check(&m).empty());
    // A stroke whose minimum is above its maximum is refused...
    d.field(QStringLiteral("actuators.strokeMinMm"))->setValue(800.0);
    std::vector<Diagnostic> problems = d.check(nullptr);
    QVERIFY(!problems.empty());
    // ...so is a home pose out of reach,
    d.field(QStringLiteral("actuators.strokeMinMm"))->setValue(490.0);
    QVERIFY(d.check(nullptr).empty());
    d.field(QStringLiteral("home.z"))->setValue(100.0);
    QVERIFY(!d.check(nullptr).empty());
    // ...and two joints in one place.
    d.field(QStringLiteral("home.z"))->setValue(500.0);
    d.field(QStringLiteral("base.angle2"))->setValue(80.0);
    problems = d.check(nullptr);
    QVERIFY(!problems.empty());
    QVERIFY(problems.front().message.find("same place") != std::string::npos);
    d.field(QStringLiteral("base.angle2"))->setValue(100.0);
    QVERIFY(d.check(&m).empty());
    QCOMPARE(machineToJson(m), machineToJson(defaultMachine()));
}

void TestMainWindow::machineDialogEditsTheDriveModel()
{
    MachineDialog d(defaultMachine());
    d.field(QStringLiteral("drive.backlashMm"))->setValue(0.05);
    d.field(QStringLiteral("load.massKg"))->setValue(6.0);
    d.field(QStringLiteral("load.centreOfMass.z"))->setValue(-60.0);
    d.field(QStringLiteral("sensor.rateFilterHz"))->setValue(30.0);
    MachineModel m;
    QVERIFY(d.check(&m).empty());
    QCOMPARE(m.drive.backlashMm, 0.05);
    QCOMPARE(m.load.massKg, 6.0);
    QCOMPARE(m.load.centreOfMassMm.z(), -60.0);
    QCOMPARE(m.sensor.rateFilterHz, 30.0);
    // Noise in ADC steps without an ADC is refused, with the loader's words.
    d.field(QStringLiteral("sensor.noiseLsb"))->setValue(0.5);
    const std::vector<Diagnostic> problems = d.check(nullptr);
    QVERIFY(!problems.empty());
    QVERIFY(problems.front().message.find("sensor.noiseLsb needs sensor.adcBits")
            != std::string::npos);
}

void TestMainWindow::budgetPanelShowsEachEffect()
{
    TestWindow tw;
    MainWindow &w = *tw.window;
    QVERIFY(w.openFile(kExamples + QStringLiteral("paper-square-reachable.nc")));
    QVERIFY(waitForAnalysis(w));
    BudgetPanel *panel = w.budget();
    panel->findChild<QCheckBox *>()->setChecked(true); // the realistic profile
    QSignalSpy done(w.budgetRunner(), &BudgetController::finished);
    panel->findChild<QPushButton *>()->click();
    QVERIFY(done.wait(120000));
    // Ideal, all, and every effect of the realistic profile; the chart has the two series.
    QTableWidget *t = panel->table();
    QVERIFY(t->rowCount() >= 8);
    QCOMPARE(t->item(0, 0)->text(), QStringLiteral("none (ideal)"));
    QCOMPARE(t->item(1, 0)->text(), QStringLiteral("all"));
    QVERIFY(t->item(1, 1)->text().toDouble() > 0.05);
    QVERIFY(t->item(1, 4)->text().toInt() > 0);
    QCOMPARE(panel->chart()->plottableCount(), 2);
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
