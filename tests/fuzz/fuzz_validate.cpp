// libFuzzer target: the whole validation path (parse, plan, check) of small programs on the
// default machine, one thread. Inputs above 4 KB are skipped so that every run stays fast. It
// checks that the report agrees with its diagnostics and that every number in it is defined.

#include "fuzz_check.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_io.h"
#include "hexamill/validate/validator.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

using namespace hexamill;

namespace {

constexpr std::size_t kMaxInput = 4096;

} // namespace

// The normal build compiles this file into a replay test (tests/core/hostile.cmake) under another
// name, so that all three targets fit in one executable.
#ifndef HEXAMILL_FUZZ_ENTRY
#define HEXAMILL_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size);

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size)
{
    if (size > kMaxInput)
        return -1; // not added to the corpus
    static const MachineModel &machine = defaultMachine();
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    gcode::ParseOptions parse = validate::parseOptionsFor(machine);
    parse.maxBlocks = 20000; // a runaway loop is an error after 2·10^4 blocks, not 10^8: planning
                             // 10^6 moves under the sanitizers takes longer than the 10 s timeout
    parse.fileName = "fuzz.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, parse));
    validate::ValidateOptions options;
    options.threads = 1;
    const auto [trajectory, report] = validate::validateProgram(program, machine, options);

    FUZZ_CHECK(!report.cancelled);
    fuzz::checkDiagnostics(report.diagnostics, program->lineCount);
    const validate::Summary &s = report.summary;
    const DiagnosticCounts counts = countDiagnostics(report.diagnostics);
    // Listing is capped per code, counting is not: a listed error always counts.
    FUZZ_CHECK(s.errors >= counts.errors);
    FUZZ_CHECK(s.valid == (s.errors == 0));
    if (program->hasErrors())
        FUZZ_CHECK(!s.valid);
    if (trajectory) {
        FUZZ_CHECK(std::isfinite(s.cycleTimeS) && s.cycleTimeS >= 0.0);
        FUZZ_CHECK(std::isfinite(s.pathLengthMm) && s.pathLengthMm >= 0.0);
        FUZZ_CHECK(report.pieceStrokeMargin.size() == trajectory->pieces().size());
    }
    // The JSON report must always be writable (it is what scripts read).
    FUZZ_CHECK(!validate::reportToJson(report).empty());
    return 0;
}
