#pragma once

#include "hexamill/gcode/program.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/pose.h"
#include "hexamill/motion/curve.h"
#include "hexamill/motion/scurve.h"

#include <compare>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hexamill::motion {

/// What bound a piece's speed (ARCHITECTURE.md §5: "limited by actuator 4 speed").
enum class LimitKind : std::uint8_t {
    None,                 ///< not a motion piece
    Feed,                 ///< the programmed F (or G93 inverse time)
    Rapid,                ///< the machine's rapid rate (G0)
    MaxFeed,              ///< the machine's maximum feed (F above it)
    ActuatorSpeed,        ///< an actuator's velocity limit through dl/ds
    ActuatorAcceleration, ///< an actuator's acceleration limit through d²l/ds² (curvature)
    ActuatorJerk,         ///< an actuator's jerk limit through d³l/ds³
    Unlimited,            ///< paper mode: programmed feed, actuator limits ignored
};

/// "F", "actuator 4 speed", ... for reports. `actuator` is 0-based.
std::string limitName(LimitKind kind, int actuator);

/// True for the kinds that name an actuator (speed, acceleration, jerk).
constexpr bool isActuatorLimit(LimitKind kind)
{
    return kind == LimitKind::ActuatorSpeed || kind == LimitKind::ActuatorAcceleration
           || kind == LimitKind::ActuatorJerk;
}

/// What bound a piece's speed, as a key (no display text): the kind and, for an actuator's
/// limit, which actuator (0-based; always 0 for the other kinds). Ordered by kind, then
/// actuator. Reports and the UI turn it into words at their edge (limitName(), tr()).
struct LimitKey
{
    LimitKind kind = LimitKind::None;
    std::uint8_t actuator = 0;

    constexpr LimitKey() = default;
    constexpr LimitKey(LimitKind k, int leg)
        : kind(k)
        , actuator(isActuatorLimit(k) ? std::uint8_t(leg) : std::uint8_t(0))
    {}
    friend constexpr auto operator<=>(const LimitKey &, const LimitKey &) = default;
};

/// limitName(key.kind, key.actuator).
std::string limitName(const LimitKey &key);

enum class PieceKind : std::uint8_t {
    Segment, ///< part of a program line or arc
    Blend,   ///< G64 corner blend between two segments
    Dwell,   ///< G4: no motion for the piece's duration
    Stop,    ///< M0/M1: no motion; a run holds here until resumed
    Event,   ///< tool change, spindle, message, tool offset: no motion, zero duration
    End,     ///< M2/M30: no motion, zero duration
};

/// One time slice of the trajectory: a jerk-limited profile along a curve parameter range.
/// 88 bytes: a plan has one or two per program line, its largest array.
struct Piece
{
    double t0 = 0.0;           ///< start time [s]
    double u0 = 0.0, u1 = 0.0; ///< parameter range on the curve (segment: mm or deg; blend: 0..1)
    Profile profile;         ///< along u − u0, over u1 − u0; duration() is the piece's duration
    std::uint32_t curve = 0; ///< segment index or blend index (by kind)
    std::uint32_t command = 0; ///< Program command index (source line/column)
    std::uint16_t tool = 0;    ///< index into Trajectory::toolOffsets()
    PieceKind kind = PieceKind::Segment;
    LimitKind limit = LimitKind::None;
    std::uint8_t actuator = 0;     ///< 0-based, when limit is an actuator's
    float feedRatio = 1.0f;        ///< planned peak speed / programmed feed (≤ 1 when slowed)
    float overrideHeadroom = 1.0f; ///< max feed-override factor the limits allow here (≥ 1)

    double duration() const { return profile.duration(); }
    double t1() const { return t0 + profile.duration(); }
    bool moves() const { return kind == PieceKind::Segment || kind == PieceKind::Blend; }
};
static_assert(sizeof(Piece) == 88, "Piece must stay compact (one or two per program line)");

/// A corner blend: the quintic from segment `from` (trimmed by `trim` at its end) to the next
/// segment (trimmed by `trim` at its start). 16 bytes: a plan has one per corner.
struct BlendRef
{
    std::uint32_t from = 0;
    double trim = 0.0; ///< the same at both ends [parameter units of each segment]

    std::uint32_t to() const { return from + 1; }
};

/// The planned state at one instant.
struct TrajectorySample
{
    double time = 0.0;      ///< planned time τ [s]
    Pose pose;              ///< tool pose [mm, rad]
    LegVector length;       ///< leg lengths [mm]
    LegVector rate;         ///< planned leg rates dl/dτ [mm/s] (the feed-forward)
    LegVector acceleration; ///< planned d²l/dτ² [mm/s²]
    double pathSpeed = 0.0; ///< tool tip speed [mm/s] (deg/s on rotary-only moves)
    std::uint32_t piece = 0;
    std::uint32_t command = 0; ///< Program command index
    std::uint32_t line = 0;    ///< source line
    std::uint16_t tool = 0;
};

/// Caches what evaluating the trajectory at nearby times reuses (the current piece's curve).
/// One per reader thread.
struct TrajectoryCursor
{
    std::size_t piece = 0;
    bool valid = false;
    Curve curve;
    Blend blend;
};

/// The whole program, time-parameterised: compact (segment geometry stays in the Program;
/// each piece keeps only its profile) and evaluated on demand at any time.
class Trajectory
{
public:
    Trajectory() = default;

    const gcode::Program &program() const { return *m_program; }
    std::shared_ptr<const gcode::Program> programPtr() const { return m_program; }
    const std::vector<Piece> &pieces() const { return m_pieces; }
    const std::vector<BlendRef> &blends() const { return m_blends; }
    const std::vector<Eigen::Vector3d> &toolOffsets() const { return m_toolOffsets; }
    const LegGeometry &geometry(std::uint16_t tool) const { return m_geometries[tool]; }
    std::size_t segmentCount() const { return m_segmentCommands.size(); }
    std::uint32_t segmentCommand(std::size_t segment) const { return m_segmentCommands[segment]; }

    double duration() const { return m_pieces.empty() ? 0.0 : m_pieces.back().t1(); }
    /// Tool-tip path length [mm] (rotary-only moves do not count).
    double pathLengthMm() const { return m_pathLengthMm; }
    /// Pose where the trajectory starts (and stays before the first piece).
    const Pose &startPose() const { return m_startPose; }

    /// The geometry of segment k (built from the Program on demand).
    Curve segmentCurve(std::size_t segment) const;
    /// The blend curve of blend k.
    Blend blendCurve(std::size_t blend) const;

    /// Index of the piece active at time t (the last piece with t0 ≤ t); `hint` speeds up
    /// sequential access.
    std::size_t pieceAt(double t, std::size_t hint = 0) const;

    /// State at time t (clamped to [0, duration]).
    void sample(double t, TrajectorySample &out, TrajectoryCursor &cursor) const;
    /// Pose at the parameter u of a piece (for drawing and validation).
    Pose poseAt(std::size_t piece, double u, TrajectoryCursor &cursor) const;
    /// Pose at the end of a piece.
    Pose endPose(std::size_t piece, TrajectoryCursor &cursor) const;

private:
    friend class TrajectoryBuilder;
    PoseJet jetAt(const Piece &piece, double u, TrajectoryCursor &cursor) const;

    std::shared_ptr<const gcode::Program> m_program;
    std::vector<Piece> m_pieces;
    std::vector<BlendRef> m_blends;
    std::vector<std::uint32_t> m_segmentCommands; ///< segment -> motion command
    /// Segments whose start is not the previous command's end (after a tool offset change the
    /// tool tip is reinterpreted): (segment, start pose).
    std::vector<std::pair<std::uint32_t, gcode::Position>> m_startOverrides;
    std::vector<Eigen::Vector3d> m_toolOffsets;
    std::vector<LegGeometry> m_geometries;
    Pose m_startPose;
    double m_pathLengthMm = 0.0;
};

} // namespace hexamill::motion
