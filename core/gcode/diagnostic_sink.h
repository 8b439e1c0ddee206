#pragma once

#include "gcode/diagnostic_codes.h"
#include "hexamill/common/diagnostic.h"
#include "hexamill/common/format.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill::gcode {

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
    /// The file of the diagnostics reported from now on (a subroutine file while it runs).
    void setFile(const std::string &fileName) { m_fileName = fileName; }

private:
    std::vector<Diagnostic> &m_out;
    std::string m_fileName;
    std::string m_mainFile; ///< the program's: its diagnostics are listed first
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
