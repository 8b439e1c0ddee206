#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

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

    const gcode::Position &workOffset() const { return m_workOffset; }
    /// Uses and remembers (for the machine in use) a work offset: X Y Z [mm], A B C [deg].
    void setWorkOffset(const gcode::Position &offset);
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

    MachineModel m_machine;
    QString m_machineFile;
    gcode::Position m_workOffset{};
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
