#include "ui/manual_control.h"

#include "hexamill/common/units.h"
#include "hexamill/motion/segment.h"
#include "hexamill/validate/reach.h"
#include "hexamill/validate/validator.h"
#include "ui/program_session.h"
#include "ui/simulation_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hexamill::ui {

namespace {

constexpr double kContinuousMm = 2000.0; ///< a continuous jog's target: beyond any workspace
constexpr double kContinuousDeg = 360.0;
constexpr double kSmallestJog = 1e-4; ///< [mm or deg] shorter is no move

bool endOfRun(control::MachineState s)
{
    return s == control::MachineState::Finished || s == control::MachineState::Alarm;
}

/// "G53 G1 X.. Y.. Z.. A.. B.. C.. F..": a move to a machine pose.
std::string machineMove(const gcode::Position &p, const char *motion, double feed)
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "G53 %s X%.6f Y%.6f Z%.6f A%.6f B%.6f C%.6f", motion, p[0],
                  p[1], p[2], p[3], p[4], p[5]);
    std::string text(buffer);
    if (feed > 0.0) {
        std::snprintf(buffer, sizeof buffer, " F%.3f", feed);
        text += buffer;
    }
    return text;
}

} // namespace

QString ManualControl::notHomedText()
{
    return tr("The machine is not homed: press Home all first.");
}

QString ManualControl::limitText(const validate::PoseCheck &check)
{
    using validate::PoseLimit;
    switch (check.limit) {
    case PoseLimit::None:
        break;
    case PoseLimit::StrokeMax:
        return tr("the stroke maximum of actuator %1").arg(check.leg + 1);
    case PoseLimit::StrokeMin:
        return tr("the stroke minimum of actuator %1").arg(check.leg + 1);
    case PoseLimit::BaseJoint:
        return tr("the base joint angle limit of actuator %1").arg(check.leg + 1);
    case PoseLimit::PlatformJoint:
        return tr("the platform joint angle limit of actuator %1").arg(check.leg + 1);
    case PoseLimit::Singularity:
        return tr("the singularity margin");
    case PoseLimit::Clearance:
        return tr("the minimum gap between two legs");
    }
    return tr("no limit");
}

ManualControl::ManualControl(ProgramSession *session, SimulationController *sim, QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_sim(sim)
    , m_pose(session->machine().home)
{}

gcode::Position ManualControl::position() const
{
    return motion::toPosition(m_pose);
}

void ManualControl::setJogSpeed(double linearMmPerMin, double angularDegPerMin)
{
    m_jogLinear = linearMmPerMin;
    m_jogAngular = angularDegPerMin;
}

ManualMove ManualControl::parseAndValidate(const std::string &text, const QString &name) const
{
    return validateWith(text, name, m_modal, m_feed);
}

ManualMove ManualControl::validateFrom(const std::string &text, const QString &name,
                                       const gcode::ModalState &modal, double feed,
                                       const Pose &from) const
{
    const MachineModel &machine = m_session->machine();
    gcode::ParseOptions po = validate::parseOptionsFor(machine);
    po.workOffsets = m_session->workOffsets();
    po.tools = m_session->tools();
    po.start = motion::toPosition(from);
    po.modal = modal;
    po.modal.localOffset = m_session->g92(); // the Work Offsets page's G92 (MDI G92 too)
    po.feedMmPerMin = feed;
    po.fileName = name.toStdString();
    po.recordModal = true;
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, po));
    ManualMove move;
    move.endModal = program->endModal;
    move.endFeedMmPerMin = program->endFeedMmPerMin;
    const auto firstError = [&move](const std::vector<Diagnostic> &diagnostics) {
        for (const Diagnostic &d : diagnostics)
            if (d.severity == Severity::Error) {
                move.error = QString::fromStdString(d.message);
                move.errorColumn = int(d.column);
                return true;
            }
        return false;
    };
    if (firstError(program->diagnostics))
        return move;
    validate::ValidateOptions vo;
    vo.strict = m_session->strict();
    vo.threads = 1; // one line: threads cost more than they save
    validate::Validation v = validate::validateProgram(program, machine, vo);
    if (firstError(v.report.diagnostics))
        return move;
    move.trajectory = std::move(v.trajectory);
    return move;
}

ManualMove ManualControl::buildMdi(const QString &line) const
{
    return parseAndValidate(line.toStdString(), tr("MDI"));
}

ManualMove ManualControl::buildMdiFrom(const QString &line, const Pose &from) const
{
    return validateFrom(line.toStdString(), tr("MDI"), m_modal, m_feed, from);
}

void ManualControl::adoptModal(const ManualMove &move)
{
    m_modal = move.endModal;
    m_feed = move.endFeedMmPerMin;
    keepG92();
}

ManualMove ManualControl::buildJog(int axis, double distance, QString *limitNote) const
{
    return buildJogFrom(axis, distance, m_pose, limitNote);
}

ManualMove ManualControl::buildJogFrom(int axis, double distance, const Pose &from,
                                       QString *limitNote) const
{
    ManualMove move;
    if (axis < 0 || axis > 5 || !std::isfinite(distance) || distance == 0.0) {
        move.error = tr("No such jog.");
        return move;
    }
    const bool rotary = axis >= 3;
    Vector6d direction = Vector6d::Zero();
    direction[axis] = distance > 0 ? 1.0 : -1.0;
    const double wanted = rotary ? degToRad(std::abs(distance)) : std::abs(distance);
    const MachineModel &machine = m_session->machine();
    const Eigen::Vector3d tool = machine.toolOffset + Eigen::Vector3d(0, 0, m_modal.toolLengthMm);
    const validate::Reach reach = validate::reachAlong(machine, tool, from, direction, wanted);
    const QString limit = limitText(reach.stop);
    double go = reach.distance;
    if ((rotary ? radToDeg(go) : go) < kSmallestJog) {
        move.error = tr("The machine is at %1: it cannot move further this way.").arg(limit);
        return move;
    }
    if (limitNote)
        *limitNote = reach.stop.ok() ? QString() : tr("stopped short of %1").arg(limit);
    // A jog runs in machine coordinates, metric and absolute, whatever MDI left; the tool
    // length in effect stays.
    gcode::ModalState modal;
    modal.toolLength = m_modal.toolLength;
    modal.toolLengthMm = m_modal.toolLengthMm;
    modal.tool = m_modal.tool;
    modal.selectedTool = m_modal.selectedTool;
    modal.spindle = m_modal.spindle;
    modal.spindleRpm = m_modal.spindleRpm;
    modal.coordSystem = m_modal.coordSystem; // (G53 moves: only for the read-out's frame)
    // The rigorous check of the whole move may still find a limit the stepped search passed
    // over: then shorter.
    for (int attempt = 0; attempt < 8; ++attempt) {
        const Pose target = Pose::fromVector(from.toVector() + go * direction);
        move = validateFrom(
            machineMove(motion::toPosition(target), "G1", rotary ? m_jogAngular : m_jogLinear),
            tr("Jog"), modal, 0.0, from);
        if (move.trajectory) {
            move.jogDistance = (distance > 0 ? 1.0 : -1.0) * (rotary ? radToDeg(go) : go);
            break;
        }
        go *= 0.8;
    }
    move.endModal = m_modal; // a jog changes no modal state
    move.endFeedMmPerMin = m_feed;
    return move;
}

ManualMove ManualControl::buildHome() const
{
    gcode::ModalState modal;
    modal.toolLength = m_modal.toolLength;
    modal.toolLengthMm = m_modal.toolLengthMm;
    modal.tool = m_modal.tool;
    modal.selectedTool = m_modal.selectedTool;
    modal.coordSystem = m_modal.coordSystem;
    ManualMove move
        = validateWith(machineMove(motion::toPosition(m_session->machine().home), "G0", 0.0),
                       tr("Home"), modal, 0.0);
    move.endModal = m_modal;
    move.endFeedMmPerMin = m_feed;
    return move;
}

bool ManualControl::start(ManualMove move, Kind kind, QString *error)
{
    const auto refuse = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (m_sim->busy() || m_running != Kind::None)
        return refuse(tr("The machine is busy."));
    if (m_sim->status().state == control::MachineState::Alarm)
        return refuse(tr("The machine is in alarm: press Reset first."));
    if (!move.trajectory)
        return refuse(move.error);
    // As LinuxCNC: jogging works unhomed (joint mode, to reach the home switches); a
    // commanded move (MDI) only on a homed machine, whose coordinates mean something.
    if (kind == Kind::Mdi && !m_homed && !move.trajectory->pieces().empty())
        return refuse(notHomedText());
    m_pendingModal = move.endModal;
    m_pendingFeed = move.endFeedMmPerMin;
    if (move.trajectory->pieces().empty()) {
        // Only modal codes (G20, G55, F, ...): nothing moves.
        m_modal = m_pendingModal;
        m_feed = m_pendingFeed;
        keepG92();
        if (kind == Kind::Home && !m_homed) {
            m_homed = true;
            emit homedChanged(true);
        }
        emit manualFinished(QString());
        return true;
    }
    if (!m_sim->load(m_session->machine(), move.trajectory, {}))
        return refuse(tr("The machine is busy."));
    m_session->setRunLoaded(false); // the program is loaded again once the machine stands
    m_generation = m_sim->status().generation;
    m_running = kind;
    m_haveSample = false;
    m_sim->cycleStart();
    return true;
}

bool ManualControl::runMdi(const QString &line, QString *error, int *column)
{
    ManualMove move = buildMdi(line);
    if (column)
        *column = move.errorColumn;
    return start(std::move(move), Kind::Mdi, error);
}

bool ManualControl::jog(int axis, double distance, bool continuous, QString *error)
{
    if (continuous)
        distance = (distance < 0 ? -1.0 : 1.0) * (axis >= 3 ? kContinuousDeg : kContinuousMm);
    QString note;
    ManualMove move = buildJog(axis, distance, &note);
    if (!continuous && !note.isEmpty() && move.trajectory)
        m_jogNote = note;
    else
        m_jogNote.clear();
    return start(std::move(move), Kind::Jog, error);
}

void ManualControl::jogStop()
{
    if (m_running == Kind::Jog)
        m_sim->stop();
}

bool ManualControl::homeAll(QString *error)
{
    return start(buildHome(), Kind::Home, error);
}

void ManualControl::observe(const control::ControlSample &last)
{
    m_lastDesired = last.poseDesired;
    m_lastActual = last.poseActual;
    m_lastCommand = last.command;
    m_haveSample = true;
}

Pose ManualControl::restPose(const control::RunnerStatus &status) const
{
    if (!m_haveSample)
        return m_pose;
    // After a trip the drives are off where the legs are; otherwise the machine holds the
    // commanded pose.
    return status.state == control::MachineState::Alarm ? m_lastActual : m_lastDesired;
}

void ManualControl::onStatus(const control::RunnerStatus &status)
{
    if (!status.loaded || !endOfRun(status.state))
        return;
    if (m_running == Kind::None) {
        // A program ended: the machine stays where it is, and its modal state carries over.
        if (m_haveSample && status.generation != m_endedGeneration) {
            m_endedGeneration = status.generation;
            m_pose = restPose(status);
            if (const auto &trajectory = m_sim->trajectory())
                programEnded(trajectory->program(), m_lastCommand,
                             status.aborted || status.state == control::MachineState::Alarm);
        }
        return;
    }
    if (status.generation != m_generation)
        return;
    const Kind kind = m_running;
    m_running = Kind::None;
    m_endedGeneration = status.generation;
    m_pose = restPose(status);
    m_modal = m_pendingModal;
    m_feed = m_pendingFeed;
    keepG92();
    QString message;
    if (status.state == control::MachineState::Alarm)
        message = tr("Alarm: %1").arg(QString::fromStdString(status.alarm.message));
    else if (kind == Kind::Home) {
        if (!m_homed) {
            m_homed = true;
            emit homedChanged(true);
        }
        message = tr("Homed.");
    } else if (kind == Kind::Jog && !m_jogNote.isEmpty()) {
        message = tr("Jog %1.").arg(m_jogNote);
    }
    emit positionChanged();
    emit manualFinished(message);
}

void ManualControl::programEnded(const gcode::Program &program, std::uint32_t lastCommand,
                                 bool aborted)
{
    if (!aborted || program.commands.empty()) {
        m_modal = program.endModal;
        m_feed = program.endFeedMmPerMin;
        return;
    }
    const std::size_t at = std::min<std::size_t>(lastCommand, program.commands.size() - 1);
    m_modal = program.modalAt(at);
    for (std::size_t i = at + 1; i-- > 0;)
        if (program.commands[i].isMotion()
            && program.commands[i].motion != gcode::MotionKind::Rapid) {
            m_feed = program.commands[i].value;
            break;
        }
}

void ManualControl::keepG92()
{
    // An MDI G92 (G92.1, G52) stays in force for what follows, as in LinuxCNC: the session
    // (the Work Offsets page) keeps it.
    if (m_modal.localOffset != m_session->g92()) {
        m_session->setWorkOffsets(m_session->workOffsets(), m_modal.localOffset);
        emit offsetsChanged();
    }
}

void ManualControl::reset()
{
    if (m_running != Kind::None) {
        m_running = Kind::None;
        m_pose = m_haveSample ? m_lastDesired : m_pose;
    } else if (m_haveSample) {
        const control::RunnerStatus st = m_sim->status();
        m_pose = restPose(st);
    }
    emit positionChanged();
}

void ManualControl::machineChanged()
{
    m_pose = m_session->machine().home;
    m_haveSample = false;
    m_running = Kind::None;
    m_modal = {};
    m_feed = 0.0;
    if (m_homed) {
        m_homed = false;
        emit homedChanged(false);
    }
}

} // namespace hexamill::ui
