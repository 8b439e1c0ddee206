// MainWindow's layout: the panels in their docks, the status bar, the menus (one function
// each) and the toolbar. Every text is set by the addTranslated() blocks, now and after a
// language change.

#include "hexamill/kinematics/machine_check.h"
#include "ui/analysis.h"
#include "ui/budget/budget_panel.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/large_program_view.h"
#include "ui/editor/program_editor.h"
#include "ui/linuxcnc_backend.h"
#include "ui/main_window.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/screen_fit.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"
#include "ui/view3d/machine_view3d.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace hexamill::ui {

namespace {

QIcon menuIcon(const char *name)
{
    return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name)));
}

} // namespace

void MainWindow::createPanels()
{
    m_view = new MachineView3D(this);
    setCentralWidget(m_view);

    QDockWidget *editorDock = createProgramDock();
    m_diagnostics = new DiagnosticsPanel(this);
    auto *diagDock = new QDockWidget(this);
    diagDock->setObjectName(QStringLiteral("ValidationDock"));
    diagDock->setWidget(m_diagnostics);
    addDockWidget(Qt::LeftDockWidgetArea, diagDock);
    splitDockWidget(editorDock, diagDock, Qt::Vertical);

    m_dro = new DroPanel(this);
    auto *droDock = new QDockWidget(this);
    droDock->setObjectName(QStringLiteral("DroDock"));
    droDock->setWidget(m_dro);
    addDockWidget(Qt::RightDockWidgetArea, droDock);

    m_charts = new ChartsPanel(this);
    auto *chartDock = new QDockWidget(this);
    chartDock->setObjectName(QStringLiteral("ChartsDock"));
    chartDock->setWidget(m_charts);
    addDockWidget(Qt::BottomDockWidgetArea, chartDock);

    m_budget = new BudgetPanel(this);
    auto *budgetDock = new QDockWidget(this);
    budgetDock->setObjectName(QStringLiteral("BudgetDock"));
    budgetDock->setWidget(m_budget);
    addDockWidget(Qt::BottomDockWidgetArea, budgetDock);
    tabifyDockWidget(chartDock, budgetDock);
    chartDock->raise();

    // Their minimum sizes would be the window's: they scroll on a small screen instead.
    screen_fit::scrollDockContent(diagDock);
    screen_fit::scrollDockContent(chartDock);
    screen_fit::scrollDockContent(budgetDock);
    resizeDocks({editorDock, droDock}, {430, 300}, Qt::Horizontal);
    resizeDocks({chartDock}, {260}, Qt::Vertical);

    connect(m_diagnostics, &DiagnosticsPanel::lineActivated, this,
            [this](int line, int column) { goToProgramLine(line, column); });
    connect(
        m_diagnostics, &DiagnosticsPanel::fileLineActivated, this,
        [this](const QString &file, int line, int column) { showSourceLine(file, line, column); });
    connect(m_view, &MachineView3D::linePicked, this,
            [this](std::uint32_t line) { goToProgramLine(int(line)); });
    createStatusBar();

    // The docks' toggle actions in the View menu take their text from the titles.
    addTranslated([=, this] {
        editorDock->setWindowTitle(tr("Program", "dock title: the program editor"));
        diagDock->setWindowTitle(tr("Validation", "dock title: the diagnostics of the program"));
        droDock->setWindowTitle(tr("Read-out", "dock title: digital read-out (DRO)"));
        chartDock->setWindowTitle(tr("Charts"));
        budgetDock->setWindowTitle(tr("Accuracy budget", "dock title"));
        m_cancel->setText(tr("Cancel", "stop the validation in progress"));
    });

    m_dockActions = {editorDock->toggleViewAction(), diagDock->toggleViewAction(),
                     droDock->toggleViewAction(), chartDock->toggleViewAction(),
                     budgetDock->toggleViewAction()};
}

QDockWidget *MainWindow::createProgramDock()
{
    m_editor = new ProgramEditor(this);
    // Large programs: a read-only view under a banner saying why.
    auto *largePage = new QWidget(this);
    auto *largeLayout = new QVBoxLayout(largePage);
    largeLayout->setContentsMargins(0, 0, 0, 0);
    largeLayout->setSpacing(0);
    m_largeBanner = new QLabel(largePage);
    m_largeBanner->setWordWrap(true);
    m_largeBanner->setMargin(4);
    m_largeBanner->setAutoFillBackground(true);
    m_largeBanner->setBackgroundRole(QPalette::ToolTipBase);
    m_largeBanner->setForegroundRole(QPalette::ToolTipText);
    m_largeView = new LargeProgramView(largePage);
    largeLayout->addWidget(m_largeBanner);
    largeLayout->addWidget(m_largeView, 1);
    m_programStack = new QStackedWidget(this);
    m_programStack->addWidget(m_editor);
    m_programStack->addWidget(largePage);
    auto *editorDock = new QDockWidget(this);
    editorDock->setObjectName(QStringLiteral("ProgramDock"));
    editorDock->setWidget(m_programStack);
    addDockWidget(Qt::LeftDockWidgetArea, editorDock);
    connect(m_editor, &ProgramEditor::cursorLineChanged, this,
            [this](int line) { m_view->setHighlightedLine(std::uint32_t(line)); });
    connect(m_largeView, &LargeProgramView::cursorLineChanged, this,
            [this](int line) { m_view->setHighlightedLine(std::uint32_t(line)); });
    return editorDock;
}

void MainWindow::createStatusBar()
{
    m_stateLabel = new QLabel(this);
    m_lineLabel = new QLabel(this);
    m_timeLabel = new QLabel(this);
    m_validLabel = new QLabel(this);
    m_validLabel->setTextFormat(Qt::RichText);
    m_stateLabel->setObjectName(QStringLiteral("StatusState"));
    m_lineLabel->setObjectName(QStringLiteral("StatusLine"));
    m_timeLabel->setObjectName(QStringLiteral("StatusTime"));
    // The work offset the program runs with, always in sight (issue 16: an offset Place had
    // found for another program applied unseen).
    m_offsetLabel = new QLabel(this);
    m_offsetLabel->setObjectName(QStringLiteral("StatusWorkOffset"));
    // NOT HOMED while programs and MDI moves are refused for it (jogging is not).
    m_homedLabel = new QLabel(this);
    m_homedLabel->setObjectName(QStringLiteral("StatusHomed"));
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(160);
    m_progress->hide();
    m_cancel = new QToolButton(this);
    m_cancel->hide();
    connect(m_cancel, &QToolButton::clicked, m_analysis, &AnalysisController::cancel);
    statusBar()->addWidget(m_stateLabel);
    statusBar()->addWidget(m_lineLabel);
    statusBar()->addWidget(m_timeLabel);
    statusBar()->addWidget(m_validLabel, 1);
    statusBar()->addPermanentWidget(m_homedLabel);
    statusBar()->addPermanentWidget(m_offsetLabel);
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);
}

void MainWindow::createActions()
{
    QAction *saveAct = nullptr;
    QAction *openAct = createFileMenu(&saveAct);
    createEditMenu();
    QAction *validateAct = createProgramMenu();
    createMachineMenu();
    createViewMenu();
    createToolbar(openAct, saveAct, validateAct);
}

QAction *MainWindow::createFileMenu(QAction **saveOut)
{
    QMenu *file = menuBar()->addMenu(QString());
    QAction *newAct = file->addAction(QString(), QKeySequence::New, this, &MainWindow::newFile);
    QAction *openAct = file->addAction(menuIcon("open"), QString(), QKeySequence::Open, this,
                                       &MainWindow::openDialog);
    m_recentMenu = file->addMenu(QString());
    QAction *saveAct = file->addAction(menuIcon("save"), QString(), QKeySequence::Save, this,
                                       [this] { save(); });
    QAction *saveAsAct
        = file->addAction(QString(), QKeySequence::SaveAs, this, [this] { saveAs(); });
    file->addSeparator();
    QAction *pngAct = file->addAction(QString(), this, [this] { exportCharts(false); });
    QAction *csvAct = file->addAction(QString(), this, [this] { exportCharts(true); });
    file->addSeparator();
    QAction *quitAct = file->addAction(QString(), QKeySequence::Quit, this, &QWidget::close);
    addTranslated([=, this] {
        file->setTitle(tr("&File"));
        newAct->setText(tr("&New", "new program"));
        openAct->setText(tr("&Open…"));
        m_recentMenu->setTitle(tr("Open &Recent"));
        saveAct->setText(tr("&Save"));
        saveAsAct->setText(tr("Save &As…"));
        pngAct->setText(tr("Export Chart as &PNG…"));
        csvAct->setText(tr("Export Run as &CSV…"));
        quitAct->setText(tr("&Quit"));
    });
    *saveOut = saveAct;
    return openAct;
}

void MainWindow::createEditMenu()
{
    QMenu *edit = menuBar()->addMenu(QString());
    QAction *undo = edit->addAction(QString(), QKeySequence::Undo, m_editor, &QPlainTextEdit::undo);
    QAction *redo = edit->addAction(QString(), QKeySequence::Redo, m_editor, &QPlainTextEdit::redo);
    connect(m_editor, &QPlainTextEdit::undoAvailable, undo, &QAction::setEnabled);
    connect(m_editor, &QPlainTextEdit::redoAvailable, redo, &QAction::setEnabled);
    undo->setEnabled(false);
    redo->setEnabled(false);
    edit->addSeparator();
    QAction *cut = edit->addAction(QString(), QKeySequence::Cut, m_editor, &QPlainTextEdit::cut);
    QAction *copy = edit->addAction(QString(), QKeySequence::Copy, m_editor, &QPlainTextEdit::copy);
    QAction *paste
        = edit->addAction(QString(), QKeySequence::Paste, m_editor, &QPlainTextEdit::paste);
    edit->addSeparator();
    QAction *goTo = edit->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_L), this,
                                    &MainWindow::goToLineDialog);
    addTranslated([=] {
        edit->setTitle(tr("&Edit"));
        undo->setText(tr("&Undo"));
        redo->setText(tr("&Redo"));
        cut->setText(tr("Cu&t"));
        copy->setText(tr("&Copy"));
        paste->setText(tr("&Paste"));
        goTo->setText(tr("&Go to Line…"));
    });
}

QAction *MainWindow::createProgramMenu()
{
    QMenu *prog = menuBar()->addMenu(QString());
    QAction *validateAct
        = prog->addAction(menuIcon("validate"), QString(), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                          &MainWindow::startAnalysis);
    m_strictAction = prog->addAction(QString());
    m_strictAction->setCheckable(true);
    m_strictAction->setChecked(m_session->strict());
    connect(m_strictAction, &QAction::toggled, this, [this](bool on) {
        m_session->setStrict(on);
        startAnalysis();
    });
    prog->addSeparator();
    QAction *placeAct
        = prog->addAction(menuIcon("place"), QString(), this, &MainWindow::placeProgram);
    QAction *stockAct = prog->addAction(QString(), this, &MainWindow::editStock);
    QAction *fromLineAct = prog->addAction(
        QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), this, &MainWindow::runFromLine);
    addTranslated([=, this] {
        prog->setTitle(tr("&Program", "menu"));
        validateAct->setText(tr("&Validate"));
        m_strictAction->setText(tr("&Strict Rate Check"));
        m_strictAction->setStatusTip(tr("The paper's rule: a feed the actuators cannot give is "
                                        "an error, not a slow-down"));
        placeAct->setText(tr("&Place on the Machine…"));
        placeAct->setStatusTip(tr("Find the work offset that puts every point in reach with the "
                                  "largest margin"));
        stockAct->setText(tr("S&tock…"));
        stockAct->setStatusTip(tr("The raw part: from the program's (STOCK …) comment, its "
                                  "extents, or your numbers"));
        fromLineAct->setText(tr("Run from &Line…"));
    });
    return validateAct;
}

void MainWindow::createMachineMenu()
{
    m_run = new RunControls(this);
    QMenu *machine = menuBar()->addMenu(QString());
    for (QAction *a : m_run->actions())
        machine->addAction(a);
    machine->addSeparator();
    QAction *settingsAct
        = machine->addAction(menuIcon("settings"), QString(), this, &MainWindow::editMachine);
    QAction *toolsAct = machine->addAction(QString(), this, &MainWindow::editTools);
    QAction *offsetsAct = machine->addAction(QString(), this, &MainWindow::showWorkOffsetsPage);
    QAction *loadAct = machine->addAction(QString(), this, &MainWindow::loadMachineFileDialog);
    addTranslated([=] {
        machine->setTitle(tr("&Machine"));
        settingsAct->setText(tr("Machine Setti&ngs…"));
        toolsAct->setText(tr("Tool T&able…"));
        offsetsAct->setText(tr("Work O&ffsets…"));
        offsetsAct->setStatusTip(tr("G54 ... G59.3 and G92: edit, touch off"));
        loadAct->setText(tr("&Load Machine File…"));
    });
    createLinuxcncActions(machine);
    connect(m_run->cycleStart(), &QAction::triggered, this, &MainWindow::cycleStart);
    // Feed Hold, Resume, Stop and the override go to the back-end in use (LinuxCNC while it is
    // connected); single block, step, reset and speed are the simulation's own.
    connect(m_run->feedHold(), &QAction::triggered, this, [this] { backend()->feedHold(); });
    connect(m_run->resume(), &QAction::triggered, this, [this] { backend()->resume(); });
    connect(m_run->singleBlock(), &QAction::toggled, m_sim, &SimulationController::setSingleBlock);
    connect(m_run->step(), &QAction::triggered, this, [this] {
        if (m_sim->status().state == control::MachineState::Idle && refuseUnhomed())
            return;
        if (m_sim->status().state == control::MachineState::Idle)
            m_charts->clear();
        m_sim->stepBlock();
    });
    connect(m_run->stop(), &QAction::triggered, this, [this] { backend()->stop(); });
    connect(m_run->reset(), &QAction::triggered, m_sim, &SimulationController::reset);
    connect(m_run, &RunControls::feedOverrideChanged, this,
            [this](double factor) { backend()->setFeedOverride(factor); });
    connect(m_run, &RunControls::speedChanged, m_sim, &SimulationController::setSpeed);
}

void MainWindow::createViewMenu()
{
    QMenu *view = menuBar()->addMenu(QString());
    using Preset = MachineView3D::ViewPreset;
    QAction *isoAct = view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_1), this,
                                      [this] { m_view->setViewPreset(Preset::Iso); });
    QAction *topAct = view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_2), this,
                                      [this] { m_view->setViewPreset(Preset::Top); });
    QAction *frontAct = view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_3), this,
                                        [this] { m_view->setViewPreset(Preset::Front); });
    QAction *sideAct = view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_4), this,
                                       [this] { m_view->setViewPreset(Preset::Side); });
    QAction *fitProgramAct
        = view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_0), this,
                          [this] { m_view->zoomToFit(MachineView3D::FitTarget::Program); });
    QAction *fitMachineAct = view->addAction(
        QString(), this, [this] { m_view->zoomToFit(MachineView3D::FitTarget::Machine); });
    view->addSeparator();
    QAction *ws = view->addAction(QString());
    ws->setCheckable(true);
    ws->setChecked(true);
    connect(ws, &QAction::toggled, m_view, &MachineView3D::setWorkspaceVisible);
    QAction *env = view->addAction(QString());
    env->setCheckable(true);
    env->setChecked(true);
    connect(env, &QAction::toggled, m_view, &MachineView3D::setEnvelopeVisible);
    QAction *stockAct = view->addAction(QString());
    stockAct->setCheckable(true);
    stockAct->setChecked(true);
    stockAct->setObjectName(QStringLiteral("showStockAction"));
    connect(stockAct, &QAction::toggled, m_view, &MachineView3D::setStockVisible);
    view->addSeparator();
    for (QAction *a : m_dockActions)
        view->addAction(a);
    view->addSeparator();
    QAction *prefsAct = view->addAction(QString(), this, &MainWindow::editPreferences);

    QMenu *help = createHelpMenu();
    QAction *aboutAct = help->addAction(QString(), this, &MainWindow::showAbout);
    addTranslated([=] {
        view->setTitle(tr("&View"));
        isoAct->setText(tr("&Iso", "isometric view of the machine"));
        topAct->setText(tr("&Top", "view from above"));
        frontAct->setText(tr("&Front", "view from the operator's side"));
        sideAct->setText(tr("&Side", "view from the right"));
        fitProgramAct->setText(tr("Zoom to P&rogram"));
        fitMachineAct->setText(tr("Zoom to &Machine"));
        ws->setText(tr("Show &Workspace"));
        env->setText(tr("Show Program &Envelope"));
        stockAct->setText(tr("Show Stoc&k"));
        prefsAct->setText(tr("&Preferences…"));
        help->setTitle(tr("&Help"));
        aboutAct->setText(tr("&About HexaMill"));
    });
}

void MainWindow::createToolbar(QAction *open, QAction *save, QAction *validate)
{
    QToolBar *tb = addToolBar(QString());
    tb->setObjectName(QStringLiteral("MainToolbar"));
    tb->setIconSize(QSize(22, 22));
    tb->addAction(open);
    tb->addAction(save);
    tb->addAction(validate);
    tb->addSeparator();
    m_run->addTo(tb);
    tb->addSeparator();
    auto *machineLabel = new QLabel(tb);
    machineLabel->setContentsMargins(4, 0, 4, 0);
    tb->addWidget(machineLabel);
    addTranslated([=] {
        tb->setWindowTitle(tr("Main", "name of the main toolbar"));
        machineLabel->setText(tr("Machine", "toolbar label of the machine selector"));
    });
    m_machineBox = new QComboBox(tb);
    m_machineBox->setMinimumContentsLength(18);
    m_machineBox->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    tb->addWidget(m_machineBox);
    connect(m_machineBox, &QComboBox::activated, this, &MainWindow::onMachineSelected);
}

void MainWindow::onMachineSelected(int index)
{
    const QString file = m_machineBox->itemData(index).toString();
    if (file == QLatin1String("<load>")) {
        loadMachineFileDialog();
        return;
    }
    if (file == m_session->machineFile())
        return;
    if (file.isEmpty()) {
        setMachine(defaultMachine(), QString());
        return;
    }
    const MachineLoadResult r = loadMachineFile(file.toStdString());
    if (!r.ok()) {
        m_prompter->warning(
            this, tr("Machine"),
            tr("%1 cannot be used:\n\n%2").arg(file, QString::fromStdString(r.errorText())));
        rebuildRecentMenu();
        return;
    }
    setMachine(*r.machine, file);
}

} // namespace hexamill::ui
