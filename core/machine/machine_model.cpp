#include "hexamill/machine/machine_model.h"

#include "hexamill/machine/machine_io.h"

#include <cmath>

namespace hexamill {

std::array<Eigen::Vector3d, 6> JointLayout::joints() const
{
    if (explicitPoints)
        return points;
    std::array<Eigen::Vector3d, 6> out;
    for (int i = 0; i < kLegCount; ++i) {
        const double angle = anglesRad[i];
        out[i] = {radiusMm * std::cos(angle), radiusMm * std::sin(angle), zMm};
    }
    return out;
}

void MachineModel::update()
{
    baseJoints = base.joints();
    platformJoints = platform.joints();
}

double noLoadLegSpeedMmPerS(const DriveParameters &drive)
{
    const MotorParameters &m = drive.motor;
    // Steady state of Eq. 17 with V = supply: ω = K_t V / (K_t K_v + B_m R_a).
    const double omega = m.torqueConstantNmPerA * drive.supplyVoltageV
                         / (m.torqueConstantNmPerA * m.backEmfConstantVsPerRad
                            + m.viscousFrictionNmsPerRad * m.resistanceOhm);
    return drive.screwLeadMmPerRad * omega;
}

ActuatorLimits deriveActuatorLimits(const DriveParameters &drive, double strokeMinMm,
                                    double strokeMaxMm)
{
    const MotorParameters &m = drive.motor;
    ActuatorLimits limits;
    limits.strokeMinMm = strokeMinMm;
    limits.strokeMaxMm = strokeMaxMm;
    // Speed: 80 % of the no-load speed, so the controller keeps voltage to correct errors.
    limits.maxVelocityMmPerS = 0.8 * noLoadLegSpeedMmPerS(drive);
    // Acceleration: at that speed the back-EMF and friction take V_ss; half of the remaining
    // headroom may drive current into acceleration, the rest is kept for the feedback.
    const double omega = limits.maxVelocityMmPerS / drive.screwLeadMmPerRad;
    const double steadyVoltage
        = (m.backEmfConstantVsPerRad
           + m.viscousFrictionNmsPerRad * m.resistanceOhm / m.torqueConstantNmPerA)
          * omega;
    const double headroom = std::max(0.0, drive.supplyVoltageV - steadyVoltage);
    const double current = 0.5 * headroom / m.resistanceOhm;
    const double alpha = m.torqueConstantNmPerA * current / m.inertiaKgM2;
    limits.maxAccelerationMmPerS2 = drive.screwLeadMmPerRad * alpha;
    // Jerk: full acceleration in 50 ms (≈ 18 electrical time constants of the paper's motor).
    limits.maxJerkMmPerS3 = limits.maxAccelerationMmPerS2 / 0.05;
    return limits;
}

} // namespace hexamill
