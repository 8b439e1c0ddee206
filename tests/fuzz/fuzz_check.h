#pragma once

// Invariant checks shared by the fuzz targets: a violated invariant aborts, which libFuzzer
// reports as a crash and saves the input (like a sanitizer finding).

#include "gcode/lexer.h"
#include "hexamill/common/diagnostic.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#define FUZZ_CHECK(condition) \
    do { \
        if (!(condition)) { \
            std::fprintf(stderr, "fuzz invariant failed: %s (%s:%d)\n", #condition, __FILE__, \
                         __LINE__); \
            std::abort(); \
        } \
    } while (false)

namespace hexamill::fuzz {

/// Valid UTF-8 without control characters: what a message shown to the operator (and written
/// to a JSON report) must be.
inline bool isPrintableUtf8(const std::string &s)
{
    const char *p = s.data();
    const char *end = p + s.size();
    while (p < end) {
        const auto c = static_cast<unsigned char>(*p);
        if (c < 0x20 || c == 0x7f)
            return false;
        const int len = gcode::utf8SequenceLength(p, end);
        if (len == 0)
            return false;
        p += len;
    }
    return true;
}

/// Every diagnostic is complete: a code, a printable message, a column when it has a line.
inline void checkDiagnostics(const std::vector<Diagnostic> &diagnostics, std::uint32_t lineCount)
{
    for (const Diagnostic &d : diagnostics) {
        FUZZ_CHECK(!d.code.empty());
        FUZZ_CHECK(!d.message.empty());
        FUZZ_CHECK(isPrintableUtf8(d.message));
        FUZZ_CHECK(d.severity == Severity::Note || d.severity == Severity::Warning
                   || d.severity == Severity::Error);
        FUZZ_CHECK(d.line <= lineCount + 1);
        FUZZ_CHECK(d.line == 0 || d.column >= 1);
    }
}

} // namespace hexamill::fuzz
