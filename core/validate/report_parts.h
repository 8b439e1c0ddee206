#pragma once

// Internal to the validation stage: the parts of a Report that validateProgram() (the whole
// trajectory) and validateReport() (streamed, validator_stream.cpp) build the same way.

#include "hexamill/validate/validator.h"
#include "validate/worker_checks.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hexamill::validate::detail {

CheckContext checkContext(const gcode::Program &program, const MachineModel &machine,
                          const ValidateOptions &options);

/// Source positions of the program's commands, and diagnostics placed there.
struct CommandLines
{
    const gcode::Program &program;

    std::uint32_t line(std::uint32_t command) const { return program.commands[command].line; }
    /// The line of the program's own file (files[0]): for a command of a subroutine file, the
    /// line of the call that led there (the summary's lines name no file).
    std::uint32_t programLine(std::uint32_t command) const;
    Diagnostic at(std::uint32_t command, Severity severity, const char *code,
                  std::string message) const;
};

/// A finding with the command of its piece.
struct CommandFinding
{
    std::uint32_t command = 0;
    Finding finding;
};

/// The error for the worst finding of one command and kind; `mask`: every leg with it.
Diagnostic findingDiagnostic(const Finding &worst, std::uint32_t command, std::uint8_t mask,
                             const CommandLines &lines, const MachineModel &machine);

/// One error per command and kind of finding (the worst piece of that command), in command
/// order; sorts `findings`.
void findingsToDiagnostics(std::vector<CommandFinding> &findings, const CommandLines &lines,
                           const MachineModel &machine, std::vector<Diagnostic> &diags);

/// Counts a moving piece into what bound the pieces' speed.
void addBindingLimit(const motion::Piece &piece, std::map<motion::LimitKey, LimitUse> &uses);

/// Planner slow-downs, piece by piece in order: a warning per run of consecutive segment pieces
/// that an actuator limit held below the programmed feed (corner blends slow down by nature and
/// rapids have no programmed feed; in strict mode speed violations are errors of their own).
class SlowdownRuns
{
public:
    SlowdownRuns(const CommandLines &lines, bool strict)
        : m_lines(lines)
        , m_strict(strict)
    {}
    void add(const motion::Piece &piece, std::vector<Diagnostic> &diags);
    /// Closes the open run (after the last piece).
    void finish(std::vector<Diagnostic> &diags);

    double slowedSeconds = 0.0; ///< time in the runs [s]

private:
    bool slowed(const motion::Piece &piece) const;

    const CommandLines &m_lines;
    bool m_strict = false;
    bool m_open = false;
    motion::Piece m_first, m_last, m_tightest;
    double m_weighted = 0.0, m_seconds = 0.0;
};

void summarizeExtremes(const Partial &total, const Pose &startPose, const LegGeometry &geometry,
                       const std::function<std::uint32_t(std::uint32_t)> &programLine,
                       const MachineModel &machine, Summary &s);
void summarizeMargins(const Partial &total, const Pose &startPose, const LegGeometry &geometry,
                      const std::function<std::uint32_t(std::uint32_t)> &programLine,
                      const CheckContext &context, Summary &s);

} // namespace hexamill::validate::detail
