// G-code parser throughput on the generated 1,000,000-line five-axis program (in memory and
// memory-mapped from a file) and on the largest real CAM file of the corpus. Reports MB/s
// (bytes_per_second), lines/s, and the memory per motion block of the resulting Program.
// Rates are per CPU second of the (single) parsing thread, so that other jobs on a shared
// machine do not distort them; the wall time is printed beside it.

#include "hexamill/gcode/parser.h"
#include "program_generator.h"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace hexamill;
using namespace hexamill::gcode;

namespace {

constexpr std::size_t kLines = 1000000;

const std::string &generatedProgram()
{
    static const std::string text = [] {
        bench::GeneratorOptions options;
        options.lines = kLines;
        options.seed = 1;
        return bench::generateProgram(options);
    }();
    return text;
}

/// The memory the program holds per motion command: all vector capacities (commands, arcs,
/// texts, diagnostics) over the number of motions.
double bytesPerMotion(const Program &p)
{
    const double bytes = double(
        p.commands.capacity() * sizeof(Command) + p.arcs.capacity() * sizeof(ArcData)
        + p.texts.capacity() * sizeof(std::string) + p.diagnostics.capacity() * sizeof(Diagnostic));
    return bytes / double(std::max<std::size_t>(1, p.motionCount()));
}

template<typename Parse>
void run(benchmark::State &state, std::size_t bytes, Parse parse)
{
    std::size_t lines = 0, motions = 0, diagnostics = 0;
    double perMotion = 0.0;
    for (auto _ : state) {
        Program p = parse();
        benchmark::DoNotOptimize(p.commands.data());
        state.PauseTiming(); // freeing the program is not part of parsing it
        lines = p.lineCount;
        motions = p.motionCount();
        diagnostics = p.diagnostics.size();
        perMotion = bytesPerMotion(p);
        {
            const Program freed = std::move(p);
        }
        state.ResumeTiming();
    }
    const auto iterations = static_cast<double>(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
    state.counters["MB/s"]
        = benchmark::Counter(iterations * double(bytes) / 1e6, benchmark::Counter::kIsRate);
    state.counters["lines/s"]
        = benchmark::Counter(iterations * double(lines), benchmark::Counter::kIsRate);
    state.counters["lines"] = double(lines);
    state.counters["motions"] = double(motions);
    state.counters["bytes_per_motion_block"] = perMotion;
    if (diagnostics != 0)
        state.SkipWithError("the benchmark program has diagnostics");
}

void BM_ParseProgram(benchmark::State &state)
{
    const std::string &text = generatedProgram();
    const ParseOptions options;
    run(state, text.size(), [&] { return parseProgram(text, options); });
}
BENCHMARK(BM_ParseProgram)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_ParseFile(benchmark::State &state)
{
    const std::string &text = generatedProgram();
    char path[] = "/tmp/hexamill-bench-XXXXXX.nc";
    const int fd = ::mkstemps(path, 3);
    if (fd < 0 || ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
        state.SkipWithError("cannot write the temporary program");
        return;
    }
    ::close(fd);
    const ParseOptions options;
    run(state, text.size(), [&] { return parseFile(path, options); });
    std::remove(path);
}
BENCHMARK(BM_ParseFile)->Unit(benchmark::kMillisecond)->MinTime(3.0);

/// How parsing grows with the program: 10^4 ... 10^6 lines (10^7 with HEXAMILL_BENCH_HUGE=1).
void BM_ParseScaling(benchmark::State &state)
{
    const auto lines = std::size_t(state.range(0));
    if (lines > kLines && !std::getenv("HEXAMILL_BENCH_HUGE")) {
        state.SkipWithError("set HEXAMILL_BENCH_HUGE=1 for 10^7 lines");
        return;
    }
    bench::GeneratorOptions options;
    options.lines = lines;
    options.seed = 1;
    const std::string text = bench::generateProgram(options);
    const ParseOptions parseOptions;
    run(state, text.size(), [&] { return parseProgram(text, parseOptions); });
}
BENCHMARK(BM_ParseScaling)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Arg(10000000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

void BM_ParseRealCamFile(benchmark::State &state)
{
    // tiger.nc from CAMotics: 1.3 MB, 67,000 lines of 3-axis G1 moves.
    const std::string path = HEXAMILL_SOURCE_DIR "/tests/data/corpus/camotics/tiger_tiger.nc";
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    if (text.empty()) {
        state.SkipWithError("tiger_tiger.nc not found");
        return;
    }
    const ParseOptions options;
    run(state, text.size(), [&] { return parseProgram(text, options); });
}
BENCHMARK(BM_ParseRealCamFile)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
