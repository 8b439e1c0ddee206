#pragma once

#include "hexamill/common/units.h"
#include "hexamill/machine/pose.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>

namespace hexamill {

inline constexpr int kLegCount = 6;

/// Where the six joints of the base or of the platform are, in that body's own frame: either
/// on a circle (radius, six angles, height) or as six explicit points.
struct JointLayout
{
    bool explicitPoints = false;
    double radiusMm = 0.0;                   ///< [mm] when !explicitPoints
    std::array<double, 6> anglesRad{};       ///< [rad] from +X towards +Y, when !explicitPoints
    double zMm = 0.0;                        ///< [mm] height of the circle, when !explicitPoints
    std::array<Eigen::Vector3d, 6> points{}; ///< [mm] when explicitPoints

    /// The joint centres this layout describes [mm].
    std::array<Eigen::Vector3d, 6> joints() const;
};

/// Limits of one linear actuator (leg).
struct ActuatorLimits
{
    double strokeMinMm = 490.0;          ///< [mm] shortest joint-to-joint length
    double strokeMaxMm = 740.0;          ///< [mm] longest joint-to-joint length
    double maxVelocityMmPerS = 0.0;      ///< [mm/s]
    double maxAccelerationMmPerS2 = 0.0; ///< [mm/s²]
    double maxJerkMmPerS3 = 0.0;         ///< [mm/s³]
};

/// The DC motor of the paper's Equation 17:
///   L_a di/dt = V − R_a i − K_v ω,   J_m dω/dt = K_t i − B_m ω − τ_load.
struct MotorParameters
{
    double resistanceOhm = 2.78;               ///< R_a [Ω]
    double inductanceH = 7.48e-3;              ///< L_a [H]
    double viscousFrictionNmsPerRad = 24.8e-3; ///< B_m [N·m·s/rad]
    double inertiaKgM2 = 1.067e-3;             ///< J_m [kg·m²]
    double torqueConstantNmPerA = 0.896;       ///< K_t [N·m/A]
    double backEmfConstantVsPerRad = 0.896;    ///< K_v [V·s/rad]
};

/// Motor + ball screw + amplifier of one leg (all six legs use the same drive).
struct DriveParameters
{
    MotorParameters motor;
    double screwLeadMmPerRad = 1.18; ///< r_bs: leg travel per motor radian [mm/rad]
    double supplyVoltageV = 24.0;    ///< amplifier output is saturated at ± this [V]
    double coulombFrictionNm = 0.0;  ///< optional dry friction at the motor shaft [N·m]
    double loadTorqueNm = 0.0;       ///< optional constant load torque at the shaft [N·m]
    /// Breakaway friction at rest (the Stribeck peak) [N·m]; ≤ coulombFrictionNm: no Stribeck
    /// term. Friction = (τ_c + (τ_s − τ_c) / (1 + (ω/ω_s)²)) · sgn ω + b_s ω (Hess and Soom).
    double staticFrictionNm = 0.0;
    double stribeckSpeedRadPerS = 1.0;  ///< ω_s: where the friction falls from τ_s [rad/s]
    double screwViscousNmsPerRad = 0.0; ///< b_s: screw and nut, beyond the motor's B_m
    double backlashMm = 0.0;            ///< dead band of the nut between motor and leg [mm]
    double currentLimitA = 0.0;         ///< amplifier current limit [A]; 0 = none
};

/// Static load on the platform: the weight of platform and spindle and a cutting force on the
/// tool tip, carried by the legs through the Jacobian transpose (Jᵀ f = −wrench). All zero =
/// no load (the default).
struct LoadParameters
{
    double massKg = 0.0;                           ///< platform + spindle [kg]
    Eigen::Vector3d centreOfMassMm{0.0, 0.0, 0.0}; ///< platform frame, from its centre [mm]
    double gravityMPerS2 = 9.81;                   ///< along −Z [m/s²]
    /// Constant cutting force on the tool tip during feed moves (not rapids), machine frame [N].
    Eigen::Vector3d cuttingForceN{0.0, 0.0, 0.0};
    /// Specific cutting force k_c [N/mm²]; > 0 replaces cuttingForceN by the mean tangential
    /// force k_c · a_p · f_z · z · a_e / (π D) against the feed direction.
    double specificCuttingForceNPerMm2 = 0.0;
    double feedPerToothMm = 0.0;  ///< f_z [mm]
    double depthOfCutMm = 0.0;    ///< a_p, axial [mm]
    double widthOfCutMm = 0.0;    ///< a_e, radial [mm]
    double toolDiameterMm = 10.0; ///< D [mm]
    int teeth = 2;                ///< z
};

/// Linear potentiometer on each leg. All zero = ideal sensor (the default).
struct SensorParameters
{
    double offsetMm = 0.0;      ///< [mm] constant offset added to the reading
    double gainError = 0.0;     ///< relative gain error (0.001 = 0.1 %)
    double noiseStdDevMm = 0.0; ///< [mm] white noise, standard deviation
    int adcBits = 0;            ///< ADC resolution over the span; 0 = no quantisation
    std::uint64_t seed = 1;     ///< noise seed (runs are reproducible)
    double spanMm = 0.0;       ///< potentiometer span on the ADC, centred on the stroke; 0 = stroke
    double noiseLsb = 0.0;     ///< white noise σ in ADC steps (instead of noiseStdDevMm)
    double antiAliasHz = 0.0;  ///< first-order anti-alias filter cut-off [Hz]; 0 = none
    double rateFilterHz = 0.0; ///< first-order filter on the measured rate [Hz]; 0 = none
};

/// Cascade PI per leg, at the control rate: length PI -> rate set point (+ planned rate as
/// feed-forward) -> rate PI -> motor voltage, saturated at the supply, with anti-windup.
struct ControllerParameters
{
    double controlPeriodS = 1e-3;       ///< [s]
    int plantSubsteps = 10;             ///< plant steps per control period (10 -> 10 kHz)
    double lengthKp = 0.0;              ///< [1/s]   rate set point per mm of length error
    double lengthKi = 0.0;              ///< [1/s²]
    double rateKp = 0.0;                ///< [V·s/mm] volts per mm/s of rate error
    double rateKi = 0.0;                ///< [V/mm]
    bool rateFeedForward = true;        ///< add the planned leg rate to the rate set point
    bool voltageFeedForward = true;     ///< add the drive's model voltage for the planned motion
    double followingErrorLimitMm = 1.0; ///< [mm] |desired − actual| that trips the machine
    /// Backlash the controller compensates [mm]: at a reversal of the planned rate it drives the
    /// motor across this gap by feed-forward (0 = no compensation).
    double backlashCompensationMm = 0.0;
};

/// Joint angle limits, measured from each joint's mounting axis, which is the leg direction
/// at the home pose (joints are mounted centred on the home position).
struct JointLimits
{
    double baseMaxRad = degToRad(40.0);     ///< universal joints at the base [rad]
    double platformMaxRad = degToRad(45.0); ///< spherical joints at the platform [rad]
};

/// Settings of the planner and the validator.
struct PlannerParameters
{
    double rapidFeedMmPerMin = 3000.0; ///< G0 feed before actuator limits [mm/min]
    double maxFeedMmPerMin = 3000.0;   ///< cap on programmed F [mm/min]
    double blendToleranceMm = 0.05;    ///< default G64 tolerance when P is not given [mm]
    double legDiameterMm = 40.0;       ///< [mm] outer diameter of a leg (cylinder + rod)
    double minLegClearanceMm = 5.0;    ///< [mm] minimum gap between two legs' surfaces
    double maxConditionNumber = 50.0;  ///< singularity margin: max scaled Jacobian condition
};

/// Everything HexaMill knows about a machine. Loaded from and saved to JSON (machine_io.h);
/// `resources/machines/paper.json` is the default machine (ARCHITECTURE.md §3).
struct MachineModel
{
    std::string name = "PMS CNC (paper)";
    std::string description;
    /// The drive-fidelity profile the file started from ("ideal" or "realistic"; fields the
    /// file gives override the profile's values).
    std::string profile = "ideal";
    JointLayout base;                                ///< base joints B_i in the base frame
    JointLayout platform;                            ///< platform joints T_i in the platform frame
    Eigen::Vector3d machineOffset{0.0, 0.0, 1093.0}; ///< M: base origin in machine coords [mm]
    Eigen::Vector3d toolOffset{0.0, 0.0, 150.0};     ///< C: tool tip -> platform centre [mm]
    Pose home;                                       ///< home pose (G28/G30, start of a run)
    std::array<ActuatorLimits, 6> actuators;
    DriveParameters drive;
    SensorParameters sensor;
    LoadParameters load;
    ControllerParameters control;
    JointLimits jointLimits;
    PlannerParameters planner;

    /// Base joints B_i and platform joints T_i [mm] (cached; call update() after editing
    /// the layouts).
    std::array<Eigen::Vector3d, 6> baseJoints{};
    std::array<Eigen::Vector3d, 6> platformJoints{};

    void update();
};

/// The machine of ARCHITECTURE.md §3, built in (parsed from the embedded paper.json).
const MachineModel &defaultMachine();

/// Velocity, acceleration and jerk limits derived from the drive with a safety margin:
/// v = 0.8 · no-load speed; a such that at v the amplifier still has half of its voltage
/// headroom for acceleration; j such that a is reached in 50 ms (see machine_model.cpp).
ActuatorLimits deriveActuatorLimits(const DriveParameters &drive, double strokeMinMm,
                                    double strokeMaxMm);

/// The drive-fidelity profiles (README "Drive fidelity"): Ideal is a perfect sensor, a
/// friction-free screw without backlash and no load; Realistic has typical values.
enum class FidelityProfile : std::uint8_t {
    Ideal,     ///< today's simulation (the paper comparison)
    Realistic, ///< 10-bit pots, friction, backlash, current limit, weight, a light cut
};
const char *fidelityProfileName(FidelityProfile profile);
/// "ideal" or "realistic" to the profile; false for another name.
bool parseFidelityProfile(const std::string &name, FidelityProfile &profile);
/// Sets the sensor, the drive's friction, backlash and current limit, the load and the
/// backlash compensation to the profile's values (and `machine.profile` to its name).
void applyFidelityProfile(MachineModel &machine, FidelityProfile profile);

/// Leg speed [mm/s] the drive reaches with the full supply voltage and no load.
double noLoadLegSpeedMmPerS(const DriveParameters &drive);

} // namespace hexamill
