#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/machine/pose.h"

#include <Eigen/Core>

namespace hexamill::control {

/// A wrench on the platform, about the tool tip, machine frame.
struct Wrench
{
    Eigen::Vector3d forceN = Eigen::Vector3d::Zero();
    Eigen::Vector3d momentNmm = Eigen::Vector3d::Zero(); ///< about the tool tip [N·mm]
};

/// The leg forces that hold the platform still against an external wrench: Jᵀ f = −w, with J
/// the twist Jacobian (l̇ = J (v, ω)). f_i > 0: leg i pushes (compression) [N]. At a singular
/// pose the forces are not finite.
LegVector staticLegForces(const LegGeometry &geometry, const Pose &pose, const Wrench &wrench);

/// The static load of LoadParameters along a trajectory: weight of platform and spindle at
/// their centre of mass, and the cutting force on the tool tip during feed moves.
class StaticLoad
{
public:
    StaticLoad() = default;
    explicit StaticLoad(const MachineModel &machine);

    bool active() const { return m_gravity || m_cutting; }
    bool cuts() const { return m_cutting; }
    /// The weight's wrench at `pose` for the tool whose tool offset is `toolOffsetMm`.
    Wrench gravity(const Pose &pose, const Eigen::Vector3d &toolOffsetMm) const;
    /// The cutting force on the tool tip while it feeds along `feedDirection` (unit) [N].
    Eigen::Vector3d cuttingForce(const Eigen::Vector3d &feedDirection) const;
    /// Mean tangential force of the specific-cutting-force model [N] (0 when not used).
    double specificCuttingForceN() const { return m_specificN; }
    /// Leg forces [N]; `cutting` false in rapids, dwells and holds.
    LegVector legForces(const LegGeometry &geometry, const Pose &pose,
                        const Eigen::Vector3d &toolOffsetMm, const Eigen::Vector3d &feedDirection,
                        bool cutting) const;

private:
    bool m_gravity = false, m_cutting = false;
    double m_weightN = 0.0;
    Eigen::Vector3d m_com = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_constantN = Eigen::Vector3d::Zero();
    double m_specificN = 0.0;
};

} // namespace hexamill::control
