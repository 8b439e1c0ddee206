#include "hexamill/control/simulation.h"

#include "hexamill/control/cascade_pi.h"
#include "hexamill/kinematics/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// step()'s phases are functions for the reader only: inlined into it (calls cost ~7 % of speed).
#define HEXAMILL_PHASE [[gnu::always_inline]] inline

// The plant's period also in an AVX2 version, chosen at load time: the six legs in one and a
// half registers instead of three. AVX2 without FMA, so that every operation rounds as in the
// default version (bit-identical results). ThreadSanitizer crashes on the ifunc resolver
// (see rotation.cpp): one generic version there.
#if defined(__SANITIZE_THREAD__)
#define HEXAMILL_PLANT_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HEXAMILL_PLANT_CLONES
#endif
#endif
#ifndef HEXAMILL_PLANT_CLONES
#define HEXAMILL_PLANT_CLONES [[gnu::target_clones("avx2", "default")]]
#endif

namespace hexamill::control {

const char *machineStateName(MachineState state)
{
    switch (state) {
    case MachineState::Idle:
        return "idle";
    case MachineState::Running:
        return "running";
    case MachineState::Stepping:
        return "stepping";
    case MachineState::Holding:
        return "holding";
    case MachineState::Held:
        return "held";
    case MachineState::Stopping:
        return "stopping";
    case MachineState::Alarm:
        return "alarm";
    case MachineState::Finished:
        return "finished";
    }
    return "idle";
}

/// The set point of this period at τ, scaled by the feed scale k.
struct MachineSimulation::SetPoint
{
    motion::TrajectorySample planned; ///< at τ, for k = 1
    LegVector rate;                   ///< l'·k [mm/s]
    LegVector acceleration;           ///< l''·k² + l'·dk/dt [mm/s²]
    LegVector jerk;                   ///< difference of the accelerations [mm/s³]
};

MachineSimulation::MachineSimulation(const MachineModel &machine,
                                     std::shared_ptr<const motion::Trajectory> trajectory,
                                     const SimulationOptions &options)
    : m_machine(machine)
    , m_traj(std::move(trajectory))
    , m_options(options)
{
    const ControllerParameters &c = m_machine.control;
    m_period = c.controlPeriodS;
    m_referenceSubsteps = std::max(1, c.plantSubsteps);
    const DriveSystem system = DriveSystem::fromDrive(m_machine.drive);
    m_referenceDrive = discretize(system, m_period / m_referenceSubsteps);
    m_periodDrive = discretize(system, m_period);
    initialiseDriveTrain();
    m_drive = m_substeps == m_referenceSubsteps ? m_referenceDrive
                                                : discretize(system, m_period / m_substeps);
    m_train.invGammaU0 = 1.0 / m_drive.gammaU[0];
    initialiseReachBound(system);
    m_sensor = LegSensor(m_machine.sensor, m_machine.actuators, m_period);
    m_load = StaticLoad(m_machine);
    for (int i = 0; i < kLegCount; ++i) {
        m_strokeMin[i] = m_machine.actuators[i].strokeMinMm;
        m_strokeMax[i] = m_machine.actuators[i].strokeMaxMm;
    }
    m_followingLimit = options.followingErrorLimitMm < 0.0 ? c.followingErrorLimitMm
                                                           : options.followingErrorLimitMm;
    // Feed-scale changes (hold, resume, override) add l'·dk/dt to a leg's acceleration:
    // keep that within a quarter of the actuator's limit.
    m_kRateMax = std::numeric_limits<double>::infinity();
    for (const ActuatorLimits &a : m_machine.actuators)
        m_kRateMax = std::min(m_kRateMax, 0.25 * a.maxAccelerationMmPerS2 / a.maxVelocityMmPerS);
    initialise();
}

void MachineSimulation::initialiseDriveTrain()
{
    const DriveParameters &d = m_machine.drive;
    DriveTrain &t = m_train;
    t.friction = d.coulombFrictionNm > 0.0 || d.staticFrictionNm > 0.0;
    t.coulombNm = d.coulombFrictionNm;
    t.stribeckNm = std::max(0.0, d.staticFrictionNm - d.coulombFrictionNm);
    t.invStribeckSq = 1.0 / (d.stribeckSpeedRadPerS * d.stribeckSpeedRadPerS);
    // The friction acts like a damper of slope τ_max/ω_ε at rest; an explicit plant step stays
    // well inside its stability limit with slope · h / J ≤ 1/4. The model (ω_ε) is set by the
    // machine file's plant rate, h_ref = T / plantSubsteps, and stays whatever step is taken.
    const double peak = t.coulombNm + t.stribeckNm;
    const double J = d.motor.inertiaKgM2;
    const double regularisation = std::max(0.02, 4.0 * peak * m_referenceDrive.stepS / J);
    t.invRegularisation = 1.0 / regularisation;
    t.currentLimit = d.currentLimitA > 0.0;
    t.currentMaxA = d.currentLimitA;
    t.supplyV = d.supplyVoltageV;
    t.backlash = d.backlashMm > 0.0;
    t.gapLo.setConstant(-0.5 * d.backlashMm);
    t.gapHi.setConstant(0.5 * d.backlashMm);
    // Plant steps per period (ARCHITECTURE.md §5, "Plant steps"). The linear part of a step is
    // exact (zero-order hold), whatever its length; the non-linear terms are held over a step.
    // The friction's stability bound slope · h / J ≤ 1/4 allows h ≤ J ω_ε / (4 τ_max): take
    // the fewest steps of at most that length. Without friction the current limit and the dead
    // band set no such bound: keep the machine file's steps.
    m_substeps = m_referenceSubsteps;
    if (t.friction && !m_options.referencePlant) {
        const double hMax = J * regularisation / (4.0 * peak);
        const double n = std::ceil(m_period / hMax * (1.0 - 1e-12));
        m_substeps = std::clamp(int(n), 1, m_referenceSubsteps);
    }
}

void MachineSimulation::initialiseReachBound(const DriveSystem &system)
{
    // The linear leg's travel over a period, bounded from its state at the start: with the
    // voltage V and the load τ held, x = (i, ω) tends to x_ss = −A⁻¹(b V + e τ), and
    // x(t) − x_ss = e^{At}(x₀ − x_ss). In the norm ‖(i, ω)‖ = max(s |i|, |ω|),
    // ‖e^{At}‖ ≤ e^{μ t} with μ the logarithmic norm of A there (the largest of
    // a₀₀ + |a₀₁| s and a₁₁ + |a₁₀| / s), so over the period |ω(t)| ≤ |ω_ss| + G ‖x₀ − x_ss‖
    // with G = e^{max(μ, 0) T}, and the leg moves at most r T that. s balances the two rows.
    const double a00 = system.a(0, 0), a01 = system.a(0, 1), a10 = system.a(1, 0);
    const double a11 = system.a(1, 1);
    const double det = a00 * a11 - a01 * a10;
    ReachBound &r = m_reach;
    // x_ss = −A⁻¹ (b V + e τ), A⁻¹ = [[a11, −a01], [−a10, a00]] / det; b = (b0, 0), e = (0, e1).
    r.ssCurrentPerV = -(a11 * system.b[0]) / det;
    r.ssSpeedPerV = -(-a10 * system.b[0]) / det;
    r.ssCurrentPerNm = -(-a01 * system.e[1]) / det;
    r.ssSpeedPerNm = -(a00 * system.e[1]) / det;
    // |a01| s² + (a00 − a11) s − |a10| = 0 makes the rows equal.
    const double p = std::abs(a01), q = a00 - a11, c = std::abs(a10);
    const double s = p > 0.0 ? (-q + std::sqrt(q * q + 4.0 * p * c)) / (2.0 * p) : 1.0;
    r.currentScale = s > 0.0 && std::isfinite(s) ? s : 1.0;
    const double mu = std::max(a00 + p * r.currentScale, a11 + c / r.currentScale);
    // 1.001: the bound is computed in floating point; keep it on the safe side.
    r.growth = 1.001 * std::exp(std::max(mu, 0.0) * m_period);
    r.mmPerRadPerS = 1.001 * m_machine.drive.screwLeadMmPerRad * m_period;
}

void MachineSimulation::initialise()
{
    m_cursor = motion::TrajectoryCursor{};
    const Pose start = m_traj->startPose();
    m_length = inverseKinematics(m_traj->geometry(0), start);
    m_current.setZero();
    m_speed.setZero();
    if (m_machine.drive.loadTorqueNm != 0.0)
        m_current.setConstant(m_machine.drive.loadTorqueNm
                              / m_machine.drive.motor.torqueConstantNmPerA);
    m_controller = {};
    m_previousAcceleration.setZero();
    m_previousDesired = m_length;
    m_havePrevious = false;
    m_sensor.reset(m_length);
    m_takeup.setZero();
    m_takeupRate.setZero();
    m_direction = {};
    m_steps = 0;
    initialiseLoad(start);
    m_tau = m_k = m_kRate = 0.0;
    m_time = m_runStart = m_settle = 0.0;
    m_blockEnd = -1.0;
    m_lastStopPiece = ~std::size_t(0);
    m_aborted = false;
    m_state = MachineState::Idle;
    m_alarm = Alarm{};
    m_actualPose = start;
    m_fk.reset(start);
    m_steps = 0;
    m_acc = {};
    m_tipSum = m_tipSumSq = m_tipMax = m_voltMax = 0.0;
    m_tipMaxLine = 0;
    m_counted = 0;
    m_fkMax = 0;
    m_finishTime = 0.0;
}

void MachineSimulation::initialiseLoad(const Pose &start)
{
    // The machine stands still holding its load: the current that balances it, the rate
    // integrator at the voltage that drives that current, the nut on its loaded flank.
    m_loadTorque.setConstant(m_machine.drive.loadTorqueNm);
    m_legForce.setZero();
    m_loadPosition = start.position;
    if (m_load.active()) {
        SetPoint sp;
        sp.planned.pose = start;
        updateLoad(sp, false);
        const MotorParameters &mo = m_machine.drive.motor;
        for (int i = 0; i < kLegCount; ++i) {
            const double staticTorque = m_loadTorque[i] - m_machine.drive.loadTorqueNm;
            m_current[i] = m_loadTorque[i] / mo.torqueConstantNmPerA;
            m_controller[i].rateIntegral
                = mo.resistanceOhm * staticTorque / mo.torqueConstantNmPerA;
        }
    }
    m_nut = m_length - m_train.gapLo.cwiseMax(LegVector::Zero())
            - m_train.gapHi.cwiseMin(LegVector::Zero());
}

void MachineSimulation::start()
{
    if (m_state == MachineState::Idle) {
        m_state = m_singleBlock ? MachineState::Stepping : MachineState::Running;
        m_runStart = m_time;
        if (m_options.paperMode)
            m_k = std::min(1.0, m_override); // the paper's profile starts at full speed
    } else if (m_state == MachineState::Held) {
        resume();
    }
}

void MachineSimulation::feedHold()
{
    if (m_state == MachineState::Running || m_state == MachineState::Stepping)
        m_state = MachineState::Holding;
}

void MachineSimulation::resume()
{
    if (m_state == MachineState::Held || m_state == MachineState::Holding) {
        m_state = m_singleBlock ? MachineState::Stepping : MachineState::Running;
        m_blockEnd = -1.0;
    } else if (m_state == MachineState::Idle) {
        start();
    }
}

void MachineSimulation::stepBlock()
{
    if (m_state == MachineState::Idle) {
        m_runStart = m_time;
        m_state = MachineState::Stepping;
    } else if (m_state == MachineState::Held || m_state == MachineState::Holding
               || m_state == MachineState::Running) {
        m_state = MachineState::Stepping;
    }
    m_blockEnd = -1.0;
}

void MachineSimulation::setSingleBlock(bool on)
{
    m_singleBlock = on;
    if (on && m_state == MachineState::Running)
        m_state = MachineState::Stepping;
    else if (!on && m_state == MachineState::Stepping) {
        m_state = MachineState::Running;
        m_blockEnd = -1.0;
    }
}

void MachineSimulation::stop()
{
    switch (m_state) {
    case MachineState::Running:
    case MachineState::Stepping:
    case MachineState::Holding:
        m_state = MachineState::Stopping;
        break;
    case MachineState::Held:
    case MachineState::Idle:
        m_aborted = m_state == MachineState::Held;
        m_finishTime = m_time;
        m_state = m_state == MachineState::Held ? MachineState::Finished : MachineState::Idle;
        break;
    default:
        break;
    }
}

void MachineSimulation::reset()
{
    const bool single = m_singleBlock;
    const double override = m_override;
    initialise();
    m_singleBlock = single;
    m_override = override;
}

void MachineSimulation::setFeedOverride(double factor)
{
    m_override = std::clamp(std::isfinite(factor) ? factor : 1.0, 0.0, 2.0);
}

double MachineSimulation::overrideCap() const
{
    const auto &pieces = m_traj->pieces();
    if (pieces.empty())
        return 1.0;
    const std::size_t i = std::min(m_cursor.piece, pieces.size() - 1);
    double cap = 2.0;
    if (pieces[i].moves())
        cap = std::min<double>(cap, pieces[i].overrideHeadroom);
    // Slow down in time for the pieces ahead: from k to h takes (k² − h²) / (2 k̇max) of τ.
    const double horizon = 3.0 / (2.0 * m_kRateMax) + 2.0 * m_period;
    for (std::size_t j = i + 1; j < pieces.size() && pieces[j].t0 - m_tau <= horizon; ++j) {
        if (!pieces[j].moves())
            continue;
        const double h = pieces[j].overrideHeadroom;
        const double r = std::max(0.0, pieces[j].t0 - m_tau);
        cap = std::min(cap, std::sqrt(h * h + 2.0 * m_kRateMax * r));
    }
    return cap;
}

void MachineSimulation::trip(const std::string &code, const std::string &message, int actuator)
{
    if (m_alarm.active)
        return;
    m_alarm.active = true;
    m_alarm.code = code;
    m_alarm.actuator = actuator;
    m_alarm.time = m_time;
    const auto &pieces = m_traj->pieces();
    if (!pieces.empty()) {
        const motion::Piece &p = pieces[std::min(m_cursor.piece, pieces.size() - 1)];
        m_alarm.line
            = m_traj->program().commands.empty() ? 0 : m_traj->program().commands[p.command].line;
    }
    std::ostringstream msg;
    msg << message << " at line " << m_alarm.line << ", t = " << m_time << " s";
    m_alarm.message = msg.str();
    m_state = MachineState::Alarm;
    m_finishTime = m_time;
}

// One control period in phases, each a function below, in the order step() calls them. They
// are private members in this file only, so the compiler sees the whole period (the plant's
// leg loops vectorise as before); none allocates.

HEXAMILL_PHASE double MachineSimulation::nextFeedScale(bool moving) const
{
    // Towards the override (capped by what the limits allow ahead), or to 0 when holding or
    // stopping; at most m_kRateMax per second either way.
    const double dt = m_period;
    double target = 0.0;
    if (moving) {
        target = std::min(m_override, overrideCap());
        if (m_state == MachineState::Stepping && m_blockEnd >= 0.0)
            target
                = std::min(target, std::sqrt(2.0 * m_kRateMax * std::max(0.0, m_blockEnd - m_tau)));
    }
    if (m_options.paperMode && moving)
        return target; // the paper's profile has no ramps
    return m_k + std::clamp(target - m_k, -m_kRateMax * dt, m_kRateMax * dt);
}

HEXAMILL_PHASE void MachineSimulation::setPoint(double kRate, SetPoint &sp)
{
    const double dt = m_period;
    m_traj->sample(m_tau, sp.planned, m_cursor);
    const motion::TrajectorySample &ts = sp.planned;
    sp.rate = ts.rate * m_k;
    sp.acceleration = ts.acceleration * (m_k * m_k) + ts.rate * kRate;
    sp.jerk = m_havePrevious ? LegVector((sp.acceleration - m_previousAcceleration) / dt)
                             : LegVector::Zero();
}

HEXAMILL_PHASE void MachineSimulation::updateLoad(const SetPoint &sp, bool moving)
{
    if (!m_load.active() || m_steps % kLoadPeriods != 0)
        return;
    const motion::TrajectorySample &ts = sp.planned;
    const Eigen::Vector3d travel = ts.pose.position - m_loadPosition;
    m_loadPosition = ts.pose.position;
    bool cutting = false;
    if (m_load.cuts() && moving && m_k > 0.0 && travel.squaredNorm() > 1e-18) {
        const auto &pieces = m_traj->pieces();
        const auto &commands = m_traj->program().commands;
        cutting = ts.piece < pieces.size() && pieces[ts.piece].moves()
                  && ts.command < commands.size()
                  && commands[ts.command].motion != gcode::MotionKind::Rapid;
    }
    const LegGeometry &g = m_traj->geometry(ts.tool);
    const Eigen::Vector3d toolOffset = g.platform[0] - m_machine.platformJoints[0];
    m_legForce = m_load.legForces(g, ts.pose, toolOffset, travel.normalized(), cutting);
    // τ = f · r_bs: thrust into shaft torque through the lead [N·m].
    const double lead = m_machine.drive.screwLeadMmPerRad * 1e-3;
    const double half = 0.5 * m_machine.drive.backlashMm;
    for (int i = 0; i < kLegCount; ++i) {
        m_loadTorque[i] = m_machine.drive.loadTorqueNm + m_legForce[i] * lead;
        // Compression pushes the leg onto the nut's shortening flank, tension onto the other.
        const double f = m_legForce[i];
        m_train.gapLo[i] = f > 0.0 ? -half : f < 0.0 ? half : -half;
        m_train.gapHi[i] = f > 0.0 ? -half : f < 0.0 ? half : half;
    }
}

HEXAMILL_PHASE void MachineSimulation::takeUpBacklash(const SetPoint &sp, LegVector &rate,
                                                      LegVector &acceleration)
{
    // After a reversal of the planned rate, drive the motor across the gap by feed-forward on
    // a time-optimal ramp (half the speed limit, the acceleration limit); the leg sensor never
    // sees it, so the PI loops stay on the leg.
    const double half = 0.5 * m_machine.control.backlashCompensationMm;
    const double dt = m_period;
    for (int i = 0; i < kLegCount; ++i) {
        if (sp.rate[i] > 1e-9)
            m_direction[i] = 1;
        else if (sp.rate[i] < -1e-9)
            m_direction[i] = -1;
        const ActuatorLimits &a = m_machine.actuators[i];
        const double e = m_direction[i] * half - m_takeup[i];
        const double want = std::copysign(
            std::min({0.5 * a.maxVelocityMmPerS,
                      std::sqrt(2.0 * a.maxAccelerationMmPerS2 * std::abs(e)), std::abs(e) / dt}),
            e);
        const double dv = a.maxAccelerationMmPerS2 * dt;
        const double v = m_takeupRate[i] + std::clamp(want - m_takeupRate[i], -dv, dv);
        acceleration[i] = (v - m_takeupRate[i]) / dt;
        rate[i] = v;
        m_takeup[i] += v * dt;
        m_takeupRate[i] = v;
    }
}

HEXAMILL_PHASE FkResult MachineSimulation::actualPose(const motion::TrajectorySample &ts)
{
    // Forward kinematics of the actual leg lengths, from the last pose (a few iterations).
    FkOptions fkOptions;
    fkOptions.toleranceMm = 1e-9;
    fkOptions.maxIterations = 20;
    const FkResult fk = m_fk.solve(m_traj->geometry(ts.tool), m_length, fkOptions);
    if (fk.ok())
        m_actualPose = fk.pose;
    return fk;
}

HEXAMILL_PHASE void MachineSimulation::checkFollowingError(const LegVector &desired,
                                                           const LegVector &measured)
{
    // On what the controller sees, not on the true lengths.
    if (m_state == MachineState::Alarm || !(m_followingLimit > 0.0) || m_state == MachineState::Idle
        || m_state == MachineState::Finished)
        return;
    for (int i = 0; i < kLegCount; ++i) {
        const double e = desired[i] - measured[i];
        if (std::abs(e) > m_followingLimit) {
            std::ostringstream msg;
            msg.precision(4);
            msg << "following error: actuator " << i + 1 << " is " << std::abs(e)
                << " mm from its set point (limit " << m_followingLimit << " mm)";
            trip("following-error", msg.str(), i);
            return;
        }
    }
}

HEXAMILL_PHASE LegVector MachineSimulation::controlLaw(const SetPoint &sp,
                                                       const LegVector &measured)
{
    // Cascade PI per leg, with feed-forward of the planned rate (and the drive's model voltage),
    // saturated at the supply, with conditional-integration anti-windup. Drives off in alarm.
    const ControllerParameters &c = m_machine.control;
    const double dt = m_period;
    const motion::TrajectorySample &ts = sp.planned;
    LegVector voltage = LegVector::Zero();
    const double vmax = m_machine.drive.supplyVoltageV;
    const bool drivesOn = m_state != MachineState::Alarm;
    const bool rateFF = c.rateFeedForward && !m_options.paperMode;
    const bool voltageFF = c.voltageFeedForward && !m_options.paperMode;
    const bool takeUp = c.backlashCompensationMm > 0.0 && !m_options.paperMode && drivesOn;
    LegVector takeUpRate = LegVector::Zero(), takeUpAcceleration = LegVector::Zero();
    if (takeUp)
        takeUpBacklash(sp, takeUpRate, takeUpAcceleration);
    if (!drivesOn)
        return voltage;
    // The feed-forward terms first, in loops over the legs without branches: they vectorise
    // (the divisions two legs at a time), where inside the controller's loop each leg's five
    // divisions ran one after the other. The same operations per leg: the same results.
    double rateFeedForward[kLegCount] = {}, voltageFeedForward[kLegCount] = {};
    // The rate is measured as the difference of two readings, i.e. the mean rate over the last
    // period; feed forward the planned rate over the same period, so that following the plan
    // exactly leaves no rate error for the integrator to wind up on.
    if (rateFF && m_havePrevious) {
        for (int i = 0; i < kLegCount; ++i)
            rateFeedForward[i] = (ts.length[i] - m_previousDesired[i]) / dt;
    } else if (rateFF) {
        for (int i = 0; i < kLegCount; ++i)
            rateFeedForward[i] = sp.rate[i];
    }
    // The voltage is held for the whole period: feed forward what the motion needs at the
    // middle of it, not at its start (halves the hold's lag).
    const DriveParameters &drive = m_machine.drive;
    if (voltageFF) {
        for (int i = 0; i < kLegCount; ++i)
            voltageFeedForward[i]
                = feedForwardVoltage(drive, sp.rate[i] + 0.5 * dt * sp.acceleration[i],
                                     sp.acceleration[i] + 0.5 * dt * sp.jerk[i], sp.jerk[i]);
    }
    if (takeUp) { // feedForwardVoltage is affine: this adds the take-up's share only
        for (int i = 0; i < kLegCount; ++i)
            voltageFeedForward[i]
                += feedForwardVoltage(drive, takeUpRate[i], takeUpAcceleration[i], 0.0)
                   - feedForwardVoltage(drive, 0.0, 0.0, 0.0);
    }
    const double rateAlpha = m_sensor.rateFilterAlpha();
    for (int i = 0; i < kLegCount; ++i) {
        CascadePiInput in;
        in.lengthSet = ts.length[i];
        in.rateFeedForward = rateFeedForward[i];
        in.voltageFeedForward = voltageFeedForward[i];
        in.measured = measured[i];
        in.rateFilterAlpha = rateAlpha;
        voltage[i] = cascadePiStep(c, vmax, dt, in, m_controller[i]);
    }
    return voltage;
}

HEXAMILL_PHASE void MachineSimulation::recordSample(const SetPoint &sp, const LegVector &measured,
                                                    const LegVector &voltage, double tipError,
                                                    int fkIterations, ControlSample &s) const
{
    const motion::TrajectorySample &ts = sp.planned;
    s.time = m_time;
    s.plannedTime = m_tau;
    s.feedScale = m_k;
    s.line = ts.line;
    s.command = ts.command;
    s.state = m_state;
    s.lengthDesired = ts.length;
    s.lengthActual = m_length;
    s.lengthMeasured = measured;
    s.rateDesired = sp.rate;
    s.rateActual = m_speed * m_machine.drive.screwLeadMmPerRad;
    s.voltage = voltage;
    s.current = m_current;
    s.poseDesired = ts.pose;
    s.poseActual = m_actualPose;
    s.tipErrorMm = tipError;
    s.fkIterations = fkIterations;
}

HEXAMILL_PHASE void MachineSimulation::accumulateMetrics(const SetPoint &sp,
                                                         const LegVector &voltage, double tipError,
                                                         int fkIterations)
{
    // Over the time the machine is being driven along the program.
    if (m_state != MachineState::Running && m_state != MachineState::Stepping
        && m_state != MachineState::Holding && m_state != MachineState::Stopping)
        return;
    const LegVector rateActual = m_speed * m_machine.drive.screwLeadMmPerRad;
    for (int i = 0; i < kLegCount; ++i) {
        Acc &a = m_acc[i];
        const double e = sp.planned.length[i] - m_length[i];
        const double re = sp.rate[i] - rateActual[i];
        a.sum += e;
        a.sumAbs += std::abs(e);
        a.sumSq += e * e;
        a.max = std::max(a.max, std::abs(e));
        a.rateSum += re;
        a.rateSumAbs += std::abs(re);
        a.rateMax = std::max(a.rateMax, std::abs(re));
    }
    m_tipSum += tipError;
    m_tipSumSq += tipError * tipError;
    if (tipError > m_tipMax) {
        m_tipMax = tipError;
        m_tipMaxLine = sp.planned.line;
    }
    m_voltMax = std::max(m_voltMax, voltage.cwiseAbs().maxCoeff());
    m_fkMax = std::max(m_fkMax, fkIterations);
    ++m_counted;
}

namespace {

/// The six legs' plant state as plain arrays, local to one period: nothing can alias them, so
/// the compiler keeps them in registers across the sub-steps and vectorises the leg loops (with
/// the members behind Eigen pointers every step stored and reloaded them).
struct LegState
{
    double cur[kLegCount], spd[kLegCount], nut[kLegCount], len[kLegCount];
};

/// The exact ZOH step of the six legs' (current, speed, length) with the voltage held over the
/// control period. The length does not act back on current and speed (Φ's third column is
/// (0, 0, 1) exactly), and the input terms are constant over the period unless the drive train
/// is non-linear (friction, current limit, backlash): then they are recomputed every step.
/// Everything a step reads is copied in here once per period, for the same reason as LegState.
class LegPlant
{
public:
    template<typename Train>
    LegPlant(const DiscreteDrive &d, const Train &t, const LegVector &voltage,
             const LegVector &loadTorque)
        : m_invRegularisation(t.invRegularisation)
        , m_coulombNm(t.coulombNm)
        , m_stribeckNm(t.stribeckNm)
        , m_invStribeckSq(t.invStribeckSq)
        , m_currentMaxA(t.currentMaxA)
        , m_invGammaU0(t.invGammaU0)
        , m_supplyV(t.supplyV)
        , m_p00(d.phi(0, 0))
        , m_p01(d.phi(0, 1))
        , m_p10(d.phi(1, 0))
        , m_p11(d.phi(1, 1))
        , m_p20(d.phi(2, 0))
        , m_p21(d.phi(2, 1))
        , m_gu0(d.gammaU[0])
        , m_gu1(d.gammaU[1])
        , m_gu2(d.gammaU[2])
        , m_gd0(d.gammaD[0])
        , m_gd1(d.gammaD[1])
        , m_gd2(d.gammaD[2])
    {
        for (int i = 0; i < kLegCount; ++i) {
            m_voltage[i] = voltage[i];
            m_load[i] = loadTorque[i];
            m_gapLo[i] = t.gapLo[i];
            m_gapHi[i] = t.gapHi[i];
            m_u0[i] = d.gammaU[0] * voltage[i] + d.gammaD[0] * loadTorque[i];
            m_u1[i] = d.gammaU[1] * voltage[i] + d.gammaD[1] * loadTorque[i];
            m_u2[i] = d.gammaU[2] * voltage[i] + d.gammaD[2] * loadTorque[i];
        }
    }

    /// One plant step of (cur, spd, len) [A, rad/s, mm] in place: 12 multiply-adds per leg in
    /// loops over the six legs that vectorise.
    [[gnu::always_inline]] void substep(LegState &s) const
    {
        for (int i = 0; i < kLegCount; ++i) {
            const double x0 = s.cur[i], x1 = s.spd[i];
            s.cur[i] = m_p00 * x0 + m_p01 * x1 + m_u0[i];
            s.spd[i] = m_p10 * x0 + m_p11 * x1 + m_u1[i];
            s.len[i] = s.len[i] + (m_p20 * x0 + m_p21 * x1 + m_u2[i]);
        }
    }

    /// The same step through the non-linear drive train: friction (Hess and Soom's Stribeck
    /// curve with a regularised sign), the amplifier's current limit (it lowers the voltage so
    /// that the step ends at the limit) and the nut's dead band between `nut` and `len`.
    template<bool Friction, bool CurrentLimit, bool Backlash>
    [[gnu::always_inline]] void substep(LegState &s) const
    {
        for (int i = 0; i < kLegCount; ++i) {
            const double x0 = s.cur[i], x1 = s.spd[i];
            double torque = m_load[i];
            if constexpr (Friction) {
                const double sign = std::clamp(x1 * m_invRegularisation, -1.0, 1.0);
                torque += (m_coulombNm + m_stribeckNm / (1.0 + x1 * x1 * m_invStribeckSq)) * sign;
            }
            double v = m_voltage[i];
            if constexpr (CurrentLimit) {
                const double free = m_p00 * x0 + m_p01 * x1 + m_gd0 * torque;
                v = std::clamp(v, (-m_currentMaxA - free) * m_invGammaU0,
                               (m_currentMaxA - free) * m_invGammaU0);
                v = std::clamp(v, -m_supplyV, m_supplyV);
            }
            s.cur[i] = m_p00 * x0 + m_p01 * x1 + m_gu0 * v + m_gd0 * torque;
            s.spd[i] = m_p10 * x0 + m_p11 * x1 + m_gu1 * v + m_gd1 * torque;
            if constexpr (Backlash) {
                s.nut[i] += m_p20 * x0 + m_p21 * x1 + m_gu2 * v + m_gd2 * torque;
                s.len[i] = std::clamp(s.len[i], s.nut[i] + m_gapLo[i], s.nut[i] + m_gapHi[i]);
            } else {
                s.len[i] += m_p20 * x0 + m_p21 * x1 + m_gu2 * v + m_gd2 * torque;
            }
        }
    }

private:
    friend bool linearPeriodInLanes(const LegPlant &legs, int substeps, LegState &state,
                                    const double *strokeMin, const double *strokeMax);

    // The drive train's constants (MachineSimulation::DriveTrain), copied: read every step.
    const double m_invRegularisation, m_coulombNm, m_stribeckNm, m_invStribeckSq;
    const double m_currentMaxA, m_invGammaU0, m_supplyV;
    const double m_p00, m_p01, m_p10, m_p11, m_p20, m_p21;
    const double m_gu0, m_gu1, m_gu2, m_gd0, m_gd1, m_gd2;
    double m_voltage[kLegCount], m_load[kLegCount], m_gapLo[kLegCount], m_gapHi[kLegCount];
    double m_u0[kLegCount], m_u1[kLegCount], m_u2[kLegCount];
};

/// The plant steps of one period with the drive train's effects fixed at compile time (effects
/// that are off cost nothing); with Track it keeps each leg's extremes in `lo`/`hi`, without it
/// it stops after the first step that leaves a stroke.
template<bool Track, bool Linear, bool Friction, bool CurrentLimit, bool Backlash, typename Plant>
[[gnu::always_inline]] inline void runPeriod(const Plant &legs, int substeps, LegState &state,
                                             const double *strokeMin, const double *strokeMax,
                                             double *lo, double *hi)
{
    // Locals, so that no store through one pointer can change what another reads.
    LegState s = state;
    double low[kLegCount], high[kLegCount];
    for (int i = 0; i < kLegCount; ++i)
        low[i] = high[i] = s.len[i];
    bool hit = false;
    for (int sub = 0; sub < substeps && !hit; ++sub) {
        if constexpr (Linear)
            legs.substep(s);
        else
            legs.template substep<Friction, CurrentLimit, Backlash>(s);
        if constexpr (Track) {
            for (int i = 0; i < kLegCount; ++i) {
                low[i] = std::min(low[i], s.len[i]);
                high[i] = std::max(high[i], s.len[i]);
            }
        } else {
            for (int i = 0; i < kLegCount; ++i)
                hit |= (s.len[i] < strokeMin[i]) | (s.len[i] > strokeMax[i]);
        }
    }
    state = s;
    if constexpr (Track) {
        for (int i = 0; i < kLegCount; ++i) {
            lo[i] = low[i];
            hi[i] = high[i];
        }
    }
}

template<bool Track>
[[gnu::always_inline]] inline void runPlantPeriod(int effects, const LegPlant &legs, int n,
                                                  LegState &s, const double *a, const double *b,
                                                  double *lo, double *hi)
{
    switch (effects) {
    case 0:
        return runPeriod<Track, true, false, false, false>(legs, n, s, a, b, lo, hi);
    case 1:
        return runPeriod<Track, false, true, false, false>(legs, n, s, a, b, lo, hi);
    case 2:
        return runPeriod<Track, false, false, true, false>(legs, n, s, a, b, lo, hi);
    case 3:
        return runPeriod<Track, false, true, true, false>(legs, n, s, a, b, lo, hi);
    case 4:
        return runPeriod<Track, false, false, false, true>(legs, n, s, a, b, lo, hi);
    case 5:
        return runPeriod<Track, false, true, false, true>(legs, n, s, a, b, lo, hi);
    case 6:
        return runPeriod<Track, false, false, true, true>(legs, n, s, a, b, lo, hi);
    default:
        return runPeriod<Track, false, true, true, true>(legs, n, s, a, b, lo, hi);
    }
}

/// runPlantPeriod as two functions (templates cannot be cloned): tracking the legs' extremes...
HEXAMILL_PLANT_CLONES void plantPeriodTracked(int effects, const LegPlant &legs, int n, LegState &s,
                                              const double *a, const double *b, double *lo,
                                              double *hi)
{
    runPlantPeriod<true>(effects, legs, n, s, a, b, lo, hi);
}

/// ... and stopping at the first step out of a stroke.
HEXAMILL_PLANT_CLONES void plantPeriodStopping(int effects, const LegPlant &legs, int n,
                                               LegState &s, const double *a, const double *b)
{
    runPlantPeriod<false>(effects, legs, n, s, a, b, nullptr, nullptr);
}

/// Four legs in one vector (GCC's vector extension), for linearPeriodInLanes.
using PlantLanes = double __attribute__((vector_size(32)));

/// The period of the linear plant (no drive-train effects) tracking the legs' extremes, with the
/// six legs in two vectors of four (legs 4 and 5 in the second, two idle lanes at rest): the
/// generic loop compiled this case to scalar code that moved the state through general
/// registers. Each lane does LegPlant::substep's operations for its leg in the same order (no
/// FMA), so the results are the same bit for bit. Returns whether a leg left its stroke.
HEXAMILL_PLANT_CLONES bool linearPeriodInLanes(const LegPlant &legs, int substeps, LegState &state,
                                               const double *strokeMin, const double *strokeMax)
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // (Vectors by reference only: passed by value they would change the default clone's ABI.)
    auto lanes = [](PlantLanes &out, const double *x, int h, double idle) {
        out = h == 0 ? PlantLanes{x[0], x[1], x[2], x[3]} : PlantLanes{x[4], x[5], idle, idle};
    };
    PlantLanes cur[2], spd[2], len[2], u0[2], u1[2], u2[2], low[2], high[2], lo[2], hi[2];
    for (int h = 0; h < 2; ++h) {
        lanes(cur[h], state.cur, h, 0.0);
        lanes(spd[h], state.spd, h, 0.0);
        lanes(len[h], state.len, h, 0.0);
        lanes(u0[h], legs.m_u0, h, 0.0);
        lanes(u1[h], legs.m_u1, h, 0.0);
        lanes(u2[h], legs.m_u2, h, 0.0);
        lanes(lo[h], strokeMin, h, -kInf);
        lanes(hi[h], strokeMax, h, kInf);
        low[h] = high[h] = len[h];
    }
    const double p00 = legs.m_p00, p01 = legs.m_p01, p10 = legs.m_p10, p11 = legs.m_p11;
    const double p20 = legs.m_p20, p21 = legs.m_p21;
    for (int sub = 0; sub < substeps; ++sub) {
        for (int h = 0; h < 2; ++h) {
            const PlantLanes x0 = cur[h], x1 = spd[h];
            cur[h] = p00 * x0 + p01 * x1 + u0[h];
            spd[h] = p10 * x0 + p11 * x1 + u1[h];
            len[h] = len[h] + (p20 * x0 + p21 * x1 + u2[h]);
            // std::min and std::max's comparisons.
            low[h] = len[h] < low[h] ? len[h] : low[h];
            high[h] = high[h] < len[h] ? len[h] : high[h];
        }
    }
    bool outside = false;
    for (int h = 0; h < 2; ++h) {
        const auto out = (low[h] < lo[h]) | (high[h] > hi[h]);
        for (int k = 0; k < 4; ++k)
            outside |= out[k] != 0;
    }
    for (int i = 0; i < kLegCount; ++i) {
        state.cur[i] = cur[i / 4][i % 4];
        state.spd[i] = spd[i / 4][i % 4];
        state.len[i] = len[i / 4][i % 4];
    }
    return outside;
}

} // namespace

HEXAMILL_PHASE int MachineSimulation::plant(const LegVector &voltage)
{
    const DriveTrain &t = m_train;
    const int effects = (t.friction ? 1 : 0) | (t.currentLimit ? 2 : 0) | (t.backlash ? 4 : 0);
    LegState s;
    for (int i = 0; i < kLegCount; ++i) {
        s.cur[i] = m_current[i];
        s.spd[i] = m_speed[i];
        s.nut[i] = m_nut[i];
        s.len[i] = m_length[i];
    }
    // The linear drive: the period in one exact step, unless the bound on a leg's travel over
    // it reaches an end stop; then the reference steps below find the step that leaves it.
    if (effects == 0 && !m_options.referencePlant) {
        const ReachBound &r = m_reach;
        bool near = false;
        for (int i = 0; i < kLegCount; ++i) {
            const double v = voltage[i], tau = m_loadTorque[i];
            const double iss = r.ssCurrentPerV * v + r.ssCurrentPerNm * tau;
            const double wss = r.ssSpeedPerV * v + r.ssSpeedPerNm * tau;
            const double dev
                = std::max(r.currentScale * std::abs(s.cur[i] - iss), std::abs(s.spd[i] - wss));
            const double reach = r.mmPerRadPerS * (std::abs(wss) + r.growth * dev);
            near |= !(s.len[i] - reach > m_strokeMin[i]) | !(s.len[i] + reach < m_strokeMax[i]);
        }
        if (!near) {
            const LegPlant period(m_periodDrive, m_train, voltage, m_loadTorque);
            period.substep(s);
            for (int i = 0; i < kLegCount; ++i) {
                m_current[i] = s.cur[i];
                m_speed[i] = s.spd[i];
                m_length[i] = s.len[i];
            }
            return -1;
        }
    }
    // Run the period without branching per step, keeping each leg's extremes; only when a leg
    // left its stroke somewhere in it, redo the period step by step to stop at that step.
    const bool linear = effects == 0;
    const LegPlant legs(linear ? m_referenceDrive : m_drive, m_train, voltage, m_loadTorque);
    const int steps = linear ? m_referenceSubsteps : m_substeps;
    double lo[kLegCount], hi[kLegCount];
    const LegState saved = s;
    bool outside = false;
    if (linear) {
        outside = linearPeriodInLanes(legs, steps, s, m_strokeMin, m_strokeMax);
    } else {
        plantPeriodTracked(effects, legs, steps, s, m_strokeMin, m_strokeMax, lo, hi);
        for (int i = 0; i < kLegCount; ++i)
            outside |= (lo[i] < m_strokeMin[i]) | (hi[i] > m_strokeMax[i]);
    }
    if (outside) {
        s = saved;
        plantPeriodStopping(effects, legs, steps, s, m_strokeMin, m_strokeMax);
    }
    for (int i = 0; i < kLegCount; ++i) {
        m_current[i] = s.cur[i];
        m_speed[i] = s.spd[i];
        m_nut[i] = s.nut[i];
        m_length[i] = s.len[i];
    }
    return outside ? stopAtEndStops() : -1;
}

HEXAMILL_PHASE int MachineSimulation::stopAtEndStops()
{
    // An end stop: the leg stops dead there (rare - the validator keeps programs inside).
    int endStopLeg = -1;
    for (int i = 0; i < kLegCount; ++i) {
        if (m_length[i] > m_strokeMax[i]) {
            m_length[i] = m_strokeMax[i];
            m_speed[i] = std::min(m_speed[i], 0.0);
            endStopLeg = i;
        } else if (m_length[i] < m_strokeMin[i]) {
            m_length[i] = m_strokeMin[i];
            m_speed[i] = std::max(m_speed[i], 0.0);
            endStopLeg = i;
        }
    }
    return endStopLeg;
}

HEXAMILL_PHASE bool MachineSimulation::holdAtProgramStop(double tauPrevious)
{
    // M0/M1 in the program: the planned speed is zero there; hold exactly at it.
    const auto &pieces = m_traj->pieces();
    if (!m_options.holdAtProgramStops || pieces.empty())
        return false;
    for (std::size_t p = m_traj->pieceAt(tauPrevious, m_cursor.piece);
         p < pieces.size() && pieces[p].t0 <= m_tau; ++p) {
        if (pieces[p].kind == motion::PieceKind::Stop && p != m_lastStopPiece
            && pieces[p].t0 >= tauPrevious) {
            m_tau = pieces[p].t0;
            m_k = 0.0;
            m_lastStopPiece = p;
            m_state = MachineState::Held;
            return true;
        }
    }
    return false;
}

HEXAMILL_PHASE bool MachineSimulation::holdAtBlockEnd(double tauPrevious, double duration)
{
    // Single block: hold at the end of the block τ is in, the last piece of its command.
    const auto &pieces = m_traj->pieces();
    if (m_state != MachineState::Stepping || pieces.empty())
        return false;
    if (m_blockEnd < 0.0) {
        std::size_t p = m_traj->pieceAt(tauPrevious, m_cursor.piece);
        const std::uint32_t command = pieces[p].command;
        while (p + 1 < pieces.size() && pieces[p + 1].command == command)
            ++p;
        m_blockEnd = pieces[p].t1();
    }
    if (!(m_tau >= m_blockEnd - 1e-12))
        return false;
    m_tau = std::min(m_blockEnd, duration);
    m_k = 0.0;
    m_blockEnd = -1.0;
    m_state = m_tau >= duration ? MachineState::Running : MachineState::Held;
    return m_state == MachineState::Held;
}

HEXAMILL_PHASE void MachineSimulation::advance(double kNext, double kRate)
{
    // Along the trajectory, then what happens there: program stops, block ends, the end.
    const double dt = m_period;
    const double duration = m_traj->duration();
    const double tauPrevious = m_tau;
    if (m_state != MachineState::Alarm) {
        m_tau = std::min(duration, m_tau + 0.5 * (m_k + kNext) * dt);
        m_k = kNext;
        m_kRate = kRate;
    } else {
        m_k = 0.0;
        m_kRate = 0.0;
    }
    switch (m_state) {
    case MachineState::Running:
    case MachineState::Stepping:
        if (holdAtProgramStop(tauPrevious) || holdAtBlockEnd(tauPrevious, duration))
            break;
        if (m_tau >= duration) {
            m_settle += dt;
            if (m_settle >= m_options.settleTimeS) {
                m_state = MachineState::Finished;
                m_finishTime = m_time;
            }
        }
        break;
    case MachineState::Holding:
        if (m_k <= 0.0) {
            m_k = 0.0;
            m_state = MachineState::Held;
        }
        break;
    case MachineState::Stopping:
        if (m_k <= 0.0) {
            m_k = 0.0;
            m_aborted = true;
            m_state = MachineState::Finished;
            m_finishTime = m_time;
        }
        break;
    default:
        break;
    }
}

void MachineSimulation::step(ControlSample *out)
{
    const double dt = m_period;
    const bool moving = m_state == MachineState::Running || m_state == MachineState::Stepping;
    // The feed scale k = dτ/dt for the end of the period, and its rate over it.
    const double kNext = nextFeedScale(moving);
    const double kRate = (kNext - m_k) / dt;

    SetPoint sp;
    setPoint(kRate, sp);
    updateLoad(sp, moving);
    const LegVector measured = m_sensor.read(m_length);
    const FkResult fk = actualPose(sp.planned);
    const double tipError = (m_actualPose.position - sp.planned.pose.position).norm();

    checkFollowingError(sp.planned.length, measured);
    if (!fk.ok() && m_state != MachineState::Alarm && m_state != MachineState::Idle)
        trip("kinematics",
             "forward kinematics failed (" + std::string(fkStatusName(fk.status)) + ")", -1);

    const LegVector voltage = controlLaw(sp, measured);
    if (out)
        recordSample(sp, measured, voltage, tipError, fk.iterations, *out);
    accumulateMetrics(sp, voltage, tipError, fk.iterations);

    const int endStopLeg = plant(voltage);
    m_previousAcceleration = sp.acceleration;
    m_previousDesired = sp.planned.length;
    m_havePrevious = true;
    m_time += dt;
    ++m_steps;
    if (endStopLeg >= 0 && m_state != MachineState::Alarm)
        trip("end-stop", "actuator " + std::to_string(endStopLeg + 1) + " hit its end stop",
             endStopLeg);

    advance(kNext, kRate);
}

std::uint64_t MachineSimulation::runToEnd(std::uint64_t maxSteps)
{
    std::uint64_t n = 0;
    if (m_state == MachineState::Idle)
        start();
    while (n < maxSteps && m_state != MachineState::Finished && m_state != MachineState::Alarm) {
        if (m_state == MachineState::Held)
            resume();
        step(nullptr);
        ++n;
    }
    return n;
}

Metrics MachineSimulation::metrics() const
{
    Metrics m;
    const double n = double(std::max<std::uint64_t>(1, m_counted));
    Acc all;
    for (int i = 0; i < kLegCount; ++i) {
        const Acc &a = m_acc[i];
        ActuatorMetrics &l = m.legs[i];
        l.meanErrorMm = a.sum / n;
        l.meanAbsErrorMm = a.sumAbs / n;
        l.rmsErrorMm = std::sqrt(a.sumSq / n);
        l.maxAbsErrorMm = a.max;
        l.meanRateErrorMmPerS = a.rateSum / n;
        l.meanAbsRateErrorMmPerS = a.rateSumAbs / n;
        l.maxAbsRateErrorMmPerS = a.rateMax;
        all.sum += a.sum;
        all.sumAbs += a.sumAbs;
        all.sumSq += a.sumSq;
        all.max = std::max(all.max, a.max);
        all.rateSum += a.rateSum;
        all.rateSumAbs += a.rateSumAbs;
        all.rateMax = std::max(all.rateMax, a.rateMax);
    }
    const double n6 = 6.0 * n;
    m.overall.meanErrorMm = all.sum / n6;
    m.overall.meanAbsErrorMm = all.sumAbs / n6;
    m.overall.rmsErrorMm = std::sqrt(all.sumSq / n6);
    m.overall.maxAbsErrorMm = all.max;
    m.overall.meanRateErrorMmPerS = all.rateSum / n6;
    m.overall.meanAbsRateErrorMmPerS = all.rateSumAbs / n6;
    m.overall.maxAbsRateErrorMmPerS = all.rateMax;
    m.maxTipErrorMm = m_tipMax;
    m.meanTipErrorMm = m_tipSum / n;
    m.rmsTipErrorMm = std::sqrt(m_tipSumSq / n);
    m.maxTipErrorLine = m_tipMaxLine;
    const bool done = m_state == MachineState::Finished || m_state == MachineState::Alarm;
    m.cycleTimeS = (done ? m_finishTime : m_time) - m_runStart;
    m.maxVoltageV = m_voltMax;
    m.samples = m_counted;
    m.maxFkIterations = m_fkMax;
    return m;
}

} // namespace hexamill::control
