#pragma once

#include "hexamill/control/runner.h"
#include "hexamill/control/simulation.h"
#include "hexamill/machine/machine_model.h"
#include "linuxcnc/following.h"
#include "linuxcnc/linuxcnc_machine.h"
#include "ui/machine_backend.h"

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace hexamill::motion {
class Trajectory;
}

namespace hexamill::ui {

/// Where LinuxCNC is and how it sees HexaMill's files (Machine ▸ Connect to LinuxCNC…).
struct LinuxcncConnection
{
    linuxcnc::RshSettings rsh;
    /// A program under `localFolder` is opened by LinuxCNC under `remoteFolder` (another
    /// host, a container, a mount); both empty: LinuxCNC sees the same path.
    QString localFolder;
    QString remoteFolder;

    /// `localFile` as LinuxCNC sees it (unchanged when it is not under `localFolder`).
    QString mapPath(const QString &localFile) const;
};

/// LinuxCNC over linuxcncrsh as a MachineBackend (issue 18 item 2). It owns a LinuxcncMachine
/// on the GUI thread (a poll is a few hundred bytes every 40 ms, no blocking wait), runs the
/// consistency check once LinuxCNC is homed, sends a validated program (`set mode auto`,
/// `set open` with the mapped path, `set run`), and turns every poll into a ControlSample
/// with LinuxCNC's joints as the actual lengths and HexaMill's planned leg path
/// (PlannedLegPath) as the desired ones, so that the charts show its following error.
/// Nothing is ever re-sent on its own: after a drop the operator connects again.
class LinuxcncBackend : public MachineBackend
{
    Q_OBJECT

public:
    enum class Link {
        Offline,    ///< not connected, or the link dropped
        Connecting, ///< TCP and the login
        Checking,   ///< connected; waiting for LinuxCNC to be homed to check its configuration
        Ready,      ///< its configuration matches the machine file: programs may run
        Refused,    ///< it does not match: nothing is sent (refusal() says why)
    };

    explicit LinuxcncBackend(QObject *parent = nullptr);

    void connectTo(const LinuxcncConnection &connection, const MachineModel &machine,
                   const QString &machineName);
    void disconnectFrom();
    Link link() const { return m_link; }
    bool connected() const { return m_link != Link::Offline; }
    /// Why it refuses to run (the consistency check's message), empty otherwise.
    const QString &refusal() const { return m_refusal; }
    /// "host:port".
    QString where() const;
    const LinuxcncConnection &connection() const { return m_connection; }
    linuxcnc::LinuxcncMachine &lcnc() { return m_lcnc; }
    const linuxcnc::LinuxcncStatus &lcncStatus() const { return m_lcnc.status(); }

    /// Sends `localFile` (validated into `plan`) and runs it: mode auto, open, a check that
    /// LinuxCNC opened that path, run. Refused (message()) unless link() is Ready.
    void startProgram(const QString &localFile, std::shared_ptr<const motion::Trajectory> plan);
    /// A program was sent and LinuxCNC has not finished it yet.
    bool running() const { return m_runStarted; }
    /// The run controls' view of LinuxCNC (`loaded`: a program may be started). Its times
    /// are the run's: metrics.cycleTimeS the elapsed time by the wall clock since `set run`
    /// was acknowledged, without the polls LinuxCNC reported paused (feed hold); duration
    /// HexaMill's planned duration and plannedTime HexaMill's planned time at the point of
    /// its plan nearest to LinuxCNC's joints on the line it reports (remaining = duration -
    /// plannedTime). After a run it is Finished (aborted after Stop or a LinuxCNC error)
    /// until the next one starts.
    control::RunnerStatus runnerStatus(bool loaded) const;
    /// LinuxCNC stands still where a program would start: connected and homed, no program
    /// running or held (neither ours nor another client's), and its pose unchanged (within
    /// kRestToleranceMm) over the last kRestPolls polls, all of them idle.
    bool atRest() const;
    /// LinuxCNC's pose (X Y Z mm, A B C deg) as a program start.
    const std::array<double, 6> &pose() const { return m_lcnc.status().pose; }
    /// 28.6 Hz aimed at, so that a GUI thread busy drawing between polls still polls at
    /// ≥ 20 Hz (issue 18; `hexamill run` polls every 40 ms, with nothing else to do).
    static constexpr int kPollIntervalMs = 35;
    static constexpr int kRestPolls = 3;
    static constexpr double kRestToleranceMm = 1e-4; ///< (and degrees)
    /// Checks LinuxCNC's configuration again (after a refusal: a LinuxCNC restarted on
    /// another export, or another machine file here) at its next homed poll; `machine` the
    /// machine file to check it against now.
    void checkAgain(const MachineModel &machine, const QString &machineName);

    /// Reads LinuxCNC's offsets now (LinuxcncMachine::readOffsets) and keeps them
    /// (offsets()) unless LinuxCNC moved meanwhile; `done` gets this reading, ok = false
    /// when it could not be read.
    void readOffsets(std::function<void(bool ok, const linuxcnc::LinuxcncOffsets &)> done);
    /// The offsets of the last reading at rest (or before a Cycle Start or MDI motion);
    /// null before the first one, and from the moment LinuxCNC moves or runs a command.
    const linuxcnc::LinuxcncOffsets *offsets() const
    {
        return m_offsetsFresh ? &m_offsets : nullptr;
    }
    /// LinuxCNC's active system's name ("G55") while its offsets are known, else empty.
    QString activeSystemName() const;
    /// Empty when LinuxCNC applies what HexaMill validated with: coordinate system `system`
    /// (0 = G54 ... 8 = G59.3), the offset `offset` (its origin plus G92/G52, X Y Z mm, A B C
    /// deg) each axis within kOffsetToleranceMm, and a tool length offset in effect (G43) on
    /// both sides or neither (`toolLengthMm` non-zero; its value is not readable from LinuxCNC).
    /// Otherwise the refusal: the system or axis, both values, and how to make them agree.
    static QString offsetMismatch(const linuxcnc::LinuxcncOffsets &lcnc, int system,
                                  const std::array<double, 6> &offset, double toolLengthMm);
    static constexpr double kOffsetToleranceMm = 1e-3; ///< (and degrees)

    /// A manual command on LinuxCNC (issue 18): an MDI line or an incremental jog.
    enum class Manual { None, Mdi, Jog };
    Manual manualRunning() const { return m_manual; }
    /// Why LinuxCNC takes no MDI command or jog now (empty: it does): not Ready (not homed,
    /// refused configuration), estop, machine off, a program or another manual command runs.
    QString manualRefusal() const;
    /// Sends one MDI line HexaMill has validated from LinuxCNC's pose: `set mode mdi`, then
    /// `set mdi LINE`. manualFinished() once LinuxCNC's interpreter is idle again (and, for a
    /// move, it stands at `target`, X Y Z [mm] A B C [deg], or has stopped). False with `error`
    /// when refused at once (manualRefusal()); nothing is sent then.
    bool sendMdi(const QString &line, bool moves, const std::array<double, 6> &target,
                 QString *error);
    /// One incremental jog in world coordinates, already shortened to HexaMill's limits:
    /// `set mode manual`, `set teleop_enable on`, `set jog_incr AXIS SPEED INCR`.
    /// manualFinished() once LinuxCNC stands at the end of it, or has stopped.
    bool sendJog(int axis, double distance, double speedPerMin, QString *error);

    void cycleStart() override;
    void feedHold() override;
    void resume() override;
    void stop() override;
    void setFeedOverride(double factor) override;
    bool homeAll(QString *error) override;
    void machineOn() override;
    MachineStatus machineStatus() const override;

signals:
    /// The offsets were read (offsets()) or became unknown.
    void offsetsChanged();
    void linkChanged(hexamill::ui::LinuxcncBackend::Link link);
    /// One per poll: LinuxCNC's joints against the planned legs (desired = actual when no
    /// program runs).
    void sampleReady(const hexamill::control::ControlSample &sample);
    /// LinuxCNC went idle after a run: the following error over it (linuxcncMetrics).
    void runEnded(const hexamill::control::Metrics &metrics);
    /// The MDI command or jog sendMdi()/sendJog() sent has ended: `ok` false when LinuxCNC
    /// refused it (a NAK), the link dropped or LinuxCNC stopped short of the target.
    void manualFinished(bool ok, const QString &message);

private:
    void setLink(Link link);
    void onStatus(const linuxcnc::LinuxcncStatus &s);
    void check(const linuxcnc::LinuxcncStatus &s);
    void trackManual(const linuxcnc::LinuxcncStatus &s);
    void endManual(bool ok, const QString &message);
    /// A NAK or a drop of one of a manual command's `set`s ends it (true); false on an ACK.
    bool refusedManual(bool ok, const QString &reply, const QString &what);
    void manualSent();
    control::ControlSample toSample(const linuxcnc::LinuxcncStatus &s);
    /// One `set`; a NAK is reported as message() naming it, then `then` runs only on an ACK.
    void send(const QString &what, const std::function<void(linuxcnc::LinuxcncMachine::Done)> &cmd,
              std::function<void()> then = {});

    /// Keeps the run's elapsed and planned time (runnerStatus) from a poll.
    void trackTimes(const linuxcnc::LinuxcncStatus &s, double plannedS);

    linuxcnc::LinuxcncMachine m_lcnc;
    LinuxcncConnection m_connection;
    MachineModel m_machine;
    std::string m_machineName;
    Link m_link = Link::Offline;
    QString m_refusal;
    std::unique_ptr<linuxcnc::PlannedLegPath> m_plan;
    std::vector<linuxcnc::RunSample> m_run;
    bool m_runStarted = false, m_seenRunning = false;
    int m_runPolls = 0;
    double m_runStartS = 0.0;
    // The run's times (runnerStatus): on LinuxcncMachine's clock.
    bool m_runEnded = false, m_runAborted = false;
    double m_elapsedS = 0.0, m_plannedS = 0.0, m_heldS = 0.0;
    double m_holdStartS = -1.0; ///< when the current hold was first polled (< 0: none)
    // At rest (atRest): the pose of the last poll and how many polls it has not moved.
    std::array<double, 6> m_restPose{};
    int m_stillPolls = 0;
    control::ControlSample m_last;
    double m_lastPollS = 0.0;
    bool m_haveLast = false;
    linuxcnc::LinuxcncOffsets m_offsets;
    bool m_offsetsFresh = false;   ///< m_offsets hold since LinuxCNC last moved or ran
    bool m_offsetsReading = false; ///< a reading at rest is out
    quint64 m_offsetsEpoch = 0;    ///< bumped whenever they may have changed
    void forgetOffsets();
    Manual m_manual = Manual::None;
    bool m_manualSent = false;  ///< its last `set` was acknowledged
    bool m_manualMoves = false; ///< an MDI line with motion (or a jog)
    bool m_manualSeenRunning = false;
    int m_manualPolls = 0; ///< polls since the acknowledgement
    int m_manualStill = 0; ///< of them, polls in a row where LinuxCNC did not move
    std::array<double, 6> m_manualTarget{};
    std::array<double, 6> m_manualLastPose{};
};

} // namespace hexamill::ui
