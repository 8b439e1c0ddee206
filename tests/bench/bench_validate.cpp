// Validation of large programs: parse + plan + every check, exact per segment, on the
// generated five-axis program of 10^4 ... 10^6 lines (10^7 with HEXAMILL_BENCH_HUGE=1), with
// peak memory; the workspace grid of 10^6 points; and a profile of 10^5 G1 moves with cutter
// radius compensation against the same moves without it (issue 15: at most twice the cost).

#include "hexamill/gcode/parser.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "program_generator.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sys/resource.h>

using namespace hexamill;

namespace {

const std::string &program(std::size_t lines)
{
    static std::map<std::size_t, std::string> cache;
    auto it = cache.find(lines);
    if (it == cache.end()) {
        bench::GeneratorOptions o;
        o.lines = lines;
        it = cache.emplace(lines, bench::generateProgram(o)).first;
    }
    return it->second;
}

double peakRssMb()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / 1024.0;
}

void BM_Validate(benchmark::State &state)
{
    const std::size_t lines = std::size_t(state.range(0));
    const std::string &text = program(lines);
    const MachineModel &m = defaultMachine();
    std::size_t errors = 0, pieces = 0;
    for (auto _ : state) {
        gcode::ParseOptions po = validate::parseOptionsFor(m);
        auto prog = std::make_shared<gcode::Program>(gcode::parseProgram(text, po));
        validate::ValidateOptions vo;
        vo.threads = 0; // both cores
        const auto [trajectory, r] = validate::validateProgram(prog, m, vo);
        errors = r.summary.errors;
        pieces = trajectory ? trajectory->pieces().size() : 0;
        benchmark::DoNotOptimize(r.summary.cycleTimeS);
    }
    state.counters["lines"] = double(lines);
    state.counters["errors"] = double(errors);
    state.counters["pieces"] = double(pieces);
    state.counters["linesPerS"]
        = benchmark::Counter(double(lines), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["peakRssMB"] = peakRssMb();
}
BENCHMARK(BM_Validate)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

/// A profile of `moves` G1 moves: a descending helix of 100-gons around the origin whose
/// vertices step in and out by 1.2 mm, so that compensated corners alternate between inside
/// (cut back) and outside (an arc each); with `compensated`, G41.1 with a 3 mm tool.
std::string profileProgram(std::size_t moves, bool compensated)
{
    std::string text = "G21 G17 G90 G94 G54\nF1000\nG0 X70 Y0 Z430\n";
    if (compensated)
        text += "G41.1 D3\n";
    char line[96];
    for (std::size_t i = 0; i < moves; ++i) {
        const double angle = 2.0 * 3.14159265358979323846 * double(i % 100) / 100.0;
        const double radius = i % 2 ? 50.6 : 49.4;
        const double z = 430.0 - 100.0 * double(i) / double(moves);
        std::snprintf(line, sizeof line, "G1 X%.4f Y%.4f Z%.4f\n", radius * std::cos(angle),
                      radius * std::sin(angle), z);
        text += line;
    }
    if (compensated)
        text += "G40\n";
    text += "G1 X70 Y0\nM2\n";
    return text;
}

/// Validates the profile of range(0) moves, compensated when range(1) is 1.
void BM_ValidateProfile(benchmark::State &state)
{
    const std::size_t moves = std::size_t(state.range(0));
    const std::string text = profileProgram(moves, state.range(1) != 0);
    const MachineModel &m = defaultMachine();
    std::size_t errors = 0, motions = 0;
    for (auto _ : state) {
        gcode::ParseOptions po = validate::parseOptionsFor(m);
        auto prog = std::make_shared<gcode::Program>(gcode::parseProgram(text, po));
        motions = prog->motionCount();
        validate::ValidateOptions vo;
        vo.threads = 0;
        const auto [trajectory, r] = validate::validateProgram(prog, m, vo);
        errors = r.summary.errors;
        benchmark::DoNotOptimize(r.summary.cycleTimeS);
    }
    state.counters["moves"] = double(moves);
    state.counters["motions"] = double(motions);
    state.counters["errors"] = double(errors);
    state.counters["usPerMove"]
        = benchmark::Counter(double(moves) * 1e-6, benchmark::Counter::kIsIterationInvariantRate
                                                       | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ValidateProfile)
    ->Args({100000, 0})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_ValidateHuge(benchmark::State &state)
{
    if (!std::getenv("HEXAMILL_BENCH_HUGE")) {
        state.SkipWithError("set HEXAMILL_BENCH_HUGE=1 for 10^7 lines");
        return;
    }
    BM_Validate(state);
}
BENCHMARK(BM_ValidateHuge)
    ->Arg(10000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_Workspace(benchmark::State &state)
{
    const MachineModel &m = defaultMachine();
    validate::WorkspaceOptions o;
    // A 100 x 100 x 100 grid over the reachable region.
    o.box = std::make_pair(Eigen::Vector3d(-250, -250, 150), Eigen::Vector3d(245, 245, 645));
    o.stepMm = 5.0;
    std::uint64_t points = 0, reachable = 0;
    for (auto _ : state) {
        const validate::Workspace ws = validate::computeWorkspace(m, o);
        points = std::uint64_t(ws.nx) * ws.ny * ws.nz;
        reachable = ws.reachableCount;
        benchmark::DoNotOptimize(ws.volumeMm3);
    }
    state.counters["points"] = double(points);
    state.counters["reachable"] = double(reachable);
    state.counters["pointsPerS"]
        = benchmark::Counter(double(points), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Workspace)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

} // namespace

BENCHMARK_MAIN();
