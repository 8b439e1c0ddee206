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

/// Time-parameterises a whole program within every actuator's velocity, acceleration and
/// jerk limit (ARCHITECTURE.md §5): segments -> G64 blends -> pieces with speed bounds mapped
/// through the kinematics -> look-ahead (backward and forward passes) -> S-curve profiles.
/// The trajectory never asks a leg for more than its limits (on the exact curves; bounds are
/// rigorous, not sampled).
PlanResult planTrajectory(std::shared_ptr<const gcode::Program> program,
                          const MachineModel &machine, const PlanOptions &options = {});

} // namespace hexamill::motion
