#pragma once

#include "hexamill/machine/machine_model.h"

#include <Eigen/Core>

namespace hexamill::control {

/// One leg's drive as a linear system (paper, Equation 17, plus the ball screw):
///   x = (i [A], ω [rad/s], l [mm]),  u = V [V],  d = τ_load [N·m]
///   L di/dt = V − R i − K_v ω,   J dω/dt = K_t i − (B + b_s) ω − τ_load,   dl/dt = r_bs ω,
/// with b_s the screw's viscous friction (the non-linear friction is the simulation's).
struct DriveSystem
{
    Eigen::Matrix3d a;
    Eigen::Vector3d b; ///< input V
    Eigen::Vector3d e; ///< disturbance torque

    static DriveSystem fromDrive(const DriveParameters &drive);
};

/// The exact zero-order-hold discretisation over a step h: x⁺ = Φ x + Γ_u V + Γ_d τ.
struct DiscreteDrive
{
    Eigen::Matrix3d phi;
    Eigen::Vector3d gammaU;
    Eigen::Vector3d gammaD;
    double stepS = 0.0;
};
DiscreteDrive discretize(const DriveSystem &system, double stepS);

/// e^M for a small square matrix (scaling and squaring with a Taylor series; accurate to a few
/// ulps for the norms that occur here).
Eigen::MatrixXd matrixExponential(const Eigen::MatrixXd &m);

/// Steady state of the drive at constant voltage and no load: motor speed [rad/s].
double steadySpeedRadPerS(const DriveParameters &drive, double voltage);

/// Voltage that holds a leg rate [mm/s] and acceleration [mm/s²] (and its derivative, jerk
/// [mm/s³]) on the model: the inverse of the drive, used as feed-forward. The model is what the
/// controller knows: the motor of Eq. 17 and the constant load torque, not the screw's friction.
/// Inline: the control law calls it up to three times per leg and period.
inline double feedForwardVoltage(const DriveParameters &drive, double rate, double acceleration,
                                 double jerk)
{
    const MotorParameters &m = drive.motor;
    const double r = drive.screwLeadMmPerRad;
    const double w = rate / r, dw = acceleration / r, ddw = jerk / r;
    // Current that makes the torque for this speed and acceleration, and the voltage that
    // drives that current against back-EMF and the winding.
    const double torque = m.inertiaKgM2 * dw + m.viscousFrictionNmsPerRad * w + drive.loadTorqueNm;
    const double i = torque / m.torqueConstantNmPerA;
    const double di
        = (m.inertiaKgM2 * ddw + m.viscousFrictionNmsPerRad * dw) / m.torqueConstantNmPerA;
    return m.resistanceOhm * i + m.inductanceH * di + m.backEmfConstantVsPerRad * w;
}

} // namespace hexamill::control
