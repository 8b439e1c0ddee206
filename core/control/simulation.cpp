#include "hexamill/control/simulation.h"

#include "hexamill/control/cascade_pi.h"
#include "hexamill/kinematics/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// step()'s phases are functions for the reader only: inlined into it (calls cost ~7 % of speed).
#define HEXAMILL_PHASE [[gnu::always_inline]] inline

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

MachineSimulation::MachineSimulation(const MachineModel &machine,
                                     std::shared_ptr<const motion::Trajectory> trajectory,
                                     const SimulationOptions &options)
    : m_machine(machine)
    , m_traj(std::move(trajectory))
    , m_options(options)
{
    const ControllerParameters &c = m_machine.control;
    m_period = c.controlPeriodS;
    m_substeps = std::max(1, c.plantSubsteps);
    m_drive = discretize(DriveSystem::fromDrive(m_machine.drive), m_period / m_substeps);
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
    for (int i = 0; i < kLegCount; ++i)
        m_rng[i].seed(m_machine.sensor.seed + std::uint64_t(i) * 0x9E3779B97F4A7C15ull);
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
    m_tipSum = m_tipMax = m_voltMax = 0.0;
    m_counted = 0;
    m_fkMax = 0;
    m_finishTime = 0.0;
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

/// The set point of this period at τ, scaled by the feed scale k.
struct MachineSimulation::SetPoint
{
    motion::TrajectorySample planned; ///< at τ, for k = 1
    LegVector rate;                   ///< l'·k [mm/s]
    LegVector acceleration;           ///< l''·k² + l'·dk/dt [mm/s²]
    LegVector jerk;                   ///< difference of the accelerations [mm/s³]
};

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

HEXAMILL_PHASE LegVector MachineSimulation::sensor()
{
    // Linear potentiometer (offset, gain, noise, ADC), ideal by default.
    const SensorParameters &sp = m_machine.sensor;
    LegVector measured = m_length;
    if (sp.offsetMm == 0.0 && sp.gainError == 0.0 && !(sp.noiseStdDevMm > 0.0) && sp.adcBits <= 0)
        return measured;
    for (int i = 0; i < kLegCount; ++i) {
        double m = (m_length[i] + sp.offsetMm) * (1.0 + sp.gainError);
        if (sp.noiseStdDevMm > 0.0) {
            std::normal_distribution<double> noise(0.0, sp.noiseStdDevMm);
            m += noise(m_rng[i]);
        }
        if (sp.adcBits > 0) {
            const double lo = m_machine.actuators[i].strokeMinMm;
            const double hi = m_machine.actuators[i].strokeMaxMm;
            const double q = (hi - lo) / (std::ldexp(1.0, sp.adcBits) - 1.0);
            m = lo + std::round(std::clamp(m - lo, 0.0, hi - lo) / q) * q;
        }
        measured[i] = m;
    }
    return measured;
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
    for (int i = 0; i < kLegCount && drivesOn; ++i) {
        CascadePiInput in;
        in.lengthSet = ts.length[i];
        // The rate is measured as the difference of two readings, i.e. the mean rate over the
        // last period; feed forward the planned rate over the same period, so that following
        // the plan exactly leaves no rate error for the integrator to wind up on.
        in.rateFeedForward
            = rateFF ? (m_havePrevious ? (ts.length[i] - m_previousDesired[i]) / dt : sp.rate[i])
                     : 0.0;
        // The voltage is held for the whole period: feed forward what the motion needs at the
        // middle of it, not at its start (halves the hold's lag).
        in.voltageFeedForward
            = voltageFF
                  ? feedForwardVoltage(m_machine.drive, sp.rate[i] + 0.5 * dt * sp.acceleration[i],
                                       sp.acceleration[i] + 0.5 * dt * sp.jerk[i], sp.jerk[i])
                  : 0.0;
        in.measured = measured[i];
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
    m_tipMax = std::max(m_tipMax, tipError);
    m_voltMax = std::max(m_voltMax, voltage.cwiseAbs().maxCoeff());
    m_fkMax = std::max(m_fkMax, fkIterations);
    ++m_counted;
}

namespace {

/// The exact ZOH step of the six legs' (current, speed, length) with the voltage held over the
/// control period. The length does not act back on current and speed (Φ's third column is
/// (0, 0, 1) exactly), and the input terms are constant over the period unless dry friction
/// depends on the speed: 12 multiply-adds per leg and step, in loops over the six legs that
/// vectorise.
class LegPlant
{
public:
    LegPlant(const DiscreteDrive &d, const DriveParameters &drive, const LegVector &voltage)
        : m_d(d)
        , m_voltage(voltage)
        , m_coulomb(drive.coulombFrictionNm)
        , m_load(drive.loadTorqueNm)
        , m_p00(d.phi(0, 0))
        , m_p01(d.phi(0, 1))
        , m_p10(d.phi(1, 0))
        , m_p11(d.phi(1, 1))
        , m_p20(d.phi(2, 0))
        , m_p21(d.phi(2, 1))
    {
        for (int i = 0; i < kLegCount; ++i) {
            m_u0[i] = d.gammaU[0] * voltage[i] + d.gammaD[0] * m_load;
            m_u1[i] = d.gammaU[1] * voltage[i] + d.gammaD[1] * m_load;
            m_u2[i] = d.gammaU[2] * voltage[i] + d.gammaD[2] * m_load;
        }
    }

    /// One plant step of (cur, spd, len) [A, rad/s, mm] in place.
    void substep(double *cur, double *spd, double *len)
    {
        const DiscreteDrive &d = m_d;
        if (m_coulomb != 0.0) {
            for (int i = 0; i < kLegCount; ++i) {
                const double torque = m_load + m_coulomb * std::tanh(spd[i] / 0.05);
                m_u0[i] = d.gammaU[0] * m_voltage[i] + d.gammaD[0] * torque;
                m_u1[i] = d.gammaU[1] * m_voltage[i] + d.gammaD[1] * torque;
                m_u2[i] = d.gammaU[2] * m_voltage[i] + d.gammaD[2] * torque;
            }
        }
        for (int i = 0; i < kLegCount; ++i) {
            const double x0 = cur[i], x1 = spd[i];
            cur[i] = m_p00 * x0 + m_p01 * x1 + m_u0[i];
            spd[i] = m_p10 * x0 + m_p11 * x1 + m_u1[i];
            len[i] = len[i] + (m_p20 * x0 + m_p21 * x1 + m_u2[i]);
        }
    }

private:
    const DiscreteDrive &m_d;
    const LegVector &m_voltage;
    const double m_coulomb, m_load;
    const double m_p00, m_p01, m_p10, m_p11, m_p20, m_p21;
    double m_u0[kLegCount], m_u1[kLegCount], m_u2[kLegCount];
};

} // namespace

HEXAMILL_PHASE int MachineSimulation::plant(const LegVector &voltage)
{
    LegPlant legs(m_drive, m_machine.drive, voltage);
    double *cur = m_current.data(), *spd = m_speed.data(), *len = m_length.data();
    // Run the period without branching per step, keeping each leg's extremes; only when a leg
    // left its stroke somewhere in it, redo the period step by step to stop at that step.
    const LegVector saved[3] = {m_current, m_speed, m_length};
    double lo[kLegCount], hi[kLegCount];
    for (int i = 0; i < kLegCount; ++i)
        lo[i] = hi[i] = len[i];
    for (int sub = 0; sub < m_substeps; ++sub) {
        legs.substep(cur, spd, len);
        for (int i = 0; i < kLegCount; ++i) {
            lo[i] = std::min(lo[i], len[i]);
            hi[i] = std::max(hi[i], len[i]);
        }
    }
    bool outside = false;
    for (int i = 0; i < kLegCount; ++i)
        outside |= (lo[i] < m_strokeMin[i]) | (hi[i] > m_strokeMax[i]);
    if (!outside)
        return -1;
    m_current = saved[0];
    m_speed = saved[1];
    m_length = saved[2];
    LegPlant replay(m_drive, m_machine.drive, voltage);
    bool hit = false;
    for (int sub = 0; sub < m_substeps && !hit; ++sub) {
        replay.substep(cur, spd, len);
        for (int i = 0; i < kLegCount; ++i)
            hit |= (len[i] < m_strokeMin[i]) | (len[i] > m_strokeMax[i]);
    }
    return stopAtEndStops();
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
    const LegVector measured = sensor();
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
    const bool done = m_state == MachineState::Finished || m_state == MachineState::Alarm;
    m.cycleTimeS = (done ? m_finishTime : m_time) - m_runStart;
    m.maxVoltageV = m_voltMax;
    m.samples = m_counted;
    m.maxFkIterations = m_fkMax;
    return m;
}

} // namespace hexamill::control
