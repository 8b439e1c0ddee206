#include "linuxcnc/linuxcnc_machine.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace hexamill::linuxcnc {

bool LinuxcncStatus::allHomed() const
{
    for (bool h : homed)
        if (!h)
            return false;
    return true;
}

bool parseNumbers(const RshReply &reply, double *out, int count)
{
    if (!reply.ok)
        return false;
    const QStringList words = reply.values();
    if (words.size() < count)
        return false;
    for (int i = 0; i < count; ++i) {
        bool ok = false;
        out[i] = words[i].toDouble(&ok);
        if (!ok || !std::isfinite(out[i]))
            return false;
    }
    return true;
}

QString coordSystemName(int index)
{
    if (index >= 0 && index <= 5)
        return QStringLiteral("G%1").arg(54 + index);
    if (index >= 6 && index <= 8)
        return QStringLiteral("G59.%1").arg(index - 5);
    return QStringLiteral("?");
}

int parseCoordSystem(const RshReply &reply)
{
    if (!reply.ok)
        return -1;
    for (const QString &w : reply.values())
        for (int i = 0; i < 9; ++i)
            if (w.compare(coordSystemName(i), Qt::CaseInsensitive) == 0)
                return i;
    return -1;
}

bool parseToolLength(const RshReply &reply)
{
    for (const QString &w : reply.values())
        if (w.startsWith(QLatin1String("G43"), Qt::CaseInsensitive))
            return true;
    return false;
}

ProgramStatus parseProgramStatus(const RshReply &reply)
{
    const QStringList words = reply.values();
    if (!reply.ok || words.size() != 1)
        return ProgramStatus::Unknown;
    const QString &w = words.front();
    if (w.compare(QLatin1String("IDLE"), Qt::CaseInsensitive) == 0)
        return ProgramStatus::Idle;
    if (w.compare(QLatin1String("RUNNING"), Qt::CaseInsensitive) == 0)
        return ProgramStatus::Running;
    if (w.compare(QLatin1String("PAUSED"), Qt::CaseInsensitive) == 0)
        return ProgramStatus::Paused;
    return ProgramStatus::Unknown;
}

LinuxcncMachine::LinuxcncMachine(QObject *parent)
    : QObject(parent)
{
    connect(&m_client, &RshClient::ready, this, &LinuxcncMachine::ready);
    connect(&m_client, &RshClient::linkDown, this, [this](const QString &reason) {
        stopPolling();
        emit linkDown(reason);
    });
    m_pollTimer.setSingleShot(true);
    m_pollTimer.setTimerType(Qt::PreciseTimer); // (a coarse timer fires up to 5 % late)
    connect(&m_pollTimer, &QTimer::timeout, this, &LinuxcncMachine::poll);
}

void LinuxcncMachine::disconnectFromServer()
{
    stopPolling();
    m_client.disconnectFromServer();
}

void LinuxcncMachine::startPolling(int intervalMs)
{
    m_polling = true;
    m_polls = 0;
    m_intervalMs = std::max(1, intervalMs);
    m_clock.start();
    poll();
}

void LinuxcncMachine::stopPolling()
{
    m_polling = false;
    m_pollTimer.stop();
}

void LinuxcncMachine::command(const QString &what, Done done)
{
    m_client.set(what, [done = std::move(done)](const RshReply &r) {
        if (done)
            done(r.ok, r.reply);
    });
}

void LinuxcncMachine::setFeedOverride(double percent, Done done)
{
    command(QStringLiteral("feed_override %1").arg(qRound(percent)), std::move(done));
}

void LinuxcncMachine::jogIncrement(int axis, double distance, double speedPerMin, Done done)
{
    static const char kAxes[] = "XYZABC";
    // linuxcncrsh: the sign of the speed is the direction, the increment is positive.
    command(QStringLiteral("jog_incr %1 %2 %3")
                .arg(QLatin1Char(kAxes[std::clamp(axis, 0, 5)]))
                .arg(distance < 0 ? -speedPerMin : speedPerMin, 0, 'f', 3)
                .arg(std::abs(distance), 0, 'f', 6),
            std::move(done));
}

void LinuxcncMachine::readOffsets(std::function<void(bool, const LinuxcncOffsets &)> done)
{
    struct Reading
    {
        LinuxcncOffsets offsets;
        std::array<double, 6> abs{}, rel{};
        bool ok = true;
    };
    auto r = std::make_shared<Reading>();
    m_client.get(QStringLiteral("program_codes"), [r](const RshReply &reply) {
        r->offsets.coordSystem = parseCoordSystem(reply);
        r->offsets.toolLength = parseToolLength(reply);
        r->ok = r->ok && r->offsets.coordSystem >= 0;
    });
    m_client.get(QStringLiteral("pos_offset"), [r](const RshReply &reply) {
        r->ok = parseNumbers(reply, r->offsets.offset.data(), 6) && r->ok;
    });
    m_client.get(QStringLiteral("abs_act_pos"), [r](const RshReply &reply) {
        r->ok = parseNumbers(reply, r->abs.data(), 6) && r->ok;
    });
    m_client.get(QStringLiteral("rel_act_pos"), [r, done = std::move(done)](const RshReply &reply) {
        r->ok = parseNumbers(reply, r->rel.data(), 6) && r->ok;
        for (std::size_t k = 0; k < 6; ++k)
            r->offsets.total[k] = r->abs[k] - r->rel[k];
        if (done)
            done(r->ok, r->offsets);
    });
}

void LinuxcncMachine::poll()
{
    if (!m_polling || m_pollInFlight)
        return;
    if (m_client.state() != RshClient::State::Ready) {
        m_pollTimer.start(m_intervalMs); // (started before the login ended: polls once it has)
        return;
    }
    m_pollInFlight = true;
    const double startS = clockS();
    // Filled in place; LinuxCNC answers in order, so the last reply completes one snapshot.
    auto next = std::make_shared<LinuxcncStatus>(m_status);
    auto bad = [this](const RshReply &r, const char *what) {
        if (r.ok || !r.reply.isEmpty()) // empty: the link is already down
            m_client.dropLink(tr("cannot read '%1' from the reply '%2'")
                                  .arg(QLatin1String(what), r.reply.left(80)));
    };
    m_client.get(QStringLiteral("estop"), [next](const RshReply &r) {
        next->estop = !r.reply.endsWith(QLatin1String("OFF"), Qt::CaseInsensitive);
    });
    m_client.get(QStringLiteral("machine"), [next](const RshReply &r) {
        next->machineOn = r.reply.endsWith(QLatin1String(" ON"), Qt::CaseInsensitive);
    });
    m_client.get(QStringLiteral("mode"), [next](const RshReply &r) {
        const QStringList v = r.values();
        next->mode = v.isEmpty() ? QString() : v.front().toUpper();
    });
    m_client.get(QStringLiteral("joint_homed"), [next](const RshReply &r) {
        const QStringList v = r.values();
        for (int i = 0; i < 6; ++i)
            next->homed[i]
                = i < v.size() && v[i].compare(QLatin1String("YES"), Qt::CaseInsensitive) == 0;
    });
    m_client.get(QStringLiteral("joint_pos"), [next, bad](const RshReply &r) {
        if (!parseNumbers(r, next->joints.data(), 6))
            bad(r, "joint_pos");
    });
    m_client.get(QStringLiteral("abs_act_pos"), [next, bad](const RshReply &r) {
        if (!parseNumbers(r, next->pose.data(), 6))
            bad(r, "abs_act_pos");
    });
    m_client.get(QStringLiteral("program_line"), [next, bad](const RshReply &r) {
        double line = 0.0;
        if (!parseNumbers(r, &line, 1))
            bad(r, "program_line");
        next->programLine = int(line);
    });
    m_client.get(QStringLiteral("program_status"),
                 [next](const RshReply &r) { next->program = parseProgramStatus(r); });
    m_client.get(QStringLiteral("error"), [this](const RshReply &r) { message(r, true); });
    m_client.get(QStringLiteral("operator_text"), [this](const RshReply &r) { message(r, false); });
    m_client.get(QStringLiteral("operator_display"), [this, next, startS](const RshReply &r) {
        m_pollInFlight = false;
        if (r.reply.isEmpty())
            return; // the link dropped during this poll: no snapshot
        message(r, false);
        next->pollTimeS = clockS();
        m_status = *next;
        ++m_polls;
        // The next poll intervalMs after this one started: at once when this one took longer
        // (a fixed timer would skip a whole interval then: 40 ms polls taking 41 ms gave
        // 12.5 Hz, not 24).
        if (m_polling)
            m_pollTimer.start(
                std::max(0, m_intervalMs - int(std::lround((next->pollTimeS - startS) * 1e3))));
        emit statusUpdated(m_status);
    });
}

void LinuxcncMachine::message(const RshReply &r, bool error)
{
    // "ERROR OK", "OPERATOR_TEXT OK": nothing queued.
    const QStringList v = r.values();
    if (!r.ok
        || (v.size() == 1 && v.front().compare(QLatin1String("OK"), Qt::CaseInsensitive) == 0))
        return;
    emit linuxcncMessage(error, v.join(QLatin1Char(' ')));
}

void LinuxcncMachine::drainMessages(std::function<void()> done)
{
    drainOne(QStringLiteral("error"), 20, [this, done = std::move(done)]() mutable {
        drainOne(QStringLiteral("operator_text"), 20, [this, done = std::move(done)]() mutable {
            drainOne(QStringLiteral("operator_display"), 20, std::move(done));
        });
    });
}

void LinuxcncMachine::drainOne(const QString &what, int left, std::function<void()> done)
{
    m_client.get(what, [this, what, left, done = std::move(done)](const RshReply &r) mutable {
        const QStringList v = r.values();
        const bool none = !r.ok
                          || (v.size() == 1
                              && v.front().compare(QLatin1String("OK"), Qt::CaseInsensitive) == 0);
        if (!none)
            emit linuxcncMessage(what == QLatin1String("error"), v.join(QLatin1Char(' ')));
        if (none || left <= 1 || m_client.state() != RshClient::State::Ready) {
            done();
            return;
        }
        drainOne(what, left - 1, std::move(done));
    });
}

} // namespace hexamill::linuxcnc
