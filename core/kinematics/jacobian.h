#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/pose.h"

namespace hexamill {

struct MachineModel;

/// Leg rates from the tool twist: l̇ = J · (v, ω), with v the tool tip velocity [mm/s] and ω
/// the platform's angular velocity [rad/s], both in machine coordinates. Row i is
/// (u_iᵀ, (R t_i × u_i)ᵀ) with u_i the unit vector along leg i.
Matrix6d twistJacobian(const LegGeometry &geometry, const Pose &pose, LegVector *lengths = nullptr);

/// Derivative of the leg lengths with respect to the pose parameters q = (x, y, z, a, b, c)
/// [mm, rad]: J_q = J · diag(I, E(a, b, c)) with E the Euler-rate matrix (rotation.h).
/// This is the exact Jacobian that forward kinematics updates q with.
Matrix6d parameterJacobian(const LegGeometry &geometry, const Pose &pose,
                           LegVector *lengths = nullptr);

/// Condition number (σ_max / σ_min) of the twist Jacobian with its angular columns divided by
/// a characteristic length (the platform joint radius), so that it does not depend on units.
/// Large values mean the pose is near a singularity; infinity at one.
double conditionNumber(const LegGeometry &geometry, const Pose &pose, double lengthScaleMm);
double conditionNumber(const MachineModel &machine, const Pose &pose);

/// The characteristic length used for conditionNumber() [mm].
double characteristicLengthMm(const MachineModel &machine);

} // namespace hexamill
