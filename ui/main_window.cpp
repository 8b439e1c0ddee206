#include "ui/main_window.h"

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/machine_check.h"
#include "hexamill/motion/segment.h"
#include "hexamill/validate/placement.h"
#include "hexamill/version.h"
#include "ui/analysis.h"
#include "ui/application.h"
#include "ui/budget/budget_controller.h"
#include "ui/budget/budget_panel.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/large_program_view.h"
#include "ui/editor/program_editor.h"
#include "ui/editor/source_viewer.h"
#include "ui/format.h"
#include "ui/large_file_reader.h"
#include "ui/linuxcnc_backend.h"
#include "ui/machine_readout.h"
#include "ui/manual_control.h"
#include "ui/password_store.h"
#include "ui/placement_controller.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/run_from_line_controller.h"
#include "ui/run_panel.h"
#include "ui/screen_fit.h"
#include "ui/settings/machine_dialog.h"
#include "ui/settings/preferences_dialog.h"
#include "ui/settings/tool_table.h"
#include "ui/settings/work_offsets_dialog.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"
#include "ui/view3d/machine_view3d.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTextDocument>
#include <QToolButton>

#include <algorithm>
#include <cmath>
#include <utility>

namespace hexamill::ui {

MainWindow::ExecutingLocation MainWindow::executingLocation(const gcode::Program &program,
                                                            std::uint32_t command,
                                                            std::uint32_t line)
{
    ExecutingLocation at;
    at.line = line;
    if (command >= program.commands.size())
        return at;
    const gcode::SourceRun run = program.runOf(command);
    if (run.file == 0 || run.file >= program.files.size())
        return at; // (a subroutine of the program's own file: its own line is in the editor)
    at.file = QString::fromStdString(program.files[run.file]);
    at.fileLine = line;
    at.line = run.callLine;
    return at;
}

std::vector<Diagnostic> MainWindow::ownDiagnostics(const validate::Report &report)
{
    if (!report.program)
        return report.diagnostics;
    const std::string &own = report.program->fileName;
    std::vector<Diagnostic> out;
    out.reserve(report.diagnostics.size());
    for (const Diagnostic &d : report.diagnostics)
        if (d.file.empty() || d.file == own)
            out.push_back(d);
    return out;
}

QString MainWindow::lineLabelText() const
{
    if (m_shownFile.isEmpty())
        return tr("Line %1", "status bar: the program line executing").arg(m_shownLine);
    return tr("Line %1 (%2:%3)",
              "status bar: the program line executing, a call; then the subroutine file and "
              "its line executing")
        .arg(m_shownLine)
        .arg(QFileInfo(m_shownFile).fileName())
        .arg(m_shownFileLine);
}

bool MainWindow::showSourceLine(const QString &file, int line, int column)
{
    if (!m_viewer) {
        m_viewer = new SourceViewer(this);
        connect(m_viewer, &SourceViewer::openRequested, this, [this](const QString &path) {
            // openFile() asks about unsaved changes of the program first.
            if (openFile(path))
                m_viewer->hide();
        });
    }
    const auto &result = m_session->result();
    QString error;
    if (!m_viewer->showFile(file, line, column,
                            result ? result->report.diagnostics : std::vector<Diagnostic>{},
                            &error)) {
        m_prompter->warning(
            this, tr("Subroutine file"),
            QStringLiteral("%1:%2\n\n%3").arg(QDir::toNativeSeparators(file)).arg(line).arg(error));
        return false;
    }
    m_viewer->show();
    m_viewer->raise();
    statusBar()->showMessage(
        tr("%1:%2 (a subroutine file, shown read-only)").arg(QFileInfo(file).fileName()).arg(line),
        6000);
    return true;
}

bool MainWindow::isProgramFile(const QString &path)
{
    static const QStringList suffixes
        = {QStringLiteral("nc"), QStringLiteral("ngc"), QStringLiteral("gcode"),
           QStringLiteral("tap"), QStringLiteral("cnc")};
    return suffixes.contains(QFileInfo(path).suffix().toLower());
}

MainWindow::MainWindow(QWidget *parent, std::unique_ptr<Prompter> prompter)
    : QMainWindow(parent)
    , m_prompter(prompter ? std::move(prompter) : std::make_unique<DialogPrompter>())
{
    hexamillInitUiResources();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/hexamill.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_session = new ProgramSession(this);
    m_document = new ProgramDocument(this);
    m_sim = new SimulationController(this);
    m_manual = new ManualControl(m_session, m_sim, this);
    m_simBackend = new SimulationBackend(m_sim, m_manual, m_session, this);
    m_lcnc = new LinuxcncBackend(this);
    m_passwords = new PasswordStore(this);
    m_analysis = new AnalysisController(this);
    m_reader = new LargeFileReader(this);
    m_placement = new PlacementController(this);
    m_budgetRunner = new BudgetController(this);
    m_fromLine = new RunFromLineController(this);
    m_revalidate.setSingleShot(true);
    m_revalidate.setInterval(700);
    connect(&m_revalidate, &QTimer::timeout, this, &MainWindow::startAnalysis);

    createPanels();
    createSessionParts();
    createManualPanels();
    createActions();
    m_readout = new MachineReadout(m_dro, m_view, m_charts, this);
    m_runPanel = new RunPanel(m_run, this);
    RunPanel::placeAbove(findChild<QDockWidget *>(QStringLiteral("DroDock")), m_runPanel);
    new RunKeyFilter(m_run, this);
    connectManual();
    connectWorkers();

    restoreSettings();
    m_editor->attachDocument(m_document->textDocument());
    const MachineModel &machine = m_session->machine();
    m_dro->setMachine(machine);
    m_view->setMachine(machine);
    showRestFrame();
    m_readout->showAtRest(machine, m_manual->pose());
    updateTitle();
    updateRunState();
}

MainWindow::~MainWindow()
{
    m_revalidate.stop();
    m_analysis->cancel();
    m_analysis->waitForFinished();
    m_placement->cancel();
    m_budgetRunner->cancel();
    m_fromLine->cancel();
    m_reader->cancel(); // a file still being read is dropped (and waited for by the reader)
}

void MainWindow::connectWorkers()
{
    connect(m_document, &ProgramDocument::changed, this, [this](ProgramDocument::Change c) {
        if (c == ProgramDocument::Change::Text)
            onTextChanged();
        updateTitle();
    });
    connect(m_analysis, &AnalysisController::progress, this,
            [this](double f) { m_progress->setValue(int(f * 100)); });
    connect(m_analysis, &AnalysisController::finished, this, &MainWindow::onAnalysisFinished);
    connect(m_analysis, &AnalysisController::cancelled, this, [this] {
        m_progress->hide();
        m_cancel->hide();
        updateRunState();
    });
    connect(m_reader, &LargeFileReader::finished, this, &MainWindow::onLargeRead);
    connect(m_placement, &PlacementController::finished, this, &MainWindow::onPlacementFinished);
    connectBudget();
    connect(m_fromLine, &RunFromLineController::finished, this, &MainWindow::onRunFromLineFinished);
    connect(m_sim, &SimulationController::samplesReady, this, &MainWindow::onSamples);
    connect(m_sim, &SimulationController::statusChanged, this, &MainWindow::onStatus);
    connect(m_sim, &SimulationController::runReset, this, [this] {
        // Every display shows where the machine stands: it keeps its position (it does not
        // jump to the program's start or home). While LinuxCNC is connected they show it (a
        // program validated again after its run is loaded here too: the charts of that run
        // stay).
        showRestFrame();
        if (!linuxcncConnected())
            m_readout->showAtRest(m_session->machine(), m_manual->pose());
        setExecutingLine(0);
        m_shownLine = 0;
        m_shownFile.clear();
        m_shownFileLine = 0;
        m_lineShown = false;
        m_lineLabel->clear();
        if (m_viewer)
            m_viewer->editor()->setExecutingLine(0);
        m_alarmShown = false;
    });
}

const MachineModel &MainWindow::machine() const
{
    return m_session->machine();
}

std::shared_ptr<const AnalysisResult> MainWindow::analysisResult() const
{
    return m_session->result();
}

gcode::Position MainWindow::workOffset() const
{
    return m_session->workOffset();
}

void MainWindow::addTranslated(std::function<void()> setTexts)
{
    setTexts();
    m_translators.push_back(std::move(setTexts));
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    // QStatusBar hides its normal widgets for a temporary message only if they are visible: a
    // message shown before the window was (a program from the command line validated at start)
    // was drawn over the state and time. Hidden as QStatusBar does it, so that the end of the
    // message (its timer) shows them again.
    if (statusBar()->currentMessage().isEmpty())
        return;
    for (QLabel *label : {m_stateLabel, m_lineLabel, m_timeLabel, m_validLabel}) {
        label->hide();
        label->setAttribute(Qt::WA_WState_ExplicitShowHide, false);
    }
}

void MainWindow::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslate()
{
    // The panels (editor, diagnostics, read-out, charts) retranslate themselves on the same
    // event, after this.
    for (const auto &setTexts : m_translators)
        setTexts();
    m_run->retranslate();
    rebuildRecentMenu();
    updateTitle();
    if (m_statusShown && !linuxcncConnected())
        updateStatusLabels(m_sim->status());
    if (m_lineShown)
        m_lineLabel->setText(lineLabelText());
    if (m_analysis->running())
        m_diagnostics->setBusy(tr("Validating %1…").arg(m_document->displayName()));
    updateRunState();
}

void MainWindow::restoreSettings()
{
    QSettings s;
    const QRect available = screen()->availableGeometry();
    // A layout saved on a larger screen is not restored: its docks would not fit this one.
    const bool fits
        = screen_fit::savedLayoutFits(s.value(QStringLiteral("window/screen")).toSize(), available);
    const bool geometry
        = fits && restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    const bool state = fits && restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    screen_fit::fitFirstStart(this, available, !geometry, !state);
    m_session->restore();
    if (m_strictAction)
        m_strictAction->setChecked(m_session->strict());
    m_dro->setInches(PreferencesDialog::inches());
    m_sim->setBatchRate(PreferencesDialog::chartRateHz());
    rebuildRecentMenu();
}

void MainWindow::saveSettings()
{
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    const MachineView3D::Camera c = m_view->camera();
    s.setValue(QStringLiteral("view/camera"),
               QVariantList{c.azimuthDeg, c.elevationDeg, c.target.x(), c.target.y(), c.target.z(),
                            c.distanceMm});
    s.setValue(QStringLiteral("view/cameraProgram"), m_document->filePath());
    // The screen the layout was made for (restoreSettings: not restored on a smaller one).
    s.setValue(QStringLiteral("window/screen"), screen()->availableGeometry().size());
    s.setValue(QStringLiteral("machine/file"), m_session->machineFile());
}

// ---- Analysis ---------------------------------------------------------------------------

void MainWindow::onTextChanged()
{
    if (m_loading)
        return;
    m_session->textChanged();
    m_revalidate.start();
    updateRunState();
}

AnalysisInput MainWindow::analysisInput() const
{
    AnalysisInput in;
    in.fileName
        = m_document->filePath().isEmpty() ? m_document->displayName() : m_document->filePath();
    in.subroutinePath = PreferencesDialog::subroutinePath();
    m_session->fillInput(in);
    in.start = validationStart(); // validated from where the machine stands
    return in;
}

void MainWindow::startAnalysis()
{
    m_revalidate.stop();
    if (m_document->textDocument()->isEmpty() && m_document->filePath().isEmpty()) {
        m_diagnostics->clear();
        return;
    }
    AnalysisInput in = analysisInput();
    m_validatedFrom = in.start;
    // Straight from disk (memory-mapped, no copy) while the editor holds the file unchanged.
    if (!m_document->isModified() && !m_document->filePath().isEmpty())
        in.filePath = m_document->filePath();
    else
        in.text = m_document->utf8();
    m_session->analysisRequested();
    m_analysis->analyse(in);
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_diagnostics->setBusy(tr("Validating %1…").arg(m_document->displayName()));
    updateRunState();
}

void MainWindow::onAnalysisFinished(const std::shared_ptr<const AnalysisResult> &result)
{
    m_progress->hide();
    m_cancel->hide();
    m_session->setResult(result);
    const validate::Report &r = result->report;
    const std::shared_ptr<const motion::Trajectory> trajectory = m_session->trajectory();
    m_diagnostics->setReport(r, result->workOffset, result->coordSystem, result->g92);
    if (m_document->isLarge())
        m_largeView->setDiagnostics(ownDiagnostics(r)); // (again when the text arrives)
    else
        m_editor->setDiagnostics(ownDiagnostics(r));
    m_view->setTrajectory(trajectory, r.pieceStrokeMargin);
    // The result's grid itself (~1.6 M points), not a copy: it is meshed in the background.
    m_view->setWorkspace(std::shared_ptr<const validate::Workspace>(result, &result->workspace));
    showStock(*result);
    if (m_fitPathOnLoad && trajectory) {
        // A newly opened program is shown framed (large paths are built in the background);
        // later re-validations after edits keep the operator's camera.
        m_fitPathOnLoad = false;
        if (const QList<double> c = std::exchange(m_startCamera, {}); c.size() == 6)
            m_view->setCamera(float(c[0]), float(c[1]),
                              QVector3D(float(c[2]), float(c[3]), float(c[4])),
                              float(c[5])); // the view the operator left at the last close
        else if (m_view->isPathReady())
            m_view->showProgram();
        else
            connect(m_view, &MachineView3D::pathReady, m_view, &MachineView3D::showProgram,
                    Qt::SingleShotConnection);
    }
    statusBar()->showMessage(tr("Validated in %1 s").arg(result->seconds, 0, 'f', 2), 4000);
    loadSimulation();
    updateRunState();
    if (std::exchange(m_startWhenAnalysed, false) && programReady() && resultStartsHere())
        cycleStart();
    emit analysisShown();
}

void MainWindow::loadSimulation()
{
    if (machineBusy()) {
        // The running program keeps running; this one loads after it.
        m_session->setLoadPending(true);
        return;
    }
    m_session->setLoadPending(false);
    m_session->setRunLoaded(false);
    const auto &result = m_session->result();
    const auto trajectory = m_session->trajectory();
    if (result && result->report.valid() && trajectory) {
        control::SimulationOptions so;
        m_session->setRunLoaded(m_sim->load(m_session->machine(), trajectory, so));
        m_sim->setFeedOverride(m_run->feedOverride());
        m_sim->setSpeed(m_run->speed());
        m_sim->setSingleBlock(m_run->singleBlock()->isChecked());
    } else {
        m_sim->unload();
    }
}

bool MainWindow::machineBusy() const
{
    // (Also between the simulation's end of a manual move and ManualControl seeing it: a load
    // then would start a new generation and the move would never be seen to end.)
    return m_sim->busy() || m_manual->running() != ManualControl::Kind::None;
}

bool MainWindow::programReady() const
{
    return m_session->readiness(m_analysis->running()) == ProgramSession::Readiness::Ready;
}

QString MainWindow::notReadyReason() const
{
    using Readiness = ProgramSession::Readiness;
    switch (m_session->readiness(m_analysis->running())) {
    case Readiness::Ready:
        return {};
    case Readiness::NoProgram:
        return tr("no program is loaded");
    case Readiness::Validating:
        return tr("the program is being validated");
    case Readiness::Edited:
        return tr("the program was edited; it is validated again after a pause");
    case Readiness::Invalid:
        if (const Diagnostic *d = m_session->firstError()) {
            const auto &r = m_session->result()->report;
            if (r.program && !d->file.empty() && d->file != r.program->fileName)
                return tr("the program is not valid on this machine (%1:%2: %3)",
                          "%1 = a subroutine file, %2 its line")
                    .arg(QFileInfo(QString::fromStdString(d->file)).fileName())
                    .arg(d->line)
                    .arg(QString::fromStdString(d->message));
            return tr("the program is not valid on this machine (line %1: %2)")
                .arg(d->line)
                .arg(QString::fromStdString(d->message));
        }
        return tr("the program is not valid on this machine");
    case Readiness::NotLoaded:
        return tr("the simulation is still running the previous program");
    }
    return {};
}

void MainWindow::updateRunState()
{
    const bool lcnc = linuxcncConnected();
    const bool ready = programReady();
    const control::RunnerStatus st = lcnc ? m_lcnc->runnerStatus(ready) : m_sim->status();
    // A valid program on a machine not homed: Cycle Start disabled, and the tip says why.
    const bool homed = lcnc ? m_lcnc->link() == LinuxcncBackend::Link::Ready : m_manual->homed();
    QString reason = notReadyReason();
    if (ready && !homed)
        reason = !lcnc ? tr("the machine is not homed: press Home all first")
                 : m_lcnc->link() == LinuxcncBackend::Link::Refused
                     ? tr("LinuxCNC's configuration does not match the machine file")
                     : tr("LinuxCNC is not homed: press Home all first");
    m_run->update(st, ready && homed, reason);
    if (lcnc) {
        // Single block and Step are the simulation's; LinuxCNC runs the program whole.
        m_run->step()->setEnabled(false);
        m_run->singleBlock()->setEnabled(false);
    }
    const bool busy = st.loaded
                      && (st.state == control::MachineState::Running
                          || st.state == control::MachineState::Stepping
                          || st.state == control::MachineState::Holding
                          || st.state == control::MachineState::Held
                          || st.state == control::MachineState::Stopping);
    m_editor->setReadOnly(busy || m_document->isLarge());
    if (const auto &result = m_session->result()) {
        const validate::Summary &s = result->report.summary;
        m_validLabel->setText(
            s.valid ? tr("<span style='color:#2a8a3a'>valid</span> · cycle %1")
                          .arg(formatDuration(s.cycleTimeS))
                    : tr("<span style='color:#c03030'>%n error(s)</span>", nullptr, int(s.errors)));
        m_validLabel->setToolTip(DiagnosticsPanel::summaryHtml(result->report));
    } else {
        m_validLabel->clear();
    }
    if (!ready && !busy)
        m_stateLabel->setToolTip(m_run->disabledReason());
    showWorkOffset();
}

void MainWindow::showWorkOffset()
{
    // The offset of the coordinate system the program runs in (G54 until it is analysed).
    const auto &result = m_session->result();
    const int system = result ? result->coordSystem : 0;
    gcode::Position offset = m_session->workOffsets()[std::size_t(system)];
    for (std::size_t k = 0; k < 6; ++k)
        offset[k] += m_session->g92()[k];
    const bool g92 = std::any_of(m_session->g92().begin(), m_session->g92().end(),
                                 [](double v) { return v != 0.0; });
    const QString text = workOffsetText(offset, system, g92);
    const bool none
        = std::all_of(offset.begin(), offset.end(), [](double v) { return std::abs(v) < 0.0005; });
    m_offsetLabel->setText(
        none ? text : QStringLiteral("<b style='color:#b06000'>%1</b>").arg(text.toHtmlEscaped()));
    m_offsetLabel->setToolTip(
        tr("The work offset the program is validated and run with (Machine ▸ Work Offsets…)"));
}

void MainWindow::setWorkOffset(const gcode::Position &offset)
{
    std::array<gcode::Position, 9> table = m_session->workOffsets();
    table[0] = offset;
    setWorkOffsets(table, m_session->g92());
}

bool MainWindow::setMachine(const MachineModel &machine, const QString &file)
{
    if (machineBusy()) {
        m_prompter->information(this, tr("Machine"),
                                tr("The machine cannot change while a program runs."));
        rebuildRecentMenu();
        return false;
    }
    m_session->setMachine(machine, file);
    m_manual->machineChanged();
    m_dro->setMachine(machine);
    m_view->setMachine(machine);
    m_sim->unload(); // (all displays to the new machine's home, through runReset)
    rebuildRecentMenu();
    // A connected LinuxCNC is checked against the new machine file.
    m_lcnc->checkAgain(machine, linuxcncMachineName());
    startAnalysis();
    return true;
}

// ---- Running ----------------------------------------------------------------------------

void MainWindow::cycleStart()
{
    if (linuxcncConnected()) {
        cycleStartOnLinuxcnc();
        return;
    }
    const control::RunnerStatus st = m_sim->status();
    if (st.state == control::MachineState::Held) {
        m_sim->resume();
        return;
    }
    if (!programReady()) {
        statusBar()->showMessage(tr("Cycle Start is disabled: %1").arg(notReadyReason()), 6000);
        return;
    }
    if (refuseUnhomed())
        return;
    // After M30 or Stop, Cycle Start runs the program again from its start (as LinuxCNC):
    // the rewind Reset did before, in the same queue, so it happens first.
    if (st.state == control::MachineState::Finished)
        m_sim->reset();
    if (!resultStartsHere()) {
        // The machine moved since the program was validated: validated again from here first.
        m_startWhenAnalysed = true;
        startAnalysis();
        return;
    }
    m_charts->clear();
    m_simBackend->cycleStart();
}

void MainWindow::onSamples(const std::vector<control::ControlSample> &samples)
{
    m_charts->appendSamples(samples);
    const control::ControlSample &last = samples.back();
    const auto &running = m_sim->trajectory();
    m_readout->showSample(last, running ? &running->program() : nullptr);
    m_manual->observe(last);
    showLiveValues(samples);
    if (m_manual->running() != ManualControl::Kind::None)
        return; // an MDI command or a jog: not a line of the program
    // A command from a subroutine file shows as its call line in the program's editor.
    ExecutingLocation at;
    at.line = last.line;
    if (const auto &trajectory = m_sim->trajectory())
        at = executingLocation(trajectory->program(), last.command, last.line);
    setExecutingLine(int(at.line));
    if (!at.file.isEmpty())
        m_dro->setLine(at.line, at.file, at.fileLine);
    // The subroutine file on show in the viewer marks its own line while it runs.
    if (m_viewer && m_viewer->isVisible())
        m_viewer->editor()->setExecutingLine(
            !at.file.isEmpty() && at.file == m_viewer->filePath() ? int(at.fileLine) : 0);
    m_shownLine = at.line;
    m_shownFile = at.file;
    m_shownFileLine = at.fileLine;
    m_lineShown = true;
    m_lineLabel->setText(lineLabelText());
}

void MainWindow::updateStatusLabels(const control::RunnerStatus &st)
{
    m_statusShown = true;
    // The banner's words (runStateText), and for a run ended by Stop where it ended instead
    // of a cycle time: it did not finish.
    m_stateLabel->setText(runStateText(st.state, st.aborted, st.frozen));
    m_timeLabel->setText(timeLabelText(st));
}

QString MainWindow::timeLabelText(const control::RunnerStatus &st) const
{
    if (!st.loaded)
        return {};
    if (st.state == control::MachineState::Finished && st.aborted)
        return tr("stopped at line %1 after %2, not finished",
                  "status bar: a program ended by Stop")
            .arg(m_shownLine)
            .arg(formatDuration(st.metrics.cycleTimeS));
    return tr("%1 / %2 left", "status bar: elapsed / remaining time")
        .arg(formatDuration(st.metrics.cycleTimeS))
        .arg(formatDuration(std::max(0.0, st.duration - st.plannedTime)));
}

void MainWindow::onStatus(const control::RunnerStatus &st)
{
    m_manual->onStatus(st);
    updateManualState(st);
    if (!linuxcncConnected()) { // (else the read-out and the status bar show LinuxCNC's run)
        m_dro->setStatus(st);
        updateStatusLabels(st);
    }
    if (st.state == control::MachineState::Finished && st.metrics.samples > 0)
        m_charts->setMetrics(st.metrics, true, !st.aborted);
    if (st.state == control::MachineState::Alarm && st.alarm.active && !m_alarmShown)
        showAlarm(st);
    // A program edited or re-validated while the last one ran is loaded once it is over.
    if (m_session->loadPending() && !machineBusy())
        loadSimulation();
    updateRunState();
}

void MainWindow::showAlarm(const control::RunnerStatus &st)
{
    m_alarmShown = true;
    m_charts->setMetrics(st.metrics, false, false);
    const QString msg = tr("ALARM: %1").arg(QString::fromStdString(st.alarm.message));
    statusBar()->showMessage(msg);
    // (In a subroutine file: the call's line, where the last sample was.)
    if (!m_shownFile.isEmpty() && m_shownLine > 0)
        goToProgramLine(int(m_shownLine));
    else if (st.alarm.line > 0)
        goToProgramLine(int(st.alarm.line));
    m_prompter->alarm(this, tr("Alarm"),
                      tr("%1\nPress Reset to clear it.", "%1 = the alarm").arg(msg));
}

void MainWindow::runFromLine()
{
    const auto &result = m_session->result();
    if (!result || !result->report.program || machineBusy() || refuseUnhomed())
        return;
    const std::optional<int> line
        = m_prompter->integer(this, tr("Run from line"), tr("Start at line:"), currentProgramLine(),
                              1, std::max(1, int(result->report.program->lineCount)));
    if (!line)
        return;
    // The resumed program is built and validated in the background (long programs take a
    // while); it runs when that ends.
    m_fromLine->start(result->report.program, std::uint32_t(*line), m_session->machine());
}

void MainWindow::onRunFromLineFinished(const std::shared_ptr<const RunFromLineResult> &result)
{
    const int line = int(result->line);
    if (!result->error.empty()) {
        // (Also why: a line inside a subroutine, an O-word loop or if.)
        m_prompter->warning(this, tr("Run from line"),
                            tr("Starting at line %1 is not possible:\n\n%2")
                                .arg(line)
                                .arg(QString::fromStdString(result->error)));
        return;
    }
    if (!result->runnable()) {
        QString first;
        for (const Diagnostic &d : result->report.diagnostics)
            if (d.severity == Severity::Error) {
                first = QString::fromStdString(formatDiagnostic(d));
                break;
            }
        m_prompter->warning(this, tr("Run from line"),
                            tr("Starting at line %1 is not possible:\n\n%2").arg(line).arg(first));
        return;
    }
    if (!m_sim->load(m_session->machine(), result->trajectory, {}))
        return;
    m_view->setTrajectory(result->trajectory, result->report.pieceStrokeMargin);
    m_session->setRunLoaded(true);
    m_charts->clear();
    m_sim->cycleStart();
    statusBar()->showMessage(tr("Running from line %1 (approach from home first)").arg(line), 6000);
}

void MainWindow::placeProgram()
{
    if (m_document->isEmpty())
        return;
    statusBar()->showMessage(tr("Searching for a placement…"));
    // The editor's text, parsed like the analysis parses it (same subroutine files).
    ProgramSource source;
    source.fileName = m_document->filePath().toStdString();
    source.subroutinePath = PreferencesDialog::subroutinePath();
    // Then validated at the offset found, as the analysis after Yes will validate it.
    m_placement->start(m_document->utf8(), analysisInput(), source);
}

void MainWindow::connectBudget()
{
    connect(m_budget, &BudgetPanel::computeRequested, this, &MainWindow::onBudgetRequested);
    connect(m_budget, &BudgetPanel::lineActivated, this,
            [this](int line) { goToProgramLine(line); });
    connect(m_budgetRunner, &BudgetController::progress, m_budget, &BudgetPanel::setProgress);
    connect(m_budgetRunner, &BudgetController::cancelled, m_budget,
            [this] { m_budget->setProgress(-1.0); });
    connect(m_budgetRunner, &BudgetController::finished, m_budget,
            [this](const std::shared_ptr<const control::AccuracyBudget> &budget) {
                m_budget->setBudget(*budget);
            });
}

void MainWindow::onBudgetRequested()
{
    const std::shared_ptr<const AnalysisResult> result = m_session->result();
    const std::shared_ptr<const motion::Trajectory> trajectory = m_session->trajectory();
    if (!result || !trajectory || !result->report.valid()) {
        m_budget->setProgress(-1.0);
        statusBar()->showMessage(tr("The budget needs a valid program."), 5000);
        return;
    }
    MachineModel machine = m_session->machine();
    if (m_budget->useRealisticProfile())
        applyFidelityProfile(machine, FidelityProfile::Realistic);
    m_budget->setProgress(0.0);
    m_budgetRunner->start(machine, trajectory);
}

void MainWindow::onPlacementFinished(const std::shared_ptr<const PlacementProposal> &proposal)
{
    const validate::Placement &p = proposal->placement;
    statusBar()->clearMessage();
    if (!p.found) {
        QStringList lines;
        for (std::uint32_t l : p.obstacleLines)
            lines << QString::number(l);
        const QString obstacle = QString::fromStdString(p.obstacle);
        m_prompter->warning(this, tr("Place program"),
                            lines.isEmpty() ? obstacle
                                            : tr("%1\n\nLines out of reach: %2")
                                                  .arg(obstacle, lines.join(QStringLiteral(", "))));
        return;
    }
    proposePlacement(*proposal);
}

// ---- Dialogs ----------------------------------------------------------------------------

void MainWindow::editMachine()
{
    MachineDialog d(m_session->machine(), this);
    if (d.exec() != QDialog::Accepted)
        return;
    setMachine(d.machine(), d.machineFile().isEmpty() ? m_session->machineFile() : d.machineFile());
}

void MainWindow::loadMachineFileDialog()
{
    const QString path = m_prompter->openFileName(this, tr("Load machine file"), QString(),
                                                  tr("Machine files (*.json);;All files (*)"));
    if (path.isEmpty()) {
        rebuildRecentMenu();
        return;
    }
    const MachineLoadResult r = loadMachineFile(path.toStdString());
    if (!r.ok()) {
        m_prompter->warning(this, tr("Load machine file"),
                            tr("%1 cannot be used; the machine in use stays:\n\n%2")
                                .arg(path, QString::fromStdString(r.errorText())));
        rebuildRecentMenu();
        return;
    }
    setMachine(*r.machine, path);
}

void MainWindow::editTools()
{
    ToolTableDialog d(m_session->tools(), this);
    if (d.exec() != QDialog::Accepted)
        return;
    QString error;
    if (!m_session->setTools(d.tools(), &error))
        m_prompter->warning(this, tr("Tool table"), error);
    startAnalysis();
}

void MainWindow::editPreferences()
{
    const QString language = PreferencesDialog::language();
    const QStringList folders = PreferencesDialog::subroutineFolders();
    PreferencesDialog d(this);
    if (d.exec() != QDialog::Accepted)
        return;
    // Other subroutine folders may find other files: the program is parsed again.
    if (PreferencesDialog::subroutineFolders() != folders)
        startAnalysis();
    m_dro->setInches(PreferencesDialog::inches());
    if (m_offsetsPage)
        m_offsetsPage->setInches(PreferencesDialog::inches()); // (an open page's edits stay)
    m_sim->setBatchRate(PreferencesDialog::chartRateHz());
    // Every open window gets QEvent::LanguageChange and retranslates.
    if (PreferencesDialog::language() != language)
        installTranslations(PreferencesDialog::language());
}

void MainWindow::goToLineDialog()
{
    const int lines = m_document->isLarge() ? m_largeView->lineCount() : m_editor->blockCount();
    if (const std::optional<int> line = m_prompter->integer(
            this, tr("Go to line"), tr("Line:"), currentProgramLine(), 1, std::max(1, lines)))
        goToProgramLine(*line);
}

void MainWindow::exportCharts(bool csv)
{
    const QString path = m_prompter->saveFileName(
        this, csv ? tr("Export run as CSV") : tr("Export chart as PNG"), QString(),
        csv ? tr("CSV files (*.csv)") : tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    const bool ok = csv ? m_charts->exportCsv(path) : m_charts->exportPng(path);
    if (!ok)
        m_prompter->warning(this, tr("Export"), tr("Could not write %1").arg(path));
}

void MainWindow::showAbout()
{
    m_prompter->about(
        this, tr("About HexaMill"),
        tr("<h3>HexaMill %1</h3><p>CNC HMI and simulator for a five-axis milling machine on a "
           "6-UPS Stewart platform.</p><p>G-code → interpolation → modified inverse kinematics "
           "→ feeds planned within every actuator's limits → cascade PI on six DC-motor "
           "ball-screw drives.</p>")
            .arg(QString::fromLatin1(kVersion)));
}

} // namespace hexamill::ui
