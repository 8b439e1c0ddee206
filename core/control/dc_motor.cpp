#include "hexamill/control/dc_motor.h"

#include <cmath>

namespace hexamill::control {

DriveSystem DriveSystem::fromDrive(const DriveParameters &drive)
{
    const MotorParameters &m = drive.motor;
    DriveSystem s;
    s.a << -m.resistanceOhm / m.inductanceH, -m.backEmfConstantVsPerRad / m.inductanceH, 0.0, //
        m.torqueConstantNmPerA / m.inertiaKgM2,
        -(m.viscousFrictionNmsPerRad + drive.screwViscousNmsPerRad) / m.inertiaKgM2, 0.0, 0.0,
        drive.screwLeadMmPerRad, 0.0;
    s.b << 1.0 / m.inductanceH, 0.0, 0.0;
    s.e << 0.0, -1.0 / m.inertiaKgM2, 0.0;
    return s;
}

Eigen::MatrixXd matrixExponential(const Eigen::MatrixXd &m)
{
    const double norm = m.cwiseAbs().rowwise().sum().maxCoeff(); // ∞-norm
    int squarings = 0;
    if (norm > 0.5)
        squarings = int(std::ceil(std::log2(norm / 0.5)));
    const Eigen::MatrixXd scaled = m / std::ldexp(1.0, squarings);
    // Taylor series: with ‖scaled‖ ≤ 0.5, 20 terms leave a remainder below 1e-23.
    Eigen::MatrixXd result = Eigen::MatrixXd::Identity(m.rows(), m.cols());
    Eigen::MatrixXd term = result;
    for (int k = 1; k <= 20; ++k) {
        term = term * scaled / double(k);
        result += term;
    }
    for (int i = 0; i < squarings; ++i)
        result = result * result;
    return result;
}

DiscreteDrive discretize(const DriveSystem &s, double stepS)
{
    // exp([[A, B, E], [0, 0, 0], [0, 0, 0]] h) = [[Φ, Γ_u, Γ_d], [0, I]]
    Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(5, 5);
    aug.topLeftCorner<3, 3>() = s.a;
    aug.block<3, 1>(0, 3) = s.b;
    aug.block<3, 1>(0, 4) = s.e;
    const Eigen::MatrixXd ex = matrixExponential(aug * stepS);
    DiscreteDrive d;
    d.phi = ex.topLeftCorner<3, 3>();
    d.gammaU = ex.block<3, 1>(0, 3);
    d.gammaD = ex.block<3, 1>(0, 4);
    d.stepS = stepS;
    return d;
}

double steadySpeedRadPerS(const DriveParameters &drive, double voltage)
{
    const MotorParameters &m = drive.motor;
    return m.torqueConstantNmPerA * voltage
           / (m.torqueConstantNmPerA * m.backEmfConstantVsPerRad
              + m.viscousFrictionNmsPerRad * m.resistanceOhm);
}

double feedForwardVoltage(const DriveParameters &drive, double rate, double acceleration,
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
