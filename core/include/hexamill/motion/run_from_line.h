#pragma once

#include "hexamill/gcode/program.h"

#include <cstdint>
#include <optional>
#include <string>

namespace hexamill::motion {

struct RunFromLine
{
    std::optional<gcode::Program> program; ///< empty when not possible (see error)
    std::string error;
    std::uint32_t firstLine = 0; ///< the line the program now starts with
};

/// The program from `line` on, with the modal state in effect there rebuilt (positions, feeds,
/// work offsets and units are already resolved in the commands; the tool offset, path mode and
/// spindle that were active are re-issued) and a safe approach from the start (home): a rapid at
/// the start's height above the first point, then a feed move down at `approachFeedMmPerMin`.
/// The approach commands carry the resumed line's number. Lines are the program's own
/// (files[0]): a call line resumes the whole call. Refused, with the reason and where to start
/// instead: a line inside a subroutine definition (Program::blocks; it runs once per call) or
/// inside an O-word loop or if (after its opening line: its commands were interpreted with the
/// conditions of each pass).
RunFromLine programFromLine(const gcode::Program &program, std::uint32_t line,
                            double approachFeedMmPerMin = 300.0);

} // namespace hexamill::motion
