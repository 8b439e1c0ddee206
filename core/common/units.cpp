#include "hexamill/common/units.h"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace hexamill {

double degreesOf(double rad)
{
    // rad came from degToRad(d): d is within a few ulps of radToDeg(rad). Of those neighbours
    // that convert back to rad exactly, the shortest text is what a person (or a program
    // printing shortest round-trip text) wrote; ties go to the one nearest radToDeg(rad).
    const double nearest = radToDeg(rad);
    if (!std::isfinite(nearest))
        return nearest;
    double best = nearest;
    std::size_t bestLength = std::numeric_limits<std::size_t>::max();
    double bestDistance = 0.0;
    double below = nearest, above = nearest;
    for (int step = 0; step <= 4; ++step) {
        for (const double d : {below, above}) {
            if (degToRad(d) != rad)
                continue;
            char buf[32];
            const auto r = std::to_chars(buf, buf + sizeof buf, d);
            const auto length = static_cast<std::size_t>(r.ptr - buf);
            const double distance = std::abs(d - nearest);
            if (length < bestLength || (length == bestLength && distance < bestDistance)) {
                best = d;
                bestLength = length;
                bestDistance = distance;
            }
        }
        below = std::nextafter(below, -std::numeric_limits<double>::infinity());
        above = std::nextafter(above, std::numeric_limits<double>::infinity());
    }
    return best;
}

} // namespace hexamill
