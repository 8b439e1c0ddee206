#pragma once

/// Unit conventions of the core: lengths in mm, angles in rad, time in s. Degrees and inches
/// exist only at the boundaries (G-code, machine files, CLI, UI) and are converted here.

namespace hexamill {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kMmPerInch = 25.4;

/// [deg] -> [rad]
constexpr double degToRad(double deg)
{
    return deg * (kPi / 180.0);
}
/// [rad] -> [deg]
constexpr double radToDeg(double rad)
{
    return rad * (180.0 / kPi);
}

/// [rad] -> [deg] for an angle that came in as degrees (a file, a dialog) and is kept in
/// radians: the degrees it was given as, so that writing it out again gives the same text.
/// Exact for degrees of up to 15 significant digits (radToDeg(degToRad(d)) is not d for about
/// one value in eight); beyond that, the shortest of the degrees that give `rad`.
double degreesOf(double rad);

} // namespace hexamill
