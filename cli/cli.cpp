#include "cli/cli.h"

#include "cli/args.h"
#include "cli/commands.h"
#include "hexamill/version.h"

#include <ostream>
#include <vector>

namespace hexamill::cli {

namespace {

struct Command
{
    const char *name;
    ExitCode (*run)(const std::vector<std::string> &tokens, std::ostream &out, std::ostream &err);
};

constexpr Command kCommands[] = {
    {"ik", &runIk},
    {"fk", &runFk},
    {"validate", &runValidate},
    {"interpret", &runInterpret},
    {"simulate", &runSimulate},
    {"workspace", &runWorkspace},
    {"export-linuxcnc", &runExportLinuxcnc},
};

struct ExternalCommand
{
    const char *name;
    CommandFunction run;
    const char *help;
};

std::vector<ExternalCommand> &externalCommands()
{
    static std::vector<ExternalCommand> commands;
    return commands;
}

CommandFunction findCommand(const std::string &name)
{
    for (const Command &c : kCommands)
        if (name == c.name)
            return c.run;
    for (const ExternalCommand &c : externalCommands())
        if (name == c.name)
            return c.run;
    return nullptr;
}

} // namespace

void registerCommand(const char *name, CommandFunction function, const char *help)
{
    externalCommands().push_back({name, function, help});
}

std::string helpText()
{
    std::string external;
    for (const ExternalCommand &c : externalCommands())
        external += c.help;
    return std::string("HexaMill ") + kVersion
           + R"( - CNC HMI and simulator for a five-axis Stewart-platform mill

Usage:
  hexamill [FILE]                       open the GUI, loading the G-code FILE if given
  hexamill ik X Y Z A B C [--machine F]
        leg lengths [mm] of the tool pose (tool tip X Y Z [mm], A B C [deg])
        exit 0; 1 when a leg is out of its stroke (still printed); 2 usage
  hexamill fk L1 L2 L3 L4 L5 L6 [--machine F] [--guess X Y Z A B C]
        tool pose X Y Z A B C of the six leg lengths [mm]
        exit 0; 1 when it does not converge; 2 usage
  hexamill validate FILE [--machine F] [--work-offset X Y Z [A B C]] [--strict] [--place]
                         [--subroutine-path DIR:DIR...] [--json]
        diagnostics, one per line "file:line:col: severity: code: message", or JSON
        exit 0 valid; 1 invalid; 2 usage or unreadable file
  hexamill interpret FILE [--machine F] [--work-offset X Y Z [A B C]] [--tool-table F]
                          [--tool-units mm|inch] [--subroutine-path DIR:DIR...]
                          [--start X Y Z [A B C]] [--home X Y Z [A B C]] [--canon | --json]
        the commands the interpreter hands the planner (machine coordinates): the program
        dump, JSON, or --canon LinuxCNC's canonical commands as `rs274 -g` prints them
        (program frame and units); diagnostics on stderr "file:line:col: severity: ..."
        exit 0; 1 the program has errors; 2 usage, unreadable file or bad tool table
  hexamill simulate FILE [--machine F] [--work-offset X Y Z [A B C]] [--csv OUT] [--json]
                         [--paper] [--following-error MM] [--profile ideal|realistic]
                         [--budget] [--subroutine-path DIR:DIR...]
        runs the control simulation headless and prints the metrics; --profile sets the
        drive-fidelity fields (sensor, friction, backlash, load) to a profile's values;
        --budget runs once with every effect on and once per effect alone and prints the
        max and RMS tool-tip error of each, and its worst line
        exit 0; 1 invalid program or following-error trip; 2 usage
  hexamill workspace [--machine F] [--orientation A B C] [--step MM] [--csv OUT] [--json]
        reachable tool-tip grid at an orientation: volume and bounds
        exit 0; 2 usage
  hexamill export-linuxcnc --out DIR [--machine F] [--port N] [--force]
        writes a LinuxCNC 2.9 configuration of the machine into DIR (hexamill.ini,
        hexamill.hal, hexamill_sim.hal, hexamill.tbl): genhexkins, simulated drives,
        DISPLAY = linuxcncrsh on port N (default 5007). DIR may be new, empty or a previous
        export (its files are rewritten, others kept); any other folder needs --force
        exit 0; 1 the folder cannot be written or needs --force; 2 usage or bad machine file
)" + external
           + R"(  hexamill --version | --help

--machine defaults to the built-in machine of the paper (resources/machines/paper.json).
)";
}

bool isHeadlessInvocation(const std::vector<std::string> &args)
{
    if (args.empty())
        return false;
    const std::string &first = args.front();
    if (first == "--help" || first == "-h" || first == "--version")
        return true;
    return findCommand(first) != nullptr;
}

int run(const std::vector<std::string> &args, std::ostream &out, std::ostream &err)
{
    if (args.empty()) {
        err << helpText();
        return exitStatus(ExitCode::Usage);
    }
    const std::string &first = args.front();
    if (first == "--help" || first == "-h") {
        out << helpText();
        return exitStatus(ExitCode::Ok);
    }
    if (first == "--version") {
        out << "hexamill " << kVersion << '\n';
        return exitStatus(ExitCode::Ok);
    }
    if (const CommandFunction command = findCommand(first)) {
        const std::vector<std::string> rest(args.begin() + 1, args.end());
        return exitStatus(command(rest, out, err));
    }
    err << "hexamill: unknown command '" << first << "' (see hexamill --help)\n";
    return exitStatus(ExitCode::Usage);
}

} // namespace hexamill::cli
