#include "ui/mainwindow.h"

#include "hexamill/version.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/machine_check.h"
#include "motion/run_from_line.h"
#include "motion/segment.h"
#include "ui/analysis.h"
#include "ui/application.h"
#include "ui/charts/chartspanel.h"
#include "ui/diagnostics/diagnosticspanel.h"
#include "ui/dropanel.h"
#include "ui/editor/largeprogramview.h"
#include "ui/editor/programeditor.h"
#include "ui/format.h"
#include "ui/programdocument.h"
#include "ui/runcontrols.h"
#include "ui/settings/machinedialog.h"
#include "ui/settings/preferencesdialog.h"
#include "ui/settings/tooltable.h"
#include "ui/settings/workoffsetdialog.h"
#include "ui/simulationcontroller.h"
#include "ui/view3d/machineview3d.h"
#include "validate/placement.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTextDocument>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace hexamill::ui {

namespace {

constexpr int kMaxRecent = 10;

QString machineKey(const QString &file)
{
    return file.isEmpty() ? QStringLiteral("builtin")
                          : QString::fromLatin1(file.toUtf8().toHex().left(60));
}

} // namespace

bool MainWindow::isProgramFile(const QString &path)
{
    static const QStringList suffixes
        = {QStringLiteral("nc"), QStringLiteral("ngc"), QStringLiteral("gcode"),
           QStringLiteral("tap"), QStringLiteral("cnc")};
    return suffixes.contains(QFileInfo(path).suffix().toLower());
}

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_machine(defaultMachine())
{
    hexamillInitUiResources();
    setObjectName(QStringLiteral("MainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/hexamill.svg")));
    setAcceptDrops(true);
    setDockNestingEnabled(true);

    m_document = new ProgramDocument(this);
    m_sim = new SimulationController(this);
    m_analysis = new AnalysisController(this);
    m_revalidate.setSingleShot(true);
    m_revalidate.setInterval(700);
    connect(&m_revalidate, &QTimer::timeout, this, &MainWindow::startAnalysis);

    createPanels();
    createActions();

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
    connect(m_sim, &SimulationController::samplesReady, this, &MainWindow::onSamples);
    connect(m_sim, &SimulationController::statusChanged, this, &MainWindow::onStatus);
    connect(m_sim, &SimulationController::runReset, this, [this] {
        m_charts->clear();
        setExecutingLine(0);
        if (m_result && m_result->report.trajectory)
            m_view->resetToPose(m_result->report.trajectory->startPose());
        m_alarmShown = false;
    });

    restoreSettings();
    m_editor->attachDocument(m_document->textDocument());
    m_dro->setMachine(m_machine);
    m_dro->setPose(m_machine.home, inverseKinematics(m_machine, m_machine.home));
    m_view->setMachine(m_machine);
    m_view->resetToPose(m_machine.home);
    updateTitle();
    updateRunState();
}

MainWindow::~MainWindow()
{
    m_revalidate.stop();
    m_analysis->cancel();
    m_analysis->waitForFinished();
    ++m_openSerial; // a file still being read is dropped
    for (QFuture<void> &reader : m_readers)
        reader.waitForFinished();
}

void MainWindow::addTranslated(std::function<void()> setTexts)
{
    setTexts();
    m_translators.push_back(std::move(setTexts));
}

void MainWindow::createPanels()
{
    m_view = new MachineView3D(this);
    setCentralWidget(m_view);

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

    resizeDocks({editorDock, droDock}, {430, 300}, Qt::Horizontal);
    resizeDocks({chartDock}, {260}, Qt::Vertical);

    connect(m_diagnostics, &DiagnosticsPanel::lineActivated, this,
            [this](int line, int column) { goToProgramLine(line, column); });
    connect(m_editor, &ProgramEditor::cursorLineChanged, this,
            [this](int line) { m_view->setHighlightedLine(std::uint32_t(line)); });
    connect(m_largeView, &LargeProgramView::cursorLineChanged, this,
            [this](int line) { m_view->setHighlightedLine(std::uint32_t(line)); });
    connect(m_view, &MachineView3D::linePicked, this,
            [this](std::uint32_t line) { goToProgramLine(int(line)); });

    // Status bar.
    m_stateLabel = new QLabel(this);
    m_lineLabel = new QLabel(this);
    m_timeLabel = new QLabel(this);
    m_validLabel = new QLabel(this);
    m_validLabel->setTextFormat(Qt::RichText);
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
    statusBar()->addPermanentWidget(m_progress);
    statusBar()->addPermanentWidget(m_cancel);

    // The docks' toggle actions in the View menu take their text from the titles.
    addTranslated([=, this] {
        editorDock->setWindowTitle(tr("Program", "dock title: the program editor"));
        diagDock->setWindowTitle(tr("Validation", "dock title: the diagnostics of the program"));
        droDock->setWindowTitle(tr("Read-out", "dock title: digital read-out (DRO)"));
        chartDock->setWindowTitle(tr("Charts"));
        m_cancel->setText(tr("Cancel", "stop the validation in progress"));
    });

    m_dockActions = {editorDock->toggleViewAction(), diagDock->toggleViewAction(),
                     droDock->toggleViewAction(), chartDock->toggleViewAction()};
}

void MainWindow::createActions()
{
    auto icon = [](const char *name) {
        return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name)));
    };
    // Every text is set by the addTranslated() blocks, now and after a language change.
    // File.
    QMenu *file = menuBar()->addMenu(QString());
    QAction *newAct = file->addAction(QString(), QKeySequence::New, this, &MainWindow::newFile);
    QAction *openAct = file->addAction(icon("open"), QString(), QKeySequence::Open, this,
                                       &MainWindow::openDialog);
    m_recentMenu = file->addMenu(QString());
    QAction *saveAct
        = file->addAction(icon("save"), QString(), QKeySequence::Save, this, [this] { save(); });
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

    // Edit.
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

    // Program.
    QMenu *prog = menuBar()->addMenu(QString());
    QAction *validateAct
        = prog->addAction(icon("validate"), QString(), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                          &MainWindow::startAnalysis);
    m_strictAction = prog->addAction(QString());
    m_strictAction->setCheckable(true);
    m_strictAction->setChecked(m_strict);
    connect(m_strictAction, &QAction::toggled, this, [this](bool on) {
        m_strict = on;
        QSettings().setValue(QStringLiteral("program/strict"), on);
        startAnalysis();
    });
    prog->addSeparator();
    QAction *placeAct = prog->addAction(icon("place"), QString(), this, &MainWindow::placeProgram);
    QAction *offsetAct = prog->addAction(QString(), this, &MainWindow::editWorkOffset);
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
        offsetAct->setText(tr("&Work Offset…"));
        fromLineAct->setText(tr("Run from &Line…"));
    });

    // Machine.
    m_run = new RunControls(this);
    QMenu *machine = menuBar()->addMenu(QString());
    for (QAction *a : m_run->actions())
        machine->addAction(a);
    machine->addSeparator();
    QAction *settingsAct
        = machine->addAction(icon("settings"), QString(), this, &MainWindow::editMachine);
    QAction *toolsAct = machine->addAction(QString(), this, &MainWindow::editTools);
    QAction *loadAct = machine->addAction(QString(), this, &MainWindow::loadMachineFileDialog);
    addTranslated([=] {
        machine->setTitle(tr("&Machine"));
        settingsAct->setText(tr("Machine Setti&ngs…"));
        toolsAct->setText(tr("Tool T&able…"));
        loadAct->setText(tr("&Load Machine File…"));
    });
    connect(m_run->cycleStart(), &QAction::triggered, this, &MainWindow::cycleStart);
    connect(m_run->feedHold(), &QAction::triggered, m_sim, &SimulationController::feedHold);
    connect(m_run->resume(), &QAction::triggered, m_sim, &SimulationController::resume);
    connect(m_run->singleBlock(), &QAction::toggled, m_sim, &SimulationController::setSingleBlock);
    connect(m_run->step(), &QAction::triggered, this, [this] {
        if (m_sim->status().state == control::MachineState::Idle)
            m_charts->clear();
        m_sim->stepBlock();
    });
    connect(m_run->stop(), &QAction::triggered, m_sim, &SimulationController::stop);
    connect(m_run->reset(), &QAction::triggered, m_sim, &SimulationController::reset);
    connect(m_run, &RunControls::feedOverrideChanged, m_sim,
            &SimulationController::setFeedOverride);
    connect(m_run, &RunControls::speedChanged, m_sim, &SimulationController::setSpeed);

    // View.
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
    view->addSeparator();
    for (QAction *a : m_dockActions)
        view->addAction(a);
    view->addSeparator();
    QAction *prefsAct = view->addAction(QString(), this, &MainWindow::editPreferences);

    QMenu *help = menuBar()->addMenu(QString());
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
        prefsAct->setText(tr("&Preferences…"));
        help->setTitle(tr("&Help"));
        aboutAct->setText(tr("&About HexaMill"));
    });

    // Toolbar (DESIGN.md §7).
    QToolBar *tb = addToolBar(QString());
    tb->setObjectName(QStringLiteral("MainToolbar"));
    tb->setIconSize(QSize(22, 22));
    tb->addAction(openAct);
    tb->addAction(saveAct);
    tb->addAction(validateAct);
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
    connect(m_machineBox, &QComboBox::activated, this, [this](int index) {
        const QString file = m_machineBox->itemData(index).toString();
        if (file == QLatin1String("<load>")) {
            loadMachineFileDialog();
            return;
        }
        if (file == m_machineFile)
            return;
        if (file.isEmpty()) {
            setMachine(defaultMachine(), QString());
            return;
        }
        const MachineLoadResult r = loadMachineFile(file.toStdString());
        if (!r.ok()) {
            QMessageBox::warning(
                this, tr("Machine"),
                tr("%1 cannot be used:\n\n%2").arg(file, QString::fromStdString(r.errorText())));
            rebuildRecentMenu();
            return;
        }
        setMachine(*r.machine, file);
    });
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
    if (m_statusShown)
        updateStatusLabels(m_sim->status());
    if (m_lineShown)
        m_lineLabel->setText(
            tr("Line %1", "status bar: the program line executing").arg(m_shownLine));
    if (m_analysis->running())
        m_diagnostics->setBusy(tr("Validating %1…").arg(m_document->displayName()));
    updateRunState();
}

void MainWindow::restoreSettings()
{
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    if (s.value(QStringLiteral("window/geometry")).isNull())
        resize(1400, 900);
    restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    m_strict = s.value(QStringLiteral("program/strict"), false).toBool();
    if (m_strictAction)
        m_strictAction->setChecked(m_strict);
    const QString machineFile = s.value(QStringLiteral("machine/file")).toString();
    if (!machineFile.isEmpty()) {
        const MachineLoadResult r = loadMachineFile(machineFile.toStdString());
        if (r.ok()) {
            m_machine = *r.machine;
            m_machineFile = machineFile;
        }
    }
    const QVariantList wo
        = s.value(QStringLiteral("machine/%1/workOffset").arg(machineKey(m_machineFile))).toList();
    for (int i = 0; i < 6 && i < wo.size(); ++i)
        m_workOffset[std::size_t(i)] = wo[i].toDouble();
    m_tools = loadToolTable(toolTablePath(m_machineFile));
    m_dro->setInches(PreferencesDialog::inches());
    m_sim->setBatchRate(PreferencesDialog::chartRateHz());
    rebuildRecentMenu();
}

void MainWindow::saveSettings()
{
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("machine/file"), m_machineFile);
}

// ---- Files ------------------------------------------------------------------------------

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1[*] - HexaMill").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified())
        return true;
    ++m_promptCount;
    int answer = m_testAnswer;
    if (answer < 0)
        answer = QMessageBox::warning(
            this, tr("Unsaved changes"),
            tr("%1 has unsaved changes. Save them?").arg(m_document->displayName()),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newFile()
{
    if (m_sim->busy() || !maybeSave())
        return;
    ++m_openSerial;
    m_loading = true;
    m_document->clear();
    m_loading = false;
    m_editor->attachDocument(m_document->textDocument());
    showProgramPage();
    m_result.reset();
    m_diagnostics->clear();
    m_view->setTrajectory(nullptr, {});
    m_sim->unload();
    m_runLoaded = false;
    updateRunState();
}

bool MainWindow::openFile(const QString &path)
{
    if (m_sim->busy()) {
        QMessageBox::information(this, tr("Open"),
                                 tr("A program is running. Stop it before opening another."));
        return false;
    }
    if (!maybeSave())
        return false;
    if (ProgramDocument::opensReadOnly(path))
        return openLarge(path);
    ++m_openSerial;
    QString error;
    m_loading = true;
    const bool ok = m_document->load(path, &error);
    m_loading = false;
    if (!ok) {
        statusBar()->showMessage(error, 8000);
        QMessageBox::warning(this, tr("Open"), error);
        return false;
    }
    m_editor->attachDocument(m_document->textDocument());
    showProgramPage();
    if (!m_editor->highlighterActive())
        statusBar()->showMessage(tr("Long program: syntax colouring is off"), 6000);
    addRecent(m_document->filePath());
    ++m_textRevision;
    m_fitPathOnLoad = true;
    startAnalysis();
    return true;
}

bool MainWindow::openLarge(const QString &path)
{
    // The analysis reads the file itself (memory-mapped) and starts at once; the text for the
    // view is read and indexed meanwhile, off the GUI thread.
    const quint64 serial = ++m_openSerial;
    m_loading = true;
    m_document->beginLargeLoad(path);
    m_loading = false;
    m_editor->attachDocument(m_document->textDocument());
    m_largeView->setText(nullptr);
    m_largeBanner->setText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    showProgramPage();
    m_result.reset();
    ++m_textRevision;
    m_fitPathOnLoad = true;
    startAnalysis();
    const QString absolute = m_document->filePath();
    m_readers.removeIf([](const QFuture<void> &f) { return f.isFinished(); });
    m_readers.append(QtConcurrent::run([this, serial, absolute] {
        lowerBackgroundThreadPriority();
        QString error;
        std::shared_ptr<const LineIndexedText> text = LineIndexedText::load(absolute, &error);
        QMetaObject::invokeMethod(
            this,
            [this, serial, absolute, text, error] { onLargeRead(serial, absolute, text, error); },
            Qt::QueuedConnection);
    }));
    return true;
}

void MainWindow::onLargeRead(quint64 serial, const QString &path,
                             const std::shared_ptr<const LineIndexedText> &text,
                             const QString &error)
{
    if (serial != m_openSerial)
        return; // another file was opened meanwhile
    if (!text) {
        m_analysis->cancel();
        m_loading = true;
        m_document->clear();
        m_loading = false;
        m_editor->attachDocument(m_document->textDocument());
        showProgramPage();
        m_diagnostics->clear();
        m_view->setTrajectory(nullptr, {});
        statusBar()->showMessage(error, 8000);
        if (m_testAnswer < 0)
            QMessageBox::warning(this, tr("Open"), error);
        updateRunState();
        return;
    }
    m_loading = true;
    m_document->setLargeText(text);
    m_loading = false;
    m_largeView->setText(text);
    // Lines as the parser counts them (the view shows the empty line after a final line end).
    int programLines = text->lineCount();
    if (!text->bytes.isEmpty() && (text->bytes.back() == '\n' || text->bytes.back() == '\r'))
        --programLines;
    m_largeBanner->setText(
        tr("%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that "
           "opening them stays instant).",
           nullptr, programLines)
            .arg(QFileInfo(path).fileName())
            .arg(ProgramDocument::kEditableBytes >> 20));
    if (m_result)
        m_largeView->setDiagnostics(m_result->report.diagnostics);
    addRecent(path);
    updateTitle();
    updateRunState();
}

void MainWindow::showProgramPage()
{
    m_programStack->setCurrentIndex(m_document->isLarge() ? 1 : 0);
}

void MainWindow::goToProgramLine(int line, int column)
{
    if (m_document->isLarge())
        m_largeView->goToLine(line, column);
    else
        m_editor->goToLine(line, column);
}

void MainWindow::setExecutingLine(int line)
{
    if (m_document->isLarge())
        m_largeView->setExecutingLine(line);
    else
        m_editor->setExecutingLine(line);
}

int MainWindow::currentProgramLine() const
{
    return m_document->isLarge() ? m_largeView->currentLine() : m_editor->currentLine();
}

void MainWindow::openDialog()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open G-code program"), QString(),
        tr("G-code programs (*.nc *.ngc *.gcode *.tap *.cnc);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    QString error;
    if (!m_document->save(m_document->filePath(), &error)) {
        QMessageBox::warning(this, tr("Save"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 4000);
    return true;
}

bool MainWindow::saveAs()
{
    const QString path
        = QFileDialog::getSaveFileName(this, tr("Save program as"), m_document->filePath(),
                                       tr("G-code programs (*.nc *.ngc *.gcode)"));
    if (path.isEmpty())
        return false;
    QString error;
    if (!m_document->save(path, &error)) {
        QMessageBox::warning(this, tr("Save"), error);
        return false;
    }
    addRecent(path);
    return true;
}

void MainWindow::addRecent(const QString &path)
{
    QSettings s;
    QStringList files = s.value(QStringLiteral("files/recent")).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent)
        files.removeLast();
    s.setValue(QStringLiteral("files/recent"), files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &f : files) {
        QAction *a
            = m_recentMenu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); });
        a->setToolTip(f);
        a->setStatusTip(f);
    }
    m_recentMenu->setEnabled(!files.isEmpty());
    // Machine selector: the built-in machine, the one in use, machines used before.
    if (m_machineBox) {
        m_machineBox->clear();
        m_machineBox->addItem(tr("Built-in: %1").arg(QString::fromStdString(defaultMachine().name)),
                              QString());
        QStringList machines = QSettings().value(QStringLiteral("machine/recent")).toStringList();
        if (!m_machineFile.isEmpty() && !machines.contains(m_machineFile))
            machines.prepend(m_machineFile);
        for (const QString &m : machines)
            m_machineBox->addItem(QFileInfo(m).fileName(), m);
        m_machineBox->addItem(tr("Load machine file…"), QStringLiteral("<load>"));
        m_machineBox->setCurrentIndex(std::max(0, m_machineBox->findData(m_machineFile)));
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_sim->busy()) {
        const int answer = m_testAnswer >= 0
                               ? int(QMessageBox::Yes)
                               : QMessageBox::question(
                                   this, tr("Quit"), tr("A program is running. Stop it and quit?"),
                                   QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
    }
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) {
        event->ignore();
        return;
    }
    const QString path = urls.front().toLocalFile();
    if (!isProgramFile(path)) {
        event->ignore();
        const QString msg = tr("HexaMill opens G-code programs (.nc, .ngc, .gcode, .tap, .cnc); "
                               "%1 is not one.")
                                .arg(QFileInfo(path).fileName());
        statusBar()->showMessage(msg, 8000);
        if (m_testAnswer < 0)
            QMessageBox::information(this, tr("Open"), msg);
        return;
    }
    event->acceptProposedAction();
    openFile(path);
}

// ---- Analysis ---------------------------------------------------------------------------

void MainWindow::onTextChanged()
{
    if (m_loading)
        return;
    ++m_textRevision;
    m_revalidate.start();
    updateRunState();
}

void MainWindow::startAnalysis()
{
    m_revalidate.stop();
    if (m_document->textDocument()->isEmpty() && m_document->filePath().isEmpty()) {
        m_diagnostics->clear();
        return;
    }
    AnalysisInput in;
    in.fileName
        = m_document->filePath().isEmpty() ? m_document->displayName() : m_document->filePath();
    // Straight from disk (memory-mapped, no copy) while the editor holds the file unchanged.
    if (!m_document->isModified() && !m_document->filePath().isEmpty())
        in.filePath = m_document->filePath();
    else
        in.text = m_document->utf8();
    in.machine = m_machine;
    in.workOffset = m_workOffset;
    in.tools = m_tools;
    in.strict = m_strict;
    m_requestedRevision = m_textRevision;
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
    m_result = result;
    m_analysedRevision = m_requestedRevision;
    const validate::Report &r = result->report;
    m_diagnostics->setReport(r);
    if (m_document->isLarge())
        m_largeView->setDiagnostics(r.diagnostics); // (again when the text arrives)
    else
        m_editor->setDiagnostics(r.diagnostics);
    m_view->setTrajectory(r.trajectory, r.pieceStrokeMargin);
    m_view->setWorkspace(result->workspace);
    if (m_fitPathOnLoad && r.trajectory) {
        // A newly opened program is shown framed (large paths are built in the background);
        // later re-validations after edits keep the operator's camera.
        m_fitPathOnLoad = false;
        if (m_view->isPathReady())
            m_view->showProgram();
        else
            connect(m_view, &MachineView3D::pathReady, m_view, &MachineView3D::showProgram,
                    Qt::SingleShotConnection);
    }
    if (r.trajectory) {
        const Pose start = r.trajectory->startPose();
        m_dro->setPose(start, inverseKinematics(r.trajectory->geometry(0), start));
    }
    statusBar()->showMessage(tr("Validated in %1 s").arg(result->seconds, 0, 'f', 2), 4000);
    loadSimulation();
    updateRunState();
    emit analysisShown();
}

void MainWindow::loadSimulation()
{
    if (m_sim->busy()) {
        m_pendingLoad = true; // the running program keeps running; this one loads after it
        return;
    }
    m_pendingLoad = false;
    m_runLoaded = false;
    if (m_result && m_result->report.valid() && m_result->report.trajectory) {
        control::SimulationOptions so;
        m_runLoaded = m_sim->load(m_machine, m_result->report.trajectory, so);
        m_sim->setFeedOverride(m_run->feedOverride());
        m_sim->setSpeed(m_run->speed());
        m_sim->setSingleBlock(m_run->singleBlock()->isChecked());
    } else {
        m_sim->unload();
    }
}

bool MainWindow::programReady() const
{
    return m_result && m_analysedRevision == m_textRevision && m_result->report.valid()
           && m_runLoaded && !m_analysis->running();
}

QString MainWindow::notReadyReason() const
{
    if (!m_result && !m_analysis->running())
        return tr("no program is loaded");
    if (m_analysis->running())
        return tr("the program is being validated");
    if (m_analysedRevision != m_textRevision)
        return tr("the program was edited; it is validated again after a pause");
    const validate::Report &r = m_result->report;
    if (!r.valid()) {
        for (const Diagnostic &d : r.diagnostics)
            if (d.severity == Severity::Error)
                return tr("the program is not valid on this machine (line %1: %2)")
                    .arg(d.line)
                    .arg(QString::fromStdString(d.message));
        return tr("the program is not valid on this machine");
    }
    if (!m_runLoaded)
        return tr("the simulation is still running the previous program");
    return {};
}

void MainWindow::updateRunState()
{
    const control::RunnerStatus st = m_sim->status();
    const bool ready = programReady();
    m_run->update(st, ready, notReadyReason());
    const bool busy = st.loaded
                      && (st.state == control::MachineState::Running
                          || st.state == control::MachineState::Stepping
                          || st.state == control::MachineState::Holding
                          || st.state == control::MachineState::Held
                          || st.state == control::MachineState::Stopping);
    m_editor->setReadOnly(busy || m_document->isLarge());
    if (m_result) {
        const validate::Summary &s = m_result->report.summary;
        m_validLabel->setText(
            s.valid ? tr("<span style='color:#2a8a3a'>valid</span> · cycle %1")
                          .arg(formatDuration(s.cycleTimeS))
                    : tr("<span style='color:#c03030'>%n error(s)</span>", nullptr, int(s.errors)));
        m_validLabel->setToolTip(DiagnosticsPanel::summaryHtml(m_result->report));
    } else {
        m_validLabel->clear();
    }
    if (!ready && !busy)
        m_stateLabel->setToolTip(m_run->disabledReason());
}

void MainWindow::setWorkOffset(const gcode::Position &offset)
{
    m_workOffset = offset;
    QVariantList v;
    for (double x : offset)
        v << x;
    QSettings().setValue(QStringLiteral("machine/%1/workOffset").arg(machineKey(m_machineFile)), v);
    startAnalysis();
}

bool MainWindow::setMachine(const MachineModel &machine, const QString &file)
{
    if (m_sim->busy()) {
        QMessageBox::information(this, tr("Machine"),
                                 tr("The machine cannot change while a program runs."));
        rebuildRecentMenu();
        return false;
    }
    m_machine = machine;
    m_machineFile = file;
    if (!file.isEmpty()) {
        QSettings s;
        QStringList machines = s.value(QStringLiteral("machine/recent")).toStringList();
        machines.removeAll(file);
        machines.prepend(file);
        while (machines.size() > kMaxRecent)
            machines.removeLast();
        s.setValue(QStringLiteral("machine/recent"), machines);
    }
    QSettings().setValue(QStringLiteral("machine/file"), file);
    m_workOffset = {};
    const QVariantList wo
        = QSettings().value(QStringLiteral("machine/%1/workOffset").arg(machineKey(file))).toList();
    for (int i = 0; i < 6 && i < wo.size(); ++i)
        m_workOffset[std::size_t(i)] = wo[i].toDouble();
    m_tools = loadToolTable(toolTablePath(file));
    m_dro->setMachine(machine);
    m_view->setMachine(machine);
    m_view->resetToPose(machine.home);
    m_dro->setPose(machine.home, inverseKinematics(machine, machine.home));
    m_sim->unload();
    m_runLoaded = false;
    rebuildRecentMenu();
    startAnalysis();
    return true;
}

// ---- Running ----------------------------------------------------------------------------

void MainWindow::cycleStart()
{
    const control::RunnerStatus st = m_sim->status();
    if (st.state == control::MachineState::Held) {
        m_sim->resume();
        return;
    }
    if (!programReady()) {
        statusBar()->showMessage(tr("Cycle Start is disabled: %1").arg(notReadyReason()), 6000);
        return;
    }
    m_charts->clear();
    m_sim->cycleStart();
}

void MainWindow::onSamples(const std::vector<control::ControlSample> &samples)
{
    m_charts->appendSamples(samples);
    const control::ControlSample &last = samples.back();
    m_dro->setSample(last);
    m_view->setSample(last);
    setExecutingLine(int(last.line));
    m_shownLine = last.line;
    m_lineShown = true;
    m_lineLabel->setText(tr("Line %1", "status bar: the program line executing").arg(m_shownLine));
}

void MainWindow::updateStatusLabels(const control::RunnerStatus &st)
{
    m_statusShown = true;
    m_stateLabel->setText(machineStateText(st.state));
    m_timeLabel->setText(tr("%1 / %2 left", "status bar: elapsed / remaining time")
                             .arg(formatDuration(st.metrics.cycleTimeS))
                             .arg(formatDuration(std::max(0.0, st.duration - st.plannedTime))));
}

void MainWindow::onStatus(const control::RunnerStatus &st)
{
    m_dro->setStatus(st);
    updateStatusLabels(st);
    if (st.state == control::MachineState::Finished && st.metrics.samples > 0)
        m_charts->setMetrics(st.metrics, true);
    if (st.state == control::MachineState::Alarm && st.alarm.active && !m_alarmShown) {
        m_alarmShown = true;
        m_charts->setMetrics(st.metrics, false);
        const QString msg = tr("ALARM: %1").arg(QString::fromStdString(st.alarm.message));
        statusBar()->showMessage(msg);
        if (st.alarm.line > 0)
            goToProgramLine(int(st.alarm.line));
        if (m_testAnswer < 0) {
            auto *box
                = new QMessageBox(QMessageBox::Critical, tr("Alarm"),
                                  tr("%1\nPress Reset to clear it.", "%1 = the alarm").arg(msg),
                                  QMessageBox::Ok, this);
            box->setAttribute(Qt::WA_DeleteOnClose);
            box->setModal(false);
            box->show();
        }
    }
    // A program edited or re-validated while the last one ran is loaded once it is over.
    if (m_pendingLoad && !m_sim->busy())
        loadSimulation();
    updateRunState();
}

void MainWindow::runFromLine()
{
    if (!m_result || !m_result->report.program || m_sim->busy())
        return;
    bool ok = false;
    const int line = QInputDialog::getInt(
        this, tr("Run from line"), tr("Start at line:"), currentProgramLine(), 1,
        std::max(1, int(m_result->report.program->lineCount)), 1, &ok);
    if (!ok)
        return;
    const motion::RunFromLine r
        = motion::programFromLine(*m_result->report.program, std::uint32_t(line));
    if (!r.program) {
        QMessageBox::warning(this, tr("Run from line"), QString::fromStdString(r.error));
        return;
    }
    auto program = std::make_shared<gcode::Program>(*r.program);
    const MachineModel machine = m_machine;
    auto *watcher = new QFutureWatcher<validate::Report>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, line] {
        watcher->deleteLater();
        const validate::Report report = watcher->result();
        if (!report.valid() || !report.trajectory) {
            QString first;
            for (const Diagnostic &d : report.diagnostics)
                if (d.severity == Severity::Error) {
                    first = QString::fromStdString(formatDiagnostic(d));
                    break;
                }
            QMessageBox::warning(
                this, tr("Run from line"),
                tr("Starting at line %1 is not possible:\n\n%2").arg(line).arg(first));
            return;
        }
        if (!m_sim->load(m_machine, report.trajectory, {}))
            return;
        m_view->setTrajectory(report.trajectory, report.pieceStrokeMargin);
        m_runLoaded = true;
        m_charts->clear();
        m_sim->cycleStart();
        statusBar()->showMessage(tr("Running from line %1 (approach from home first)").arg(line),
                                 6000);
    });
    watcher->setFuture(QtConcurrent::run(
        [program, machine] { return validate::validateProgram(program, machine, {}); }));
}

void MainWindow::placeProgram()
{
    if (m_document->isEmpty())
        return;
    const QByteArray text = m_document->utf8();
    const MachineModel machine = m_machine;
    const gcode::ToolTable tools = m_tools;
    auto *watcher = new QFutureWatcher<validate::Placement>(this);
    statusBar()->showMessage(tr("Searching for a placement…"));
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        watcher->deleteLater();
        const validate::Placement p = watcher->result();
        statusBar()->clearMessage();
        if (!p.found) {
            QStringList lines;
            for (std::uint32_t l : p.obstacleLines)
                lines << QString::number(l);
            QMessageBox::warning(
                this, tr("Place program"),
                tr("%1\n\nLines out of reach: %2")
                    .arg(QString::fromStdString(p.obstacle), lines.join(QStringLiteral(", "))));
            return;
        }
        const QString g10 = QString::fromStdString(validate::placementGcode(p.offset));
        const int answer = m_testAnswer >= 0
                               ? int(QMessageBox::Yes)
                               : QMessageBox::question(
                                   this, tr("Place program"),
                                   tr("Work offset found: %1\nWorst stroke margin %2 mm over "
                                      "%n point(s).\n\nUse it for this machine?",
                                      "%1 = the G10 line", int(p.samples))
                                       .arg(g10)
                                       .arg(p.marginMm, 0, 'f', 2));
        if (answer == QMessageBox::Yes)
            setWorkOffset(p.offset);
    });
    watcher->setFuture(QtConcurrent::run([text, machine, tools] {
        gcode::ParseOptions po = validate::parseOptionsFor(machine);
        po.tools = tools;
        const gcode::Program base
            = gcode::parseProgram(std::string_view(text.constData(), std::size_t(text.size())), po);
        return validate::placeProgram(base, machine);
    }));
}

void MainWindow::editWorkOffset()
{
    WorkOffsetDialog d(m_workOffset, this);
    if (d.exec() == QDialog::Accepted)
        setWorkOffset(d.offset());
}

void MainWindow::editMachine()
{
    MachineDialog d(m_machine, this);
    if (d.exec() != QDialog::Accepted)
        return;
    setMachine(d.machine(), d.machineFile().isEmpty() ? m_machineFile : d.machineFile());
}

void MainWindow::loadMachineFileDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load machine file"), QString(),
                                                      tr("Machine files (*.json);;All files (*)"));
    if (path.isEmpty()) {
        rebuildRecentMenu();
        return;
    }
    const MachineLoadResult r = loadMachineFile(path.toStdString());
    if (!r.ok()) {
        QMessageBox::warning(this, tr("Load machine file"),
                             tr("%1 cannot be used; the machine in use stays:\n\n%2")
                                 .arg(path, QString::fromStdString(r.errorText())));
        rebuildRecentMenu();
        return;
    }
    setMachine(*r.machine, path);
}

void MainWindow::editTools()
{
    ToolTableDialog d(m_tools, this);
    if (d.exec() != QDialog::Accepted)
        return;
    QString error;
    if (!saveToolTable(toolTablePath(m_machineFile), d.tools(), &error))
        QMessageBox::warning(this, tr("Tool table"), error);
    m_tools = d.tools();
    startAnalysis();
}

void MainWindow::editPreferences()
{
    const QString language = PreferencesDialog::language();
    PreferencesDialog d(this);
    if (d.exec() != QDialog::Accepted)
        return;
    m_dro->setInches(PreferencesDialog::inches());
    m_sim->setBatchRate(PreferencesDialog::chartRateHz());
    // Every open window gets QEvent::LanguageChange and retranslates.
    if (PreferencesDialog::language() != language)
        installTranslations(PreferencesDialog::language());
}

void MainWindow::goToLineDialog()
{
    bool ok = false;
    const int line = QInputDialog::getInt(
        this, tr("Go to line"), tr("Line:"), currentProgramLine(), 1,
        std::max(1, m_document->isLarge() ? m_largeView->lineCount() : m_editor->blockCount()), 1,
        &ok);
    if (ok)
        goToProgramLine(line);
}

void MainWindow::exportCharts(bool csv)
{
    const QString path = QFileDialog::getSaveFileName(
        this, csv ? tr("Export run as CSV") : tr("Export chart as PNG"), QString(),
        csv ? tr("CSV files (*.csv)") : tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    const bool ok = csv ? m_charts->exportCsv(path) : m_charts->exportPng(path);
    if (!ok)
        QMessageBox::warning(this, tr("Export"), tr("Could not write %1").arg(path));
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About HexaMill"),
        tr("<h3>HexaMill %1</h3><p>CNC HMI and simulator for a five-axis milling machine on a "
           "6-UPS Stewart platform.</p><p>G-code → interpolation → modified inverse kinematics "
           "→ feeds planned within every actuator's limits → cascade PI on six DC-motor "
           "ball-screw drives.</p>")
            .arg(QString::fromLatin1(kVersion)));
}

} // namespace hexamill::ui
