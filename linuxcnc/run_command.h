#pragma once

#include "cli/cli.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace hexamill::linuxcnc {

/// `hexamill run FILE --linuxcnc [HOST:]PORT [--machine F] [--timeout S] [--max-time S]
/// [--json]`: validates FILE with HexaMill's checks, then runs it on LinuxCNC through
/// linuxcncrsh and prints simulate's metrics with LinuxCNC as the machine (see
/// PlannedLegPath for how its joints are matched to the plan). Needs no QCoreApplication
/// (makes one if there is none) and runs its own event loop until the end.
cli::ExitCode runOnLinuxcnc(const std::vector<std::string> &tokens, std::ostream &out,
                            std::ostream &err);

/// The --help lines of `run`.
extern const char *const kRunHelp;

/// "[HOST:]PORT" ("5007", "cnc:5007", "[::1]:5007"); false when malformed.
bool parseHostPort(const std::string &text, std::string &host, unsigned &port);
/// localhost, 127.0.0.0/8, ::1.
bool isLocalHost(const std::string &host);

} // namespace hexamill::linuxcnc
