#include "hexamill/control/runner.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace hexamill::control {

namespace {

bool isBusy(MachineState s)
{
    return s == MachineState::Running || s == MachineState::Stepping || s == MachineState::Holding
           || s == MachineState::Held || s == MachineState::Stopping;
}

bool isStart(RunnerCommandKind k)
{
    return k == RunnerCommandKind::CycleStart || k == RunnerCommandKind::Resume
           || k == RunnerCommandKind::StepBlock;
}

constexpr std::uint64_t kMaxChunk = 2000; ///< steps per lock of the simulation

} // namespace

MachineRunner::MachineRunner(std::size_t ringCapacity)
    : m_ring(ringCapacity)
{}

MachineRunner::~MachineRunner() = default;

bool MachineRunner::load(const MachineModel &machine,
                         std::shared_ptr<const motion::Trajectory> trajectory,
                         const SimulationOptions &options)
{
    std::lock_guard lock(m_simMutex);
    if ((m_sim && isBusy(m_sim->state())) || m_pendingStarts.load() > 0)
        return false;
    m_sim = std::make_unique<MachineSimulation>(machine, std::move(trajectory), options);
    ++m_generation;
    m_reanchor = true;
    publishStatus();
    return true;
}

bool MachineRunner::unload()
{
    std::lock_guard lock(m_simMutex);
    if ((m_sim && isBusy(m_sim->state())) || m_pendingStarts.load() > 0)
        return false;
    m_sim.reset();
    ++m_generation;
    publishStatus();
    return true;
}

void MachineRunner::post(const RunnerCommand &command)
{
    if (isStart(command.kind))
        ++m_pendingStarts; // before it is queued: busy() from now on
    {
        std::lock_guard lock(m_commandMutex);
        m_commands.push_back(command);
    }
    m_wake.notify_one();
}

void MachineRunner::requestQuit()
{
    {
        std::lock_guard lock(m_commandMutex);
        m_quit = true;
    }
    m_wake.notify_one();
}

std::size_t MachineRunner::drain(std::vector<RunnerSample> &out, std::size_t max)
{
    const std::size_t n = m_ring.pop(out, max);
    if (n > 0)
        m_wake.notify_one(); // a producer waiting for space may go on
    return n;
}

RunnerStatus MachineRunner::status() const
{
    std::lock_guard lock(m_statusMutex);
    return m_status;
}

bool MachineRunner::busy() const
{
    if (m_pendingStarts.load() > 0)
        return true;
    std::lock_guard lock(m_statusMutex);
    return m_status.loaded && isBusy(m_status.state);
}

bool MachineRunner::activeState() const
{
    if (!m_sim)
        return false;
    const MachineState s = m_sim->state();
    return s == MachineState::Running || s == MachineState::Stepping || s == MachineState::Holding
           || s == MachineState::Stopping;
}

unsigned MachineRunner::applyCommands(std::deque<RunnerCommand> &commands)
{
    unsigned starts = 0;
    for (const RunnerCommand &c : commands) {
        starts += isStart(c.kind) ? 1 : 0;
        const bool wasActive = activeState();
        switch (c.kind) {
        case RunnerCommandKind::SetSpeed:
            m_speed = std::isfinite(c.value) && c.value >= 0.0 ? c.value : 1.0;
            m_reanchor = true;
            break;
        case RunnerCommandKind::Freeze:
            m_frozen = true;
            break;
        case RunnerCommandKind::Thaw:
            m_frozen = false;
            m_reanchor = true;
            break;
        default:
            if (!m_sim)
                break;
            switch (c.kind) {
            case RunnerCommandKind::CycleStart:
                m_sim->start();
                break;
            case RunnerCommandKind::FeedHold:
                m_sim->feedHold();
                break;
            case RunnerCommandKind::Resume:
                m_sim->resume();
                break;
            case RunnerCommandKind::StepBlock:
                m_sim->stepBlock();
                break;
            case RunnerCommandKind::SetSingleBlock:
                m_sim->setSingleBlock(c.value != 0.0);
                break;
            case RunnerCommandKind::Stop:
                m_sim->stop();
                break;
            case RunnerCommandKind::Reset:
                m_sim->reset();
                ++m_generation;
                break;
            case RunnerCommandKind::SetFeedOverride:
                m_sim->setFeedOverride(c.value);
                break;
            default:
                break;
            }
        }
        if (!wasActive && activeState())
            m_reanchor = true;
    }
    commands.clear();
    return starts;
}

void MachineRunner::publishStatus()
{
    RunnerStatus s;
    s.generation = m_generation;
    s.speed = m_speed;
    s.frozen = m_frozen;
    if (m_sim) {
        s.loaded = true;
        s.state = m_sim->state();
        s.time = m_sim->time();
        s.plannedTime = m_sim->plannedTime();
        s.duration = m_sim->trajectory().duration();
        s.feedOverride = m_sim->feedOverride();
        s.singleBlock = m_sim->singleBlock();
        s.aborted = m_sim->aborted();
        s.steps = m_sim->stepCount();
        s.alarm = m_sim->alarm();
        s.metrics = m_sim->metrics();
    }
    std::lock_guard lock(m_statusMutex);
    m_status = std::move(s);
}

void MachineRunner::run()
{
    using Clock = std::chrono::steady_clock;
    Clock::time_point anchorWall = Clock::now();
    std::uint64_t anchorSteps = 0;
    std::deque<RunnerCommand> commands;
    for (;;) {
        {
            std::lock_guard lock(m_commandMutex);
            if (m_quit)
                break;
            commands.swap(m_commands);
        }
        bool active = false;
        bool ringFull = false;
        double period = 1e-3;
        double speed = 1.0;
        {
            std::lock_guard lock(m_simMutex);
            const unsigned starts = applyCommands(commands);
            active = activeState() && !m_frozen;
            speed = m_speed;
            if (m_sim)
                period = m_sim->controlPeriodS();
            if (m_reanchor || !active) {
                anchorWall = Clock::now();
                anchorSteps = 0;
                m_reanchor = false;
            }
            if (active) {
                std::uint64_t due = kMaxChunk;
                if (speed > 0.0) {
                    const double elapsed
                        = std::chrono::duration<double>(Clock::now() - anchorWall).count();
                    const auto target = std::uint64_t(std::floor(elapsed * speed / period));
                    due = target > anchorSteps ? std::min(kMaxChunk, target - anchorSteps) : 0;
                }
                const std::size_t space = m_ring.freeSpace();
                if (due > space) {
                    due = space;
                    ringFull = true;
                }
                RunnerSample s;
                s.generation = m_generation;
                for (std::uint64_t k = 0; k < due && activeState(); ++k) {
                    m_sim->step(&s.sample);
                    m_ring.push(s);
                    ++anchorSteps;
                }
                if (ringFull)
                    m_reanchor = true; // do not sprint to catch up once the consumer drains
                active = activeState();
            }
            publishStatus();
            // Only now, with the started state published, may busy() read the status alone.
            m_pendingStarts -= starts;
        }
        std::unique_lock lock(m_commandMutex);
        if (m_quit)
            break;
        if (!m_commands.empty())
            continue;
        if (active && speed == 0.0 && !ringFull) {
            lock.unlock();
            std::this_thread::yield();
            continue;
        }
        // Sleep until the next step is due (or a command, or space in the ring, arrives).
        const double wait = active && !ringFull
                                ? std::clamp(period / std::max(speed, 1e-9), 1e-4, 2e-3)
                                : (ringFull ? 2e-3 : 0.05);
        m_wake.wait_for(lock, std::chrono::duration<double>(wait),
                        [&] { return m_quit || !m_commands.empty(); });
    }
}

} // namespace hexamill::control
