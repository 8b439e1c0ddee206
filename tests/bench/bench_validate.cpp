// Validation of large programs: parse + plan + every check, exact per segment, on the
// generated five-axis program of 10^4 ... 10^6 lines (10^7 with HEXAMILL_BENCH_HUGE=1), with
// peak memory; canned cycles (10^5 G81 holes with L repeats) against the same path written out
// and against plain G1 moves, per motion; a profile of 10^5 G1 moves with cutter radius
// compensation against the same moves without it (issue 15: at most twice the cost); and the
// workspace grid of 10^6 points.

#include "hexamill/gcode/parser.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "program_generator.h"

#include <algorithm>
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

/// The same through validateReport(): planned and checked in windows, nothing kept per piece
/// (what `hexamill validate` runs).
void BM_ValidateStream(benchmark::State &state)
{
    const std::size_t lines = std::size_t(state.range(0));
    const std::string &text = program(lines);
    const MachineModel &m = defaultMachine();
    std::size_t errors = 0;
    validate::StreamReportStats stats;
    for (auto _ : state) {
        gcode::ParseOptions po = validate::parseOptionsFor(m);
        auto prog = std::make_shared<gcode::Program>(gcode::parseProgram(text, po));
        validate::ValidateOptions vo;
        vo.threads = 0; // both cores
        const validate::Report r = validate::validateReport(prog, m, vo, &stats);
        errors = r.summary.errors;
        benchmark::DoNotOptimize(r.summary.cycleTimeS);
    }
    state.counters["lines"] = double(lines);
    state.counters["errors"] = double(errors);
    state.counters["windows"] = double(stats.plan.windows);
    state.counters["largestWindow"] = double(stats.plan.largestWindow);
    state.counters["fellBack"] = stats.fellBack ? 1.0 : 0.0;
    state.counters["linesPerS"]
        = benchmark::Counter(double(lines), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["peakRssMB"] = peakRssMb();
}
BENCHMARK(BM_ValidateStream)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_ValidateStreamHuge(benchmark::State &state)
{
    if (!std::getenv("HEXAMILL_BENCH_HUGE")) {
        state.SkipWithError("set HEXAMILL_BENCH_HUGE=1 for 10^7 lines");
        return;
    }
    BM_ValidateStream(state);
}
BENCHMARK(BM_ValidateStreamHuge)
    ->Arg(10000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

/// Rows of G81 holes 0.1 mm apart, 1000 per line (G91 L1000), 100 rows: 10^5 holes; or
/// (`explicitPath`) the same path written out as the G0/G1 lines the cycle expands to.
std::string drillProgram(std::size_t holes, bool explicitPath)
{
    std::string text = "G21 G90 G17 G94 G99 F600\nG0 X-50 Y-50 Z400\n";
    const std::size_t perRow = 1000;
    char line[128];
    for (std::size_t row = 0; row * perRow < holes; ++row) {
        const std::size_t n = std::min(perRow, holes - row * perRow);
        const double y = -50.0 + 0.5 * double(row % 200);
        std::snprintf(line, sizeof line, "G90 G0 X-50 Y%.1f Z400\n", y);
        text += line;
        if (!explicitPath) {
            std::snprintf(line, sizeof line, "G91 G81 X0.1 Y0 Z-2 R-5 L%zu\n", n);
            text += line;
            continue;
        }
        text += "G90\n";
        for (std::size_t i = 0; i < n; ++i) {
            const double x = -50.0 + 0.1 * double(i + 1);
            std::snprintf(line, sizeof line, "G0 X%.1f Y%.1f Z%d\n", x, y, i == 0 ? 400 : 395);
            text += line;
            if (i == 0)
                text += "G0 Z395\n";
            text += "G1 Z393\nG0 Z395\n";
        }
    }
    text += "G80\nM2\n";
    return text;
}

/// Plain G1 moves, a zigzag of 0.5 ... 2 mm steps in the same region as the holes.
std::string plainG1Program(std::size_t moves)
{
    std::string text = "G21 G90 G17 G94 F600\nG0 X-50 Y-50 Z400\n";
    char line[96];
    for (std::size_t i = 0; i < moves; ++i) {
        const double x = -50.0 + 0.1 * double(i % 1000);
        const double y = -50.0 + 0.5 * double((i / 1000) % 200);
        const double z = 393.0 + 2.0 * double(i % 2);
        std::snprintf(line, sizeof line, "G1 X%.1f Y%.1f Z%.1f\n", x, y, z);
        text += line;
    }
    text += "M2\n";
    return text;
}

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

/// Validates `text` as BM_Validate does; counters per motion (and per hole when `holes`).
void validateText(benchmark::State &state, const std::string &text, double holes)
{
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
    state.counters["motions"] = double(motions);
    state.counters["errors"] = double(errors);
    state.counters["motionsPerS"]
        = benchmark::Counter(double(motions), benchmark::Counter::kIsIterationInvariantRate);
    if (holes > 0)
        state.counters["holes"] = holes;
}

void BM_ValidateDrillCycles(benchmark::State &state)
{
    const auto holes = std::size_t(state.range(0));
    validateText(state, drillProgram(holes, false), double(holes));
}
BENCHMARK(BM_ValidateDrillCycles)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_ValidateDrillExplicit(benchmark::State &state)
{
    const auto holes = std::size_t(state.range(0));
    validateText(state, drillProgram(holes, true), double(holes));
}
BENCHMARK(BM_ValidateDrillExplicit)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_ValidatePlainG1(benchmark::State &state)
{
    validateText(state, plainG1Program(std::size_t(state.range(0))), 0.0);
}
BENCHMARK(BM_ValidatePlainG1)
    ->Arg(300000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

/// Validates the profile of range(0) moves, compensated when range(1) is 1.
void BM_ValidateProfile(benchmark::State &state)
{
    const std::size_t moves = std::size_t(state.range(0));
    validateText(state, profileProgram(moves, state.range(1) != 0), 0.0);
    state.counters["moves"] = double(moves);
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
