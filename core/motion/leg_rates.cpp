// legRates(): the six legs in the lanes of one vector (AVX-512: one register; AVX2: two; the
// baseline: four SSE2 registers), the kernel chosen at run time as the batched IK's is. This
// unit is compiled with -ffp-contract=off (core/CMakeLists.txt): the AVX-512 kernel could use
// FMA, and each lane must round as the scalar loop (legRatesReference()) does, so that the
// planner's bounds and the checks' results stay bit for bit what they were.

#include "motion/leg_rates.h"

#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hexamill::motion {

namespace {

using Lanes = double __attribute__((vector_size(64)));

// (Vectors by reference only: returned or passed by value they would change the baseline
// kernel's ABI.)
[[gnu::always_inline]] inline void load(Lanes &x, const double (&v)[8])
{
    std::memcpy(&x, v, sizeof x);
}

[[gnu::always_inline]] inline void storeSix(const Lanes &x, LegVector &v)
{
    for (int k = 0; k < kLegCount; ++k)
        v[k] = x[k];
}

/// The operations of legRatesReference() in their order for each leg: R t as Eigen sums it
/// (the third row r20 t0 + (r21 t1 + r22 t2)), (arm + p) − b, w × arm + ṗ by the cross
/// product's formula, |L| = sqrt((x² + y²) + z²), L·L' / |L|.
[[gnu::always_inline]] inline void kernel(const LegLanes &g, const Eigen::Matrix3d &r,
                                          const Eigen::Vector3d &w, const PoseJet &jet,
                                          LegRates &out)
{
    Lanes tx, ty, tz, bx, by, bz;
    load(tx, g.tx);
    load(ty, g.ty);
    load(tz, g.tz);
    load(bx, g.bx);
    load(by, g.by);
    load(bz, g.bz);
    const Lanes ax = r(0, 0) * tx + r(0, 1) * ty + r(0, 2) * tz;
    const Lanes ay = r(1, 0) * tx + r(1, 1) * ty + r(1, 2) * tz;
    const Lanes az = r(2, 0) * tx + (r(2, 1) * ty + r(2, 2) * tz);
    const Lanes lx = (ax + jet.p.x()) - bx;
    const Lanes ly = (ay + jet.p.y()) - by;
    const Lanes lz = (az + jet.p.z()) - bz;
    const Lanes dx = (w.y() * az - w.z() * ay) + jet.dp.x();
    const Lanes dy = (w.z() * ax - w.x() * az) + jet.dp.y();
    const Lanes dz = (w.x() * ay - w.y() * ax) + jet.dp.z();
    const Lanes sq = (lx * lx + ly * ly) + lz * lz;
    Lanes l;
    for (int k = 0; k < 8; ++k)
        l[k] = std::sqrt(sq[k]); // (one vector sqrt: no errno in this unit)
    const Lanes dl = ((lx * dx + ly * dy) + lz * dz) / l;
    storeSix(l, out.l);
    storeSix(dl, out.dl);
    for (int k = 0; k < kLegCount; ++k)
        out.leg[std::size_t(k)] = Eigen::Vector3d(lx[k], ly[k], lz[k]);
}

using Kernel = void (*)(const LegLanes &, const Eigen::Matrix3d &, const Eigen::Vector3d &,
                        const PoseJet &, LegRates &);

void kernelBaseline(const LegLanes &g, const Eigen::Matrix3d &r, const Eigen::Vector3d &w,
                    const PoseJet &jet, LegRates &out)
{
    kernel(g, r, w, jet, out);
}

#if (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__))
#define HEXAMILL_LEG_RATES_X86
[[gnu::target("avx2")]] void kernelAvx2(const LegLanes &g, const Eigen::Matrix3d &r,
                                        const Eigen::Vector3d &w, const PoseJet &jet, LegRates &out)
{
    kernel(g, r, w, jet, out);
}

[[gnu::target("avx512f")]] void kernelAvx512(const LegLanes &g, const Eigen::Matrix3d &r,
                                             const Eigen::Vector3d &w, const PoseJet &jet,
                                             LegRates &out)
{
    kernel(g, r, w, jet, out);
}

int detectIsaLevel()
{
    __builtin_cpu_init();
    // GCC's checks include the OS's support (XCR0) for the wider registers.
    if (__builtin_cpu_supports("avx512f"))
        return 2;
    if (__builtin_cpu_supports("avx2"))
        return 1;
    return 0;
}
#else
int detectIsaLevel()
{
    return 0;
}
#endif

Kernel kernelFor(int level)
{
    switch (level) {
#ifdef HEXAMILL_LEG_RATES_X86
    case 2:
        return kernelAvx512;
    case 1:
        return kernelAvx2;
#endif
    default:
        return kernelBaseline;
    }
}

} // namespace

int legRatesIsaLevel()
{
    static const int level = detectIsaLevel();
    return level;
}

LegLanes legLanes(const LegGeometry &g)
{
    LegLanes out;
    for (int k = 0; k < 8; ++k) {
        const int i = k < kLegCount ? k : 0;
        out.tx[k] = g.platform[i].x();
        out.ty[k] = g.platform[i].y();
        out.tz[k] = g.platform[i].z();
        out.bx[k] = g.base[i].x();
        out.by[k] = g.base[i].y();
        out.bz[k] = g.base[i].z();
        out.tNorm[k] = g.platform[i].norm();
    }
    return out;
}

namespace {

void rates(Kernel kernel, const LegLanes &lanes, const PoseJet &jet, LegRates &out)
{
    Eigen::Matrix3d e;
    rotationAndEulerRate(jet.th, out.rotation, e);
    const Eigen::Vector3d w = e * jet.dth;
    kernel(lanes, out.rotation, w, jet, out);
}

} // namespace

void legRates(const LegLanes &lanes, const PoseJet &jet, LegRates &out)
{
    static const Kernel best = kernelFor(legRatesIsaLevel());
    rates(best, lanes, jet, out);
}

void legRates(const LegLanes &lanes, const PoseJet &jet, LegRates &out, int isaLevel)
{
    rates(kernelFor(std::clamp(isaLevel, 0, legRatesIsaLevel())), lanes, jet, out);
}

void legRates(const LegGeometry &g, const PoseJet &jet, LegRates &out)
{
    legRates(legLanes(g), jet, out);
}

} // namespace hexamill::motion
