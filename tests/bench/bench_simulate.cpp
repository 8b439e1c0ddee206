// Simulation speed: simulated seconds per wall second for the full six-actuator machine at
// 10 kHz plant / 1 kHz control with forward kinematics every control sample, with the ideal
// drive and with the realistic profile (sensor noise and ADC, friction, backlash, current
// limit, gravity and cutting load).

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

void simulate(benchmark::State &state, const char *name, const MachineModel &machine)
{
    const auto traj = trajectory(name);
    control::SimulationOptions o;
    o.holdAtProgramStops = false;
    double simulated = 0.0;
    std::uint64_t steps = 0;
    for (auto _ : state) {
        control::MachineSimulation sim(machine, traj, o);
        sim.runToEnd();
        simulated += sim.time();
        steps += sim.stepCount();
    }
    state.counters["realTimeFactor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    state.counters["controlStepsPerS"]
        = benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}

void BM_Simulate(benchmark::State &state, const char *name)
{
    simulate(state, name, defaultMachine());
}

void BM_SimulateRealistic(benchmark::State &state, const char *name)
{
    MachineModel machine = defaultMachine();
    applyFidelityProfile(machine, FidelityProfile::Realistic);
    simulate(state, name, machine);
}

BENCHMARK_CAPTURE(BM_Simulate, square, "paper-square-reachable.nc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Simulate, fiveAxis, "five-axis-tilt.nc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateRealistic, square, "paper-square-reachable.nc")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulateRealistic, fiveAxis, "five-axis-tilt.nc")
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
