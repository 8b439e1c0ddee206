#pragma once

#include "linuxcnc/rsh_client.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <array>
#include <functional>
#include <optional>

namespace hexamill::linuxcnc {

/// `get program_status`.
enum class ProgramStatus {
    Unknown, ///< not polled yet
    Idle,
    Running,
    Paused,
};

/// LinuxCNC's state as one poll saw it (linuxcncrsh's units: the export's mm and degrees).
struct LinuxcncStatus
{
    bool estop = true;
    bool machineOn = false;
    QString mode;                   ///< "MANUAL", "AUTO", "MDI"
    std::array<bool, 6> homed{};    ///< joints 0..5
    std::array<double, 6> joints{}; ///< actual joint positions = leg lengths [mm]
    std::array<double, 6> pose{};   ///< abs_act_pos X Y Z [mm] A B C [deg]
    int programLine = 0;            ///< the executing line (1-based, 0 = none)
    ProgramStatus program = ProgramStatus::Unknown;
    double pollTimeS = 0.0; ///< when the poll ended, since startPolling() [s]

    bool allHomed() const;
};

/// The offsets LinuxCNC applies (issue 18): read at rest by LinuxcncMachine::readOffsets().
struct LinuxcncOffsets
{
    /// The active coordinate system from `get program_codes` ("G54" ... "G59.3"): 0 ... 8,
    /// -1 when the reply names none.
    int coordSystem = -1;
    /// `get pos_offset`: the origin of the active system plus the G92/G52 offset, X Y Z [mm]
    /// A B C [deg] (LinuxCNC 2.9: "POS_OFFSET 5.000000 -2.000000 ...").
    std::array<double, 6> offset{};
    /// abs_act_pos - rel_act_pos: the offset in effect (with a G10 L2 R rotation it differs
    /// from `offset` in X and Y). LinuxCNC 2.9's rel_act_pos leaves a G43/G43.1 tool length
    /// offset out, and `get tool_offset` answers garbage ("TOOL_OFFSET 115"), so its value is
    /// not readable: only whether one is in effect (`toolLength`).
    std::array<double, 6> total{};
    /// A tool length offset is in effect (G43, G43.1 or G43.2 among the program codes).
    bool toolLength = false;
};

/// "G54" ... "G59", "G59.1" ... "G59.3" for 0 ... 8.
QString coordSystemName(int index);
/// The coordinate system among a `get program_codes` reply's words (-1: none).
int parseCoordSystem(const RshReply &reply);
/// Whether a `get program_codes` reply has G43, G43.1 or G43.2 (a tool length offset).
bool parseToolLength(const RshReply &reply);

/// Parses "KEYWORD v1 v2 ..." into `out` (exactly out.size() numbers, finite); false when
/// the reply has fewer or a word is not a number.
bool parseNumbers(const RshReply &reply, double *out, int count);
/// "PROGRAM_STATUS IDLE" etc.
ProgramStatus parseProgramStatus(const RshReply &reply);

/// LinuxCNC driven through linuxcncrsh: its commands, and its state polled at a fixed rate
/// (status() and statusUpdated()). Everything runs on the owner's thread through RshClient's
/// event-driven socket; a poll starts only when the previous one is answered, so a slow
/// LinuxCNC lowers the rate instead of piling up requests. Nothing is retried: a command
/// whose link drops is reported failed, never sent again.
class LinuxcncMachine : public QObject
{
    Q_OBJECT

public:
    using Done = std::function<void(bool ok, const QString &reply)>;

    explicit LinuxcncMachine(QObject *parent = nullptr);

    RshClient &client() { return m_client; }
    const LinuxcncStatus &status() const { return m_status; }

    void connectToServer(const RshSettings &settings) { m_client.connectToServer(settings); }
    void disconnectFromServer();

    /// Polls every `intervalMs` (≥ 20 Hz at the default 40 ms) until stopPolling() or a drop:
    /// estop, machine, mode, joint_homed, joint_pos, abs_act_pos, program_line,
    /// program_status, and one of each queued error, operator text and operator display.
    void startPolling(int intervalMs = 40);
    void stopPolling();
    /// Polls performed since startPolling().
    int polls() const { return m_polls; }
    /// Now on the clock of LinuxcncStatus::pollTimeS [s] (0 before startPolling()).
    double clockS() const
    {
        return m_clock.isValid() ? double(m_clock.nsecsElapsed()) * 1e-9 : 0.0;
    }

    // Commands (each one `set`; `done` gets its ACK or NAK, or ok = false on a drop).
    void estopOff(Done done) { command(QStringLiteral("estop off"), std::move(done)); }
    void machineOn(Done done) { command(QStringLiteral("machine on"), std::move(done)); }
    /// Homes every joint (`set home -1`; LinuxCNC must be in manual mode).
    void homeAll(Done done) { command(QStringLiteral("home -1"), std::move(done)); }
    void setMode(const QString &mode, Done done)
    {
        command(QStringLiteral("mode ") + mode, std::move(done));
    }
    void mdi(const QString &line, Done done)
    {
        command(QStringLiteral("mdi ") + line, std::move(done));
    }
    /// `set open FILE`: LinuxCNC opens FILE itself (an absolute path on its host).
    void openProgram(const QString &file, Done done)
    {
        command(QStringLiteral("open ") + file, std::move(done));
    }
    void run(Done done) { command(QStringLiteral("run"), std::move(done)); }
    void pause(Done done) { command(QStringLiteral("pause"), std::move(done)); }
    void resume(Done done) { command(QStringLiteral("resume"), std::move(done)); }
    void abort(Done done) { command(QStringLiteral("abort"), std::move(done)); }
    void setFeedOverride(double percent, Done done);
    /// `set teleop_enable on|off`: jogs move X Y Z A B C (world) instead of joints.
    void teleop(bool on, Done done)
    {
        command(on ? QStringLiteral("teleop_enable on") : QStringLiteral("teleop_enable off"),
                std::move(done));
    }
    /// `set jog_incr AXIS SPEED INCR`: one increment of axis 0 ... 5 (X Y Z A B C, teleop) by
    /// |distance| [mm or deg] at `speed` [per minute], in the direction of distance's sign.
    void jogIncrement(int axis, double distance, double speedPerMin, Done done);

    /// Reads LinuxCNC's queued messages (`get error`, `get operator_text`,
    /// `get operator_display`, each until "OK", at most 20) into linuxcncMessage(), then `done`.
    void drainMessages(std::function<void()> done);
    /// Reads the offsets in effect (`get program_codes`, `pos_offset`, `abs_act_pos`,
    /// `rel_act_pos`, sent together); meaningful only while LinuxCNC stands still. `done` gets
    /// ok = false when a reply could not be read or the link dropped.
    void readOffsets(std::function<void(bool ok, const LinuxcncOffsets &offsets)> done);
    /// One `get`, for what the poll does not cover.
    void get(const QString &what, RshClient::Callback done) { m_client.get(what, std::move(done)); }

signals:
    void ready();
    void linkDown(const QString &reason);
    void statusUpdated(const hexamill::linuxcnc::LinuxcncStatus &status);
    /// An error or operator message from LinuxCNC (`error` true for `get error`).
    void linuxcncMessage(bool error, const QString &text);

private:
    void command(const QString &what, Done done);
    void poll();
    void drainOne(const QString &what, int left, std::function<void()> done);
    void message(const RshReply &reply, bool error);

    RshClient m_client;
    LinuxcncStatus m_status;
    QTimer m_pollTimer;
    QElapsedTimer m_clock;
    bool m_polling = false;
    bool m_pollInFlight = false;
    int m_intervalMs = 40;
    int m_polls = 0;
};

} // namespace hexamill::linuxcnc
