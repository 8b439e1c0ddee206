// HexaMill entry point: headless subcommands (ik, fk, validate, simulate, workspace) run
// without Qt and without a display; anything else starts the GUI.

#include "cli/cli.h"

#include <iostream>
#include <string>
#include <vector>

#ifdef HEXAMILL_WITH_GUI
#include "ui/application.h"
#endif

int main(int argc, char *argv[])
{
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (hexamill::cli::isHeadlessInvocation(args))
        return hexamill::cli::run(args, std::cout, std::cerr);
#ifdef HEXAMILL_WITH_GUI
    return hexamill::ui::runApplication(argc, argv);
#else
    std::cerr << "hexamill: this build has no GUI; use a subcommand (see hexamill --help)\n";
    return hexamill::cli::exitStatus(hexamill::cli::ExitCode::Usage);
#endif
}
