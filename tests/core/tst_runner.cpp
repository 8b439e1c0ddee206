// The simulation worker: commands from another thread, samples through the lock-free ring,
// pacing, and thousands of random command sequences without deadlock; the streamed run equals
// the batch run bit for bit when only the pacing is interrupted. Runs under ThreadSanitizer
// (label "threads"): only std::thread here, no Qt threads.

#include "hexamill/control/runner.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "testutil.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <random>
#include <thread>

using namespace hexamill;
using namespace hexamill::control;

namespace {

std::shared_ptr<const motion::Trajectory> planText(const std::string &text)
{
    auto prog = std::make_shared<gcode::Program>(
        gcode::parseProgram(text, validate::parseOptionsFor(defaultMachine())));
    return motion::planTrajectory(prog, defaultMachine()).trajectory;
}

std::shared_ptr<const motion::Trajectory> shortProgram()
{
    static const auto traj
        = planText("G21 G90 G64 P0.02\nG0 X0 Y0 Z450\nG1 X20 F900\nG1 Y20\nG1 X0 Y0\nM0\nG1 "
                   "Z440\nM2\n");
    return traj;
}

bool same(const ControlSample &a, const ControlSample &b)
{
    return a.time == b.time && a.plannedTime == b.plannedTime
           && std::memcmp(a.lengthActual.data(), b.lengthActual.data(), 6 * sizeof(double)) == 0
           && std::memcmp(a.voltage.data(), b.voltage.data(), 6 * sizeof(double)) == 0
           && a.tipErrorMm == b.tipErrorMm && a.state == b.state;
}

/// Runs the worker on its own thread for the lifetime of the object.
struct Worker
{
    MachineRunner runner{1u << 12};
    std::thread thread;
    Worker()
        : thread([this] { runner.run(); })
    {}
    ~Worker()
    {
        runner.requestQuit();
        thread.join();
    }
};

template<class Pred>
bool waitFor(Pred pred, double seconds)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        if (pred())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return pred();
}

} // namespace

class TestRunner : public QObject
{
    Q_OBJECT

private slots:
    void ringIsFifoAcrossThreads();
    void streamedRunEqualsBatchRun();
    void freezeAndSpeedChangesDoNotChangeTheRun();
    void pacedAtRealTime();
    void loadRefusedMidRun();
    void postedStartIsBusyBeforeTheWorkerSeesIt();
    void quitWhileRunning();
    void randomCommandStress();
};

void TestRunner::ringIsFifoAcrossThreads()
{
    SampleRing<std::uint64_t> ring(1000);
    QCOMPARE(ring.capacity(), std::size_t(1024));
    const std::uint64_t n = 2'000'000;
    std::thread producer([&] {
        for (std::uint64_t i = 0; i < n;)
            if (ring.push(i))
                ++i;
    });
    std::vector<std::uint64_t> got;
    got.reserve(n);
    while (got.size() < n)
        ring.pop(got, 333);
    producer.join();
    for (std::uint64_t i = 0; i < n; ++i)
        QCOMPARE(got[i], i);
}

void TestRunner::streamedRunEqualsBatchRun()
{
    const auto traj = shortProgram();
    SimulationOptions o;
    o.holdAtProgramStops = false;
    MachineSimulation batch(defaultMachine(), traj, o);
    batch.start();
    std::vector<ControlSample> ref;
    ControlSample s;
    while (batch.state() != MachineState::Finished) {
        batch.step(&s);
        ref.push_back(s);
    }

    Worker w;
    QVERIFY(w.runner.load(defaultMachine(), traj, o));
    w.runner.post(RunnerCommandKind::SetSpeed, 0.0); // as fast as possible
    w.runner.post(RunnerCommandKind::CycleStart);
    std::vector<RunnerSample> got;
    QVERIFY(waitFor(
        [&] {
            w.runner.drain(got);
            return w.runner.status().state == MachineState::Finished && got.size() >= ref.size();
        },
        60.0));
    w.runner.drain(got);
    QCOMPARE(got.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i)
        QVERIFY2(same(got[i].sample, ref[i]), qPrintable(QString::number(i)));
}

void TestRunner::freezeAndSpeedChangesDoNotChangeTheRun()
{
    const auto traj = shortProgram();
    SimulationOptions o;
    o.holdAtProgramStops = false;
    MachineSimulation batch(defaultMachine(), traj, o);
    batch.start();
    std::vector<ControlSample> ref;
    ControlSample s;
    while (batch.state() != MachineState::Finished) {
        batch.step(&s);
        ref.push_back(s);
    }
    Worker w;
    QVERIFY(w.runner.load(defaultMachine(), traj, o));
    w.runner.post(RunnerCommandKind::SetSpeed, 0.0);
    w.runner.post(RunnerCommandKind::CycleStart);
    std::mt19937_64 rng(3);
    std::vector<RunnerSample> got;
    int guard = 0;
    while (w.runner.status().state != MachineState::Finished && guard++ < 20000) {
        switch (rng() % 4) {
        case 0:
            w.runner.post(RunnerCommandKind::Freeze);
            break;
        case 1:
            w.runner.post(RunnerCommandKind::Thaw);
            break;
        case 2:
            w.runner.post(RunnerCommandKind::SetSpeed, double(rng() % 3) * 50.0);
            break;
        default:
            break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(rng() % 500));
        w.runner.drain(got);
    }
    w.runner.post(RunnerCommandKind::Thaw);
    w.runner.post(RunnerCommandKind::SetSpeed, 0.0);
    QVERIFY(waitFor(
        [&] {
            w.runner.drain(got);
            return w.runner.status().state == MachineState::Finished && got.size() >= ref.size();
        },
        60.0));
    QCOMPARE(got.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i)
        QVERIFY(same(got[i].sample, ref[i]));
}

void TestRunner::pacedAtRealTime()
{
    Worker w;
    QVERIFY(w.runner.load(defaultMachine(), shortProgram(), {}));
    w.runner.post(RunnerCommandKind::SetSpeed, 1.0);
    w.runner.post(RunnerCommandKind::CycleStart);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const RunnerStatus st = w.runner.status();
    // Paced, not as fast as possible (which would be hundreds of simulated seconds by now).
    QVERIFY2(st.time > 0.0 && st.time < 2.0, qPrintable(QString::number(st.time)));
    QVERIFY(w.runner.busy());
}

void TestRunner::loadRefusedMidRun()
{
    Worker w;
    QVERIFY(w.runner.load(defaultMachine(), shortProgram(), {}));
    w.runner.post(RunnerCommandKind::CycleStart);
    QVERIFY(waitFor([&] { return w.runner.busy(); }, 5.0));
    QVERIFY(!w.runner.load(defaultMachine(), shortProgram(), {}));
    QVERIFY(!w.runner.unload());
    w.runner.post(RunnerCommandKind::Stop);
    QVERIFY(waitFor([&] { return !w.runner.busy(); }, 10.0));
    QVERIFY(w.runner.load(defaultMachine(), shortProgram(), {}));
}

void TestRunner::postedStartIsBusyBeforeTheWorkerSeesIt()
{
    // No worker yet: the Cycle Start waits in the queue. A caller that posted it must see the
    // machine busy and must not load another trajectory under it (the GUI once reloaded the
    // program over a jog whose start was still queued, and the jog never ended).
    MachineRunner runner{1u << 12};
    QVERIFY(runner.load(defaultMachine(), shortProgram(), {}));
    QVERIFY(!runner.busy());
    runner.post(RunnerCommandKind::CycleStart);
    QVERIFY(runner.busy());
    QVERIFY(!runner.load(defaultMachine(), shortProgram(), {}));
    QVERIFY(!runner.unload());
    // The worker applies it: busy while it runs, and free again once stopped.
    std::thread worker([&] { runner.run(); });
    QVERIFY(waitFor([&] { return runner.status().state != MachineState::Idle; }, 5.0));
    runner.post(RunnerCommandKind::Stop);
    QVERIFY(waitFor([&] { return !runner.busy(); }, 10.0));
    QVERIFY(runner.load(defaultMachine(), shortProgram(), {}));
    runner.requestQuit();
    worker.join();
}

void TestRunner::quitWhileRunning()
{
    for (int i = 0; i < 20; ++i) {
        Worker w;
        QVERIFY(w.runner.load(defaultMachine(), shortProgram(), {}));
        w.runner.post(RunnerCommandKind::SetSpeed, i % 2 ? 0.0 : 10.0);
        w.runner.post(RunnerCommandKind::CycleStart);
        std::this_thread::sleep_for(std::chrono::milliseconds(i % 5));
        // ~Worker: requestQuit + join must return (nobody drains the ring).
    }
}

void TestRunner::randomCommandStress()
{
    const auto traj = shortProgram();
    std::mt19937_64 rng(2026);
    const RunnerCommandKind kinds[] = {RunnerCommandKind::CycleStart,
                                       RunnerCommandKind::FeedHold,
                                       RunnerCommandKind::Resume,
                                       RunnerCommandKind::StepBlock,
                                       RunnerCommandKind::SetSingleBlock,
                                       RunnerCommandKind::Stop,
                                       RunnerCommandKind::Reset,
                                       RunnerCommandKind::SetFeedOverride,
                                       RunnerCommandKind::SetSpeed,
                                       RunnerCommandKind::Freeze,
                                       RunnerCommandKind::Thaw};
    // The uninterrupted run that every abused worker must reproduce once reset.
    SimulationOptions plain;
    plain.holdAtProgramStops = false;
    std::vector<ControlSample> ref;
    {
        MachineSimulation batch(defaultMachine(), traj, plain);
        batch.start();
        ControlSample s;
        while (batch.state() != MachineState::Finished) {
            batch.step(&s);
            ref.push_back(s);
        }
    }
    std::size_t commands = 0, rerun = 0;
    for (int sequence = 0; sequence < 300; ++sequence) {
        Worker w;
        QVERIFY(w.runner.load(defaultMachine(), traj, {}));
        w.runner.post(RunnerCommandKind::SetSpeed, 0.0);
        std::vector<RunnerSample> got;
        const int n = 5 + int(rng() % 40);
        for (int k = 0; k < n; ++k) {
            const RunnerCommandKind kind = kinds[rng() % std::size(kinds)];
            const double value = kind == RunnerCommandKind::SetFeedOverride
                                     ? double(rng() % 201) / 100.0
                                 : kind == RunnerCommandKind::SetSpeed ? double(rng() % 3) * 100.0
                                                                       : double(rng() % 2);
            w.runner.post(kind, value);
            ++commands;
            if (rng() % 4 == 0)
                (void) w.runner.load(defaultMachine(), traj,
                                     {}); // "machine change": refused when busy
            if (rng() % 3 == 0)
                std::this_thread::sleep_for(std::chrono::microseconds(rng() % 300));
            w.runner.drain(got, rng() % 1000);
            (void) w.runner.status();
        }
        // End it: thaw, stop, reset -> idle, whatever happened before. The status may still be
        // that of before the queued commands; a feed override no random command uses marks the
        // point where the worker has handled everything posted before it.
        const auto settled = [&](double mark, auto pred) {
            return waitFor(
                [&] {
                    w.runner.drain(got);
                    const RunnerStatus st = w.runner.status();
                    return st.feedOverride == mark && pred(st.state);
                },
                30.0);
        };
        w.runner.post(RunnerCommandKind::Thaw);
        w.runner.post(RunnerCommandKind::Stop);
        w.runner.post(RunnerCommandKind::SetFeedOverride, 0.375);
        QVERIFY(settled(0.375, [](MachineState s) {
            return s == MachineState::Finished || s == MachineState::Idle
                   || s == MachineState::Alarm;
        }));
        w.runner.post(RunnerCommandKind::Reset);
        w.runner.post(RunnerCommandKind::SetFeedOverride, 0.625);
        QVERIFY(settled(0.625, [](MachineState s) { return s == MachineState::Idle; }));
        QVERIFY(!w.runner.busy());
        // Samples of one generation come in time order.
        for (std::size_t i = 1; i < got.size(); ++i)
            if (got[i].generation == got[i - 1].generation)
                QVERIFY(got[i].sample.time > got[i - 1].sample.time);
        if (sequence % 10 != 0)
            continue; // (the worker is closed mid-state by ~Worker for the others)
        // After all that, a fresh uninterrupted run gives the reference run bit for bit: no
        // state (override, single block, freeze, speed, hold) survives the reset.
        w.runner.drain(got);
        QVERIFY(w.runner.load(defaultMachine(), traj, plain));
        w.runner.post(RunnerCommandKind::SetFeedOverride, 1.0);
        w.runner.post(RunnerCommandKind::SetSingleBlock, 0.0);
        w.runner.post(RunnerCommandKind::SetSpeed, 0.0);
        w.runner.post(RunnerCommandKind::CycleStart);
        std::vector<RunnerSample> run;
        QVERIFY(waitFor(
            [&] {
                w.runner.drain(run);
                return w.runner.status().state == MachineState::Finished && !run.empty()
                       && std::count_if(run.begin(), run.end(), [&](const RunnerSample &r) {
                              return r.generation == run.back().generation;
                          }) >= std::ptrdiff_t(ref.size());
            },
            60.0));
        w.runner.drain(run);
        const std::uint64_t generation = run.back().generation;
        std::vector<ControlSample> last;
        for (const RunnerSample &r : run)
            if (r.generation == generation)
                last.push_back(r.sample);
        QCOMPARE(last.size(), ref.size());
        for (std::size_t i = 0; i < ref.size(); ++i)
            QVERIFY2(same(last[i], ref[i]), qPrintable(QString::number(i)));
        ++rerun;
    }
    QVERIFY(commands > 3000);
    QCOMPARE(rerun, std::size_t(30));
}

QTEST_GUILESS_MAIN(TestRunner)
#include "tst_runner.moc"
