// Simulation speed: simulated seconds per wall second for the full six-actuator machine at
// 10 kHz plant / 1 kHz control with forward kinematics every control sample.

#include "hexamill/control/simulation.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"

#include <benchmark/benchmark.h>
#include <fstream>
#include <sstream>

using namespace hexamill;

namespace {

std::shared_ptr<const motion::Trajectory> trajectory(const char *name)
{
    std::ifstream f(std::string(HEXAMILL_SOURCE_DIR "/resources/examples/") + name);
    std::stringstream text;
    text << f.rdbuf();
    auto program = std::make_shared<gcode::Program>(
        gcode::parseProgram(text.str(), validate::parseOptionsFor(defaultMachine())));
    return motion::planTrajectory(program, defaultMachine()).trajectory;
}

void BM_Simulate(benchmark::State &state, const char *name)
{
    const auto traj = trajectory(name);
    control::SimulationOptions o;
    o.holdAtProgramStops = false;
    double simulated = 0.0;
    std::uint64_t steps = 0;
    for (auto _ : state) {
        control::MachineSimulation sim(defaultMachine(), traj, o);
        sim.runToEnd();
        simulated += sim.time();
        steps += sim.stepCount();
    }
    state.counters["realTimeFactor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    state.counters["controlStepsPerS"]
        = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Simulate, square, "paper-square-reachable.nc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate, fiveAxis, "five-axis-tilt.nc")->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
