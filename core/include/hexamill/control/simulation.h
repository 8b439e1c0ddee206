#pragma once

#include "hexamill/control/cascade_pi.h"
#include "hexamill/control/dc_motor.h"
#include "hexamill/control/leg_sensor.h"
#include "hexamill/control/static_load.h"
#include "hexamill/kinematics/forward_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/machine/pose.h"
#include "hexamill/motion/trajectory.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace hexamill::control {

struct SimulationOptions
{
    /// The paper's controller: no rate or voltage feed-forward (use with a trajectory planned
    /// in paper mode to reproduce the paper's set-up).
    bool paperMode = false;
    /// Following-error limit [mm]: < 0 uses the machine's, 0 disables the trip.
    double followingErrorLimitMm = -1.0;
    /// M0 (and M1 when the program has it) hold the machine until resume(); batch runs set
    /// this false and carry on.
    bool holdAtProgramStops = true;
    /// How long to keep simulating after the trajectory's end, so the final settling is in
    /// the metrics [s].
    double settleTimeS = 0.1;
    /// Step the plant exactly `plantSubsteps` times per period, whatever the drive: the
    /// reference scheme the faster default is tested against (ARCHITECTURE.md §5, "Plant steps").
    /// By default a linear drive takes the period in one exact step, and a non-linear one takes
    /// as few steps as its friction's stability bound allows (at most `plantSubsteps`).
    bool referencePlant = false;
};

enum class MachineState : std::uint8_t {
    Idle,     ///< at the start, waiting for Cycle Start
    Running,  ///< following the program
    Stepping, ///< single block: running to the end of the current block
    Holding,  ///< feed hold: decelerating along the path
    Held,     ///< stopped on the path (feed hold, M0, end of a single block)
    Stopping, ///< Stop: decelerating, then the program is over
    Alarm,    ///< following error or end stop: drives off, latched until reset()
    Finished, ///< the program ran to its end (or was stopped)
};
const char *machineStateName(MachineState state);

/// One control period's values (what the CSV and the charts show).
struct ControlSample
{
    double time = 0.0;        ///< simulated time [s]
    double plannedTime = 0.0; ///< position on the planned trajectory τ [s]
    double feedScale = 0.0;   ///< dτ/dt: 1 = as planned, 0 = held
    std::uint32_t line = 0;
    std::uint32_t command = 0;
    MachineState state = MachineState::Idle;
    LegVector lengthDesired, lengthActual, lengthMeasured; ///< [mm]
    LegVector rateDesired, rateActual;                     ///< [mm/s]
    LegVector voltage;                                     ///< applied over the period [V]
    LegVector current;                                     ///< [A]
    Pose poseDesired, poseActual; ///< actual from forward kinematics of the actual lengths
    double tipErrorMm = 0.0;      ///< |actual − desired tool tip| [mm]
    int fkIterations = 0;
};

struct ActuatorMetrics
{
    double meanErrorMm = 0.0; ///< mean of (desired − actual): the paper's figure
    double meanAbsErrorMm = 0.0;
    double rmsErrorMm = 0.0;
    double maxAbsErrorMm = 0.0;
    double meanRateErrorMmPerS = 0.0;
    double meanAbsRateErrorMmPerS = 0.0;
    double maxAbsRateErrorMmPerS = 0.0;
};

struct Metrics
{
    std::array<ActuatorMetrics, 6> legs{};
    ActuatorMetrics overall; ///< over all legs and samples
    double maxTipErrorMm = 0.0;
    double meanTipErrorMm = 0.0;
    double rmsTipErrorMm = 0.0;
    std::uint32_t maxTipErrorLine = 0; ///< source line of the largest tool-tip error
    double cycleTimeS = 0.0;           ///< simulated time from Cycle Start to Finished
    double maxVoltageV = 0.0;          ///< largest |V| applied
    std::uint64_t samples = 0;         ///< control samples counted (held time excluded)
    int maxFkIterations = 0;
};

/// What tripped the machine.
struct Alarm
{
    bool active = false;
    std::string code; ///< "following-error", "end-stop", "kinematics"
    std::string message;
    std::uint32_t line = 0;
    int actuator = -1; ///< 0-based
    double time = 0.0;
};

/// Six DC-motor ball-screw actuators under cascade PI following a trajectory, in lock-step,
/// with the plant integrated exactly (zero-order hold) at controlPeriod / plantSubsteps.
/// Deterministic: the same trajectory, options and commands applied before the same steps give
/// bit-identical samples, however the caller spreads the steps over time.
class MachineSimulation
{
public:
    MachineSimulation(const MachineModel &machine,
                      std::shared_ptr<const motion::Trajectory> trajectory,
                      const SimulationOptions &options = {});

    // Commands: they take effect at the next step().
    void start(); ///< Cycle Start (from Idle) or resume (from Held)
    void feedHold();
    void resume();
    void stepBlock(); ///< run to the end of the current block, then hold
    void setSingleBlock(bool on);
    void stop();  ///< decelerate on the path and end the program
    void reset(); ///< back to the start at home, alarm cleared, metrics cleared
    void setFeedOverride(double factor); ///< 0 ... 2

    /// Advances one control period and fills `out` (if given) with the values at its start.
    void step(ControlSample *out = nullptr);
    /// Steps until the state is Finished or Alarm (or `maxSteps`); returns the steps taken.
    std::uint64_t runToEnd(std::uint64_t maxSteps = ~std::uint64_t(0));

    MachineState state() const { return m_state; }
    /// Static leg forces of the load model at the last update (> 0: compression) [N].
    const LegVector &legForces() const { return m_legForce; }
    double time() const { return m_time; }
    double plannedTime() const { return m_tau; }
    double feedOverride() const { return m_override; }
    bool singleBlock() const { return m_singleBlock; }
    bool aborted() const { return m_aborted; }
    const Alarm &alarm() const { return m_alarm; }
    Metrics metrics() const;
    const motion::Trajectory &trajectory() const { return *m_traj; }
    double controlPeriodS() const { return m_period; }
    std::uint64_t stepCount() const { return m_steps; }
    /// Plant steps per control period with the drive train's non-linear effects (the linear
    /// drive takes one exact step per period unless a leg is near an end stop).
    int plantSteps() const { return m_substeps; }

private:
    struct SetPoint;

    void initialise();
    double overrideCap() const;
    void trip(const std::string &code, const std::string &message, int actuator);

    // The phases of step(), in its order (simulation.cpp).
    /// The feed scale k = dτ/dt at the end of this period.
    double nextFeedScale(bool moving) const;
    /// Set point: the trajectory at τ, scaled by k and dk/dt = `kRate` [1/s].
    void setPoint(double kRate, SetPoint &sp);
    /// Load: the static leg forces along the trajectory (every kLoadPeriods periods), as motor
    /// torques and the flank of the nut they press the leg against.
    void updateLoad(const SetPoint &sp, bool moving);
    /// Backlash compensation: the extra motor rate [mm/s] and acceleration [mm/s²] per leg that
    /// take up the gap after a reversal of the planned rate.
    void takeUpBacklash(const SetPoint &sp, LegVector &rate, LegVector &acceleration);
    /// Forward kinematics of the actual lengths; updates the actual pose when it converges.
    FkResult actualPose(const motion::TrajectorySample &planned);
    /// Following error: trips the machine when a leg is too far from its set point.
    void checkFollowingError(const LegVector &desired, const LegVector &measured);
    /// Control law: the voltage per leg over this period [V] (zero in alarm).
    LegVector controlLaw(const SetPoint &sp, const LegVector &measured);
    void recordSample(const SetPoint &sp, const LegVector &measured, const LegVector &voltage,
                      double tipError, int fkIterations, ControlSample &s) const;
    void accumulateMetrics(const SetPoint &sp, const LegVector &voltage, double tipError,
                           int fkIterations);
    /// Plant: integrates the legs over the period; returns the leg stopped at an end stop
    /// (0-based) or -1.
    int plant(const LegVector &voltage);
    /// The plant steps of one period; with `lo`/`hi` it tracks each leg's extremes, without
    /// them it stops after the first step that leaves a stroke.
    void initialiseDriveTrain();
    void initialiseReachBound(const DriveSystem &system);
    void initialiseLoad(const Pose &start);
    int stopAtEndStops();
    /// Advance: τ and k to the end of the period, then the program stops, block ends and the
    /// end of the trajectory.
    void advance(double kNext, double kRate);
    bool holdAtProgramStop(double tauPrevious);
    bool holdAtBlockEnd(double tauPrevious, double duration);

    /// Non-linear parts of the drive train, fixed for a run (the gaps follow the load).
    struct DriveTrain
    {
        bool friction = false, currentLimit = false, backlash = false;
        double coulombNm = 0.0, stribeckNm = 0.0; ///< τ_c and τ_s − τ_c
        double invStribeckSq = 0.0;               ///< 1 / ω_s² [s²/rad²]
        double invRegularisation = 0.0;           ///< 1 / ω_ε: sgn ω ≈ clamp(ω / ω_ε, ±1)
        double currentMaxA = 0.0, supplyV = 0.0;
        double invGammaU0 = 0.0; ///< 1 / Γ_u[0]: volts per ampere of current step
        LegVector gapLo = LegVector::Zero(), gapHi = LegVector::Zero(); ///< leg − nut [mm]
    };
    static constexpr int kLoadPeriods = 10;

    MachineModel m_machine;
    std::shared_ptr<const motion::Trajectory> m_traj;
    SimulationOptions m_options;
    DiscreteDrive m_drive; ///< one plant step of the non-linear drive (m_substeps a period)
    DiscreteDrive m_referenceDrive; ///< one of plantSubsteps steps a period
    DiscreteDrive m_periodDrive;    ///< the whole period (the linear drive)
    /// Bound on a linear leg's travel over a period (see linearReach() in simulation.cpp).
    struct ReachBound
    {
        double ssCurrentPerV = 0.0, ssCurrentPerNm = 0.0; ///< steady current per volt, per N·m
        double ssSpeedPerV = 0.0, ssSpeedPerNm = 0.0;     ///< steady speed per volt, per N·m
        double currentScale = 1.0; ///< weight of the current in the ∞-norm [rad/s per A]
        double growth = 1.0;       ///< sup over the period of ‖e^{At}‖ in that norm
        double mmPerRadPerS = 0.0; ///< lead × period: travel per rad/s held for a period
    } m_reach;
    DriveTrain m_train;
    LegSensor m_sensor;
    StaticLoad m_load;
    double m_period = 1e-3;
    int m_substeps = 10;          ///< plant steps per period with the non-linear drive
    int m_referenceSubsteps = 10; ///< plantSubsteps
    double m_followingLimit = 0.0;
    double m_strokeMin[6] = {}, m_strokeMax[6] = {};
    double m_kRateMax = 1.0; ///< |dk/dt| limit of the feed scale [1/s]

    // Plant: per leg current, speed, length.
    LegVector m_current, m_speed, m_length;
    LegVector m_nut; ///< motor side of the nut, with backlash (else the leg length) [mm]
    LegVector m_loadTorque, m_legForce;                       ///< per leg [N·m] at the motor, [N]
    Eigen::Vector3d m_loadPosition = Eigen::Vector3d::Zero(); ///< tool tip at the last update
    // Backlash compensation: taken-up gap, its rate, the planned direction per leg.
    LegVector m_takeup, m_takeupRate;
    std::array<signed char, 6> m_direction{};
    // Controller.
    std::array<CascadePiState, 6> m_controller{};
    LegVector m_previousAcceleration, m_previousDesired;
    bool m_havePrevious = false;
    // Trajectory following.
    double m_tau = 0.0, m_k = 0.0, m_kRate = 0.0;
    double m_time = 0.0, m_runStart = 0.0, m_settle = 0.0;
    double m_override = 1.0;
    double m_blockEnd = -1.0; ///< τ where a single block ends (< 0: none)
    std::size_t m_lastStopPiece = ~std::size_t(0);
    bool m_singleBlock = false;
    bool m_aborted = false;
    MachineState m_state = MachineState::Idle;
    Alarm m_alarm;
    Pose m_actualPose;
    FkTracker m_fk;
    motion::TrajectoryCursor m_cursor;
    std::uint64_t m_steps = 0;

    // Metrics accumulators.
    struct Acc
    {
        double sum = 0, sumAbs = 0, sumSq = 0, max = 0;
        double rateSum = 0, rateSumAbs = 0, rateMax = 0;
    };
    std::array<Acc, 6> m_acc{};
    double m_tipSum = 0.0, m_tipSumSq = 0.0, m_tipMax = 0.0, m_voltMax = 0.0;
    std::uint32_t m_tipMaxLine = 0;
    std::uint64_t m_counted = 0;
    int m_fkMax = 0;
    double m_finishTime = 0.0;
};

} // namespace hexamill::control
