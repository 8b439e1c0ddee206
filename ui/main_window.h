#pragma once

#include "hexamill/control/runner.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/stock.h"
#include "ui/help/help_dialog.h"
#include "ui/prompter.h"

#include <QMainWindow>
#include <QTimer>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QToolBar;
class QToolButton;

namespace hexamill::validate {
struct Placement;
struct Report;
} // namespace hexamill::validate

namespace hexamill::ui {

class AnalysisController;
class Autosave;
struct RecoveryData;
class WelcomePage;
struct AnalysisInput;
struct AnalysisResult;
class BudgetController;
class BudgetPanel;
class ChartsPanel;
class DiagnosticsPanel;
class DroPanel;
class LargeFileReader;
class LinuxcncBackend;
struct LinuxcncConnection;
class MachineBackend;
class PasswordStore;
class SimulationBackend;
class JogPanel;
class LargeProgramView;
struct LineIndexedText;
class MachineReadout;
class MachineView3D;
class ManualControl;
struct ManualMove;
class MdiPanel;
class ModalStateBar;
class PlacementController;
struct PlacementProposal;
class ProgramDocument;
class ProgramEditor;
class ProgramSession;
class RunControls;
class RunPanel;
struct RunFromLineResult;
class RunFromLineController;
class SimulationController;
class SourceViewer;
class WorkOffsetsDialog;
struct WorkFrame;

/// The operator's main window. It wires the panels - program editor and diagnostics (left),
/// 3D view (centre), read-out (right), charts (bottom) - to the program document, the session
/// state (ProgramSession: machine, offsets, tools, the analysis result, readiness), the
/// background work (analysis, placement, run from line, large-file reads) and the simulation
/// worker; each panel is its own class. Questions to the operator go through a Prompter.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    /// `prompter` asks the operator (null: Qt's dialogs, DialogPrompter).
    explicit MainWindow(QWidget *parent = nullptr, std::unique_ptr<Prompter> prompter = nullptr);
    ~MainWindow() override;

    /// Opens a program (asks about unsaved changes first); false if it was not opened.
    bool openFile(const QString &path);
    /// Uses another machine (refused while a program runs); `file` empty = built-in.
    bool setMachine(const MachineModel &machine, const QString &file);

    // For tests and for the panels' owners.
    ProgramDocument *document() const { return m_document; }
    ProgramEditor *editor() const { return m_editor; }
    /// The read-only view of large programs (shown instead of the editor for them).
    LargeProgramView *largeView() const { return m_largeView; }
    DiagnosticsPanel *diagnosticsPanel() const { return m_diagnostics; }
    DroPanel *dro() const { return m_dro; }
    ChartsPanel *charts() const { return m_charts; }
    BudgetPanel *budget() const { return m_budget; }
    BudgetController *budgetRunner() const { return m_budgetRunner; }
    MachineView3D *view3d() const { return m_view; }
    RunControls *runControls() const { return m_run; }
    ManualControl *manual() const { return m_manual; }
    MdiPanel *mdi() const { return m_mdi; }
    JogPanel *jog() const { return m_jog; }
    ModalStateBar *modalBar() const { return m_modalBar; }
    /// Cycle Start, Feed Hold and STOP above the read-out.
    RunPanel *runPanel() const { return m_runPanel; }
    MachineReadout *readout() const { return m_readout; }
    SimulationController *simulation() const { return m_sim; }
    /// LinuxCNC (main_window_linuxcnc.cpp): its back-end, connected or not.
    LinuxcncBackend *linuxcnc() const { return m_lcnc; }
    /// The back-end the run controls drive: LinuxCNC while it is connected, else the
    /// simulation.
    MachineBackend *backend() const;
    /// Connects to LinuxCNC (what Machine ▸ Connect to LinuxCNC… does after its dialog).
    void connectLinuxcnc(const LinuxcncConnection &connection);
    void disconnectLinuxcnc();
    PasswordStore *passwords() const { return m_passwords; }
    AnalysisController *analysis() const { return m_analysis; }
    ProgramSession *session() const { return m_session; }
    Prompter &prompter() const { return *m_prompter; }
    const MachineModel &machine() const;
    std::shared_ptr<const AnalysisResult> analysisResult() const;
    /// A valid program is analysed, unchanged since, and loaded into the simulation.
    bool programReady() const;
    /// The analysis of the program in the editor as it is asked for now: its name and
    /// subroutine folders, the session's machine, offsets and tools, from where the machine
    /// stands (the text or file is added by the caller).
    AnalysisInput analysisInput() const;
    /// A program runs, or a manual move (MDI, jog, home): nothing may load over it.
    bool machineBusy() const;
    /// Why Cycle Start is disabled (empty when it is not).
    QString notReadyReason() const;
    /// Whether opening a dropped file with this name is allowed.
    static bool isProgramFile(const QString &path);

    /// Where command `command` (on `line` of its file) of a running program is, as the window
    /// shows it: `line` is a line of the program's own file - the line of the call that led
    /// there when the command comes from a subroutine file, which `file` and `fileLine` then
    /// name (empty file: the command is the program's own).
    struct ExecutingLocation
    {
        std::uint32_t line = 0;
        QString file;
        std::uint32_t fileLine = 0;
    };
    static ExecutingLocation executingLocation(const gcode::Program &program, std::uint32_t command,
                                               std::uint32_t line);
    /// The diagnostics of a report that are in the program's own file (those of its
    /// subroutine files are listed in the validation panel only).
    static std::vector<Diagnostic> ownDiagnostics(const validate::Report &report);
    /// Shows a subroutine file read-only at a line (from a diagnostic); false when it cannot
    /// be read (the operator is told which file and line).
    bool showSourceLine(const QString &file, int line, int column = 1);
    /// The read-only viewer of subroutine files (null until one was shown).
    SourceViewer *sourceViewer() const { return m_viewer; }
    /// The status bar's text for the line executing.
    QString lineLabelText() const;
    gcode::Position workOffset() const;
    /// Sets G54 (the Work Offsets page's first row).
    void setWorkOffset(const gcode::Position &offset);
    /// The operator's stock for the open program (nullopt: from the program), stored with it;
    /// the program is validated again (main_window_stock.cpp).
    void setProgramStock(const std::optional<validate::StockBox> &stock);

    // Session and help (main_window_session.cpp).
    /// At start: offers to recover autosaved edits, else opens `files` or the last program.
    void startSession(const QStringList &files);
    /// Offers the edits a HexaMill that died autosaved; true if some were restored.
    bool offerRecovery();
    Autosave *autosave() const { return m_autosave; }
    /// The program panel of an empty window (examples, recent files).
    WelcomePage *welcomePage() const { return m_welcome; }
    HelpDialog *showHelp(HelpDialog::Page page);
    /// Where the Open dialog starts: the last program's folder, else the examples.
    static QString openDialogFolder();
    // Work offsets, the work frame of the read-out, Place's proposal and homing
    // (main_window_offsets.cpp).
    /// Uses G54 ... G59.3 and G92 (stored, shown on the page and the read-out, and the
    /// program validated again with them).
    void setWorkOffsets(const std::array<gcode::Position, 9> &table, const gcode::Position &g92);
    /// The Work Offsets page (Machine ▸ Work Offsets…), made on first use, filled.
    WorkOffsetsDialog *workOffsetsPage();

signals:
    /// An analysis finished and its result is shown (tests wait for it).
    void analysisShown();

protected:
    void showEvent(QShowEvent *event) override;
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    /// Runs `setTexts` (which sets texts in the current language) now and after every
    /// language change.
    void addTranslated(std::function<void()> setTexts);
    void retranslate();
    void connectWorkers();
    // Panels, menus and the toolbar (main_window_layout.cpp).
    void createPanels();
    QDockWidget *createProgramDock();
    void createStatusBar();
    void createActions();
    QAction *createFileMenu(QAction **saveOut);
    void createEditMenu();
    QAction *createProgramMenu();
    void createMachineMenu();
    void createViewMenu();
    void createToolbar(QAction *open, QAction *save, QAction *validate);
    void onMachineSelected(int index);
    void createSessionParts();
    QMenu *createHelpMenu();
    void restoreRecovered(const RecoveryData &data);
    void restoreSettings();
    void saveSettings();

    // MDI, jog, home and the modal state (main_window_manual.cpp).
    void createManualPanels();
    void connectManual();
    void runMdi(const QString &command);
    void onJogPressed(int axis, int sign);
    void onJogReleased(int axis);
    void homeAll();
    void onManualFinished(const QString &message);
    void updateManualState(const control::RunnerStatus &status);
    // MDI and jog on LinuxCNC (main_window_linuxcnc_manual.cpp).
    void connectLinuxcncManual();
    void runMdiOnLinuxcnc(const QString &command);
    /// Sends a validated MDI line to LinuxCNC (its offsets checked when it moves).
    void sendMdiToLinuxcnc(const QString &command, std::shared_ptr<const ManualMove> move,
                           const std::array<double, 6> &target);
    void jogOnLinuxcnc(int axis, int sign);
    void onLinuxcncManualFinished(bool ok, const QString &message);
    void updateManualStateLinuxcnc();
    void showLiveValues(const std::vector<control::ControlSample> &samples);
    /// The analysed program starts where the machine stands (else it is validated again).
    bool resultStartsHere() const;

    // Files (main_window_files.cpp).
    void newFile();
    void openDialog();
    bool save();
    bool saveAs();
    bool maybeSave();
    void addRecent(const QString &path);
    void rebuildRecentMenu();
    void rebuildMachineBox();
    void updateTitle();
    /// The document emptied and the panels cleared (a new file, or a large file that failed).
    void resetProgram();
    /// Drops the last program's path, line and times from every display (a new file).
    void forgetLastRun();

    bool openLarge(const QString &path);
    void onLargeRead(const QString &path, const std::shared_ptr<const LineIndexedText> &text,
                     const QString &error);
    void showProgramPage();
    void goToProgramLine(int line, int column = 1);
    void setExecutingLine(int line);
    int currentProgramLine() const;
    void startAnalysis();
    void onAnalysisFinished(const std::shared_ptr<const AnalysisResult> &result);
    void onTextChanged();
    void onSamples(const std::vector<control::ControlSample> &samples);
    void onStatus(const control::RunnerStatus &status);
    void showAlarm(const control::RunnerStatus &status);
    void updateStatusLabels(const control::RunnerStatus &status);
    void updateRunState();
    /// The work offset in use, in the status bar (highlighted when it is not zero).
    void showWorkOffset();
    void loadSimulation();

    void cycleStart();
    void runFromLine();
    void onRunFromLineFinished(const std::shared_ptr<const RunFromLineResult> &result);
    void placeProgram();
    void onPlacementFinished(const std::shared_ptr<const PlacementProposal> &proposal);
    /// The accuracy budget of the analysed program on the machine in use.
    void onBudgetRequested();
    void connectBudget();
    void showWorkOffsetsPage();
    void fillWorkOffsetsPage();
    /// The work frame of the read-out at rest: the MDI coordinate system with its offsets.
    WorkFrame restFrame() const;
    void showRestFrame();
    /// The program just opened (or none): its stored placement becomes G54, and says so.
    void useProgramOffsets();
    /// Place found `offset`: asks, and on Yes stores it with the program and uses it.
    void proposePlacement(const PlacementProposal &proposal);
    void showHomed(bool homed);
    /// Cycle Start, Step and Run from Line on a machine that is not homed: refused, with the
    /// reason in the status bar. True when refused.
    bool refuseUnhomed();
    // The stock (main_window_stock.cpp).
    void editStock();
    void showStock(const AnalysisResult &result);
    void clearStock();
    void editMachine();
    void editTools();
    void loadMachineFileDialog();
    void editPreferences();
    void goToLineDialog();
    void exportCharts(bool csv);
    void showAbout();

    // LinuxCNC (main_window_linuxcnc.cpp).
    void createLinuxcncActions(QMenu *machine);
    void showLinuxcncDialog();
    bool linuxcncConnected() const;
    void cycleStartOnLinuxcnc();
    void onLinuxcncLink();
    void onLinuxcncSample(const control::ControlSample &sample);
    void onMachineMessage(bool error, const QString &text);
    QString linuxcncStateText() const;
    /// The machine file's name in LinuxCNC's refusals.
    QString linuxcncMachineName() const;
    /// Where a program is validated from: LinuxCNC's pose while it is connected and homed,
    /// else where the simulated machine stands.
    gcode::Position validationStart() const;
    /// Validates the program again unless it was last validated from `here` (within
    /// kStartToleranceMm): LinuxCNC came to rest elsewhere, or the link ended.
    void revalidateFrom(const gcode::Position &here);
    /// LinuxCNC's run times on the read-out, the status bar and the progress bar.
    void showLinuxcncRun(const control::ControlSample &sample);
    void checkLinuxcncAgain();
    /// The status bar's "elapsed / remaining" (empty when nothing is loaded).
    QString timeLabelText(const control::RunnerStatus &status) const;

    std::unique_ptr<Prompter> m_prompter;
    ProgramSession *m_session = nullptr;
    ProgramDocument *m_document = nullptr;
    ProgramEditor *m_editor = nullptr;
    LargeProgramView *m_largeView = nullptr;
    QStackedWidget *m_programStack = nullptr; ///< the editor, or the large-program page
    QLabel *m_largeBanner = nullptr;
    DiagnosticsPanel *m_diagnostics = nullptr;
    DroPanel *m_dro = nullptr;
    ChartsPanel *m_charts = nullptr;
    MachineView3D *m_view = nullptr;
    RunControls *m_run = nullptr;
    ManualControl *m_manual = nullptr;
    MdiPanel *m_mdi = nullptr;
    JogPanel *m_jog = nullptr;
    ModalStateBar *m_modalBar = nullptr;
    bool m_startWhenAnalysed = false; ///< Cycle Start waits for the validation from here
    RunPanel *m_runPanel = nullptr;
    MachineReadout *m_readout = nullptr;

    SimulationController *m_sim = nullptr;
    SimulationBackend *m_simBackend = nullptr;
    LinuxcncBackend *m_lcnc = nullptr;
    PasswordStore *m_passwords = nullptr;
    QAction *m_connectAct = nullptr, *m_disconnectAct = nullptr, *m_machineOnAct = nullptr;
    std::shared_ptr<const ManualMove> m_lcncMove; ///< the MDI line LinuxCNC runs (null: none)
    QString m_lcncManualText; ///< that line, or why the jog LinuxCNC runs was shortened
    QString m_lcncManualKey;  ///< the manual state last shown for LinuxCNC
    int m_lcncShownKey = -1;  ///< the LinuxCNC state last shown (updateRunState on a change)
    QAction *m_recheckAct = nullptr;
    std::optional<QString> m_lcncShownTimes; ///< LinuxCNC's run times last shown (none: redo)
    /// The start of the last validation asked for (analysisInput().start).
    std::optional<gcode::Position> m_validatedFrom;
    AnalysisController *m_analysis = nullptr;
    LargeFileReader *m_reader = nullptr;
    PlacementController *m_placement = nullptr;
    BudgetController *m_budgetRunner = nullptr;
    BudgetPanel *m_budget = nullptr;
    RunFromLineController *m_fromLine = nullptr;
    SourceViewer *m_viewer = nullptr;
    Autosave *m_autosave = nullptr;
    WelcomePage *m_welcome = nullptr;
    HelpDialog *m_help = nullptr;
    WorkOffsetsDialog *m_offsetsPage = nullptr;

    bool m_loading = false;       ///< the document is being replaced (not an edit)
    bool m_alarmShown = false;    ///< the alarm of this run was shown
    bool m_fitPathOnLoad = false; ///< frame the path in 3D once the opened file is analysed
    /// The 3D camera saved at the last close, for the last program reopened at start (item 11:
    /// "the view comes back"): azimuth, elevation, target x y z, distance; empty: frame it.
    QList<double> m_startCamera;
    QTimer m_revalidate;

    QMenu *m_recentMenu = nullptr;
    QLabel *m_stateLabel = nullptr, *m_lineLabel = nullptr, *m_timeLabel = nullptr,
           *m_validLabel = nullptr, *m_offsetLabel = nullptr, *m_homedLabel = nullptr;
    QProgressBar *m_progress = nullptr;
    QToolButton *m_cancel = nullptr;
    QComboBox *m_machineBox = nullptr;
    QAction *m_strictAction = nullptr;
    QList<QAction *> m_dockActions;
    std::vector<std::function<void()>> m_translators;
    bool m_statusShown = false;    ///< the state and time labels show a status
    bool m_lineShown = false;      ///< the line label shows m_shownLine
    std::uint32_t m_shownLine = 0; ///< the line of the last sample (in the program's file)
    QString m_shownFile;           ///< the subroutine file of the last sample (empty: none)
    std::uint32_t m_shownFileLine = 0;
};

} // namespace hexamill::ui
