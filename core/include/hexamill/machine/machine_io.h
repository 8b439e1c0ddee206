#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/machine/machine_model.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexamill {

/// Result of reading a machine file: either a complete, checked machine or none at all,
/// never a half-loaded one. Diagnostics name the field (`actuators.strokeMinMm`) and why
/// (missing, wrong type, out of range, geometry degenerate); warnings (unknown keys) may
/// come with a valid machine.
struct MachineLoadResult
{
    std::optional<MachineModel> machine;
    std::vector<Diagnostic> diagnostics;

    bool ok() const { return machine.has_value(); }
    /// All error messages, one per line, formatted as diagnostics.
    std::string errorText() const;
};

/// Reads a machine file's text: the JSON, every field, then checkMachineModel(). `fileName` is
/// only used in diagnostics. The home pose is not checked here (it needs the kinematics):
/// parseMachineJson() in kinematics/machine_check.h is this and that check.
MachineLoadResult readMachineJson(std::string_view text, const std::string &fileName);

/// Reads a machine file (at most 16 MB) and then as readMachineJson().
MachineLoadResult readMachineFile(const std::string &path);

/// The machine as JSON text (2-space indentation, stable key order, trailing newline).
/// Layouts keep their form (radius + angles or explicit points).
std::string machineToJson(const MachineModel &machine);

/// Writes the machine atomically: to a temporary file in the same folder, flushed to disk,
/// then renamed over `path`. On failure `path` is untouched and the reason is returned.
std::optional<std::string> saveMachineFile(const std::string &path, const MachineModel &machine);

/// Checks what the model alone tells (joints distinct and not on one line, strokes and limits,
/// finite offsets and home pose). checkMachine() in kinematics/machine_check.h adds the home
/// pose's kinematics.
std::vector<Diagnostic> checkMachineModel(const MachineModel &machine, const std::string &fileName);

/// The embedded text of resources/machines/paper.json.
std::string_view defaultMachineJson();

} // namespace hexamill
