#pragma once

// A fake linuxcncrsh for tests: speaks enough of the protocol for RshClient, LinuxcncMachine
// and `hexamill run` (hello, echo, verbose, enable, the gets and sets they use, a program
// that "runs" for a few polls), and misbehaves on purpose when told to (see Fault).

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QStringList>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

#include <array>
#include <cmath>
#include <optional>

class FakeRshServer : public QObject
{
    Q_OBJECT

public:
    enum class Fault {
        None,
        Close,    ///< close the socket on receiving the trigger
        Hang,     ///< from the trigger on, answer nothing (the socket stays open)
        Slow,     ///< answer every request `delayMs` late
        Garbage,  ///< answer the trigger with control bytes
        LongLine, ///< answer the trigger with `longLineBytes` bytes and no line end
        Error,    ///< from the trigger on, `get error` reports an error once
        Unasked,  ///< answer the trigger with a line that answers something else
    };

    explicit FakeRshServer(QObject *parent = nullptr)
        : QObject(parent)
    {
        connect(&m_server, &QTcpServer::newConnection, this, &FakeRshServer::onConnection);
        m_server.listen(QHostAddress::LocalHost, 0);
    }

    quint16 port() const { return m_server.serverPort(); }

    /// What the fault reacts to: a request's start, e.g. "set run", "get joint_pos".
    void setFault(Fault fault, const QByteArray &trigger = {})
    {
        m_fault = fault;
        m_trigger = trigger.toLower();
    }
    int delayMs = 300;
    qsizetype longLineBytes = 1 << 20;
    int runPolls = 10; ///< `get program_status` answers RUNNING this many times after run
    std::array<double, 6> joints{};
    std::array<double, 6> pose{0, 0, 500, 0, 0, 0};
    bool homed = true;
    /// The offsets it applies: the active system (in `get program_codes`), `get pos_offset`
    /// (origin + G92) and a tool length offset on Z (G43 in the program codes when not 0;
    /// like LinuxCNC 2.9, rel_act_pos = pose - posOffset leaves it out).
    QByteArray coordSystem = "G54";
    std::array<double, 6> posOffset{};
    double toolLengthZ = 0.0;
    int mdiPolls = 3; ///< `get program_status` answers RUNNING this many times after `set mdi`
    /// Where an MDI command takes the fake (X Y Z A B C); unset: it stays where it is.
    std::optional<std::array<double, 6>> mdiPose;
    /// Where a program leaves the machine: at the end of a run (not at abort) the joints and
    /// pose become these, when `moveAtRunEnd`.
    bool moveAtRunEnd = false;
    std::array<double, 6> endJoints{}, endPose{};

    QStringList received; ///< every request line, in order (passwords too: it is a test)
    int connections = 0;
    QElapsedTimer faultClock; ///< started when a fault fires
    bool faultFired = false;

    int count(const QString &prefix) const
    {
        int n = 0;
        for (const QString &r : received)
            n += r.startsWith(prefix, Qt::CaseInsensitive);
        return n;
    }

private:
    void onConnection()
    {
        while (QTcpSocket *s = m_server.nextPendingConnection()) {
            ++connections;
            m_socket = s;
            m_echo = true;
            m_verbose = false;
            connect(s, &QTcpSocket::readyRead, this, [this, s] { onRead(s); });
            connect(s, &QTcpSocket::disconnected, s, &QObject::deleteLater);
        }
    }

    void onRead(QTcpSocket *s)
    {
        m_buffer += s->readAll();
        qsizetype end;
        while ((end = m_buffer.indexOf('\n')) >= 0) {
            const QByteArray line = m_buffer.left(end).trimmed();
            m_buffer.remove(0, end + 1);
            if (!line.isEmpty())
                onRequest(s, line);
            if (!s->isOpen())
                return;
        }
    }

    void fire()
    {
        if (!faultFired)
            faultClock.start();
        faultFired = true;
    }

    void onRequest(QTcpSocket *s, const QByteArray &line)
    {
        received.append(QString::fromUtf8(line));
        const QByteArray lower = line.toLower();
        const bool trigger = !m_trigger.isEmpty() && lower.startsWith(m_trigger);
        if (m_hung)
            return;
        if (trigger) {
            switch (m_fault) {
            case Fault::Close:
                fire();
                s->close();
                return;
            case Fault::Hang:
                fire();
                m_hung = true;
                return;
            case Fault::Garbage:
                fire();
                s->write("\x01\x02\x7f garbage\r\n");
                return;
            case Fault::LongLine:
                fire();
                s->write(QByteArray(longLineBytes, 'A'));
                return;
            case Fault::Error:
                fire();
                m_pendingError = true;
                break;
            case Fault::Unasked:
                fire();
                s->write("MACHINE ON\r\n");
                return;
            default:
                break;
            }
        }
        if (m_echo)
            s->write(line + "\r\n");
        const QByteArray reply = answer(lower, line);
        if (reply.isEmpty())
            return;
        if (m_fault == Fault::Slow) {
            QPointer<QTcpSocket> guard(s);
            QTimer::singleShot(delayMs, this, [guard, reply] {
                if (guard)
                    guard->write(reply);
            });
        } else {
            s->write(reply);
        }
    }

    static QByteArray numbers(const char *keyword, const std::array<double, 6> &v)
    {
        QByteArray r = keyword;
        for (double x : v)
            r += ' ' + QByteArray::number(x, 'f', 6);
        return r + "\r\n";
    }

    QByteArray setReply(const QByteArray &word, bool ok)
    {
        // linuxcncrsh ends set replies in "\n\r", and only in verbose mode sends them.
        return m_verbose ? "SET " + word.toUpper() + (ok ? " ACK\n\r" : " NAK\n\r") : QByteArray();
    }

    QByteArray answer(const QByteArray &lower, const QByteArray &line)
    {
        const QList<QByteArray> w = lower.split(' ');
        if (w[0] == "hello") {
            m_helloOk = w.size() == 4 && line.split(' ')[1] == "EMC";
            return m_helloOk ? "HELLO ACK EMCNETSVR 1.1\r\n" : "HELLO NAK\r\n";
        }
        if (!m_helloOk || w.size() < 2)
            return "NAK\r\n";
        if (w[0] == "set")
            return doSet(w, line);
        if (w[1] == "joint_pos")
            return numbers("JOINT_POS", joints);
        if (w[1] == "abs_act_pos")
            return numbers("ABS_ACT_POS", pose);
        if (w[1] == "program_codes")
            return "PROGRAM_CODES G80 G17 G40 G21 G90 G94 " + coordSystem
                   + (toolLengthZ != 0.0 ? " G43" : " G49")
                   + " G99 G64 G97 G91.1 G8 G92.2 F0 S0\r\n";
        if (w[1] == "pos_offset")
            return numbers("POS_OFFSET", posOffset);
        if (w[1] == "rel_act_pos") {
            std::array<double, 6> rel = pose;
            for (std::size_t k = 0; k < 6; ++k)
                rel[k] -= posOffset[k];
            return numbers("REL_ACT_POS", rel);
        }
        if (w[1] == "estop")
            return m_estop ? "ESTOP ON\r\n" : "ESTOP OFF\r\n";
        if (w[1] == "machine")
            return m_machineOn ? "MACHINE ON\r\n" : "MACHINE OFF\r\n";
        if (w[1] == "mode")
            return "MODE " + m_mode + "\r\n";
        if (w[1] == "joint_homed")
            return homed ? "JOINT_HOMED YES YES YES YES YES YES\r\n"
                         : "JOINT_HOMED NO NO NO NO NO NO\r\n";
        if (w[1] == "program_line")
            return "PROGRAM_LINE " + QByteArray::number(m_running > 0 ? 3 : 0) + "\r\n";
        if (w[1] == "program_status") {
            if (m_running > 0 && m_paused)
                return "PROGRAM_STATUS PAUSED\r\n";
            if (m_running > 0 && --m_running == 0 && moveAtRunEnd) {
                joints = endJoints;
                pose = endPose;
            }
            if (m_mdiRunning > 0)
                --m_mdiRunning;
            return m_running > 0 || m_mdiRunning > 0 ? "PROGRAM_STATUS RUNNING\r\n"
                                                     : "PROGRAM_STATUS IDLE\r\n";
        }
        if (w[1] == "program")
            return "PROGRAM " + (m_program.isEmpty() ? QByteArray("NONE") : m_program) + "\r\n";
        if (w[1] == "error") {
            if (m_pendingError) {
                m_pendingError = false;
                return "ERROR fake joint 2 following error\r\n";
            }
            return "ERROR OK\r\n";
        }
        if (w[1] == "operator_text" || w[1] == "operator_display")
            return w[1].toUpper() + " OK\r\n";
        return "GET " + w[1].toUpper() + " NAK\r\n\r\n";
    }

    QByteArray doSet(const QList<QByteArray> &w, const QByteArray &line)
    {
        const QByteArray &what = w[1];
        const QByteArray arg = w.size() > 2 ? w[2] : QByteArray();
        if (what == "echo") {
            m_echo = arg == "on";
            return setReply(what, true);
        }
        if (what == "verbose") {
            m_verbose = arg == "on";
            return setReply(what, true);
        }
        if (what == "enable") {
            m_enabled = line.split(' ').value(2) == "EMCTOO";
            return setReply(what, m_enabled);
        }
        if (!m_enabled)
            return setReply(what, false);
        if (what == "estop")
            m_estop = arg == "on";
        else if (what == "machine")
            m_machineOn = arg == "on" && !m_estop;
        else if (what == "mode")
            m_mode = arg.toUpper();
        else if (what == "home")
            homed = true;
        else if (what == "teleop_enable")
            m_teleop = arg == "on";
        else if (what == "mdi") {
            // As LinuxCNC: only in MDI mode, and not while something runs.
            if (m_mode != "MDI" || m_running > 0 || m_mdiRunning > 0)
                return setReply(what, false);
            m_mdiRunning = mdiPolls + 1;
            if (mdiPose)
                pose = *mdiPose;
        } else if (what == "jog_incr") {
            // "jog_incr X SPEED INCR", world coordinates: only in manual mode with teleop on.
            const int axis = QByteArrayLiteral("xyzabc").indexOf(arg);
            bool okSpeed = false, okIncr = false;
            const double speed = w.value(3).toDouble(&okSpeed);
            const double incr = w.value(4).toDouble(&okIncr);
            if (m_mode != "MANUAL" || !m_teleop || arg.size() != 1 || axis < 0 || !okSpeed
                || !okIncr || incr <= 0 || speed == 0)
                return setReply(what, false);
            pose[std::size_t(axis)] += std::copysign(incr, speed);
        } else if (what == "open")
            m_program = line.mid(9);
        else if (what == "run") {
            if (m_program.isEmpty() || m_running > 0)
                return setReply(what, false);
            m_running = runPolls + 1;
            m_paused = false;
        } else if (what == "abort") {
            m_running = 0;
            m_mdiRunning = 0;
        } else if (what == "pause")
            m_paused = m_running > 0;
        else if (what == "resume")
            m_paused = false;
        return setReply(what, true);
    }

    QTcpServer m_server;
    QPointer<QTcpSocket> m_socket;
    QByteArray m_buffer;
    Fault m_fault = Fault::None;
    QByteArray m_trigger;
    bool m_hung = false;
    bool m_echo = true, m_verbose = false, m_helloOk = false, m_enabled = false;
    bool m_estop = true, m_machineOn = false, m_pendingError = false, m_teleop = false;
    QByteArray m_mode = "MANUAL";
    QByteArray m_program;
    int m_running = 0;
    int m_mdiRunning = 0; ///< polls an MDI command still "runs"
    bool m_paused = false;
};
