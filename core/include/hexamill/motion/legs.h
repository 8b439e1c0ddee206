#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/motion/curve.h"

namespace hexamill::motion {

/// Leg lengths and their derivatives with respect to a curve parameter u, exact.
struct LegJet
{
    LegVector l;   ///< [mm]
    LegVector dl;  ///< dl/du
    LegVector ddl; ///< d²l/du²
};

/// l, dl/du, d²l/du² of the six legs at a pose jet.
LegJet legJet(const LegGeometry &geometry, const PoseJet &jet);

/// Leg lengths and rates (no second derivatives), with the rotation and the leg vectors:
/// what the planner's and the validator's samples need, at about half the cost of legJet().
struct LegRates
{
    LegVector l, dl;
    Eigen::Matrix3d rotation;
    std::array<Eigen::Vector3d, 6> leg; ///< L_i [mm]
};
void legRates(const LegGeometry &geometry, const PoseJet &jet, LegRates &out);

/// Bounds of |d^k (R(θ(u)) t)/du^k| / |t| for k = 1, 2, 3 over a curve with the given
/// angle-derivative bounds (R = Rz Ry Rx; product rule on the three factor rotations).
std::array<double, 3> rotationDerivativeBounds(const JetBounds &bounds);

/// Upper bounds over a piece of |l''| and |l'''| of each leg, from the curve's derivative
/// bounds and a lower bound of the leg length on the piece.
struct LegCurvatureBounds
{
    LegVector d2;    ///< ≥ |d²l_i/du²| on the piece
    LegVector d3;    ///< ≥ |d³l_i/du³| on the piece
    LegVector d1Leg; ///< ≥ |dL_i/du| (leg vector), also ≥ |dl_i/du|
};
LegCurvatureBounds legCurvatureBounds(const LegGeometry &geometry, const JetBounds &bounds,
                                      const LegVector &minLength);

} // namespace hexamill::motion
