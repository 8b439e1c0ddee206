#pragma once

#include "hexamill/common/diagnostic.h"
#include "hexamill/machine/machine_io.h"
#include "hexamill/machine/machine_model.h"

#include <string>
#include <string_view>
#include <vector>

// Loading and checking a machine completely: machine/ reads the file and checks the model on
// its own; the checks that need the kinematics (the home pose) are here, so that machine/ does
// not depend on kinematics/.

namespace hexamill {

/// The home pose: inside the stroke of every leg ("machine.home") and away from a singularity
/// ("machine.geometry"). Expects a machine that passed checkMachineModel().
std::vector<Diagnostic> checkHomePose(const MachineModel &machine, const std::string &fileName);

/// Checks a machine (ranges, geometry, home pose within stroke, Jacobian at home):
/// checkMachineModel(), then, when it finds no error, checkHomePose(). Used by the loader and
/// by the settings dialog before it applies an edited machine.
std::vector<Diagnostic> checkMachine(const MachineModel &machine, const std::string &fileName);

/// Parses a machine file's text into a checked machine: readMachineJson(), then
/// checkHomePose(). `fileName` is only used in diagnostics.
MachineLoadResult parseMachineJson(std::string_view text, const std::string &fileName);

/// Reads and parses a machine file (readMachineFile(), then checkHomePose()).
MachineLoadResult loadMachineFile(const std::string &path);

} // namespace hexamill
