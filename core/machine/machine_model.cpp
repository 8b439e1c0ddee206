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

namespace hexamill {

const char *fidelityProfileName(FidelityProfile profile)
{
    return profile == FidelityProfile::Realistic ? "realistic" : "ideal";
}

bool parseFidelityProfile(const std::string &name, FidelityProfile &profile)
{
    if (name == "ideal")
        profile = FidelityProfile::Ideal;
    else if (name == "realistic")
        profile = FidelityProfile::Realistic;
    else
        return false;
    return true;
}

namespace {

// The realistic values and where they come from: README.md, "Drive fidelity".
void setRealistic(SensorParameters &s, DriveParameters &d, LoadParameters &l)
{
    s.adcBits = 10;               // a microcontroller's 10-bit ADC over the 250 mm stroke: 0.244 mm
    s.noiseLsb = 0.5;             // about one bit of effective resolution lost to noise
    s.antiAliasHz = 150.0;        // RC on the wiper (1 kΩ, 1 µF)
    s.rateFilterHz = 30.0;        // the differenced rate steps by 244 mm/s per LSB: filter it
    d.coulombFrictionNm = 0.02;   // ball-screw nut and motor brushes: ≈ 17 N of thrust
    d.staticFrictionNm = 0.03;    // breakaway ≈ 1.5 × Coulomb
    d.stribeckSpeedRadPerS = 0.5; // ≈ 0.6 mm/s of leg speed
    d.screwViscousNmsPerRad = 2e-3;
    d.backlashMm = 0.05;   // single rolled-screw nut without preload
    d.currentLimitA = 3.0; // a 3 A amplifier (stall would be 8.6 A)
    l.massKg = 6.0;        // aluminium platform 2.5 kg + spindle with its mount 3.5 kg
    l.centreOfMassMm = {0.0, 0.0, -60.0};  // the spindle hangs below the platform
    l.specificCuttingForceNPerMm2 = 700.0; // aluminium alloy, k_c1
    l.feedPerToothMm = 0.05;
    l.depthOfCutMm = 2.0;
    l.widthOfCutMm = 3.0;
    l.toolDiameterMm = 6.0;
    l.teeth = 2;
}

} // namespace

void applyFidelityProfile(MachineModel &m, FidelityProfile profile)
{
    const std::uint64_t seed = m.sensor.seed;
    m.sensor = SensorParameters{};
    m.sensor.seed = seed;
    DriveParameters &d = m.drive;
    d.coulombFrictionNm = 0.0;
    d.loadTorqueNm = 0.0;
    d.staticFrictionNm = 0.0;
    d.stribeckSpeedRadPerS = 1.0;
    d.screwViscousNmsPerRad = 0.0;
    d.backlashMm = 0.0;
    d.currentLimitA = 0.0;
    m.load = LoadParameters{};
    m.control.backlashCompensationMm = 0.0;
    if (profile == FidelityProfile::Realistic)
        setRealistic(m.sensor, d, m.load);
    m.profile = fidelityProfileName(profile);
}

} // namespace hexamill
