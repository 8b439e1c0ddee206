#include "hexamill/motion/legs.h"

#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"
#include "motion/leg_rates.h"

#include <Eigen/Geometry>
#include <cmath>

namespace hexamill::motion {

namespace {

using JetLanes = double __attribute__((vector_size(32)));

// The legs of legJet() also in an AVX2 version, chosen at load time. No FMA, so that every
// operation rounds as in the default version. ThreadSanitizer crashes on the ifunc resolver
// (see rotation.cpp): one generic version there.
#if defined(__SANITIZE_THREAD__)
#define HEXAMILL_JET_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HEXAMILL_JET_CLONES
#endif
#endif
#ifndef HEXAMILL_JET_CLONES
#define HEXAMILL_JET_CLONES [[gnu::target_clones("avx2", "default")]]
#endif

/// The six legs of legJet() in two vectors of four lanes (legs 4 and 5 in the second, its idle
/// lanes a copy of leg 0), with the operations of the Eigen expressions they replace in their
/// order (r·t as Eigen sums it, (arm + p) − b, the cross products' formula, (x² + y²) + z² ...):
/// the same results bit for bit, for the six legs at once instead of one leg per loop turn.
HEXAMILL_JET_CLONES void legJetLanes(const LegGeometry &g, const Eigen::Matrix3d &r,
                                     const PoseJet &jet, const Eigen::Vector3d &w,
                                     const Eigen::Vector3d &dw, LegJet &out)
{
    // Vectors by reference only: passed by value they would change the default clone's ABI.
    auto lanes = [](JetLanes &v, int h, auto &&value) {
        if (h == 0)
            v = JetLanes{value(0), value(1), value(2), value(3)};
        else
            v = JetLanes{value(4), value(5), value(0), value(0)};
    };
    for (int h = 0; h < 2; ++h) {
        JetLanes tx, ty, tz, bx, by, bz;
        lanes(tx, h, [&](int i) { return g.platform[i].x(); });
        lanes(ty, h, [&](int i) { return g.platform[i].y(); });
        lanes(tz, h, [&](int i) { return g.platform[i].z(); });
        lanes(bx, h, [&](int i) { return g.base[i].x(); });
        lanes(by, h, [&](int i) { return g.base[i].y(); });
        lanes(bz, h, [&](int i) { return g.base[i].z(); });
        const JetLanes ax = r(0, 0) * tx + r(0, 1) * ty + r(0, 2) * tz;
        const JetLanes ay = r(1, 0) * tx + r(1, 1) * ty + r(1, 2) * tz;
        // (Eigen 3.4 sums the third row of a 3×3 product as r20 t0 + (r21 t1 + r22 t2).)
        const JetLanes az = r(2, 0) * tx + (r(2, 1) * ty + r(2, 2) * tz);
        const JetLanes lx = (ax + jet.p.x()) - bx, ly = (ay + jet.p.y()) - by,
                       lz = (az + jet.p.z()) - bz;
        // w × arm, then + ṗ
        const JetLanes cx = w.y() * az - w.z() * ay, cy = w.z() * ax - w.x() * az,
                       cz = w.x() * ay - w.y() * ax;
        const JetLanes dx = cx + jet.dp.x(), dy = cy + jet.dp.y(), dz = cz + jet.dp.z();
        // dw × arm + w × (w × arm) + p̈
        const JetLanes ddx
            = ((dw.y() * az - dw.z() * ay) + (w.y() * cz - w.z() * cy)) + jet.ddp.x();
        const JetLanes ddy
            = ((dw.z() * ax - dw.x() * az) + (w.z() * cx - w.x() * cz)) + jet.ddp.y();
        const JetLanes ddz
            = ((dw.x() * ay - dw.y() * ax) + (w.x() * cy - w.y() * cx)) + jet.ddp.z();
        const JetLanes sq = (lx * lx + ly * ly) + lz * lz;
        JetLanes l;
        for (int k = 0; k < 4; ++k)
            l[k] = std::sqrt(sq[k]);
        const JetLanes dl = ((lx * dx + ly * dy) + lz * dz) / l;
        const JetLanes ddl
            = (((dx * dx + dy * dy) + dz * dz) + ((lx * ddx + ly * ddy) + lz * ddz) - dl * dl) / l;
        for (int k = 0; k < 4 && 4 * h + k < kLegCount; ++k) {
            out.l[4 * h + k] = l[k];
            out.dl[4 * h + k] = dl[k];
            out.ddl[4 * h + k] = ddl[k];
        }
    }
}

} // namespace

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
    legJetLanes(g, r, jet, w, dw, out);
    return out;
}

void legRatesReference(const LegGeometry &g, const PoseJet &jet, LegRates &out)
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
        out.leg[std::size_t(i)] = leg;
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
    // The multinomial coefficients n! / (a! (n−a−c)! c!), small integers, exact as doubles: the
    // same values the factorials' quotient gave, without three divisions per term.
    constexpr double multinomial[4][4][4] = {
        {{1, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}},
        {{1, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}},
        {{1, 2, 1, 0}, {2, 2, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 0}},
        {{1, 3, 3, 1}, {3, 6, 3, 0}, {3, 3, 0, 0}, {1, 0, 0, 0}},
    };
    for (int n = 1; n <= 3; ++n) {
        double sum = 0.0;
        for (int a = 0; a <= n; ++a)
            for (int c = 0; a + c <= n; ++c) {
                const int bb = n - a - c;
                sum += multinomial[n][a][c] * g[0][a] * g[1][bb] * g[2][c];
            }
        out[n - 1] = sum;
    }
    return out;
}

LegCurvatureBounds legCurvatureBounds(const LegGeometry &g, const JetBounds &b,
                                      const LegVector &minLength)
{
    return legCurvatureBounds(legLanes(g), b, rotationDerivativeBounds(b), minLength);
}

LegCurvatureBounds legCurvatureBounds(const LegLanes &lanes, const JetBounds &b,
                                      const std::array<double, 3> &w, const LegVector &minLength)
{
    LegCurvatureBounds out;
    for (int i = 0; i < kLegCount; ++i) {
        const double t = lanes.tNorm[i];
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
