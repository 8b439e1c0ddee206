#include "kinematics/ik_batch.h"

#include "common/fastmath.h"
#include "hexamill/kinematics/rotation.h"

#include <algorithm>
#include <cmath>

namespace hexamill {

namespace {

/// Per-leg constants of the kernel.
struct LegConstants
{
    double tx[6], ty[6], tz[6], bx[6], by[6], bz[6];
};

/// The kernel, written as a plain loop of independent lanes without branches (and with
/// restrict pointers, so that no alias checks are needed) so that the compiler vectorises it;
/// instantiated once per instruction set below.
[[gnu::always_inline]] inline void ikKernel(
    const LegConstants &g, const double *__restrict px, const double *__restrict py,
    const double *__restrict pz, const double *__restrict pa, const double *__restrict pb,
    const double *__restrict pc, double *__restrict l0, double *__restrict l1,
    double *__restrict l2, double *__restrict l3, double *__restrict l4, double *__restrict l5,
    std::size_t n)
{
    for (std::size_t k = 0; k < n; ++k) {
        double sa, ca, sb, cb, sc, cc;
        fastmath::sincosReduced(pa[k], sa, ca);
        fastmath::sincosReduced(pb[k], sb, cb);
        fastmath::sincosReduced(pc[k], sc, cc);
        const double r00 = cc * cb, r01 = cc * sb * sa - sc * ca, r02 = cc * sb * ca + sc * sa;
        const double r10 = sc * cb, r11 = sc * sb * sa + cc * ca, r12 = sc * sb * ca - cc * sa;
        const double r20 = -sb, r21 = cb * sa, r22 = cb * ca;
        const double x = px[k], y = py[k], z = pz[k];
        auto leg = [&](int i) {
            const double lx = r00 * g.tx[i] + r01 * g.ty[i] + r02 * g.tz[i] + x - g.bx[i];
            const double ly = r10 * g.tx[i] + r11 * g.ty[i] + r12 * g.tz[i] + y - g.by[i];
            const double lz = r20 * g.tx[i] + r21 * g.ty[i] + r22 * g.tz[i] + z - g.bz[i];
            return std::sqrt(lx * lx + ly * ly + lz * lz);
        };
        l0[k] = leg(0);
        l1[k] = leg(1);
        l2[k] = leg(2);
        l3[k] = leg(3);
        l4[k] = leg(4);
        l5[k] = leg(5);
    }
}

LegConstants constants(const LegGeometry &g)
{
    LegConstants c;
    for (int i = 0; i < 6; ++i) {
        c.tx[i] = g.platform[i].x();
        c.ty[i] = g.platform[i].y();
        c.tz[i] = g.platform[i].z();
        c.bx[i] = g.base[i].x();
        c.by[i] = g.base[i].y();
        c.bz[i] = g.base[i].z();
    }
    return c;
}

#define HEXAMILL_IK_ARGS \
    constants(g), p.x.data(), p.y.data(), p.z.data(), p.a.data(), p.b.data(), p.c.data(), out[0], \
        out[1], out[2], out[3], out[4], out[5], n

void ikBaseline(const LegGeometry &g, const PoseBatch &p, double *const *out, std::size_t n)
{
    ikKernel(HEXAMILL_IK_ARGS);
}

#if defined(__x86_64__) && defined(__GNUC__)
[[gnu::target("avx2,fma")]] void ikAvx2(const LegGeometry &g, const PoseBatch &p,
                                        double *const *out, std::size_t n)
{
    ikKernel(HEXAMILL_IK_ARGS);
}

bool haveAvx2()
{
    static const bool yes = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    return yes;
}
#endif

} // namespace

int ikBatchIsaLevel()
{
#if defined(__x86_64__) && defined(__GNUC__)
    return haveAvx2() ? 1 : 0;
#else
    return 0;
#endif
}

void inverseKinematicsBatch(const LegGeometry &g, const PoseBatch &poses, LegBatch &out)
{
    const std::size_t n = poses.size();
    // Angles outside the fast range (never in practice) go through the scalar path.
    bool inRange = true;
    for (const auto *v : {&poses.a, &poses.b, &poses.c})
        for (double x : *v)
            inRange = inRange && std::abs(x) <= fastmath::kSinCosRange;
    if (!inRange) {
        for (std::size_t k = 0; k < n; ++k) {
            const Pose p{{poses.x[k], poses.y[k], poses.z[k]},
                         {poses.a[k], poses.b[k], poses.c[k]}};
            const LegVector l = inverseKinematics(g, p);
            for (int i = 0; i < 6; ++i)
                out.length[i][k] = l[i];
        }
        return;
    }
    double *dst[6];
    for (int i = 0; i < 6; ++i)
        dst[i] = out.length[i].data();
#if defined(__x86_64__) && defined(__GNUC__)
    if (haveAvx2()) {
        ikAvx2(g, poses, dst, n);
        return;
    }
#endif
    ikBaseline(g, poses, dst, n);
}

} // namespace hexamill
