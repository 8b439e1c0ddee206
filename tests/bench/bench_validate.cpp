// Validation of large programs: parse + plan + every check, exact per segment, on the
// generated five-axis program of 10^4 ... 10^6 lines (10^7 with HEXAMILL_BENCH_HUGE=1), with
// peak memory; and the workspace grid of 10^6 points.

#include "hexamill/gcode/parser.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "program_generator.h"

#include <benchmark/benchmark.h>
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
