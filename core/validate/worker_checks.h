#pragma once

// Internal to the validation stage: the checks that run inside the planner, one WorkerChecks
// per planning worker, and what they accumulate until validateProgram() merges it.

#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "validate/piece_check.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace hexamill::validate {

/// A problem found on one piece, before it becomes a diagnostic.
struct Finding
{
    /// In the order the diagnostics of one command are listed.
    enum class Kind : std::uint8_t {
        StrokeMax,     ///< a leg beyond its stroke maximum (value: length [mm])
        StrokeMin,     ///< a leg below its stroke minimum (value: length [mm])
        BaseJoint,     ///< a base joint over its limit (value: angle [rad])
        PlatformJoint, ///< a platform joint over its limit (value: angle [rad])
        Rate,          ///< strict mode: the programmed feed asks too much (value: [mm/s])
        Singular,      ///< condition number over the limit (value: the condition number)
        Clearance,     ///< two legs too close (value: surface gap [mm]; leg, other: the pair)
    };
    std::uint32_t piece = 0;
    Kind kind = Kind::StrokeMax;
    std::uint8_t leg = 0, other = 0;
    double value = 0.0;        ///< the length/angle/rate/condition/gap found
    std::uint8_t legsMask = 0; ///< all legs with this kind of problem on the piece
    double severity = 0.0;     ///< larger is worse (how far beyond the limit)
};

/// One worker's accumulation of the summary (and, merged, the whole program's).
struct Partial
{
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    std::vector<Finding> findings;
    /// Per piece from marginsBegin on (the worker's chunk): the smallest stroke margin [mm],
    /// NaN on pieces that do not move. 4 bytes per piece, reserved for the chunk.
    std::vector<float> strokeMargins;
    std::size_t marginsBegin = 0;
    Eigen::Vector3d envMin = Eigen::Vector3d::Constant(kInf),
                    envMax = Eigen::Vector3d::Constant(-kInf);
    Eigen::Vector3d angMin = Eigen::Vector3d::Constant(kInf),
                    angMax = Eigen::Vector3d::Constant(-kInf);
    LegVector legMin = LegVector::Constant(kInf), legMax = LegVector::Constant(-kInf);
    LegVector legMargin = LegVector::Constant(kInf);
    std::array<std::uint32_t, 6> legMarginPiece{};
    /// Smallest cosine (largest angle) of any base and any platform joint, and where: the
    /// angles and the margin come at the end (acos once, not per piece).
    double minCosBase = kInf, minCosPlatform = kInf;
    std::uint32_t minCosBasePiece = 0, minCosPlatformPiece = 0;
    double maxCondition = 0.0;
    std::uint32_t maxConditionPiece = 0;
    double minClearance = kInf;
    std::uint32_t minClearancePiece = 0;
    std::array<int, 2> minClearancePair{0, 1};

    /// Takes `other`'s extremes where they are worse (ties: the earlier piece), and appends its
    /// findings. Merging the workers in order gives the same result whatever the split.
    void merge(const Partial &other);
};

/// What every worker's checks read (shared, never written while planning).
struct CheckContext
{
    const gcode::Program *program = nullptr;
    const MachineModel *machine = nullptr;
    JointAxes axes;
    CheckLimits limits;
    double lengthScale = 1.0; ///< characteristicLengthMm() for the condition number
    double legGap = 0.0;      ///< leg diameter + minimum clearance [mm]: closer is an error
    bool strict = false;      ///< ValidateOptions::strict
};

/// The validation's PieceChecker: on each moving piece of one worker, checkPiece() on the
/// planner's samples (stroke, joints, strict rates), then the smooth margins (singularity,
/// clearance) at a few points; all into this worker's Partial.
class WorkerChecks final : public motion::PieceChecker
{
public:
    explicit WorkerChecks(const CheckContext &context)
        : m_context(context)
    {}

    void checkPiece(const motion::PieceVisit &visit) override;
    void beginChunk(std::size_t begin, std::size_t end) override;
    Partial &partial() { return m_partial; }

private:
    /// The limits for this piece: the strict-mode feed in parameter units per second.
    CheckLimits limitsFor(const motion::PieceVisit &visit) const;
    /// Extremes, margins and one finding per kind from the piece's check.
    void record(std::uint32_t piece, const PieceCheck &c, double feed);
    /// Condition number and leg clearance at points `spacing` apart along the piece (or at its
    /// end); true when one of them comes near its limit.
    bool smoothMargins(const motion::PieceVisit &visit, double spacing);

    const CheckContext &m_context;
    Partial m_partial;
};

} // namespace hexamill::validate
