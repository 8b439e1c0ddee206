// libFuzzer target: the G-code front end (lexer, parser, interpreter) on arbitrary bytes with
// the default options. Besides the sanitizers it checks what every parse must give: complete,
// printable diagnostics at lines that exist, commands in source order at finite positions, and
// the same program from the same text.

#include "fuzz_check.h"
#include "gcode/dump.h"
#include "hexamill/gcode/parser.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

using namespace hexamill;

// The normal build compiles this file into a replay test (tests/core/hostile.cmake) under another
// name, so that all three targets fit in one executable.
#ifndef HEXAMILL_FUZZ_ENTRY
#define HEXAMILL_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size);

extern "C" int HEXAMILL_FUZZ_ENTRY(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    gcode::ParseOptions options;
    options.fileName = "fuzz.nc";
    options.maxBlocks = 100000; // a runaway loop is an error after 10^5 blocks, not 10^8
    const gcode::Program program = gcode::parseProgram(text, options);
    // Loops and calls of the RS274/NGC language run lines again and out of order.
    const bool language = text.find_first_of("#[oO") != std::string_view::npos;

    FUZZ_CHECK(program.byteCount == size);
    FUZZ_CHECK(!program.cancelled);
    fuzz::checkDiagnostics(program.diagnostics, program.lineCount);
    std::uint32_t previousLine = 0;
    for (const gcode::Command &c : program.commands) {
        FUZZ_CHECK(c.line >= 1 && (language || c.line <= program.lineCount));
        FUZZ_CHECK(language || c.line >= previousLine);
        FUZZ_CHECK(c.column >= 1);
        previousLine = c.line;
        for (double v : c.end)
            FUZZ_CHECK(std::isfinite(v));
        FUZZ_CHECK(std::isfinite(c.value));
        if (c.isArc()) {
            FUZZ_CHECK(c.aux < program.arcs.size());
            FUZZ_CHECK(program.arcs[c.aux].centre.allFinite());
        }
        if (c.kind == gcode::CommandKind::Message)
            FUZZ_CHECK(c.aux < program.texts.size());
        // Nothing runs after the end of the program.
        if (c.kind == gcode::CommandKind::End)
            FUZZ_CHECK(&c == &program.commands.back());
    }
    // Deterministic: the same text gives the same program (no state leaks between parses).
    if (size <= 4096) {
        const gcode::Program again = gcode::parseProgram(text, options);
        FUZZ_CHECK(gcode::dumpProgram(again) == gcode::dumpProgram(program));
    }
    return 0;
}
