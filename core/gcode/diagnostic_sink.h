#pragma once

#include "common/diagnostic.h"
#include "common/format.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode {

/// The stable diagnostic codes of the G-code front end (scripts and tests depend on them).
namespace code {
inline constexpr std::string_view kUnknownWord
    = "gcode.unknown-word"; ///< a letter or character that is not G-code
inline constexpr std::string_view kUnknownCode
    = "gcode.unknown-code";                                        ///< G number that does not exist
inline constexpr std::string_view kBadNumber = "gcode.bad-number"; ///< malformed or missing number
inline constexpr std::string_view kNumberRange
    = "gcode.number-range"; ///< number out of its sane range
inline constexpr std::string_view kModalConflict
    = "gcode.modal-conflict"; ///< codes that exclude each other
inline constexpr std::string_view kRepeatedWord = "gcode.repeated-word"; ///< the same word twice
inline constexpr std::string_view kMissingFeed = "gcode.missing-feed";   ///< feed move without F
inline constexpr std::string_view kMissingAxis = "gcode.missing-axis";   ///< code needs axis words
inline constexpr std::string_view kMissingWord = "gcode.missing-word"; ///< code needs P, L, Z, ...
inline constexpr std::string_view kNoMotionMode = "gcode.no-motion-mode"; ///< axis words, no G0-G3
inline constexpr std::string_view kArcMissingIjkR = "gcode.arc-missing-ijk-r";
inline constexpr std::string_view kArcBadFormat
    = "gcode.arc-bad-format"; ///< R with IJK, K in G17, ...
inline constexpr std::string_view kArcRadiusMismatch = "gcode.arc-radius-mismatch";
inline constexpr std::string_view kArcImpossibleRadius = "gcode.arc-impossible-radius";
inline constexpr std::string_view kArcZeroRadius = "gcode.arc-zero-radius";
inline constexpr std::string_view kLineTooLong = "gcode.line-too-long";
inline constexpr std::string_view kBinary = "gcode.binary";     ///< NUL or other control characters
inline constexpr std::string_view kEncoding = "gcode.encoding"; ///< UTF-16, invalid UTF-8
inline constexpr std::string_view kUnclosedComment = "gcode.unclosed-comment";
inline constexpr std::string_view kNestedComment = "gcode.nested-comment";
inline constexpr std::string_view kAfterEnd = "gcode.after-end";             ///< warning
inline constexpr std::string_view kMissingPercent = "gcode.missing-percent"; ///< warning
inline constexpr std::string_view kUnsupported = "gcode.unsupported";
inline constexpr std::string_view kIgnored = "gcode.ignored";          ///< warning: unknown M code
inline constexpr std::string_view kUnusedWord = "gcode.unused-word";   ///< warning
inline constexpr std::string_view kUnknownTool = "gcode.unknown-tool"; ///< warning
inline constexpr std::string_view kTooManyDiagnostics = "gcode.too-many-diagnostics";
inline constexpr std::string_view kUnreadable = "gcode.unreadable"; ///< the file cannot be read
} // namespace code

/// Collects the diagnostics of one parse: stores at most `maxDiagnostics`, counts the rest and
/// adds one final diagnostic with that count (an error when an error was among them, so that
/// Program::hasErrors() never turns false by truncation).
class DiagnosticSink
{
public:
    DiagnosticSink(std::vector<Diagnostic> &out, std::string fileName, std::size_t maxDiagnostics);

    void report(Severity severity, std::string_view code, std::uint32_t line, std::uint32_t column,
                std::string message);
    void error(std::string_view code, std::uint32_t line, std::uint32_t column, std::string message)
    {
        report(Severity::Error, code, line, column, std::move(message));
    }
    void warning(std::string_view code, std::uint32_t line, std::uint32_t column,
                 std::string message)
    {
        report(Severity::Warning, code, line, column, std::move(message));
    }

    /// Adds the final "N more" diagnostic if any were dropped. Call once, at the end.
    void finish();

    /// A point to go back to: rollback() forgets everything reported since (used when a line
    /// turns out to be too long, so that it gets that one diagnostic only).
    struct Mark
    {
        std::size_t size = 0, errors = 0, dropped = 0;
        bool droppedError = false;
    };
    Mark mark() const { return {m_out.size(), m_errors, m_dropped, m_droppedError}; }
    void rollback(const Mark &mark);

    std::size_t errorCount() const { return m_errors; }

private:
    std::vector<Diagnostic> &m_out;
    std::string m_fileName;
    std::size_t m_max;
    std::size_t m_errors = 0;
    std::size_t m_dropped = 0;
    bool m_droppedError = false;
    std::uint32_t m_firstDroppedLine = 0;
    std::uint32_t m_firstDroppedColumn = 0;
};

/// `value` with up to `decimals` decimals, trailing zeros removed ("12.5", "-0.001", "3").
inline std::string formatNumber(double value, int decimals = 4)
{
    return hexamill::formatNumber(value, decimals, TrailingZeros::Trim);
}

namespace detail {
inline void appendPart(std::string &s, std::string_view part)
{
    s.append(part);
}
inline void appendPart(std::string &s, char c)
{
    s.push_back(c);
}
} // namespace detail

/// Joins message pieces by appending. (`"literal" + std::string(...)` inserts at the front,
/// which GCC 12 at -O3 reports as a false -Wrestrict warning.)
template<typename... Parts>
std::string cat(const Parts &...parts)
{
    std::string s;
    (detail::appendPart(s, parts), ...);
    return s;
}

} // namespace hexamill::gcode
