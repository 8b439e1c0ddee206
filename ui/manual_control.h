#pragma once

#include "hexamill/control/runner.h"
#include "hexamill/control/simulation.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"

#include <QObject>
#include <QString>

#include <memory>
#include <vector>

namespace hexamill::validate {
struct PoseCheck;
}

namespace hexamill::ui {

class ProgramSession;
class SimulationController;

/// A manual move built and validated, ready to run (or the reason it may not).
struct ManualMove
{
    std::shared_ptr<const motion::Trajectory> trajectory; ///< null: refused (see error)
    QString error;                                        ///< why it is refused
    int errorColumn = 0;                                  ///< MDI: column of the error (1-based)
    gcode::ModalState endModal;                           ///< the modal state after it
    double endFeedMmPerMin = 0.0;
    /// A jog: how far it goes along its axis after the limits [mm or deg], with its sign.
    double jogDistance = 0.0;
};

/// Where the simulated machine stands and the manual operations on it: MDI, jog and Home all.
/// The machine keeps its position between runs: a program, an MDI command or a jog starts
/// where the last one ended, and every manual move is parsed by gcode::parseProgram and
/// validated by validate::validateProgram from there before it moves (the same pipeline as a
/// program), then run by the same SimulationController. The MDI modal state (G20, G91, G55,
/// F, S, ...) carries over from one command to the next, and from a program that ran.
class ManualControl : public QObject
{
    Q_OBJECT

public:
    enum class Kind { None, Mdi, Jog, Home };

    ManualControl(ProgramSession *session, SimulationController *sim, QObject *parent = nullptr);

    /// Where the machine stands (commanded pose at rest; during a run, where it was last).
    const Pose &pose() const { return m_pose; }
    gcode::Position position() const;
    bool homed() const { return m_homed; }
    /// The modal state manual commands start from (the last MDI command's or program's).
    const gcode::ModalState &modal() const { return m_modal; }
    double feedMmPerMin() const { return m_feed; }
    /// The manual move running (None: none, or a program runs).
    Kind running() const { return m_running; }

    /// Builds an MDI command from the current position and state (does not run it).
    ManualMove buildMdi(const QString &line) const;
    /// Builds a jog of axis 0 ... 5 (X Y Z A B C) by `distance` [mm or deg] (sign = direction),
    /// stopped short of the first workspace, stroke, joint, singularity or clearance limit.
    /// `limitNote` says which limit shortened it (empty: none).
    ManualMove buildJog(int axis, double distance, QString *limitNote = nullptr) const;
    ManualMove buildHome() const;
    /// As buildMdi and buildJog, from `from` instead of where the simulated machine stands:
    /// a command for LinuxCNC, validated from LinuxCNC's pose (issue 18).
    ManualMove buildMdiFrom(const QString &line, const Pose &from) const;
    ManualMove buildJogFrom(int axis, double distance, const Pose &from,
                            QString *limitNote = nullptr) const;
    /// An MDI command another machine (LinuxCNC) ran: its modal state (and G92) carries over
    /// to the next command, as after one the simulation ran.
    void adoptModal(const ManualMove &move);

    /// Runs a command: false with `error` (and the column) when it is refused.
    bool runMdi(const QString &line, QString *error = nullptr, int *column = nullptr);
    /// One increment (`distance` with its sign) or, with `continuous`, towards the limit until
    /// jogStop(). False with `error` when it cannot move at all.
    bool jog(int axis, double distance, bool continuous, QString *error = nullptr);
    void jogStop();
    bool homeAll(QString *error = nullptr);

    /// Why an MDI move (or a program) is refused on a machine not homed.
    static QString notHomedText();
    /// The limit a jog stops at, in words ("the stroke minimum of actuator 3").
    static QString limitText(const validate::PoseCheck &check);

    /// Jog speeds [mm/min] and [deg/min].
    void setJogSpeed(double linearMmPerMin, double angularDegPerMin);

    /// Feeds the position from the samples of any run (program or manual).
    void observe(const control::ControlSample &last);
    /// The runner's status: a finished manual move updates the position and the state.
    void onStatus(const control::RunnerStatus &status);
    /// Reset: the machine stays where it is (no jump home).
    void reset();
    /// The machine changed: it is at the new machine's home, not homed.
    void machineChanged();

signals:
    /// The machine stands somewhere else now (a manual move ended, or Reset after a run).
    void positionChanged();
    /// A manual move ended (or was refused); `message` for the status bar.
    void manualFinished(const QString &message);
    void homedChanged(bool homed);
    /// An MDI command changed the G92 offset (kept in the session).
    void offsetsChanged();

private:
    ManualMove parseAndValidate(const std::string &text, const QString &name) const;
    ManualMove validateWith(const std::string &text, const QString &name,
                            const gcode::ModalState &modal, double feed) const
    {
        return validateFrom(text, name, modal, feed, m_pose);
    }
    ManualMove validateFrom(const std::string &text, const QString &name,
                            const gcode::ModalState &modal, double feed, const Pose &from) const;
    /// A program ran to its end (or stopped at `lastCommand`): its state carries over to MDI.
    void programEnded(const gcode::Program &program, std::uint32_t lastCommand, bool aborted);
    bool start(ManualMove move, Kind kind, QString *error);
    Pose restPose(const control::RunnerStatus &status) const;
    void keepG92();

    ProgramSession *m_session;
    SimulationController *m_sim;
    Pose m_pose;
    Pose m_lastDesired, m_lastActual;
    std::uint32_t m_lastCommand = 0;
    bool m_haveSample = false;
    std::uint64_t m_generation = 0; ///< the runner generation of the manual move
    std::uint64_t m_endedGeneration = ~std::uint64_t(0); ///< the last run whose end was seen
    QString m_jogNote;
    bool m_homed = false;
    gcode::ModalState m_modal;
    double m_feed = 0.0;
    Kind m_running = Kind::None;
    gcode::ModalState m_pendingModal;
    double m_pendingFeed = 0.0;
    double m_jogLinear = 600.0, m_jogAngular = 600.0;
};

} // namespace hexamill::ui
