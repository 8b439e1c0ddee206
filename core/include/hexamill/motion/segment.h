#pragma once

#include "hexamill/gcode/program.h"
#include "hexamill/motion/curve.h"

namespace hexamill::motion {

/// Below this tool-tip travel [mm] a move is rotary-only (its parameter is then degrees).
inline constexpr double kMinLinearMm = 1e-9;
/// Below this parameter length a move has no length at all and is skipped.
inline constexpr double kMinParameterLength = 1e-9;

/// The curve of a motion command that starts at `start` (machine coordinates, mm and deg).
Curve makeSegmentCurve(const gcode::Program &program, const gcode::Position &start,
                       const gcode::Command &command);

/// A Position (mm, deg) as a Pose (mm, rad), and back.
Pose toPose(const gcode::Position &p);
gcode::Position toPosition(const Pose &pose);

} // namespace hexamill::motion
