#pragma once

#include "cli/cli.h"
#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace hexamill::cli {

struct Args;

// Each subcommand gets the tokens after its name and returns the process exit code.
ExitCode runIk(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runFk(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runValidate(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runInterpret(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runSimulate(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runWorkspace(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
ExitCode runExportLinuxcnc(const std::vector<std::string> &tokens, std::ostream &out,
                           std::ostream &err);

/// The machine named by --machine, or the built-in default; prints the reasons and returns
/// nullopt when the file cannot be used.
std::optional<MachineModel> machineFromArgs(const Args &args, std::ostream &err);

/// Parses N numbers; prints "hexamill CMD: WHAT: bad number 'x'" and returns false on failure.
bool parseNumbers(const std::vector<std::string> &tokens, double *out, std::size_t count,
                  const char *command, const char *what, std::ostream &err);

/// --work-offset X Y Z [A B C] into `offset` (zero when absent).
bool workOffsetFromArgs(const Args &args, gcode::Position &offset, const char *command,
                        std::ostream &err);

} // namespace hexamill::cli
