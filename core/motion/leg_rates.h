#pragma once

#include "hexamill/motion/legs.h"

namespace hexamill::motion {

/// A leg geometry as eight lanes per coordinate (legs 0 to 5; lanes 6 and 7 repeat leg 0), the
/// form the vector kernels of legRates() load: made once per piece, not on every sample.
struct alignas(64) LegLanes
{
    double tx[8], ty[8], tz[8]; ///< t_i, platform frame [mm]
    double bx[8], by[8], bz[8]; ///< b_i, machine frame [mm]
    double tNorm[8];            ///< |t_i| [mm]
};
LegLanes legLanes(const LegGeometry &geometry);

/// legCurvatureBounds() with the arms' lengths |t_i| of the lanes and
/// rotationDerivativeBounds(bounds) given: the same values, without computing them again.
LegCurvatureBounds legCurvatureBounds(const LegLanes &lanes, const JetBounds &bounds,
                                      const std::array<double, 3> &rotationBounds,
                                      const LegVector &minLength);

/// legRates() from prepared lanes, with the best kernel this CPU has.
void legRates(const LegLanes &lanes, const PoseJet &jet, LegRates &out);
/// The same with the kernel of `isaLevel` (0 = baseline x86-64, 1 = AVX2, 2 = AVX-512F), or
/// the best this CPU has below it: for the tests that check every kernel.
void legRates(const LegLanes &lanes, const PoseJet &jet, LegRates &out, int isaLevel);
/// The kernel legRates() uses on this CPU (legRates()'s numbering).
int legRatesIsaLevel();

/// The six legs one at a time over Eigen vectors, as legRates() was before its kernels: the
/// reference they are tested against.
void legRatesReference(const LegGeometry &geometry, const PoseJet &jet, LegRates &out);

} // namespace hexamill::motion
