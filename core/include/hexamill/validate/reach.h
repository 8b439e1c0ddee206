#pragma once

#include "hexamill/machine/machine_model.h"
#include "hexamill/machine/pose.h"

#include <Eigen/Core>
#include <string>

namespace hexamill::validate {

/// Which limit a pose is at or beyond (the checks validation makes, at one pose).
enum class PoseLimit : std::uint8_t {
    None,          ///< every check passes
    StrokeMax,     ///< a leg beyond its stroke maximum
    StrokeMin,     ///< a leg below its stroke minimum
    BaseJoint,     ///< a universal joint at the base over its angle limit
    PlatformJoint, ///< a spherical joint at the platform over its angle limit
    Singularity,   ///< the Jacobian's condition number over the machine's limit
    Clearance,     ///< two legs closer than their diameter plus the minimum gap
};

struct PoseCheck
{
    PoseLimit limit = PoseLimit::None;
    int leg = -1; ///< 0-based, for stroke and joint limits
    bool ok() const { return limit == PoseLimit::None; }
};

/// Checks one pose against the stroke, joint, singularity and clearance limits of `machine`
/// with the tool offset C = `toolOffset` [mm] (the checks validation makes along a path).
PoseCheck checkPose(const MachineModel &machine, const Eigen::Vector3d &toolOffset,
                    const Pose &pose);

/// How far a jog can go.
struct Reach
{
    double distance = 0.0; ///< along the direction [mm, or rad for A B C]
    PoseCheck stop;        ///< the limit it stops at (None: maxDistance reached)
};

/// How far the tool can move from `start` along `direction` (a unit step of the pose
/// parameters x y z [mm], a b c [rad]) before any pose on the way fails checkPose(), up to
/// `maxDistance`: stepped, then bisected to 1 µm (1 µrad), less a safety margin of
/// `marginMm` so that the end pose stays inside. `start` itself is not checked (a machine
/// at a limit may move away from it). Qt-free; used by jogging.
Reach reachAlong(const MachineModel &machine, const Eigen::Vector3d &toolOffset, const Pose &start,
                 const Vector6d &direction, double maxDistance, double marginMm = 0.01);

/// The limit's name in a sentence ("the stroke maximum of leg 3").
std::string poseLimitText(const PoseCheck &check);

} // namespace hexamill::validate
