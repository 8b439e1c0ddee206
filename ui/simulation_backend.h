#pragma once

#include "ui/machine_backend.h"

namespace hexamill::ui {

class ManualControl;
class ProgramSession;
class SimulationController;

/// The built-in simulation as a MachineBackend: a thin adapter that forwards each action to
/// the SimulationController (and Home all to ManualControl), so that the simulation's flow
/// and behaviour stay exactly what they were.
class SimulationBackend : public MachineBackend
{
    Q_OBJECT

public:
    SimulationBackend(SimulationController *sim, ManualControl *manual,
                      const ProgramSession *session, QObject *parent);

    void cycleStart() override;
    void feedHold() override;
    void resume() override;
    void stop() override;
    void setFeedOverride(double factor) override;
    bool homeAll(QString *error) override;
    void machineOn() override {}
    MachineStatus machineStatus() const override;

private:
    SimulationController *m_sim;
    ManualControl *m_manual;
    const ProgramSession *m_session;
};

} // namespace hexamill::ui
