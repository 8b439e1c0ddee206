#pragma once

#include "hexamill/control/simulation.h"

#include <QString>

#include <string>

namespace hexamill::ui {

/// "1:23.4" below an hour, "2:05:07" above; "–" when unknown (hexamill::formatDuration).
QString formatDuration(double seconds);

/// The machine state as the status bar shows it ("IDLE", "RUNNING", ...), translated.
QString machineStateText(control::MachineState state);

/// What bounds the speed ("F", "rapid rate", "actuator 4 speed": motion::limitName(), the keys
/// of validate::Summary::bindingLimits), translated; a name it does not know stays as it is.
QString limitText(const std::string &name);

} // namespace hexamill::ui
