#pragma once

#include "hexamill/control/sample_ring.h"
#include "hexamill/control/simulation.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace hexamill::control {

/// What an operator (or a test) asks of a running simulation. Commands are queued and applied
/// by the worker between two control steps, so they never block the caller.
enum class RunnerCommandKind : std::uint8_t {
    CycleStart,      ///< start from idle, resume from held
    FeedHold,        ///< decelerate along the path and hold
    Resume,          ///< carry on after a hold (feed hold, M0, end of a single block)
    StepBlock,       ///< one block, then hold
    SetSingleBlock,  ///< value: 0 off, 1 on
    Stop,            ///< decelerate on the path and end the program
    Reset,           ///< back to the start at home, alarm and metrics cleared
    SetFeedOverride, ///< value: 0 ... 2
    SetSpeed,        ///< value: simulated seconds per wall second; 0 = as fast as possible
    Freeze,          ///< stop stepping (simulated time stands still); bit-identical on thaw
    Thaw,            ///< step again after Freeze
};

struct RunnerCommand
{
    RunnerCommandKind kind = RunnerCommandKind::CycleStart;
    double value = 0.0;
};

/// A sample tagged with the run it belongs to (reset and load start a new generation).
struct RunnerSample
{
    std::uint64_t generation = 0;
    ControlSample sample;
};

/// A snapshot of the worker's state for the UI.
struct RunnerStatus
{
    bool loaded = false;
    std::uint64_t generation = 0;
    MachineState state = MachineState::Idle;
    double time = 0.0, plannedTime = 0.0, duration = 0.0;
    double feedOverride = 1.0, speed = 1.0;
    bool singleBlock = false, frozen = false, aborted = false;
    std::uint64_t steps = 0;
    Alarm alarm;
    Metrics metrics;
};

/// Runs a MachineSimulation on a worker thread, paced against the wall clock at a chosen speed,
/// taking commands through a queue and handing samples out through a lock-free ring. Qt-free, so
/// its concurrency is tested under ThreadSanitizer; the GUI's QThread calls run().
class MachineRunner
{
public:
    explicit MachineRunner(std::size_t ringCapacity = 1u << 16);
    ~MachineRunner();
    MachineRunner(const MachineRunner &) = delete;
    MachineRunner &operator=(const MachineRunner &) = delete;

    /// Replaces the simulation (new generation). Refused (returns false) while a program is
    /// being run, or a Cycle Start, Resume or Step posted for it is not yet applied: a machine
    /// file cannot change mid-run, and a start must not start a different trajectory.
    bool load(const MachineModel &machine, std::shared_ptr<const motion::Trajectory> trajectory,
              const SimulationOptions &options);
    /// Drops the simulation (refused mid-run like load()).
    bool unload();

    /// Thread-safe, never blocks on the worker.
    void post(const RunnerCommand &command);
    void post(RunnerCommandKind kind, double value = 0.0) { post(RunnerCommand{kind, value}); }

    /// The worker loop; returns after requestQuit(). Call it from exactly one thread.
    void run();
    void requestQuit();

    /// Consumer side of the sample ring (one thread).
    std::size_t drain(std::vector<RunnerSample> &out, std::size_t max = ~std::size_t(0));

    RunnerStatus status() const;
    /// True while a program is between Cycle Start and its end (running, held, stepping...),
    /// from the moment the Cycle Start (Resume, Step) is posted, not only once the worker has
    /// applied it: a caller that posts a start and then asks must never see "not busy".
    bool busy() const;

private:
    /// Returns how many of them were starts (Cycle Start, Resume, Step).
    unsigned applyCommands(std::deque<RunnerCommand> &commands); // with m_simMutex held
    void publishStatus();                                        // with m_simMutex held
    bool activeState() const;                                    // with m_simMutex held

    // Three locks, never held together except sim -> status: commands (taken briefly by
    // post()), the simulation (held by the worker while it steps a chunk; load() waits for
    // it) and the status snapshot (taken briefly by status()).
    mutable std::mutex m_commandMutex;
    std::condition_variable m_wake;
    std::deque<RunnerCommand> m_commands;
    bool m_quit = false;
    /// Starts posted and not yet applied and published (see busy()).
    std::atomic<unsigned> m_pendingStarts{0};

    mutable std::mutex m_simMutex;
    std::unique_ptr<MachineSimulation> m_sim;
    std::uint64_t m_generation = 0;
    double m_speed = 1.0;
    bool m_frozen = false;
    bool m_reanchor = true;

    mutable std::mutex m_statusMutex;
    RunnerStatus m_status;

    SampleRing<RunnerSample> m_ring;
};

} // namespace hexamill::control
