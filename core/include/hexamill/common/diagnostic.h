#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill {

enum class Severity : std::uint8_t {
    Note,    ///< information, e.g. what the planner did
    Warning, ///< the program runs, but not as written (slowed down, ignored word, ...)
    Error,   ///< the program cannot run
};

std::string_view severityName(Severity severity);

/// One message about a program or a machine file, tied to where it comes from.
/// `line` and `column` are 1-based; 0 means "the whole file" (e.g. binary input).
struct Diagnostic
{
    std::string file;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    Severity severity = Severity::Error;
    std::string code;    ///< stable identifier, e.g. "gcode.unknown-word", "stroke.max"
    std::string message; ///< a sentence a machinist understands
};

/// `file:line:col: severity: code: message` (ARCHITECTURE.md §6); line/col omitted when 0.
std::string formatDiagnostic(const Diagnostic &diagnostic);

/// `text` (bytes from a file) made fit for a message: valid UTF-8 is kept, other bytes and
/// control characters are written as \xNN, so that a message is always valid UTF-8 (JSON reports
/// and the UI need it). Longer than `maxBytes`, it is cut at a character boundary and ends in
/// "..." (within `maxBytes`).
std::string printableText(std::string_view text, std::size_t maxBytes = std::string_view::npos);

/// Counts by severity.
struct DiagnosticCounts
{
    std::size_t errors = 0;
    std::size_t warnings = 0;
    std::size_t notes = 0;
};
DiagnosticCounts countDiagnostics(const std::vector<Diagnostic> &diagnostics);

} // namespace hexamill
