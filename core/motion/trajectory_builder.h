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
    /// planStreaming(): the same plan in windows (planner_stream.cpp).
    StreamResult runStreaming(const StreamOptions &stream, PlanSink &sink);

private:
    /// Per-segment data needed while planning (transient: freed once the pieces are made).
    /// 32 bytes; a segment's blends (and how much they trim from it) are the BlendRefs whose
    /// `from` it is or precedes.
    struct SegmentInfo
    {
        double length = 0.0;
        double feed = 0.0;      ///< parameter units per second
        double tolerance = 0.0; ///< blend tolerance at its end [mm], 0 = exact stop
        LimitKind feedKind = LimitKind::Feed;
        std::uint16_t tool = 0;
        bool rotaryOnly = false;
        bool breakBefore = true; ///< no blend with the previous segment possible
    };
    /// Per-piece planning bounds (transient). Not kept in an array beside the pieces: while the
    /// plan is made, a moving piece's own fields hold them (storeBound(), boundOf()), so that
    /// the plan's peak memory has no second per-piece array. Before its bounds, a piece holds its
    /// feed (storeFeed()); planProfiles() replaces all of it with the profile, and planSpeeds()
    /// sets the start times last.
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
    /// One command of collectSegments(); false at the program's end (M2/M30).
    bool collectCommand(std::uint32_t index, CollectState &state);
    /// One motion command: a SegmentInfo (nothing for a move of zero length).
    void addSegment(std::uint32_t index, const gcode::Command &cmd, CollectState &state);
    /// A tool offset change: the tool tip is reinterpreted, the platform stays.
    void changeToolOffset(std::uint32_t index, const gcode::Command &cmd, CollectState &state);
    /// A non-motion piece to insert before the next segment.
    void addEvent(std::uint32_t index, PieceKind kind, double seconds, std::uint16_t tool);
    void computeBlends();
    /// How much the blend at the corner after segment k trims from both segments (0: none).
    double blendTrim(std::size_t k) const;
    /// Pieces a segment's range [u0, u1] is planned as.
    int partsOf(double u0, double u1) const;
    /// The pieces of segment k over [u0, u1], then its blend into k + 1 (blend ≥ 0).
    void pushSegmentPieces(std::size_t k, double u0, double u1, std::ptrdiff_t blend);
    void buildPieces();
    void computeBounds();
    /// Junction speeds, then the profiles (or the paper's constant speeds), then the times.
    void planSpeeds();
    void planPaperSpeeds(std::size_t count);
    /// Backward and forward passes: junction speeds every piece can reach and leave from.
    void lookAhead(std::vector<double> &junction) const;
    /// The S-curve profile of moving pieces [0, count) between their junction speeds (in
    /// parallel); `in0` is the speed at the start of piece 0. False: a profile could not meet
    /// its end speed.
    bool planProfiles(const std::vector<double> &junction, std::size_t count, double in0);
    /// The look-ahead's steps on moving piece p: the speed it may start with to end at
    /// `after` (backward), and the speed it can reach at its end from `before` (forward; in
    /// piece p + 1's units, as the junction after it).
    double backwardIn(std::size_t p, double after) const;
    double forwardOut(std::size_t p, double before) const;
    /// The junction speed after piece p before the look-ahead (p + 1 must exist).
    double junctionBound(std::size_t p) const;
    /// The error for a profile that could not meet its end speed (once per plan).
    void addInfeasibleError();
    /// Pieces p and p + 1 join without a stop (one segment's parts, or a blend and its
    /// segments).
    bool connected(std::size_t p) const;
    /// Multiplies a speed in piece p's units at its end into piece p + 1's units (1 where they
    /// do not join). Reads the bounds stored in the pieces: before planProfiles() only.
    double kappa(std::size_t p) const;

    /// The transient fields of a moving piece (see PieceBound): the feed [parameter units/s]
    /// in profile.tCruise and its kind in limit, until computeBounds(); then the bound: v in
    /// profile.vp, a and j in profile.amax and jmax, scale in profile.v1, headCruise in
    /// overrideHeadroom and headAccel in t0.
    static void storeFeed(Piece &piece, double feed, LimitKind kind)
    {
        piece.profile.tCruise = feed;
        piece.limit = kind;
    }
    static void storeBound(Piece &piece, const PieceBound &b)
    {
        piece.profile.vp = b.v;
        piece.profile.v1 = b.scale;
        piece.profile.amax = b.a;
        piece.profile.jmax = b.j;
        piece.overrideHeadroom = b.headCruise;
        piece.t0 = b.headAccel;
    }
    static PieceBound boundOf(const Piece &piece)
    {
        return {piece.profile.vp,   piece.profile.v1,       piece.profile.amax,
                piece.profile.jmax, piece.overrideHeadroom, float(piece.t0)};
    }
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

    // planner_stream.cpp: the window's state (local indices; the window's segment k is the
    // program's segment m_segBase + k, its blend b the program's blend m_blendBase + b).
    struct Stream
    {
        std::uint32_t command = 0; ///< next command to collect
        CollectState collect;
        bool collected = false;  ///< every command collected (or the program ended)
        std::size_t blended = 0; ///< junctions after segments [0, blended) decided
        std::size_t pieced = 0;  ///< segments [0, pieced) made into pieces
        std::size_t nextBlend = 0, nextEvent = 0;
        double trimStart = 0.0;  ///< trim at the start of segment `pieced`
        std::size_t bounded = 0; ///< window pieces [0, bounded) bounded
        std::size_t segBase = 0, blendBase = 0, pieceBase = 0;
        double time = 0.0;      ///< start time of the window's first piece
        double in0 = 0.0;       ///< final junction speed before the window's first piece
        double closedAt = -1.0; ///< backward speed assumed there by the last window (< 0: none)
        bool infeasible = false;
    };
    bool streamStep(const StreamOptions &stream, PlanSink &sink, StreamResult &result);
    void streamCollect(std::size_t batch);
    void streamBlend();
    void streamPieces();
    void streamBound(PlanSink &sink);
    /// The last junction of the window whose backward speed does not depend on what follows
    /// (−1: none within `scan` pieces of its end); `exact`: proven without the reach bound.
    std::ptrdiff_t closingJunction(std::size_t scan, bool &exact) const;
    /// Plans window pieces [0, last] (junction speed `closing` after `last`) and hands them
    /// over; false when the window's start contradicts the last window's closing speed.
    bool streamPlan(std::size_t last, double closing, PlanSink &sink);
    void streamDrop(std::size_t count);
    Stream m_stream;

    const MachineModel &m_machine;
    PlanOptions m_options;
    std::shared_ptr<Trajectory> m_traj;
    std::vector<SegmentInfo> m_segments;
    /// Non-motion pieces to insert before segment k (k = segment count: after the last).
    std::vector<std::pair<std::uint32_t, Piece>> m_events;
    std::vector<Diagnostic> m_diagnostics;
    bool m_cancelled = false;
};

} // namespace hexamill::motion
