#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/curve.h"
#include "hexamill/motion/planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace hexamill::validate {

/// Mounting axes of the joints: the leg directions at the home pose, in the base frame (for
/// the universal joints) and in the platform frame (for the spherical joints).
struct JointAxes
{
    std::array<Eigen::Vector3d, 6> base;
    std::array<Eigen::Vector3d, 6> platform;
};
JointAxes jointAxes(const MachineModel &machine);

/// Per-leg joint angles [rad] at a pose: between the leg and each joint's mounting axis.
void jointAngles(const LegGeometry &geometry, const JointAxes &axes, const Pose &pose,
                 LegVector &baseAngle, LegVector &platformAngle, LegVector *lengths = nullptr);

/// What the checks found on one piece of the path. Extremes are over the whole piece:
/// violations cannot hide between the evaluated points (each check subdivides until a bound
/// proves the limit holds, or a point violates it, or the interval is below 1 µm).
struct PieceCheck
{
    LegVector minLength, maxLength; ///< extremes found at evaluated points [mm]
    std::array<bool, 6> overStroke{}, underStroke{};
    /// Cosines of the largest joint angles found (what the checks compare; the angles are
    /// maxBaseAngle() and maxPlatformAngle(), computed on demand).
    LegVector minCosBase, minCosPlatform;
    std::array<bool, 6> baseJointOver{}, platformJointOver{};
    LegVector maxRate; ///< max |dl/du| found (times the feed: programmed leg rate)
    std::array<bool, 6> rateOver{};
    Eigen::Vector3d envelopeMin, envelopeMax; ///< tool tip over the evaluated points [mm]
    Eigen::Vector3d anglesMin, anglesMax;     ///< [rad]
    double minMargin = 0.0; ///< min over legs of the distance to a stroke end (< 0 violated)
    int evaluations = 0;

    double maxBaseAngle(int leg) const { return cosineToAngle(minCosBase[leg]); }
    double maxPlatformAngle(int leg) const { return cosineToAngle(minCosPlatform[leg]); }
    static double cosineToAngle(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }
};

struct CheckLimits
{
    std::array<double, 6> strokeMin{}, strokeMax{};
    double baseMaxRad = 0.0, platformMaxRad = 0.0;
    /// cos(baseMaxRad), cos(platformMaxRad): set by setJointLimits() (NaN: computed per call).
    double cosBaseMax = std::numeric_limits<double>::quiet_NaN();
    double cosPlatformMax = std::numeric_limits<double>::quiet_NaN();
    /// Programmed-rate check (strict mode): feed in parameter units per second, 0 = off.
    double feed = 0.0;
    std::array<double, 6> maxRate{};

    void setJointLimits(double baseRad, double platformRad)
    {
        baseMaxRad = baseRad;
        platformMaxRad = platformRad;
        cosBaseMax = std::cos(baseRad);
        cosPlatformMax = std::cos(platformRad);
    }
};

/// Checks one piece [u0, u1] of a curve given by `jet`, with the curve's derivative bounds.
PieceCheck checkPiece(const LegGeometry &geometry, const JointAxes &axes,
                      const std::function<motion::PoseJet(double)> &jet,
                      const motion::JetBounds &bounds, double u0, double u1,
                      const CheckLimits &limits);

/// The same, starting from samples already taken on the piece (at least two: the first at u0,
/// the last at u1, increasing), as the planner hands them to a motion::PieceChecker.
/// `rotationBounds` and `curvature`, when given, are what the function would compute from
/// `bounds` and the samples (PieceVisit carries them).
PieceCheck checkPiece(const LegGeometry &geometry, const JointAxes &axes,
                      const std::function<motion::PoseJet(double)> &jet,
                      const motion::JetBounds &bounds, const motion::PieceSample *samples,
                      std::size_t sampleCount, const CheckLimits &limits,
                      const std::array<double, 3> *rotationBounds = nullptr,
                      const motion::LegCurvatureBounds *curvature = nullptr);

} // namespace hexamill::validate
