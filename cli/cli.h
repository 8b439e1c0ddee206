#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace hexamill::cli {

/// Exit codes of the headless commands (ARCHITECTURE.md §6; scripts depend on them).
enum class ExitCode : int {
    Ok = 0,      ///< done (validate: the program is valid)
    Failure = 1, ///< out of stroke, no convergence, invalid program, trip
    Usage = 2,   ///< bad arguments or unreadable input
};

/// The process exit status of `code` (what main() returns).
constexpr int exitStatus(ExitCode code)
{
    return static_cast<int>(code);
}

/// True when `args` (without the program name) name a headless command or --help/--version,
/// i.e. when the GUI must not start.
bool isHeadlessInvocation(const std::vector<std::string> &args);

/// Runs a headless command: `ik`, `fk`, `validate`, `interpret`, `simulate`, `workspace`,
/// `export-linuxcnc`, `--help`, `--version`. Writes results to `out` and messages to `err`; returns
/// the process exit status (exitStatus() of an ExitCode).
int run(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

/// A command implemented outside this library, e.g. `run` in linuxcnc/, which needs Qt's
/// event loop (cli/ stays Qt-free). The app registers it before isHeadlessInvocation() and
/// run(); `help` (its usage lines, each ending in '\n') is added to --help.
using CommandFunction
    = ExitCode (*)(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
void registerCommand(const char *name, CommandFunction function, const char *help);

/// The text of --help.
std::string helpText();

} // namespace hexamill::cli
