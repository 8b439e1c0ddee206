#include "ui/simulation_controller.h"

#include <QThread>

namespace hexamill::ui {

using control::RunnerCommandKind;

SimulationController::SimulationController(QObject *parent)
    : QObject(parent)
{
    m_thread.reset(QThread::create([this] { m_runner.run(); }));
    m_thread->setObjectName(QStringLiteral("hexamill-simulation"));
    m_thread->start();
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SimulationController::drain);
    setBatchRate(30);
    m_timer.start();
}

SimulationController::~SimulationController()
{
    m_timer.stop();
    m_runner.requestQuit();
    m_thread->requestInterruption();
    m_thread->quit();
    m_thread->wait();
}

void SimulationController::setBatchRate(int hz)
{
    m_timer.setInterval(1000 / std::clamp(hz, 1, 120));
}

bool SimulationController::load(const MachineModel &machine,
                                std::shared_ptr<const motion::Trajectory> trajectory,
                                const control::SimulationOptions &options)
{
    const bool ok = m_runner.load(machine, trajectory, options);
    if (ok) {
        m_trajectory = std::move(trajectory);
        drain();
    }
    return ok;
}

bool SimulationController::unload()
{
    const bool ok = m_runner.unload();
    if (ok) {
        m_trajectory.reset();
        drain();
    }
    return ok;
}

bool SimulationController::busy() const
{
    return m_runner.busy();
}

void SimulationController::cycleStart()
{
    m_runner.post(RunnerCommandKind::CycleStart);
}
void SimulationController::feedHold()
{
    m_runner.post(RunnerCommandKind::FeedHold);
}
void SimulationController::resume()
{
    m_runner.post(RunnerCommandKind::Resume);
}
void SimulationController::stepBlock()
{
    m_runner.post(RunnerCommandKind::StepBlock);
}
void SimulationController::setSingleBlock(bool on)
{
    m_runner.post(RunnerCommandKind::SetSingleBlock, on ? 1.0 : 0.0);
}
void SimulationController::stop()
{
    m_runner.post(RunnerCommandKind::Stop);
}
void SimulationController::reset()
{
    m_runner.post(RunnerCommandKind::Reset);
}
void SimulationController::setFeedOverride(double factor)
{
    m_runner.post(RunnerCommandKind::SetFeedOverride, factor);
}
void SimulationController::setSpeed(double factor)
{
    m_runner.post(RunnerCommandKind::SetSpeed, factor);
}
void SimulationController::setFrozen(bool frozen)
{
    m_runner.post(frozen ? RunnerCommandKind::Freeze : RunnerCommandKind::Thaw);
}

void SimulationController::drain()
{
    m_buffer.clear();
    m_runner.drain(m_buffer);
    // Read after draining: samples older than the status's generation are dropped below.
    const control::RunnerStatus st = m_runner.status();
    if (st.generation != m_generation) {
        m_generation = st.generation;
        emit runReset();
    }
    std::vector<control::ControlSample> batch;
    batch.reserve(m_buffer.size());
    for (const control::RunnerSample &s : m_buffer)
        if (s.generation == m_generation)
            batch.push_back(s.sample);
    if (!batch.empty())
        emit samplesReady(batch);
    const bool changed
        = st.state != m_status.state || st.time != m_status.time || st.loaded != m_status.loaded
          || st.frozen != m_status.frozen || st.feedOverride != m_status.feedOverride
          || st.singleBlock != m_status.singleBlock || st.alarm.active != m_status.alarm.active
          || st.generation != m_status.generation;
    m_status = st;
    if (changed)
        emit statusChanged(m_status);
}

} // namespace hexamill::ui
