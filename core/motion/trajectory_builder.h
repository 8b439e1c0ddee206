#pragma once

// Internal to the motion stage: the planner's working state, shared by planner.cpp (segments,
// blends, pieces, look-ahead) and planner_bounds.cpp (the per-piece speed bounds).

#include "hexamill/motion/planner.h"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hexamill::motion {

/// Builds a Trajectory (friend of the class). One instance per planTrajectory() call.
class TrajectoryBuilder
{
public:
    TrajectoryBuilder(std::shared_ptr<const gcode::Program> program, const MachineModel &machine,
                      const PlanOptions &options)
        : m_machine(machine)
        , m_options(options)
    {
        m_traj = std::make_shared<Trajectory>();
        m_traj->m_program = std::move(program);
    }

    PlanResult run();

private:
    /// Per-segment data needed while planning (transient).
    struct SegmentInfo
    {
        double length = 0.0;
        double feed = 0.0;      ///< parameter units per second
        double tolerance = 0.0; ///< blend tolerance at its end [mm], 0 = exact stop
        double trimStart = 0.0, trimEnd = 0.0;
        LimitKind feedKind = LimitKind::Feed;
        std::uint16_t tool = 0;
        bool rotaryOnly = false;
        bool breakBefore = true;      ///< no blend with the previous segment possible
        std::int32_t blendAfter = -1; ///< index of the blend to the next segment
    };
    /// Per-piece planning bounds (transient).
    struct PieceBound
    {
        double v = 0.0;         ///< speed bound
        double scale = 1.0;     ///< d(arclength)/d(piece parameter) at both ends
        float a = 0.f, j = 0.f; ///< acceleration, jerk bounds (floats, as the profile stores)
        /// Feed-override headroom at the speed bound: cruising, and accelerating at (a, j).
        float headCruise = 1.f, headAccel = 1.f;
    };
    /// The modal state collectSegments() carries from command to command.
    struct CollectState
    {
        gcode::Position pos{};
        std::uint16_t tool = 0;
        double tolerance = 0.0; ///< G61 until the program says G64
        bool broken = true;     ///< the next segment cannot blend with the previous
        bool pendingOverride = false;
    };
    /// A moving piece's curve and what the speed bounds start from (planner_bounds.cpp).
    struct PieceCurve;
    /// The piece's samples and the bounds on the legs' derivatives (planner_bounds.cpp).
    struct PieceRates;

    void collectSegments();
    /// One motion command: a SegmentInfo (nothing for a move of zero length).
    void addSegment(std::uint32_t index, const gcode::Command &cmd, CollectState &state);
    /// A tool offset change: the tool tip is reinterpreted, the platform stays.
    void changeToolOffset(std::uint32_t index, const gcode::Command &cmd, CollectState &state);
    /// A non-motion piece to insert before the next segment.
    void addEvent(std::uint32_t index, PieceKind kind, double seconds, std::uint16_t tool);
    void computeBlends();
    void buildPieces();
    void computeBounds();
    /// Junction speeds, then the profiles (or the paper's constant speeds), then the times.
    void planSpeeds();
    void planPaperSpeeds();
    /// Backward and forward passes: junction speeds every piece can reach and leave from.
    void lookAhead(std::vector<double> &junction, const std::vector<double> &kappa) const;
    /// The S-curve profile of every moving piece between its junction speeds (in parallel).
    void planProfiles(const std::vector<double> &junction, const std::vector<double> &kappa);
    bool progress(double fraction)
    {
        if (!m_options.progress)
            return true;
        if (!m_options.progress(fraction))
            m_cancelled = true;
        return !m_cancelled;
    }
    std::uint16_t toolIndex(const Eigen::Vector3d &c);
    void warn(std::uint32_t command, const std::string &code, const std::string &message);

    // planner_bounds.cpp
    PieceBound boundsFor(Piece &piece, std::size_t index, PieceChecker *checker) const;
    PieceCurve pieceCurve(const Piece &piece) const;
    PieceRates sampleRates(const Piece &piece, const PieceCurve &pc) const;
    /// The speed bound and what decides it (sets piece.limit, actuator, feedRatio).
    double speedBound(Piece &piece, const PieceCurve &pc, const PieceRates &rates) const;
    /// The acceleration and jerk bounds at speed bound v, and the feed-override headroom.
    void accelerationBounds(const PieceRates &rates, PieceBound &out) const;

    const MachineModel &m_machine;
    PlanOptions m_options;
    std::shared_ptr<Trajectory> m_traj;
    std::vector<SegmentInfo> m_segments;
    /// Non-motion pieces to insert before segment k (k = segment count: after the last).
    std::vector<std::pair<std::uint32_t, Piece>> m_events;
    std::vector<PieceBound> m_bounds;
    std::vector<Diagnostic> m_diagnostics;
    bool m_cancelled = false;
};

} // namespace hexamill::motion
