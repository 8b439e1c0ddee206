#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/legs.h"
#include "hexamill/motion/trajectory.h"

#include <functional>
#include <memory>
#include <vector>

namespace hexamill::motion {

/// One sample the planner took on a piece: where, the pose there and the legs.
struct PieceSample
{
    double u = 0.0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< tool tip [mm]
    Eigen::Vector3d th = Eigen::Vector3d::Zero(); ///< angles [rad]
    LegRates legs;
};

/// What the planner knows about a moving piece when it has bounded it: its curve, the curve's
/// derivative bounds and the samples it took (first at u0, last at u1, increasing). Lets the
/// validator check the piece without building its curve or sampling it again. Every pointer is
/// valid during the PieceChecker::checkPiece() call only.
struct PieceVisit
{
    std::size_t index = 0; ///< piece index in the trajectory being built
    const Piece *piece = nullptr;
    const LegGeometry *geometry = nullptr;
    const std::function<PoseJet(double)> *jet = nullptr;
    const JetBounds *bounds = nullptr;
    /// rotationDerivativeBounds(*bounds), and the leg curvature bounds from the samples' lower
    /// length bound (as checkPiece() would compute them: handed over so it need not).
    const std::array<double, 3> *rotationBounds = nullptr;
    const LegCurvatureBounds *curvature = nullptr;
    const PieceSample *samples = nullptr;
    std::size_t sampleCount = 0;
    double curveLength = 0.0; ///< length of a segment piece's whole segment curve (blends: 0)
};

/// Checks that run inside the planner on its own samples of every moving piece (validation
/// checks strokes, joints and rates there: no second pass over the path). One object per
/// worker thread, holding that worker's state; see PlanOptions::checkerFor.
class PieceChecker
{
public:
    virtual ~PieceChecker() = default;
    /// One moving piece, just bounded. Called from the worker's own thread only, once for each
    /// moving piece of the worker's contiguous chunk, in increasing piece order.
    virtual void checkPiece(const PieceVisit &visit) = 0;
    /// The worker's chunk of pieces [begin, end), before its first checkPiece() call (once;
    /// lets a checker size what it keeps per piece).
    virtual void beginChunk(std::size_t begin, std::size_t end)
    {
        (void) begin;
        (void) end;
    }

protected:
    PieceChecker() = default;
    PieceChecker(const PieceChecker &) = default;
    PieceChecker &operator=(const PieceChecker &) = default;
};

struct PlanOptions
{
    /// The paper's set-up: the plain interpolated profile at the programmed feed, no actuator
    /// limits, no blending, instant velocity changes. For comparison only.
    bool paperMode = false;
    /// Worker threads for the per-piece work (0 = all cores; at most this many checkers).
    unsigned threads = 0;
    /// Longest piece a segment is planned as [mm or deg]; longer ones are split so that each
    /// part runs as fast as its own kinematics allow.
    double maxPieceLength = 25.0;
    /// Called now and then with the fraction done; return false to cancel.
    std::function<bool(double)> progress;
    /// The checker of worker `w` (0 ... workerCount(pieces, threads) − 1), owned by the caller
    /// and alive until planTrajectory() returns. Asked once per worker, on the calling thread,
    /// before any piece is bounded; empty: no checks. The trajectory does not depend on it.
    std::function<PieceChecker &(unsigned worker)> checkerFor;
};

struct PlanResult
{
    std::shared_ptr<const Trajectory> trajectory;
    std::vector<Diagnostic> diagnostics;
    bool cancelled = false;
};

/// What a streaming plan (planStreaming()) hands its consumer, window by window. Every call
/// comes from the planning thread; the pointers are valid during the call only.
class PlanSink
{
public:
    virtual ~PlanSink() = default;
    /// Pieces [first, first + count) (global indices) have been bounded and checked by the
    /// PieceCheckers: kind, command, tool, limit, actuator and feedRatio are final, the profile
    /// and t0 are not yet. In order, each piece once.
    virtual void bounded(std::size_t first, const Piece *pieces, std::size_t count)
    {
        (void) first;
        (void) pieces;
        (void) count;
    }
    /// Pieces [first, first + count) are final (profile, t0; `curve` is the whole program's
    /// segment or blend index): exactly what planTrajectory() gives them. In order, each once.
    virtual void planned(std::size_t first, const Piece *pieces, std::size_t count) = 0;
    /// The planner's diagnostics, in the order planTrajectory() lists them.
    virtual void diagnostic(Diagnostic &&d) = 0;

protected:
    PlanSink() = default;
    PlanSink(const PlanSink &) = default;
    PlanSink &operator=(const PlanSink &) = default;
};

/// How planStreaming() windows the plan (ARCHITECTURE.md §5, "Streaming").
struct StreamOptions
{
    /// Segments collected (and so, about, pieces bounded) per step; a window is planned once
    /// it holds a closing junction.
    std::size_t batchSegments = 1u << 15;
    /// How far back from a window's end a closing junction is looked for [pieces] (0: twice
    /// the pieces of a step). No closing junction there: the window grows by another step.
    std::size_t scanPieces = 0;
    /// A window beyond this many pieces is counted in StreamStats::oversizedWindows (it keeps
    /// growing: in the worst case to the whole plan).
    std::size_t largeWindowPieces = 1u << 20;
    /// Tests only: close every window at its last known junction whatever it depends on, so
    /// that the verification must catch the wrong guesses (StreamResult::verified false).
    bool closeAnywhere = false;
};

/// What a streaming plan found about its own windows.
struct StreamStats
{
    std::size_t windows = 0;          ///< windows planned
    std::size_t largestWindow = 0;    ///< most pieces held at once
    std::size_t grownWindows = 0;     ///< steps that found no closing junction
    std::size_t oversizedWindows = 0; ///< steps with more than largeWindowPieces held
    std::size_t exactClosures = 0;    ///< closed where the speed is proven in floating point
    std::size_t boundClosures = 0;    ///< closed on the reach bound (checked afterwards)
};

struct StreamResult
{
    bool cancelled = false;
    /// Every window's closing speed was confirmed by the next window (always, unless the
    /// reach bound was wrong): the plan is planTrajectory()'s. False: stopped, nothing valid.
    bool verified = true;
    double duration = 0.0;     ///< Trajectory::duration()
    double pathLengthMm = 0.0; ///< Trajectory::pathLengthMm()
    Pose startPose;            ///< Trajectory::startPose()
    LegGeometry startGeometry; ///< Trajectory::geometry(0)
    std::size_t pieces = 0;
    StreamStats stats;
};

/// The plan of planTrajectory(), bit for bit, made in bounded windows and handed to `sink`
/// piece by piece instead of kept: memory does not grow with the program (beyond the
/// Program). Windows close at junctions whose speed does not depend on what follows
/// (ARCHITECTURE.md §5, "Streaming"); each is confirmed by the next window.
StreamResult planStreaming(std::shared_ptr<const gcode::Program> program,
                           const MachineModel &machine, const PlanOptions &options,
                           const StreamOptions &stream, PlanSink &sink);

/// Time-parameterises a whole program within every actuator's velocity, acceleration and
/// jerk limit (ARCHITECTURE.md §5): segments -> G64 blends -> pieces with speed bounds mapped
/// through the kinematics -> look-ahead (backward and forward passes) -> S-curve profiles.
/// The trajectory never asks a leg for more than its limits (on the exact curves; bounds are
/// rigorous, not sampled).
PlanResult planTrajectory(std::shared_ptr<const gcode::Program> program,
                          const MachineModel &machine, const PlanOptions &options = {});

} // namespace hexamill::motion
