#pragma once

#include <string_view>

namespace hexamill::gcode {

/// The stable diagnostic codes of the G-code stage, all of them in one list: scripts and tests
/// depend on these strings, so the lexer, the interpreter and the parser name them only through
/// these constants (never as literals). A new code is added here.
namespace code {
// Words and numbers (lexer)
inline constexpr std::string_view kUnknownWord = "gcode.unknown-word"; ///< not a G-code character
inline constexpr std::string_view kUnknownCode = "gcode.unknown-code"; ///< G number that is none
inline constexpr std::string_view kBadNumber = "gcode.bad-number";     ///< malformed/missing number
inline constexpr std::string_view kNumberRange = "gcode.number-range"; ///< out of its sane range
inline constexpr std::string_view kRepeatedWord = "gcode.repeated-word"; ///< the same word twice
inline constexpr std::string_view kLineTooLong = "gcode.line-too-long";
inline constexpr std::string_view kBinary = "gcode.binary";     ///< NUL or other control characters
inline constexpr std::string_view kEncoding = "gcode.encoding"; ///< UTF-16, invalid UTF-8
inline constexpr std::string_view kUnclosedComment = "gcode.unclosed-comment";
inline constexpr std::string_view kNestedComment = "gcode.nested-comment";
// Codes and their words (interpreter)
inline constexpr std::string_view kModalConflict = "gcode.modal-conflict"; ///< codes that clash
inline constexpr std::string_view kMissingFeed = "gcode.missing-feed";     ///< feed move without F
inline constexpr std::string_view kMissingAxis = "gcode.missing-axis";     ///< needs axis words
inline constexpr std::string_view kMissingWord = "gcode.missing-word";     ///< needs P, L, Z, ...
inline constexpr std::string_view kNoMotionMode = "gcode.no-motion-mode";  ///< axis words, no G0-3
inline constexpr std::string_view kArcMissingIjkR = "gcode.arc-missing-ijk-r";
inline constexpr std::string_view kArcBadFormat = "gcode.arc-bad-format"; ///< R with IJK, K in G17
inline constexpr std::string_view kArcRadiusMismatch = "gcode.arc-radius-mismatch";
inline constexpr std::string_view kArcImpossibleRadius = "gcode.arc-impossible-radius";
inline constexpr std::string_view kArcZeroRadius = "gcode.arc-zero-radius";
inline constexpr std::string_view kSpline = "gcode.spline";            ///< G5 ... G5.3 misused
inline constexpr std::string_view kUnsupported = "gcode.unsupported";  ///< known, not implemented
inline constexpr std::string_view kIgnored = "gcode.ignored";          ///< warning: unknown M code
inline constexpr std::string_view kUnusedWord = "gcode.unused-word";   ///< warning
inline constexpr std::string_view kUnknownTool = "gcode.unknown-tool"; ///< warning
inline constexpr std::string_view kToolTable = "gcode.tool-table"; ///< G10 L1 of a tool not there
/// G38.n: a warning that the probe never trips here; errors of the probe move itself.
inline constexpr std::string_view kProbe = "gcode.probe";
inline constexpr std::string_view kModalState = "gcode.modal-state"; ///< M72 with nothing saved
inline constexpr std::string_view kCutterComp = "gcode.cutter-comp"; ///< G41/G42: gouge, entry ...
// The language: parameters, expressions, O-words (ngc_*.cpp)
inline constexpr std::string_view kExpression = "gcode.expression"; ///< a line that cannot be read
inline constexpr std::string_view kEvaluation = "gcode.evaluation"; ///< division by zero, SQRT[-1]
inline constexpr std::string_view kParameter = "gcode.parameter";   ///< undefined, out of range
inline constexpr std::string_view kOWord = "gcode.o-word";          ///< unmatched, unknown sub
inline constexpr std::string_view kCallDepth = "gcode.call-depth";  ///< calls nested too deep
inline constexpr std::string_view kRunaway = "gcode.runaway";       ///< more blocks than the limit
inline constexpr std::string_view kAbort = "gcode.abort";           ///< (ABORT, ...)
// The program as a whole (parser)
inline constexpr std::string_view kAfterEnd = "gcode.after-end";             ///< warning
inline constexpr std::string_view kMissingPercent = "gcode.missing-percent"; ///< warning
/// A closing '%' in a program that does not start with one (LinuxCNC refuses it).
inline constexpr std::string_view kStrayPercent = "gcode.stray-percent";
inline constexpr std::string_view kTooManyDiagnostics = "gcode.too-many-diagnostics";
inline constexpr std::string_view kUnreadable = "gcode.unreadable"; ///< the file cannot be read
} // namespace code

} // namespace hexamill::gcode
