#pragma once

#include "hexamill/gcode/program.h"

#include <string>
#include <string_view>

namespace hexamill::gcode {

/// A readable, stable text form of a Program (golden tests compare it; the CLI can print it):
///
///     start X0 Y0 Z500 A0 B0 C0 tool-offset 0 0 150
///     3:1 rapid X10 Y0 Z500 A0 B0 C0
///     4:1 linear X10 Y10 Z500 A0 B0 C0 F600
///     5:1 arc-cw X20 Y10 Z500 A0 B0 C0 F600 XY centre 15 10 500 turns 2
///     6:1 dwell 0.5
///     7:1 tool-offset 0 0 160 T1 length 10
///     ...
///     error 9:4 gcode.bad-number: X needs a number after it.
///
/// Positions are machine coordinates; numbers have at most 6 decimals. Flags follow the
/// command: `inverse-time`, `home`, `machine`.
std::string dumpProgram(const Program &program);

std::string_view commandKindName(CommandKind kind);
std::string_view motionKindName(MotionKind kind);
std::string_view planeName(Plane plane);

} // namespace hexamill::gcode
