#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/stock.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <array>
#include <memory>
#include <optional>

namespace hexamill::ui {

struct AnalysisInput;
struct AnalysisResult;

/// The state of the operator's session that is not a widget: the machine in use (and its
/// file), its work offset and tool table, the strict-rate setting, the analysis result on
/// show, the revisions that tell whether that result still belongs to the text, and whether
/// it is loaded into the simulation. The machine, offsets, tools and strictness are kept in
/// QSettings as they change. The main window owns one and shows what it holds; nothing here
/// touches a widget, so what makes a program ready to run is decided in one place.
class ProgramSession : public QObject
{
    Q_OBJECT

public:
    /// Whether the program can run, and if not, why (readiness()).
    enum class Readiness {
        Ready,      ///< a valid program is analysed, unchanged since, and loaded to run
        NoProgram,  ///< nothing has been analysed and no analysis is running
        Validating, ///< an analysis is running
        Edited,     ///< the text changed after the result on show was requested
        Invalid,    ///< the result on show has errors (firstError() says which)
        NotLoaded,  ///< valid, but the simulation still runs the previous program
    };
    Q_ENUM(Readiness)

    explicit ProgramSession(QObject *parent = nullptr);
    ~ProgramSession() override;

    // ---- Machine, work offset, tools, strictness ---------------------------------------
    const MachineModel &machine() const { return m_machine; }
    /// The machine file in use (empty: the built-in machine).
    const QString &machineFile() const { return m_machineFile; }
    /// The settings of the last session: strictness, the machine file (if it still loads, else
    /// the built-in machine stays), its work offset and tool table.
    void restore();
    /// Uses `machine`, read from `file` (empty: built-in): remembers it among the recent
    /// machines and as the one in use, and loads the work offset and tool table kept for it.
    void setMachine(const MachineModel &machine, const QString &file);
    /// Machine files used before (most recent first), as remembered in the settings.
    static QStringList recentMachineFiles();

    /// The work offsets: the origins of G54 ... G59.3 (index 0 ... 8) in machine coordinates,
    /// X Y Z [mm], A B C [deg], as the Work Offsets page edits them, and the G92 offset a
    /// program starts with (LinuxCNC keeps G92 from one program to the next). G54 is the
    /// program's stored placement when the open program has one (programPlacement()).
    using WorkOffsets = std::array<gcode::Position, 9>;
    WorkOffsets workOffsets() const;
    const gcode::Position &g92() const { return m_g92; }
    /// G54 as it applies (the program's placement, else the machine's own).
    gcode::Position workOffset() const { return workOffsets()[0]; }
    /// Sets G54 (through setWorkOffsets).
    void setWorkOffset(const gcode::Position &offset);
    /// Uses and remembers offsets: G54 goes to the program's placement when it has one, the
    /// rest (and G54 otherwise) to the machine's table in the settings.
    void setWorkOffsets(const WorkOffsets &offsets, const gcode::Position &g92);
    /// "G54" ... "G59", "G59.1" ... "G59.3" for index 0 ... 8.
    static QString systemName(int index);

    // ---- The placement stored with a program (Place on the Machine) ---------------------
    /// The program in the editor is `path` (empty: unsaved): its stored placement on this
    /// machine, if any, becomes G54; else G54 is the machine's own. True when it has one.
    bool setProgram(const QString &path);
    /// Stores `offset` as the open program's placement on this machine and uses it as G54
    /// (an unsaved program: used, not stored).
    void setProgramPlacement(const gcode::Position &offset);
    /// The open program's placement (G54 while it is open), if it has one.
    const std::optional<gcode::Position> &programPlacement() const { return m_placement; }
    /// The settings key of a program's placement on a machine (for tests).
    static QString placementKey(const QString &machineFile, const QString &programPath);

    // ---- The stock stored with a program (Program ▸ Stock…) ------------------------------
    /// The operator's stock for the open program (work coordinates), if any; without it the
    /// analysis takes the program's STOCK comment or its extents.
    const std::optional<validate::StockBox> &programStock() const { return m_stock; }
    /// Sets (nullopt: clears) the open program's stock, stored with the program on every
    /// machine (an unsaved program: used, not stored).
    void setProgramStock(const std::optional<validate::StockBox> &stock);
    /// The settings key of a program's stock (for tests).
    static QString stockKey(const QString &programPath);

    const gcode::ToolTable &tools() const { return m_tools; }
    /// Saves the tool table beside the machine and uses it; false with `error` set when it
    /// could not be saved (it is used all the same).
    bool setTools(const gcode::ToolTable &tools, QString *error);
    bool strict() const { return m_strict; }
    /// The strict rate check on or off (remembered).
    void setStrict(bool on);
    /// Puts the machine, work offset, tools and strictness into an analysis request.
    void fillInput(AnalysisInput &input) const;

    // ---- Analysis result and revisions --------------------------------------------------
    /// The text changed (an edit or another program).
    void textChanged() { ++m_textRevision; }
    /// An analysis of the current text was requested.
    void analysisRequested() { m_requestedRevision = m_textRevision; }
    /// The result of the last requested analysis.
    void setResult(std::shared_ptr<const AnalysisResult> result);
    /// No result on show (another program is being opened).
    void clearResult() { m_result.reset(); }
    const std::shared_ptr<const AnalysisResult> &result() const { return m_result; }
    /// The planned trajectory of the result on show (null: none, or planning failed).
    std::shared_ptr<const motion::Trajectory> trajectory() const;
    /// The planned trajectory of an analysis result (null when planning failed): the one place
    /// that knows where the result keeps it.
    static std::shared_ptr<const motion::Trajectory> trajectoryOf(const AnalysisResult &result);
    /// The first error of the result on show (null: none).
    const Diagnostic *firstError() const;

    // ---- The simulation -----------------------------------------------------------------
    /// Whether the result on show is loaded into the simulation (to run it).
    bool runLoaded() const { return m_runLoaded; }
    void setRunLoaded(bool loaded) { m_runLoaded = loaded; }
    /// A result waits for the running program to end before it is loaded.
    bool loadPending() const { return m_pendingLoad; }
    void setLoadPending(bool pending) { m_pendingLoad = pending; }
    /// Whether Cycle Start may run the program; `analysing`: an analysis is in flight.
    Readiness readiness(bool analysing) const;

private:
    void loadMachineSettings(const QString &file);
    void loadProgramStock();

    MachineModel m_machine;
    QString m_machineFile;
    WorkOffsets m_table{}; ///< the machine's own offsets (the settings)
    gcode::Position m_g92{};
    QString m_programPath; ///< canonical path of the open program (empty: none or unsaved)
    std::optional<gcode::Position> m_placement;
    std::optional<validate::StockBox> m_stock;
    gcode::ToolTable m_tools;
    bool m_strict = false;

    std::shared_ptr<const AnalysisResult> m_result;
    quint64 m_textRevision = 0;         ///< bumped by every edit
    quint64 m_analysedRevision = ~0ull; ///< the revision the shown result belongs to
    quint64 m_requestedRevision = ~0ull;
    bool m_runLoaded = false;
    bool m_pendingLoad = false;
};

} // namespace hexamill::ui
