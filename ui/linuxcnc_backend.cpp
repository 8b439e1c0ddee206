#include "ui/linuxcnc_backend.h"

#include "hexamill/common/units.h"
#include "hexamill/motion/trajectory.h"
#include "linuxcnc/consistency.h"

#include <QDir>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

using linuxcnc::LinuxcncStatus;
using linuxcnc::ProgramStatus;

QString LinuxcncConnection::mapPath(const QString &localFile) const
{
    if (localFolder.isEmpty())
        return localFile;
    const QString from = QDir::cleanPath(localFolder);
    const QString file = QDir::cleanPath(localFile);
    if (file != from && !file.startsWith(from + QLatin1Char('/')))
        return localFile;
    QString to = QDir::cleanPath(remoteFolder.isEmpty() ? from : remoteFolder);
    return to + file.mid(from.size());
}

LinuxcncBackend::LinuxcncBackend(QObject *parent)
    : MachineBackend(parent)
{
    connect(&m_lcnc, &linuxcnc::LinuxcncMachine::ready, this, [this] {
        setLink(Link::Checking);
        // Messages LinuxCNC queued before HexaMill came are shown, then the polls start.
        m_lcnc.drainMessages([this] { m_lcnc.startPolling(kPollIntervalMs); });
    });
    connect(&m_lcnc, &linuxcnc::LinuxcncMachine::linkDown, this, [this](const QString &reason) {
        m_runStarted = false;
        forgetOffsets();
        // An MDI command or a jog in progress is not sent again; LinuxCNC may still finish it.
        endManual(false, tr("the link to LinuxCNC dropped: %1").arg(reason));
        setLink(Link::Offline);
        emit message(true, tr("LinuxCNC disconnected: %1").arg(reason));
    });
    connect(&m_lcnc, &linuxcnc::LinuxcncMachine::statusUpdated, this, &LinuxcncBackend::onStatus);
    connect(&m_lcnc, &linuxcnc::LinuxcncMachine::linuxcncMessage, this, &LinuxcncBackend::message);
    // A LinuxCNC error during a run ends it unfinished (LinuxCNC aborts the program).
    connect(&m_lcnc, &linuxcnc::LinuxcncMachine::linuxcncMessage, this, [this](bool error) {
        if (error && m_runStarted)
            m_runAborted = true;
    });
}

void LinuxcncBackend::connectTo(const LinuxcncConnection &connection, const MachineModel &machine,
                                const QString &machineName)
{
    disconnectFrom();
    m_connection = connection;
    m_machine = machine;
    m_machineName = machineName.toStdString();
    m_refusal.clear();
    m_haveLast = false;
    m_runEnded = false;
    m_stillPolls = 0;
    forgetOffsets();
    setLink(Link::Connecting);
    m_lcnc.connectToServer(connection.rsh);
}

void LinuxcncBackend::disconnectFrom()
{
    if (m_link == Link::Offline)
        return;
    m_lcnc.disconnectFromServer();
    m_runStarted = false;
    endManual(false, tr("disconnected from LinuxCNC"));
    setLink(Link::Offline);
}

QString LinuxcncBackend::where() const
{
    return QStringLiteral("%1:%2").arg(m_connection.rsh.host).arg(m_connection.rsh.port);
}

void LinuxcncBackend::setLink(Link link)
{
    if (link == m_link)
        return;
    m_link = link;
    emit linkChanged(link);
}

void LinuxcncBackend::send(const QString &what,
                           const std::function<void(linuxcnc::LinuxcncMachine::Done)> &cmd,
                           std::function<void()> then)
{
    cmd([this, what, then = std::move(then)](bool ok, const QString &reply) {
        if (!ok) {
            // A drop is reported once by linkDown; a NAK here.
            if (!reply.isEmpty())
                emit message(true, tr("LinuxCNC refused 'set %1': %2").arg(what, reply));
            return;
        }
        if (then)
            then();
    });
}

void LinuxcncBackend::check(const LinuxcncStatus &s)
{
    const linuxcnc::ConsistencyCheck c = linuxcnc::checkConsistency(
        m_machine, s.joints, s.pose, m_machineName, where().toStdString());
    m_refusal = c.ok ? QString() : QString::fromStdString(c.message);
    setLink(c.ok ? Link::Ready : Link::Refused);
    if (!c.ok)
        emit message(true, tr("HexaMill refuses to run on LinuxCNC: %1").arg(m_refusal));
}

void LinuxcncBackend::startProgram(const QString &localFile,
                                   std::shared_ptr<const motion::Trajectory> plan)
{
    if (m_link != Link::Ready || !plan) {
        emit message(true, m_link == Link::Refused
                               ? tr("HexaMill refuses to run on LinuxCNC: %1").arg(m_refusal)
                               : tr("LinuxCNC is not ready: connect and home it first"));
        return;
    }
    const QString remote = m_connection.mapPath(localFile);
    if (remote.contains(QLatin1Char(' ')) || remote.contains(QLatin1Char('\t'))) {
        emit message(true,
                     tr("linuxcncrsh's 'set open' takes a path without spaces: %1").arg(remote));
        return;
    }
    m_plan = std::make_unique<linuxcnc::PlannedLegPath>(*plan);
    m_run.clear();
    send(
        QStringLiteral("mode auto"), [this](auto d) { m_lcnc.setMode(QStringLiteral("auto"), d); },
        [this, remote] {
            send(
                QStringLiteral("open"), [this, remote](auto d) { m_lcnc.openProgram(remote, d); },
                [this, remote] {
                    m_lcnc.get(QStringLiteral("program"), [this, remote](const auto &r) {
                        if (!r.ok)
                            return;
                        if (r.reply.mid(8) != remote) {
                            emit message(
                                true,
                                tr("LinuxCNC opened '%1', not %2").arg(r.reply.mid(8), remote));
                            return;
                        }
                        // Sent once: a drop now ends the run, it is never sent again.
                        send(
                            QStringLiteral("run"), [this](auto d) { m_lcnc.run(d); },
                            [this] {
                                m_runStarted = true;
                                m_seenRunning = false;
                                m_runPolls = 0;
                                m_runStartS = m_lcnc.clockS();
                                m_runEnded = m_runAborted = false;
                                m_elapsedS = m_plannedS = m_heldS = 0.0;
                                m_holdStartS = -1.0;
                            });
                    });
                });
        });
}

void LinuxcncBackend::onStatus(const LinuxcncStatus &s)
{
    if (m_link == Link::Checking && s.allHomed())
        check(s);
    if (m_manual != Manual::None && m_manualSent)
        trackManual(s);
    double moved = 0.0;
    for (std::size_t k = 0; k < 6; ++k)
        moved = std::max(moved, std::abs(s.pose[k] - m_restPose[k]));
    // (Counted only while LinuxCNC is idle: the end of a run is not yet a rest.)
    m_stillPolls = moved <= kRestToleranceMm && s.program == ProgramStatus::Idle && !m_runStarted
                       ? m_stillPolls + 1
                       : 0;
    m_restPose = s.pose;
    // The offsets are read once each time LinuxCNC comes to rest, not on every poll.
    if (!atRest())
        forgetOffsets();
    else if (!m_offsetsFresh && !m_offsetsReading) {
        m_offsetsReading = true;
        readOffsets([this](bool, const auto &) { m_offsetsReading = false; });
    }
    const control::ControlSample sample = toSample(s);
    if (m_runStarted) {
        ++m_runPolls;
        trackTimes(s, sample.plannedTime);
        if (s.program == ProgramStatus::Running || s.program == ProgramStatus::Paused) {
            m_seenRunning = true;
            if (s.programLine > 0)
                m_run.push_back({sample.time, s.programLine, s.joints, s.pose});
        } else if (s.program == ProgramStatus::Idle && (m_seenRunning || m_runPolls > 25)) {
            m_runStarted = false;
            m_runEnded = true;
            if (!m_runAborted && m_plan)
                m_plannedS = m_plan->durationS();
            emit runEnded(linuxcnc::linuxcncMetrics(m_machine, *m_plan, m_run, sample.time));
        }
    }
    m_last = sample;
    m_lastPollS = s.pollTimeS;
    m_haveLast = true;
    emit sampleReady(sample);
}

void LinuxcncBackend::forgetOffsets()
{
    ++m_offsetsEpoch;
    if (!m_offsetsFresh)
        return;
    m_offsetsFresh = false;
    emit offsetsChanged();
}

void LinuxcncBackend::readOffsets(
    std::function<void(bool ok, const linuxcnc::LinuxcncOffsets &)> done)
{
    const quint64 epoch = m_offsetsEpoch;
    m_lcnc.readOffsets(
        [this, epoch, done = std::move(done)](bool ok, const linuxcnc::LinuxcncOffsets &o) {
            // (Kept only when nothing moved or ran meanwhile.)
            if (ok && epoch == m_offsetsEpoch) {
                const bool changed = !m_offsetsFresh || o.coordSystem != m_offsets.coordSystem
                                     || o.offset != m_offsets.offset || o.total != m_offsets.total;
                m_offsets = o;
                m_offsetsFresh = true;
                if (changed)
                    emit offsetsChanged();
            }
            if (done)
                done(ok, o);
        });
}

QString LinuxcncBackend::activeSystemName() const
{
    return m_offsetsFresh ? linuxcnc::coordSystemName(m_offsets.coordSystem) : QString();
}

QString LinuxcncBackend::offsetMismatch(const linuxcnc::LinuxcncOffsets &lcnc, int system,
                                        const std::array<double, 6> &offset, double toolLengthMm)
{
    const QString fix = tr("Set the same offsets in Machine ▸ Work Offsets, or in LinuxCNC.");
    const QString name = linuxcnc::coordSystemName(system);
    if (lcnc.coordSystem != system)
        return tr("LinuxCNC's active coordinate system is %1, HexaMill validated in %2. Select "
                  "%2 on LinuxCNC (MDI %2) or the program's system in HexaMill.")
            .arg(linuxcnc::coordSystemName(lcnc.coordSystem), name);
    const bool want = std::abs(toolLengthMm) > kOffsetToleranceMm;
    if (lcnc.toolLength && !want)
        return tr("LinuxCNC has a tool length offset in effect (G43), HexaMill validated "
                  "without one (G49). Send G49 on LinuxCNC, or G43 in HexaMill's MDI.");
    if (!lcnc.toolLength && want)
        return tr("HexaMill validated with a tool length offset of %1 mm (G43), LinuxCNC has "
                  "none (G49). Send G43 on LinuxCNC, or G49 in HexaMill's MDI.")
            .arg(toolLengthMm, 0, 'f', 4);
    static const char kAxes[] = "XYZABC";
    for (std::size_t k = 0; k < 6; ++k) {
        // (Z under G43: pos_offset's, as abs - rel may or may not hold the tool length.)
        const double have = k == 2 && lcnc.toolLength ? lcnc.offset[k] : lcnc.total[k];
        if (std::abs(have - offset[k]) <= kOffsetToleranceMm)
            continue;
        const QString unit = k < 3 ? tr("mm") : tr("°");
        return tr("LinuxCNC's %1 offset in %2 is %3 %4, HexaMill validated with %5 %4 (the "
                  "origin of %1 plus G92/G52). %6")
            .arg(name, QString(QLatin1Char(kAxes[k])))
            .arg(have, 0, 'f', 4)
            .arg(unit)
            .arg(offset[k], 0, 'f', 4)
            .arg(fix);
    }
    return {};
}

void LinuxcncBackend::trackTimes(const LinuxcncStatus &s, double plannedS)
{
    // A hold counts from the first poll that saw it paused to the first that did not.
    const bool paused = s.program == ProgramStatus::Paused;
    if (paused && m_holdStartS < 0.0)
        m_holdStartS = s.pollTimeS;
    else if (!paused && m_holdStartS >= 0.0) {
        m_heldS += s.pollTimeS - m_holdStartS;
        m_holdStartS = -1.0;
    }
    const double now = m_holdStartS >= 0.0 ? m_holdStartS : s.pollTimeS;
    m_elapsedS = std::max(0.0, now - m_runStartS - m_heldS);
    m_plannedS = std::max(m_plannedS, plannedS);
}

bool LinuxcncBackend::atRest() const
{
    const LinuxcncStatus &s = m_lcnc.status();
    return (m_link == Link::Checking || m_link == Link::Ready || m_link == Link::Refused)
           && s.allHomed() && s.program == ProgramStatus::Idle && !m_runStarted
           && m_stillPolls >= kRestPolls;
}

void LinuxcncBackend::checkAgain(const MachineModel &machine, const QString &machineName)
{
    m_machine = machine;
    m_machineName = machineName.toStdString();
    if (m_link != Link::Ready && m_link != Link::Refused)
        return; // (Offline, Connecting: nothing to check; Checking: checked when homed)
    m_refusal.clear();
    setLink(Link::Checking);
    const LinuxcncStatus &s = m_lcnc.status();
    if (s.allHomed())
        check(s);
}

control::ControlSample LinuxcncBackend::toSample(const LinuxcncStatus &s)
{
    control::ControlSample c;
    c.time = s.pollTimeS - (m_runStarted ? m_runStartS : 0.0);
    c.plannedTime = m_plannedS;
    c.line = std::uint32_t(std::max(0, s.programLine));
    c.state = runnerStatus(true).state;
    c.feedScale = c.state == control::MachineState::Running ? 1.0 : 0.0;
    for (int i = 0; i < kLegCount; ++i)
        c.lengthActual[i] = s.joints[std::size_t(i)];
    c.lengthMeasured = c.lengthActual;
    c.poseActual = Pose{{s.pose[0], s.pose[1], s.pose[2]},
                        {degToRad(s.pose[3]), degToRad(s.pose[4]), degToRad(s.pose[5])}};
    c.lengthDesired = c.lengthActual;
    c.poseDesired = c.poseActual;
    c.rateActual.setZero();
    c.rateDesired.setZero();
    c.voltage.setZero();
    c.current.setZero();
    if (m_runStarted && m_plan && c.line > 0) {
        const auto match = m_plan->nearest(int(c.line), c.lengthActual);
        if (match.found) {
            c.lengthDesired = match.length;
            c.rateDesired = match.rate;
            c.poseDesired.position = match.tip;
            c.tipErrorMm = (match.tip - c.poseActual.position).norm();
            c.plannedTime = match.timeS;
        }
    }
    const double dt = s.pollTimeS - m_lastPollS;
    if (m_haveLast && m_runStarted && dt > 0.0)
        c.rateActual = (c.lengthActual - m_last.lengthActual) / dt;
    return c;
}

control::RunnerStatus LinuxcncBackend::runnerStatus(bool loaded) const
{
    control::RunnerStatus st;
    st.loaded = loaded;
    switch (m_lcnc.status().program) {
    case ProgramStatus::Running:
        st.state = control::MachineState::Running;
        break;
    case ProgramStatus::Paused:
        st.state = control::MachineState::Held;
        break;
    default:
        st.state = m_runEnded ? control::MachineState::Finished : control::MachineState::Idle;
        st.aborted = m_runEnded && m_runAborted;
    }
    if (m_runStarted || m_runEnded) {
        st.duration = m_plan ? m_plan->durationS() : 0.0;
        st.plannedTime = std::min(m_plannedS, st.duration);
        st.time = st.plannedTime;
        st.metrics.cycleTimeS = m_elapsedS;
    }
    return st;
}

QString LinuxcncBackend::manualRefusal() const
{
    const LinuxcncStatus &l = m_lcnc.status();
    switch (m_link) {
    case Link::Offline:
    case Link::Connecting:
        return tr("LinuxCNC is not connected.");
    case Link::Refused:
        return tr("LinuxCNC's configuration does not match the machine file.");
    case Link::Checking:
        return tr("LinuxCNC is not homed: press Home all first.");
    case Link::Ready:
        break;
    }
    if (l.estop)
        return tr("LinuxCNC is in E-stop: Machine ▸ LinuxCNC: Estop Reset and Machine On.");
    if (!l.machineOn)
        return tr("LinuxCNC's machine is off: Machine ▸ LinuxCNC: Estop Reset and Machine On.");
    // (An MDI command makes LinuxCNC's program_status RUNNING too: it is named first.)
    if (m_manual != Manual::None)
        return tr("LinuxCNC is still running the last manual command.");
    if (m_runStarted || l.program == ProgramStatus::Running || l.program == ProgramStatus::Paused)
        return tr("Not while a program runs or is held on LinuxCNC.");
    return {};
}

bool LinuxcncBackend::sendMdi(const QString &line, bool moves, const std::array<double, 6> &target,
                              QString *error)
{
    const QString why = manualRefusal();
    if (!why.isEmpty() || line.contains(QLatin1Char('\n'))) {
        if (error)
            *error = why.isEmpty() ? tr("One line at a time.") : why;
        return false;
    }
    m_manual = Manual::Mdi;
    m_manualSent = false;
    m_manualMoves = moves;
    m_manualTarget = target;
    m_lcnc.setMode(QStringLiteral("mdi"), [this, line](bool ok, const QString &reply) {
        if (refusedManual(ok, reply, QStringLiteral("mode mdi")))
            return;
        // Sent once, never again (a drop ends it: see linkDown).
        m_lcnc.mdi(line, [this, line](bool ok2, const QString &reply2) {
            if (refusedManual(ok2, reply2, QStringLiteral("mdi ") + line))
                return;
            manualSent();
        });
    });
    return true;
}

bool LinuxcncBackend::refusedManual(bool ok, const QString &reply, const QString &what)
{
    if (!ok)
        endManual(false, reply.isEmpty() ? tr("the link to LinuxCNC dropped")
                                         : tr("LinuxCNC refused 'set %1': %2").arg(what, reply));
    return !ok;
}

void LinuxcncBackend::manualSent()
{
    m_manualSent = true;
    m_manualSeenRunning = false;
    m_manualPolls = 0;
    m_manualStill = 0;
    m_manualLastPose = m_lcnc.status().pose;
}

bool LinuxcncBackend::sendJog(int axis, double distance, double speedPerMin, QString *error)
{
    const QString why = manualRefusal();
    if (!why.isEmpty() || axis < 0 || axis > 5 || !(std::abs(distance) > 0.0)
        || !(speedPerMin > 0.0)) {
        if (error)
            *error = why.isEmpty() ? tr("No such jog.") : why;
        return false;
    }
    m_manual = Manual::Jog;
    m_manualSent = false;
    m_manualMoves = true;
    m_manualTarget = m_lcnc.status().pose;
    m_manualTarget[std::size_t(axis)] += distance;
    m_lcnc.setMode(QStringLiteral("manual"), [=, this](bool ok, const QString &reply) {
        if (refusedManual(ok, reply, QStringLiteral("mode manual")))
            return;
        m_lcnc.teleop(true, [=, this](bool ok2, const QString &reply2) {
            if (refusedManual(ok2, reply2, QStringLiteral("teleop_enable on")))
                return;
            m_lcnc.jogIncrement(axis, distance, speedPerMin,
                                [this](bool ok3, const QString &reply3) {
                                    if (!refusedManual(ok3, reply3, QStringLiteral("jog_incr")))
                                        manualSent();
                                });
        });
    });
    return true;
}

void LinuxcncBackend::trackManual(const LinuxcncStatus &s)
{
    ++m_manualPolls;
    double moved = 0.0, off = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
        moved = std::max(moved, std::abs(s.pose[k] - m_manualLastPose[k]));
        off = std::max(off, std::abs(s.pose[k] - m_manualTarget[k]));
    }
    m_manualLastPose = s.pose;
    m_manualStill = moved < 1e-6 ? m_manualStill + 1 : 0;
    const bool busy = s.program == ProgramStatus::Running || s.program == ProgramStatus::Paused;
    m_manualSeenRunning = m_manualSeenRunning || busy || moved >= 1e-6;
    if (busy)
        return;
    // The poll after the acknowledgement is the first to see the command (LinuxCNC answers
    // in order): idle there means done for a line without motion. A move is done at its
    // target, or once LinuxCNC has stood still for 0.2 s (it stopped short: its own limit,
    // an abort, an error, which comes as its message).
    const bool arrived = off < 1e-4;
    if (!m_manualMoves) {
        if (m_manualPolls >= 1)
            endManual(true, {});
        return;
    }
    if (arrived && (m_manual == Manual::Jog || m_manualSeenRunning || m_manualPolls >= 2))
        endManual(true, {});
    else if (m_manualStill >= 5 && (m_manualSeenRunning || m_manualPolls >= 25))
        endManual(false, tr("LinuxCNC stopped %1 from the target").arg(off, 0, 'f', 3));
}

void LinuxcncBackend::endManual(bool ok, const QString &message)
{
    if (m_manual == Manual::None)
        return;
    forgetOffsets(); // (MDI G55, G10, G92 change them without moving)
    m_manual = Manual::None;
    m_manualSent = false;
    emit manualFinished(ok, message);
}

void LinuxcncBackend::cycleStart()
{
    if (m_lcnc.status().program == ProgramStatus::Paused)
        resume();
}

void LinuxcncBackend::feedHold()
{
    send(QStringLiteral("pause"), [this](auto d) { m_lcnc.pause(d); });
}

void LinuxcncBackend::resume()
{
    send(QStringLiteral("resume"), [this](auto d) { m_lcnc.resume(d); });
}

void LinuxcncBackend::stop()
{
    if (m_runStarted)
        m_runAborted = true;
    send(QStringLiteral("abort"), [this](auto d) { m_lcnc.abort(d); });
}

void LinuxcncBackend::setFeedOverride(double factor)
{
    send(QStringLiteral("feed_override"),
         [this, factor](auto d) { m_lcnc.setFeedOverride(factor * 100.0, d); });
}

bool LinuxcncBackend::homeAll(QString *error)
{
    if (m_link == Link::Offline || m_link == Link::Connecting) {
        if (error)
            *error = tr("LinuxCNC is not connected");
        return false;
    }
    send(
        QStringLiteral("mode manual"),
        [this](auto d) { m_lcnc.setMode(QStringLiteral("manual"), d); },
        [this] { send(QStringLiteral("home -1"), [this](auto d) { m_lcnc.homeAll(d); }); });
    return true;
}

void LinuxcncBackend::machineOn()
{
    send(
        QStringLiteral("estop off"), [this](auto d) { m_lcnc.estopOff(d); },
        [this] { send(QStringLiteral("machine on"), [this](auto d) { m_lcnc.machineOn(d); }); });
}

MachineStatus LinuxcncBackend::machineStatus() const
{
    const LinuxcncStatus &l = m_lcnc.status();
    MachineStatus s;
    if (m_link == Link::Offline || m_link == Link::Connecting)
        s.state = MachineStatus::State::Offline;
    else if (l.estop)
        s.state = MachineStatus::State::EStop;
    else if (!l.machineOn)
        s.state = MachineStatus::State::MachineOff;
    else if (l.program == ProgramStatus::Running)
        s.state = MachineStatus::State::Running;
    else if (l.program == ProgramStatus::Paused)
        s.state = MachineStatus::State::Held;
    else
        s.state = MachineStatus::State::Idle;
    s.homed = l.allHomed();
    s.pose = l.pose;
    s.legs = l.joints;
    s.line = l.programLine;
    return s;
}

} // namespace hexamill::ui
