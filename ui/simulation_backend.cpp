#include "ui/simulation_backend.h"

#include "hexamill/control/runner.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "ui/manual_control.h"
#include "ui/program_session.h"
#include "ui/simulation_controller.h"

#include <cmath>

namespace hexamill::ui {

SimulationBackend::SimulationBackend(SimulationController *sim, ManualControl *manual,
                                     const ProgramSession *session, QObject *parent)
    : MachineBackend(parent)
    , m_sim(sim)
    , m_manual(manual)
    , m_session(session)
{}

void SimulationBackend::cycleStart()
{
    m_sim->cycleStart();
}

void SimulationBackend::feedHold()
{
    m_sim->feedHold();
}

void SimulationBackend::resume()
{
    m_sim->resume();
}

void SimulationBackend::stop()
{
    m_sim->stop();
}

void SimulationBackend::setFeedOverride(double factor)
{
    m_sim->setFeedOverride(factor);
}

bool SimulationBackend::homeAll(QString *error)
{
    return m_manual->homeAll(error);
}

MachineStatus SimulationBackend::machineStatus() const
{
    using control::MachineState;
    MachineStatus s;
    switch (m_sim->status().state) {
    case MachineState::Running:
    case MachineState::Stepping:
    case MachineState::Stopping:
        s.state = MachineStatus::State::Running;
        break;
    case MachineState::Holding:
    case MachineState::Held:
        s.state = MachineStatus::State::Held;
        break;
    case MachineState::Alarm:
        s.state = MachineStatus::State::MachineOff; // drives off until Reset
        break;
    default:
        s.state = MachineStatus::State::Idle;
    }
    s.homed = m_manual->homed();
    const Pose &pose = m_manual->pose();
    for (int k = 0; k < 3; ++k) {
        s.pose[std::size_t(k)] = pose.position[k];
        s.pose[std::size_t(k + 3)] = pose.angles[k] * 180.0 / M_PI;
    }
    const LegVector legs = inverseKinematics(m_session->machine(), pose);
    for (int i = 0; i < kLegCount; ++i)
        s.legs[std::size_t(i)] = legs[i];
    return s;
}

} // namespace hexamill::ui
