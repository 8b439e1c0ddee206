#pragma once

#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"

#include <string>
#include <vector>

namespace hexamill::validate {

struct PlacementOptions
{
    bool rotateAboutZ = false; ///< also search a rotation of the work about Z
    unsigned threads = 0;
    std::size_t maxSamples = 3000; ///< program poses the search works on (decimated)
};

/// Where to put a program's work zero so that every pose is reachable with the largest worst
/// stroke margin (no peer has this: real CAM output comes with its own zero).
struct Placement
{
    bool found = false;       ///< every sampled pose reachable at `offset`
    gcode::Position offset{}; ///< G54 origin: X Y Z [mm], C = rotation about Z [deg]
    double marginMm = 0.0;    ///< worst stroke margin over the sampled poses at `offset`
    /// When not found: which part of the program is the obstacle, in words, and its lines.
    std::string obstacle;
    std::vector<std::uint32_t> obstacleLines;
    std::size_t samples = 0; ///< poses the search used
};

/// Searches the work offset for `program`, which must have been parsed with a zero G54
/// offset (moves flagged as machine coordinates or home moves are not shifted). The result
/// is checked on the sampled poses; run the full validation with the offset to be exact.
Placement placeProgram(const gcode::Program &program, const MachineModel &machine,
                       const PlacementOptions &options = {});

/// "G10 L2 P1 X.. Y.. Z.. [R..]" for an offset (LinuxCNC syntax; R = rotation about Z).
std::string placementGcode(const gcode::Position &offset);

} // namespace hexamill::validate
