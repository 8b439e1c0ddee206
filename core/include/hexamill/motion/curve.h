#pragma once

#include "hexamill/machine/pose.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace hexamill::motion {

/// Pose along a curve and its derivatives with respect to the curve parameter u.
/// Position in mm, angles (a, b, c) in rad. `order` says how many derivatives are valid.
struct PoseJet
{
    Eigen::Vector3d p, dp, ddp;    ///< tool tip and its 1st/2nd derivative w.r.t. u
    Eigen::Vector3d th, dth, ddth; ///< angles and their 1st/2nd derivative w.r.t. u
};

/// Upper bounds over a whole curve (or part of it) of the magnitudes of the 1st to 3rd
/// derivatives of the position [mm/u^k], and of the angle derivatives expressed as
/// per-axis magnitudes |dθ_k/du|, |d²θ_k/du²|, |d³θ_k/du³| [rad/u^k].
struct JetBounds
{
    std::array<double, 3> dp{};           ///< |P'|, |P''|, |P'''|
    std::array<Eigen::Vector3d, 3> dth{}; ///< per axis |θ'|, |θ''|, |θ'''|
};

/// A straight line or circular/helical arc in the tool tip, with angles linear in the
/// parameter. The parameter u runs over [0, length]: u is the tool-tip path length [mm], or,
/// for a rotary-only move, the Euclidean length of the angle change [deg] (LinuxCNC's rule
/// for feeds of rotary-only moves).
struct Curve
{
    enum class Kind : std::uint8_t { Line, Arc };

    Kind kind = Kind::Line;
    bool rotaryOnly = false;
    double length = 0.0; ///< parameter length [mm, or deg when rotaryOnly]

    Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();   ///< [mm]
    Eigen::Vector3d th0 = Eigen::Vector3d::Zero(), th1 = Eigen::Vector3d::Zero(); ///< [rad]

    // Arc: p(φ) = centre + ρ (cos φ e1 + sin φ e2) + (rise · φ / sweep) n, φ ∈ [0, sweep]
    // (sweep signed: positive is counter-clockwise about n).
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< [mm], in the start's plane
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(),
                    n = Eigen::Vector3d::UnitZ();
    double radius = 0.0; ///< ρ [mm]
    double sweep = 0.0;  ///< [rad], signed
    double rise = 0.0;   ///< helix travel along n over the whole arc [mm]

    /// Pose and its first two derivatives at u (clamped to [0, length]).
    PoseJet jet(double u) const;
    /// Bounds of the derivatives over the whole curve (exact constants for lines and arcs).
    JetBounds bounds() const;
    /// Tool tip at u.
    Eigen::Vector3d position(double u) const;
    /// Angles at u [rad] (linear in u).
    Eigen::Vector3d angles(double u) const
    {
        return length > 0.0 ? Eigen::Vector3d(th0 + (th1 - th0) * std::clamp(u / length, 0.0, 1.0))
                            : th0;
    }
};

/// A quintic Hermite blend between two curves (G64): matches pose, first and second
/// derivatives at both ends, so leg lengths stay C² across the corner. u ∈ [0, 1].
struct Blend
{
    /// Coefficients c_0..c_5 of p(u) = Σ c_k u^k and θ(u) = Σ d_k u^k.
    std::array<Eigen::Vector3d, 6> pc{};
    std::array<Eigen::Vector3d, 6> thc{};

    /// The blend from jet `a` (end side) to jet `b` (start side); the jets' derivatives are
    /// with respect to the curves' own parameters and are rescaled by `scaleA`/`scaleB`
    /// (du_curve/du_blend at each end).
    static Blend fromJets(const PoseJet &a, double scaleA, const PoseJet &b, double scaleB);

    PoseJet jet(double u) const;
    Eigen::Vector3d position(double u) const;
    Eigen::Vector3d angles(double u) const;
    JetBounds bounds() const; ///< over u ∈ [0, 1] (Bernstein control-point bounds)
};

/// The G64 corner blend from `from` (trimmed by trimFrom at its end) to `to` (trimmed by
/// trimTo at its start). Both end tangents are scaled by the chord between the trim points, so
/// du_curve/du_blend = blendScale(...) at both ends.
Blend makeCornerBlend(const Curve &from, double trimFrom, const Curve &to, double trimTo);
double blendScale(const Curve &from, double trimFrom, const Curve &to, double trimTo);

} // namespace hexamill::motion
