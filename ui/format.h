#pragma once

#include "hexamill/control/simulation.h"

#include <QString>

#include <string>

namespace hexamill::ui {

/// "1:23.4" below an hour, "2:05:07" above; "–" when unknown (hexamill::formatDuration).
QString formatDuration(double seconds);

/// The machine state as the status bar shows it ("IDLE", "RUNNING", ...), translated.
QString machineStateText(control::MachineState state);

} // namespace hexamill::ui
