#include "hexamill/motion/legs.h"

#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"

#include <Eigen/Geometry>
#include <cmath>

namespace hexamill::motion {

LegJet legJet(const LegGeometry &g, const PoseJet &jet)
{
    double sn[3], cs[3];
    sinCos3(jet.th, sn, cs);
    const double sb = sn[1], cb = cs[1], sc = sn[2], cc = cs[2];
    Eigen::Matrix3d r, e;
    rotationAndEulerRate(sn, cs, r, e);
    // dE/du = ∂E/∂b · b' + ∂E/∂c · c'
    Eigen::Matrix3d dEdb, dEdc;
    dEdb << -cc * sb, 0.0, 0.0, -sc * sb, 0.0, 0.0, -cb, 0.0, 0.0;
    dEdc << -sc * cb, -cc, 0.0, cc * cb, -sc, 0.0, 0.0, 0.0, 0.0;
    const Eigen::Matrix3d de = dEdb * jet.dth.y() + dEdc * jet.dth.z();
    const Eigen::Vector3d w = e * jet.dth;
    const Eigen::Vector3d dw = de * jet.dth + e * jet.ddth;

    LegJet out;
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d arm = r * g.platform[i];
        const Eigen::Vector3d leg = arm + jet.p - g.base[i];
        const Eigen::Vector3d wxa = w.cross(arm);
        const Eigen::Vector3d dleg = wxa + jet.dp;
        const Eigen::Vector3d ddleg = dw.cross(arm) + w.cross(wxa) + jet.ddp;
        const double l = leg.norm();
        const double dl = leg.dot(dleg) / l;
        out.l[i] = l;
        out.dl[i] = dl;
        out.ddl[i] = (dleg.squaredNorm() + leg.dot(ddleg) - dl * dl) / l;
    }
    return out;
}

void legRates(const LegGeometry &g, const PoseJet &jet, LegRates &out)
{
    Eigen::Matrix3d e;
    rotationAndEulerRate(jet.th, out.rotation, e);
    const Eigen::Vector3d w = e * jet.dth;
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d arm = out.rotation * g.platform[i];
        const Eigen::Vector3d leg = arm + jet.p - g.base[i];
        const Eigen::Vector3d dleg = w.cross(arm) + jet.dp;
        const double l = leg.norm();
        out.l[i] = l;
        out.dl[i] = leg.dot(dleg) / l;
        out.leg[i] = leg;
    }
}

std::array<double, 3> rotationDerivativeBounds(const JetBounds &b)
{
    // Each factor R_k(θ_k(u)) has |R_k^(n)| = 1, so by Faà di Bruno
    //   |d R_k/du| ≤ g1, |d² R_k/du²| ≤ g1² + g2', |d³ R_k/du³| ≤ g1³ + 3 g1 g2' + g3'
    // with g1 = |θ_k'|, g2' = |θ_k''|, g3' = |θ_k'''|; the product rule over the three
    // factors gives the multinomial sums below.
    if (b.dth[1].isZero() && b.dth[2].isZero()) {
        // Angles linear in u (lines and arcs): the sums collapse to (Σ|θ_k'|)^n.
        const double s = b.dth[0].sum();
        return {s, s * s, s * s * s};
    }
    std::array<std::array<double, 4>, 3> g{};
    for (int k = 0; k < 3; ++k) {
        const double d1 = b.dth[0][k], d2 = b.dth[1][k], d3 = b.dth[2][k];
        g[k] = {1.0, d1, d1 * d1 + d2, d1 * d1 * d1 + 3.0 * d1 * d2 + d3};
    }
    std::array<double, 3> out{};
    const double factorial[4] = {1, 1, 2, 6};
    for (int n = 1; n <= 3; ++n) {
        double sum = 0.0;
        for (int a = 0; a <= n; ++a)
            for (int c = 0; a + c <= n; ++c) {
                const int bb = n - a - c;
                sum += factorial[n] / (factorial[a] * factorial[bb] * factorial[c]) * g[0][a]
                       * g[1][bb] * g[2][c];
            }
        out[n - 1] = sum;
    }
    return out;
}

LegCurvatureBounds legCurvatureBounds(const LegGeometry &g, const JetBounds &b,
                                      const LegVector &minLength)
{
    const std::array<double, 3> w = rotationDerivativeBounds(b);
    LegCurvatureBounds out;
    for (int i = 0; i < kLegCount; ++i) {
        const double t = g.platform[i].norm();
        const double l1 = b.dp[0] + w[0] * t; // |L'|
        const double l2 = b.dp[1] + w[1] * t; // |L''|
        const double l3 = b.dp[2] + w[2] * t; // |L'''|
        const double l = std::max(minLength[i], 1e-9);
        // l'' = (|L'|² − l'² + L·L'')/l  and  l''' = (3 L'·L'' + L·L''' − 3 l' l'')/l
        const double k2 = l1 * l1 / l + l2;
        const double k3 = 3.0 * l1 * l2 / l + l3 + 3.0 * l1 * k2 / l;
        out.d1Leg[i] = l1;
        out.d2[i] = k2;
        out.d3[i] = k3;
    }
    return out;
}

} // namespace hexamill::motion
