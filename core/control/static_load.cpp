#include "hexamill/control/static_load.h"

#include "hexamill/kinematics/rotation.h"
#include "kinematics/jacobian.h"

#include <Eigen/LU>
#include <numbers>

namespace hexamill::control {

LegVector staticLegForces(const LegGeometry &geometry, const Pose &pose, const Wrench &w)
{
    const Matrix6d j = twistJacobian(geometry, pose);
    Vector6d rhs;
    rhs << -w.forceN, -w.momentNmm;
    return j.transpose().partialPivLu().solve(rhs);
}

StaticLoad::StaticLoad(const MachineModel &m)
{
    const LoadParameters &l = m.load;
    m_weightN = l.massKg * l.gravityMPerS2;
    m_gravity = m_weightN > 0.0;
    m_com = l.centreOfMassMm;
    m_constantN = l.cuttingForceN;
    if (l.specificCuttingForceNPerMm2 > 0.0)
        m_specificN = l.specificCuttingForceNPerMm2 * l.depthOfCutMm * l.feedPerToothMm * l.teeth
                      * l.widthOfCutMm / (std::numbers::pi * l.toolDiameterMm);
    m_cutting = m_specificN > 0.0 || m_constantN != Eigen::Vector3d::Zero();
}

Wrench StaticLoad::gravity(const Pose &pose, const Eigen::Vector3d &toolOffsetMm) const
{
    Wrench w;
    if (!m_gravity)
        return w;
    w.forceN = {0.0, 0.0, -m_weightN};
    const Eigen::Vector3d arm = rotationMatrix(pose.angles) * (toolOffsetMm + m_com);
    w.momentNmm = arm.cross(w.forceN);
    return w;
}

Eigen::Vector3d StaticLoad::cuttingForce(const Eigen::Vector3d &feedDirection) const
{
    if (m_specificN > 0.0)
        return -m_specificN * feedDirection;
    return m_constantN;
}

LegVector StaticLoad::legForces(const LegGeometry &geometry, const Pose &pose,
                                const Eigen::Vector3d &toolOffsetMm,
                                const Eigen::Vector3d &feedDirection, bool cutting) const
{
    Wrench w = gravity(pose, toolOffsetMm);
    if (cutting && m_cutting)
        w.forceN += cuttingForce(feedDirection); // on the tip: no moment about it
    if (w.forceN == Eigen::Vector3d::Zero() && w.momentNmm == Eigen::Vector3d::Zero())
        return LegVector::Zero();
    return staticLegForces(geometry, pose, w);
}

} // namespace hexamill::control
