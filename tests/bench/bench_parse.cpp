// G-code parser throughput on the generated 1,000,000-line five-axis program (in memory and
// memory-mapped from a file) and on the largest real CAM file of the corpus. Reports MB/s
// (bytes_per_second), lines/s, and the memory per motion block of the resulting Program; and
// the RS274/NGC language path: a 10^6-move while loop, and parameters in expressions.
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
    std::string first;
    double perMotion = 0.0;
    for (auto _ : state) {
        Program p = parse();
        benchmark::DoNotOptimize(p.commands.data());
        state.PauseTiming(); // freeing the program is not part of parsing it
        lines = p.lineCount;
        motions = p.motionCount();
        diagnostics = p.diagnostics.size();
        if (diagnostics)
            first = p.diagnostics.front().message;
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
        state.SkipWithError(("the benchmark program has diagnostics: " + first).c_str());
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

void BM_LanguageWhileLoop(benchmark::State &state)
{
    // The language path's interpreter speed: 10^6 G1 moves made by one while loop (4 lines
    // executed per move: while, G1, assignment, endwhile), in the same run as the plain parse.
    const auto moves = static_cast<std::size_t>(state.range(0));
    const std::string text = "G21 G90 G94 F1000\n#1 = 0\no100 while [#1 LT " + std::to_string(moves)
                             + "]\n  G1 X[#1 MOD 100] Y[FIX[#1 / 100] MOD 100]\n"
                               "  #1 = [#1 + 1]\no100 endwhile\nM2\n";
    ParseOptions options;
    std::size_t motions = 0;
    for (auto _ : state) {
        Program p = parseProgram(text, options);
        motions = p.motionCount();
        if (p.hasErrors()) {
            state.SkipWithError("the loop program has errors");
            return;
        }
        benchmark::DoNotOptimize(p.commands.data());
        state.PauseTiming();
        {
            const Program freed = std::move(p);
        }
        state.ResumeTiming();
    }
    state.counters["motions"] = double(motions);
    state.counters["blocks/s"] = benchmark::Counter(
        double(state.iterations()) * 4.0 * double(moves), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LanguageWhileLoop)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_LanguageExpressions(benchmark::State &state)
{
    // Straight-line parameters and expressions (what CAM post-processors with variables
    // write): the generated program with every X written as an expression of a parameter.
    bench::GeneratorOptions po;
    po.lines = 200000;
    po.seed = 1;
    const std::string plain = bench::generateProgram(po);
    // After the opening '%' line, if any.
    std::string text;
    text.reserve(plain.size() * 2);
    std::size_t from = 0;
    if (!plain.empty() && plain[0] == '%') {
        from = plain.find('\n') + 1;
        text = plain.substr(0, from);
    }
    text += "#<_off> = 0.5\n";
    while (from < plain.size()) {
        std::size_t end = plain.find('\n', from);
        if (end == std::string::npos)
            end = plain.size();
        std::string_view line(plain.data() + from, end - from);
        const std::size_t x = line.find('X');
        if (x != std::string_view::npos) {
            std::size_t e = x + 1;
            while (e < line.size() && line[e] != ' ')
                ++e;
            text.append(line.substr(0, x + 1));
            text += "[";
            text.append(line.substr(x + 1, e - x - 1));
            text += " + #<_off> - 0.5]";
            text.append(line.substr(e));
        } else {
            text.append(line);
        }
        text += '\n';
        from = end + 1;
    }
    const ParseOptions options;
    run(state, text.size(), [&] { return parseProgram(text, options); });
}
BENCHMARK(BM_LanguageExpressions)->Unit(benchmark::kMillisecond)->MinTime(2.0);

} // namespace

BENCHMARK_MAIN();
