// HexaMill entry point: headless subcommands (ik, fk, validate, simulate, workspace) run
// without a display (`run`, from linuxcnc/, uses Qt Core's event loop, still no display);
// anything else starts the GUI.

#include "cli/cli.h"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#ifdef HEXAMILL_WITH_GUI
#include "ui/application.h"
#endif
#ifdef HEXAMILL_WITH_LINUXCNC
#include "linuxcnc/run_command.h"
#endif

namespace {

#ifdef HEXAMILL_WITH_GUI
bool isSet(const char *name)
{
    const char *value = std::getenv(name);
    return value && *value;
}

/// Whether Qt can find a screen: an X11 or Wayland display, or a platform chosen explicitly
/// (offscreen, vnc, eglfs, ...). Only Linux and the BSDs need one of these variables.
bool hasDisplay()
{
#if defined(__linux__) || defined(__FreeBSD__) || defined(__OpenBSD__) || defined(__NetBSD__)
    return isSet("DISPLAY") || isSet("WAYLAND_DISPLAY") || isSet("QT_QPA_PLATFORM");
#else
    return true;
#endif
}
#endif

} // namespace

int main(int argc, char *argv[])
{
    const std::vector<std::string> args(argv + 1, argv + argc);
#ifdef HEXAMILL_WITH_LINUXCNC
    // `run` needs Qt's event loop, which cli/ does not link: it lives in linuxcnc/.
    hexamill::cli::registerCommand("run", &hexamill::linuxcnc::runOnLinuxcnc,
                                   hexamill::linuxcnc::kRunHelp);
#endif
    if (hexamill::cli::isHeadlessInvocation(args))
        return hexamill::cli::run(args, std::cout, std::cerr);
#ifdef HEXAMILL_WITH_GUI
    if (!hasDisplay()) {
        // Qt would abort with "could not connect to display" and a core dump: say what to do.
        std::cerr << "hexamill: there is no display (DISPLAY, WAYLAND_DISPLAY and "
                     "QT_QPA_PLATFORM are unset), so the GUI cannot start.\n"
                     "Run it on a desktop, under xvfb-run, or with QT_QPA_PLATFORM=offscreen; "
                     "the headless commands are listed by: hexamill --help\n";
        return hexamill::cli::exitStatus(hexamill::cli::ExitCode::Usage);
    }
    return hexamill::ui::runApplication(argc, argv);
#else
    std::cerr << "hexamill: this build has no GUI; use a subcommand (see hexamill --help)\n";
    return hexamill::cli::exitStatus(hexamill::cli::ExitCode::Usage);
#endif
}
