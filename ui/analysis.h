#pragma once

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/stock.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hexamill::ui {

/// What to analyse: a file on disk (fast path, memory-mapped) or a text buffer, on a machine.
struct AnalysisInput
{
    QString filePath; ///< read from disk when `text` is null
    QByteArray text;  ///< the editor's text (when it has unsaved changes)
    QString fileName; ///< for diagnostics; its folder is searched first for subroutine files
    /// Further folders searched for the files of `o<name> call` (gcode::ParseOptions).
    std::vector<std::string> subroutinePath;
    MachineModel machine;
    /// The origins of G54 ... G59.3 and the G92 offset the program starts with.
    std::array<gcode::Position, 9> workOffsets{};
    gcode::Position g92{};
    gcode::ToolTable tools;
    bool strict = false;
    /// Where the machine stands (machine coordinates, mm and deg): the program starts there.
    /// Empty: at the machine's home.
    std::optional<gcode::Position> start;
    /// The operator's stock for this program (work coordinates); empty: from the program.
    std::optional<validate::StockBox> operatorStock;
};

/// The outcome: motion's trajectory (what a run executes and the 3D view draws), the
/// validation report on it (program, diagnostics, summary, path margins) and the workspace at
/// the program's mid orientation for the 3D view.
struct AnalysisResult
{
    std::shared_ptr<const motion::Trajectory> trajectory; ///< never null in a delivered result
    validate::Report report;
    validate::Workspace workspace;
    double seconds = 0.0;
    quint64 id = 0;
    /// The work offset it was validated with: the one in effect at its first move (the origin
    /// of its coordinate system plus G92), that system (0 = G54 ... 8 = G59.3) and whether a
    /// G92/G52 offset is part of it.
    gcode::Position workOffset{};
    int coordSystem = 0;
    bool g92 = false;
    /// The stock: the operator's, else the program's STOCK comment, else its cutting moves'
    /// extents (validate::stockFromExtents), in work coordinates, placed by `stockFrame` (the
    /// frame of the first move). Problems with it are warnings in the report.
    std::optional<validate::StockBox> stock;
    validate::StockSource stockSource = validate::StockSource::None;
    validate::StockFrame stockFrame;
};

/// Parses and validates programs in the background (QtConcurrent on the pure core functions,
/// with copied inputs): progress and cancel through the future, results by signal in the GUI
/// thread. A new request cancels the one in flight. Never processEvents().
class AnalysisController : public QObject
{
    Q_OBJECT

public:
    explicit AnalysisController(QObject *parent = nullptr);
    ~AnalysisController() override;

    /// Starts an analysis; returns its id (results of older ids are dropped).
    quint64 analyse(const AnalysisInput &input);
    void cancel();
    bool running() const;
    /// Blocks until the current analysis (if any) ends - for tests and shutdown.
    void waitForFinished();

    /// The work itself, synchronous (also used by tests). `progress` gets 0..1 and returns
    /// false to cancel; then nullptr is returned.
    static std::shared_ptr<AnalysisResult> run(const AnalysisInput &input,
                                               const std::function<bool(double)> &progress);

signals:
    void progress(double fraction);
    void finished(std::shared_ptr<const hexamill::ui::AnalysisResult> result);
    void cancelled();

private:
    QFutureWatcher<std::shared_ptr<AnalysisResult>> m_watcher;
    quint64 m_nextId = 1;
    quint64 m_currentId = 0;
};

/// Gives the calling thread (a pool thread doing background work: analysis, file reading,
/// geometry) a lower CPU priority than the GUI thread, so that on a machine with few cores the
/// window stays responsive while both cores validate. Threads it starts inherit it. Linux:
/// nice +5 for this thread only (raising niceness needs no privilege); elsewhere nothing.
void lowerBackgroundThreadPriority();

} // namespace hexamill::ui
