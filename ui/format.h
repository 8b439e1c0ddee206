#pragma once

#include "hexamill/control/simulation.h"

#include <QString>

#include <array>
#include <string>

namespace hexamill::ui {

/// "1:23.4" below an hour, "2:05:07" above; "–" when unknown (hexamill::formatDuration).
QString formatDuration(double seconds);

/// `value` with `decimals` decimals, never "-0.000": a value that rounds to zero is shown as
/// zero (a read-out that flickers between 0.000 and -0.000 at rest is noise to an operator).
QString formatFixed(double value, int decimals);

/// The work offset a program runs with, as the status bar shows it: "Work offset X10 Z-5",
/// only the axes that are not zero; "Work offset none" when all are.
/// With the coordinate system (0 = G54 ... 8 = G59.3) named when it is not G54 alone:
/// "Work offset G55 X10", "Work offset G54 + G92 Z-5", "Work offset G56 none".
QString workOffsetText(const std::array<double, 6> &offset, int system, bool g92 = false);
QString workOffsetText(const std::array<double, 6> &offset);
/// "G54" ... "G59", "G59.1" ... "G59.3" for 0 ... 8.
QString coordSystemName(int system);

/// The machine state as the status bar shows it ("IDLE", "RUNNING", ...), translated.
QString machineStateText(control::MachineState state);
/// The state word of a run as the banner and the status bar both show it: machineStateText(),
/// but STOPPED for a program ended by Stop (FINISHED only when it ran to its end), and
/// "(paused)" while the simulation is paused.
QString runStateText(control::MachineState state, bool aborted, bool frozen);

} // namespace hexamill::ui
