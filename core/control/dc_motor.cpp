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

} // namespace hexamill::control
