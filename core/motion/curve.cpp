#include "hexamill/motion/curve.h"

#include <algorithm>
#include <cmath>

namespace hexamill::motion {

namespace {

/// Arc angle and radius at parameter u.
struct ArcPoint
{
    double phi, rho;
};

} // namespace

Eigen::Vector3d Curve::position(double u) const
{
    if (kind == Kind::Line) {
        if (length <= 0.0)
            return p0;
        const double f = std::clamp(u / length, 0.0, 1.0);
        return p0 + (p1 - p0) * f;
    }
    return jet(u).p;
}

PoseJet Curve::jet(double u) const
{
    PoseJet j;
    const double invLen = length > 0.0 ? 1.0 / length : 0.0;
    const double f = std::clamp(u * invLen, 0.0, 1.0);
    j.th = th0 + (th1 - th0) * f;
    j.dth = (th1 - th0) * invLen;
    j.ddth.setZero();
    if (kind == Kind::Line) {
        j.p = p0 + (p1 - p0) * f;
        j.dp = (p1 - p0) * invLen;
        j.ddp.setZero();
        return j;
    }
    // Arc (spiral when the end radius differs from the start's, as LinuxCNC does within its
    // tolerance): ρ(φ) = radius + drho·φ/sweep. φ is linear in u.
    const double phi = sweep * f;
    const double dphi = sweep * invLen;
    const double rhoEnd = (p1 - centre - ((p1 - centre).dot(n)) * n).norm();
    const double drhoDphi = sweep != 0.0 ? (rhoEnd - radius) / sweep : 0.0;
    const double rho = radius + drhoDphi * phi;
    const double c = std::cos(phi), s = std::sin(phi);
    const Eigen::Vector3d radial = c * e1 + s * e2;
    const Eigen::Vector3d tangent = -s * e1 + c * e2;
    const double risePerPhi = sweep != 0.0 ? rise / sweep : 0.0;
    j.p = centre + rho * radial + (risePerPhi * phi) * n;
    // d/dφ: drho·radial + ρ·tangent + risePerPhi·n;  d²/dφ²: 2 drho·tangent − ρ·radial.
    j.dp = (drhoDphi * radial + rho * tangent + risePerPhi * n) * dphi;
    j.ddp = (2.0 * drhoDphi * tangent - rho * radial) * (dphi * dphi);
    return j;
}

JetBounds Curve::bounds() const
{
    JetBounds b;
    const double invLen = length > 0.0 ? 1.0 / length : 0.0;
    b.dth[0] = ((th1 - th0) * invLen).cwiseAbs();
    b.dth[1].setZero();
    b.dth[2].setZero();
    if (kind == Kind::Line) {
        b.dp = {(p1 - p0).norm() * invLen, 0.0, 0.0};
        return b;
    }
    const double rhoEnd = (p1 - centre - ((p1 - centre).dot(n)) * n).norm();
    const double drho = sweep != 0.0 ? std::abs((rhoEnd - radius) / sweep) : 0.0;
    const double rhoMax = std::max(radius, rhoEnd);
    const double dphi = std::abs(sweep) * invLen;
    b.dp[0] = (drho + rhoMax) * dphi + std::abs(rise) * invLen;
    b.dp[1] = (2.0 * drho + rhoMax) * dphi * dphi;
    b.dp[2] = (3.0 * drho + rhoMax) * dphi * dphi * dphi;
    return b;
}

Blend Blend::fromJets(const PoseJet &a, double scaleA, const PoseJet &b, double scaleB)
{
    Blend blend;
    auto hermite
        = [](const Eigen::Vector3d &p0, const Eigen::Vector3d &v0, const Eigen::Vector3d &a0,
             const Eigen::Vector3d &p1, const Eigen::Vector3d &v1, const Eigen::Vector3d &a1,
             std::array<Eigen::Vector3d, 6> &c) {
              const Eigen::Vector3d d = p1 - p0;
              c[0] = p0;
              c[1] = v0;
              c[2] = 0.5 * a0;
              c[3] = 10.0 * d - 6.0 * v0 - 4.0 * v1 - 0.5 * (3.0 * a0 - a1);
              c[4] = -15.0 * d + 8.0 * v0 + 7.0 * v1 + 0.5 * (3.0 * a0 - 2.0 * a1);
              c[5] = 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * (a0 - a1);
          };
    hermite(a.p, a.dp * scaleA, a.ddp * (scaleA * scaleA), b.p, b.dp * scaleB,
            b.ddp * (scaleB * scaleB), blend.pc);
    hermite(a.th, a.dth * scaleA, a.ddth * (scaleA * scaleA), b.th, b.dth * scaleB,
            b.ddth * (scaleB * scaleB), blend.thc);
    return blend;
}

Eigen::Vector3d Blend::position(double u) const
{
    Eigen::Vector3d p = pc[5];
    for (int k = 4; k >= 0; --k)
        p = p * u + pc[k];
    return p;
}

Eigen::Vector3d Blend::angles(double u) const
{
    Eigen::Vector3d a = thc[5];
    for (int k = 4; k >= 0; --k)
        a = a * u + thc[k];
    return a;
}

PoseJet Blend::jet(double u) const
{
    PoseJet j;
    auto eval = [u](const std::array<Eigen::Vector3d, 6> &c, Eigen::Vector3d &v,
                    Eigen::Vector3d &dv, Eigen::Vector3d &ddv) {
        v = c[5];
        dv = 5.0 * c[5];
        ddv = 20.0 * c[5];
        for (int k = 4; k >= 0; --k) {
            v = v * u + c[k];
            if (k >= 1)
                dv = dv * u + double(k) * c[k];
            if (k >= 2)
                ddv = ddv * u + double(k * (k - 1)) * c[k];
        }
    };
    eval(pc, j.p, j.dp, j.ddp);
    eval(thc, j.th, j.dth, j.ddth);
    return j;
}

JetBounds Blend::bounds() const
{
    // The derivatives are polynomials of degree 4, 3 and 2 on [0, 1]. A polynomial curve lies in
    // the convex hull of its Bernstein control points, so the largest control point bounds it:
    // b_k = Σ_{j≤k} C(k, j) / C(n, j) · a_j for the power coefficients a_j.
    static constexpr double kBinom[6][6]
        = {{1, 0, 0, 0, 0, 0}, {1, 1, 0, 0, 0, 0}, {1, 2, 1, 0, 0, 0},
           {1, 3, 3, 1, 0, 0}, {1, 4, 6, 4, 1, 0}, {1, 5, 10, 10, 5, 1}};
    JetBounds b;
    for (int order = 1; order <= 3; ++order) {
        const int n = 5 - order; // degree of the derivative
        std::array<Eigen::Vector3d, 6> ap{}, at{};
        for (int j = 0; j <= n; ++j) {
            double factor = 1.0;
            for (int m = 1; m <= order; ++m)
                factor *= double(j + m);
            ap[j] = factor * pc[j + order];
            at[j] = factor * thc[j + order];
        }
        double pMax = 0.0;
        Eigen::Vector3d thMax = Eigen::Vector3d::Zero();
        for (int k = 0; k <= n; ++k) {
            Eigen::Vector3d bp = Eigen::Vector3d::Zero(), bt = Eigen::Vector3d::Zero();
            for (int j = 0; j <= k; ++j) {
                const double w = kBinom[k][j] / kBinom[n][j];
                bp += w * ap[j];
                bt += w * at[j];
            }
            pMax = std::max(pMax, bp.norm());
            thMax = thMax.cwiseMax(bt.cwiseAbs());
        }
        b.dp[order - 1] = pMax;
        b.dth[order - 1] = thMax;
    }
    return b;
}

double blendScale(const Curve &from, double trimFrom, const Curve &to, double trimTo)
{
    return (to.position(trimTo) - from.position(from.length - trimFrom)).norm();
}

Blend makeCornerBlend(const Curve &from, double trimFrom, const Curve &to, double trimTo)
{
    const double scale = blendScale(from, trimFrom, to, trimTo);
    return Blend::fromJets(from.jet(from.length - trimFrom), scale, to.jet(trimTo), scale);
}

} // namespace hexamill::motion
