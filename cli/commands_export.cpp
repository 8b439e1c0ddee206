#include "cli/args.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/export_linuxcnc.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <system_error>

namespace hexamill::cli {

namespace {

namespace fs = std::filesystem;

// A folder that holds hexamill.ini written by this exporter (LinuxCNC adds hexamill.var and
// logs next to it at run time; those do not make it foreign).
bool isPreviousExport(const fs::path &dir)
{
    std::ifstream ini(dir / "hexamill.ini");
    std::string first;
    return ini && std::getline(ini, first) && first.rfind(kLinuxCncExportMarker, 0) == 0;
}

// Refuses a folder that is a file, or not empty and not an export, unless `force`.
bool checkOutDir(const fs::path &dir, bool force, std::ostream &err)
{
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st))
        return true;
    if (!fs::is_directory(st)) {
        err << "hexamill export-linuxcnc: --out " << dir.string() << " is not a folder\n";
        return false;
    }
    if (force || fs::is_empty(dir, ec) || isPreviousExport(dir))
        return true;
    err << "hexamill export-linuxcnc: " << dir.string()
        << " is not empty and holds no previous export (no hexamill.ini of ours); choose "
           "another folder or add --force to write the configuration into it\n";
    return false;
}

// Writes next to the target and renames, so that a failed write never leaves half a file.
bool writeExportFile(const fs::path &dir, const ExportedFile &file, std::ostream &err)
{
    const fs::path target = dir / file.name;
    const fs::path temp = dir / (file.name + ".tmp");
    {
        std::ofstream o(temp, std::ios::binary | std::ios::trunc);
        if (o)
            o << file.text;
        if (!o || !o.flush()) {
            err << "hexamill export-linuxcnc: cannot write " << target.string() << ": "
                << std::strerror(errno) << '\n';
            std::error_code ignored;
            fs::remove(temp, ignored);
            return false;
        }
    }
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) {
        err << "hexamill export-linuxcnc: cannot write " << target.string() << ": " << ec.message()
            << '\n';
        fs::remove(temp, ec);
        return false;
    }
    return true;
}

} // namespace

ExitCode runExportLinuxcnc(const std::vector<std::string> &tokens, std::ostream &out,
                           std::ostream &err)
{
    std::string error;
    const auto args = parseArgs(
        tokens, {{"--machine", 1, 1}, {"--out", 1, 1}, {"--port", 1, 1}, {"--force", 0, 0}}, error);
    if (!args) {
        err << "hexamill export-linuxcnc: " << error << '\n';
        return ExitCode::Usage;
    }
    if (!args->positional.empty() || !args->has("--out")) {
        err << "hexamill export-linuxcnc: expected --out DIR and no other arguments (see "
               "hexamill --help)\n";
        return ExitCode::Usage;
    }
    LinuxCncExportOptions options;
    if (const auto *port = args->values("--port")) {
        const auto value = parseNumber(port->front());
        if (!value || *value < 1 || *value > 65535 || *value != static_cast<int>(*value)) {
            err << "hexamill export-linuxcnc: --port: expected a TCP port 1...65535, got '"
                << port->front() << "'\n";
            return ExitCode::Usage;
        }
        options.linuxcncrshPort = static_cast<int>(*value);
    }
    const auto machine = machineFromArgs(*args, err);
    if (!machine)
        return ExitCode::Usage;
    if (const auto *file = args->values("--machine"))
        options.machineSource = file->front();

    const fs::path dir = args->values("--out")->front();
    if (!checkOutDir(dir, args->has("--force"), err))
        return ExitCode::Failure;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        err << "hexamill export-linuxcnc: cannot create " << dir.string() << ": " << ec.message()
            << '\n';
        return ExitCode::Failure;
    }
    for (const ExportedFile &file : linuxCncConfig(*machine, options)) {
        if (!writeExportFile(dir, file, err))
            return ExitCode::Failure;
        out << (dir / file.name).string() << '\n';
    }
    return ExitCode::Ok;
}

} // namespace hexamill::cli
