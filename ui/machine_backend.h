#pragma once

#include <QObject>
#include <QString>

#include <array>

namespace hexamill::ui {

/// What the operator sees of a machine, whichever back-end drives it.
struct MachineStatus
{
    enum class State {
        Offline,    ///< no link (LinuxCNC not connected or the link dropped)
        EStop,      ///< emergency stop active
        MachineOff, ///< estop reset, drives off
        Idle,       ///< ready, no program running
        Running,
        Held, ///< feed hold (LinuxCNC: paused)
    };
    State state = State::Offline;
    bool homed = false;
    std::array<double, 6> pose{}; ///< the DRO: X Y Z [mm] A B C [deg]
    std::array<double, 6> legs{}; ///< actuator lengths [mm]
    int line = 0;                 ///< the executing line (1-based, 0 = none)
};

/// The operator's actions on a machine (issue 18 item 2), so that the run controls drive
/// either HexaMill's own simulation (SimulationBackend) or LinuxCNC (LinuxcncBackend) the same
/// way. Only what both do is here: the simulation's own extras (single block, step, speed,
/// reset) stay on SimulationController, and the checks before a Cycle Start (a valid program,
/// a homed machine) stay with the main window for both.
class MachineBackend : public QObject
{
    Q_OBJECT

public:
    using QObject::QObject;

    virtual void cycleStart() = 0;
    virtual void feedHold() = 0;
    virtual void resume() = 0;
    virtual void stop() = 0;
    /// `factor` 1 = 100 %.
    virtual void setFeedOverride(double factor) = 0;
    /// False with `error` when refused at once; an asynchronous refusal comes as message().
    virtual bool homeAll(QString *error) = 0;
    /// Estop reset and machine on (the simulated machine is always on).
    virtual void machineOn() = 0;
    virtual MachineStatus machineStatus() const = 0;

signals:
    /// An error (or, `error` false, an operator message) from the machine.
    void message(bool error, const QString &text);
};

} // namespace hexamill::ui
