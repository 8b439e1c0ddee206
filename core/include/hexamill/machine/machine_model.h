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
};

/// Linear potentiometer on each leg. All zero = ideal sensor (the default).
struct SensorParameters
{
    double offsetMm = 0.0;      ///< [mm] constant offset added to the reading
    double gainError = 0.0;     ///< relative gain error (0.001 = 0.1 %)
    double noiseStdDevMm = 0.0; ///< [mm] white noise, standard deviation
    int adcBits = 0;            ///< ADC resolution over the stroke; 0 = no quantisation
    std::uint64_t seed = 1;     ///< noise seed (runs are reproducible)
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
    JointLayout base;                                ///< base joints B_i in the base frame
    JointLayout platform;                            ///< platform joints T_i in the platform frame
    Eigen::Vector3d machineOffset{0.0, 0.0, 1093.0}; ///< M: base origin in machine coords [mm]
    Eigen::Vector3d toolOffset{0.0, 0.0, 150.0};     ///< C: tool tip -> platform centre [mm]
    Pose home;                                       ///< home pose (G28/G30, start of a run)
    std::array<ActuatorLimits, 6> actuators;
    DriveParameters drive;
    SensorParameters sensor;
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

/// Leg speed [mm/s] the drive reaches with the full supply voltage and no load.
double noLoadLegSpeedMmPerS(const DriveParameters &drive);

} // namespace hexamill
