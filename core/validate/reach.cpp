#include "hexamill/validate/reach.h"

#include "hexamill/kinematics/inverse_kinematics.h"
#include "kinematics/jacobian.h"
#include "validate/clearance.h"
#include "validate/piece_check.h"

#include <algorithm>
#include <cmath>

namespace hexamill::validate {

namespace {

/// The checks at one pose, with what they need prepared once.
class PoseChecker
{
public:
    PoseChecker(const MachineModel &machine, const Eigen::Vector3d &toolOffset)
        : m_machine(machine)
        , m_geometry(legGeometry(machine, toolOffset))
        , m_axes(jointAxes(machine))
        , m_lengthScale(characteristicLengthMm(machine))
        , m_legGap(machine.planner.legDiameterMm + machine.planner.minLegClearanceMm)
    {}

    PoseCheck operator()(const Pose &pose) const
    {
        LegVector base, platform, lengths;
        jointAngles(m_geometry, m_axes, pose, base, platform, &lengths);
        for (int i = 0; i < kLegCount; ++i) {
            const ActuatorLimits &a = m_machine.actuators[i];
            if (!(lengths[i] <= a.strokeMaxMm))
                return {PoseLimit::StrokeMax, i};
            if (!(lengths[i] >= a.strokeMinMm))
                return {PoseLimit::StrokeMin, i};
            if (!(base[i] <= m_machine.jointLimits.baseMaxRad))
                return {PoseLimit::BaseJoint, i};
            if (!(platform[i] <= m_machine.jointLimits.platformMaxRad))
                return {PoseLimit::PlatformJoint, i};
        }
        if (!(conditionNumber(m_geometry, pose, m_lengthScale)
              <= m_machine.planner.maxConditionNumber))
            return {PoseLimit::Singularity, -1};
        if (!(legClearance(m_geometry, pose).distanceMm >= m_legGap))
            return {PoseLimit::Clearance, -1};
        return {};
    }

private:
    const MachineModel &m_machine;
    LegGeometry m_geometry;
    JointAxes m_axes;
    double m_lengthScale, m_legGap;
};

Pose poseAlong(const Pose &start, const Vector6d &direction, double s)
{
    return Pose::fromVector(start.toVector() + s * direction);
}

} // namespace

PoseCheck checkPose(const MachineModel &machine, const Eigen::Vector3d &toolOffset,
                    const Pose &pose)
{
    return PoseChecker(machine, toolOffset)(pose);
}

Reach reachAlong(const MachineModel &machine, const Eigen::Vector3d &toolOffset, const Pose &start,
                 const Vector6d &direction, double maxDistance, double marginMm)
{
    const PoseChecker check(machine, toolOffset);
    Reach r;
    if (!(maxDistance > 0.0) || direction.norm() == 0.0)
        return r;
    // Steps of 0.5 mm (5 mrad) are far below the scale over which the limits bend; bisection
    // then finds the first violation. (The jog move itself is validated rigorously after.)
    const bool rotary = direction.head<3>().norm() == 0.0;
    const double step = rotary ? 0.005 : 0.5;
    const double tolerance = rotary ? 1e-6 : 1e-3;
    double good = 0.0;
    for (;;) {
        const double next = std::min(maxDistance, good + step);
        const PoseCheck c = check(poseAlong(start, direction, next));
        if (!c.ok()) {
            double bad = next;
            r.stop = c;
            while (bad - good > tolerance) {
                const double mid = 0.5 * (good + bad);
                const PoseCheck m = check(poseAlong(start, direction, mid));
                (m.ok() ? good : bad) = mid;
                if (!m.ok())
                    r.stop = m;
            }
            const double margin = rotary ? marginMm * 1e-3 : marginMm;
            r.distance = std::max(0.0, good - margin);
            return r;
        }
        good = next;
        if (next >= maxDistance)
            break;
    }
    r.distance = maxDistance;
    return r;
}

std::string poseLimitText(const PoseCheck &check)
{
    const std::string leg = " of leg " + std::to_string(check.leg + 1);
    switch (check.limit) {
    case PoseLimit::None:
        return "no limit";
    case PoseLimit::StrokeMax:
        return "the stroke maximum" + leg;
    case PoseLimit::StrokeMin:
        return "the stroke minimum" + leg;
    case PoseLimit::BaseJoint:
        return "the base joint angle limit" + leg;
    case PoseLimit::PlatformJoint:
        return "the platform joint angle limit" + leg;
    case PoseLimit::Singularity:
        return "the singularity margin";
    case PoseLimit::Clearance:
        return "the minimum clearance between two legs";
    }
    return "a limit";
}

} // namespace hexamill::validate
