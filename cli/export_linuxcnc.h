#pragma once

#include "hexamill/machine/machine_model.h"

#include <string>
#include <vector>

namespace hexamill::cli {

/// One file of an exported LinuxCNC configuration: its name inside the output folder and its
/// complete text.
struct ExportedFile
{
    std::string name;
    std::string text;
};

/// What the export needs besides the machine.
struct LinuxCncExportOptions
{
    /// Where the machine came from, written into the headers (no clock, no host: two exports
    /// of the same file are byte-identical).
    std::string machineSource = "built-in machine (resources/machines/paper.json)";
    int linuxcncrshPort = 5007; ///< TCP port of `DISPLAY = linuxcncrsh`
};

/// The first line of every INI this exporter writes; a folder whose hexamill.ini starts with
/// it is a previous export and may be rewritten without --force.
inline constexpr const char *kLinuxCncExportMarker = "# HexaMill export-linuxcnc";

/// The LinuxCNC 2.9 configuration (hexamill.ini, hexamill.hal, hexamill.tbl) of `machine`:
/// genhexkins with base joints B_i + M and platform joints T_i + C, so that LinuxCNC's pose is
/// HexaMill's tool tip with the same angles (R = Rz(c) Ry(b) Rx(a), ARCHITECTURE.md §2), a
/// simulated drive loop and a commented section for real drives. Pure: no files, no clock.
std::vector<ExportedFile> linuxCncConfig(const MachineModel &machine,
                                         const LinuxCncExportOptions &options);

} // namespace hexamill::cli
