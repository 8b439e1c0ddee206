#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/motion/trajectory.h"

#include <Eigen/Core>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace hexamill::validate {

struct ValidateOptions
{
    /// The paper's rule: a feed move whose programmed feed asks an actuator for more speed
    /// than it has is an error. Default: the planner slows it down and warns.
    bool strict = false;
    /// Plan like the paper (no actuator-aware planning); see motion::PlanOptions::paperMode.
    bool paperMode = false;
    unsigned threads = 0; ///< 0 = all cores
    /// Diagnostics of one code beyond this are counted in a final note, not listed.
    std::size_t maxDiagnosticsPerCode = 200;
    std::function<bool(double)> progress; ///< fraction done; return false to cancel
    /// validateReport() only: how the plan is windowed (motion::StreamOptions).
    motion::StreamOptions stream;
};

/// Extremes of one leg over the whole program.
struct LegSummary
{
    double minMm = 0.0, maxMm = 0.0;
    double marginMm = 0.0;        ///< smallest distance to either stroke end (< 0: violated)
    std::uint32_t marginLine = 0; ///< where that happens
};

/// How many pieces (and how much time) each limit bound.
struct LimitUse
{
    std::size_t pieces = 0;
    double seconds = 0.0;
};

/// The whole program at a glance. Its lines (worstStrokeLine, LegSummary::marginLine, ...) are
/// lines of the program's own file: a command of a subroutine file counts at its call's line.
struct Summary
{
    bool valid = false;
    std::size_t errors = 0, warnings = 0;
    double cycleTimeS = 0.0;
    double pathLengthMm = 0.0;
    std::size_t lines = 0, motions = 0;
    Eigen::Vector3d envelopeMin = Eigen::Vector3d::Zero(); ///< tool tip [mm]
    Eigen::Vector3d envelopeMax = Eigen::Vector3d::Zero();
    Eigen::Vector3d anglesMinRad = Eigen::Vector3d::Zero(); ///< A B C [rad]
    Eigen::Vector3d anglesMaxRad = Eigen::Vector3d::Zero();
    std::array<LegSummary, 6> legs{};
    double worstStrokeMarginMm = 0.0;
    int worstStrokeLeg = 0; ///< 0-based
    std::uint32_t worstStrokeLine = 0;
    double worstJointMarginRad = 0.0; ///< smallest margin to a joint angle limit [rad]
    std::uint32_t worstJointLine = 0;
    double maxConditionNumber = 0.0;
    std::uint32_t maxConditionLine = 0;
    double minLegClearanceMm = 0.0; ///< smallest surface gap between two legs
    std::uint32_t minLegClearanceLine = 0;
    std::array<int, 2> minLegClearancePair{0, 1};
    /// What bound the moving pieces' speed -> how many pieces and how long.
    std::map<motion::LimitKey, LimitUse> bindingLimits;
    double slowedSeconds = 0.0; ///< time in pieces an actuator limit slowed below F
};

/// Summary::bindingLimits in the order reports list them (JSON, CLI text, the UI): by
/// motion::limitName(), as when the names were the keys.
std::vector<std::pair<motion::LimitKey, LimitUse>> bindingLimitsInReportOrder(const Summary &s);

/// Everything validation found about a program on a machine. The trajectory it was found on is
/// motion's output, beside the report (Validation), not in it.
struct Report
{
    std::shared_ptr<const gcode::Program> program;
    std::vector<Diagnostic> diagnostics; ///< front end + planner + checks, sorted by line
    Summary summary;
    /// Per trajectory piece: the smallest stroke margin of any leg on it [mm] (< 0 violated),
    /// for colouring the path.
    std::vector<float> pieceStrokeMargin;
    bool planned = false; ///< the program was planned: the summary's figures are filled in
    bool cancelled = false;

    bool valid() const { return summary.valid; }
};

/// The pipeline's two outputs side by side: motion's trajectory (what a run executes and the
/// 3D view draws) and validation's report on it.
struct Validation
{
    std::shared_ptr<const motion::Trajectory> trajectory; ///< null when cancelled
    Report report;
};

/// Program -> motion::planTrajectory -> Trajectory -> checks -> Report. Checks stroke limits
/// of every leg between any two points (rigorous bounds with adaptive subdivision), joint angle
/// limits and actuator rates (strict mode) on the planner's own samples (a PieceChecker per
/// worker), then the singularity margin and leg-to-leg clearance, plus the planner's
/// slow-downs. Cancelled through ValidateOptions::progress: no trajectory, report.cancelled.
Validation validateProgram(std::shared_ptr<const gcode::Program> program,
                           const MachineModel &machine, const ValidateOptions &options = {});

/// How validateReport() went: the planner's windows, and whether it fell back to the whole
/// trajectory (a window's closing speed was not confirmed: never seen, see ARCHITECTURE §5).
struct StreamReportStats
{
    motion::StreamStats plan;
    bool fellBack = false;
};

/// The report of validateProgram(), identical in every field but pieceStrokeMargin (left
/// empty), made by planning and checking in bounded windows (motion::planStreaming()): beyond
/// the Program it keeps only the summary, the diagnostics it lists (capped per code), the open
/// slow-down run and the findings of the command being checked. For everything that needs only
/// the report (`hexamill validate`).
Report validateReport(std::shared_ptr<const gcode::Program> program, const MachineModel &machine,
                      const ValidateOptions &options = {}, StreamReportStats *stats = nullptr);

/// Parses a file and validateReport()s it. An unreadable file gives a report with one error.
Report validateFileReport(const std::string &path, const MachineModel &machine,
                          const gcode::ParseOptions &parseOptions,
                          const ValidateOptions &options = {}, StreamReportStats *stats = nullptr);

/// Parse options for a machine: start and G28 at the machine's home, its tool offset, and
/// the work offset (G54) given from outside (X Y Z [mm], A B C [deg]).
gcode::ParseOptions parseOptionsFor(const MachineModel &machine,
                                    const gcode::Position &workOffset = {});

/// Parses a file and validates it. An unreadable file gives a report with one error.
Validation validateFile(const std::string &path, const MachineModel &machine,
                        const gcode::ParseOptions &parseOptions,
                        const ValidateOptions &options = {});

/// Report as JSON text (stable field names, documented in README; angles in degrees).
std::string reportToJson(const Report &report);

} // namespace hexamill::validate
