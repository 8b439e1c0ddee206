#include "kinematics/ik_batch.h"

#include "hexamill/kinematics/rotation.h"
#include "kinematics/ik_kernel.h"

#include <algorithm>
#include <cmath>

namespace hexamill {

namespace {

IkLegConstants constants(const LegGeometry &g)
{
    IkLegConstants c;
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

void ikBaseline(const IkLegConstants &g, const IkBatchView &v, std::size_t n)
{
    ikKernel(g, v, n);
}

#if defined(HEXAMILL_IK_X86_KERNELS)
[[gnu::target("avx2,fma")]] void ikAvx2(const IkLegConstants &g, const IkBatchView &v,
                                        std::size_t n)
{
    ikKernel(g, v, n);
}

int detectIsaLevel()
{
    __builtin_cpu_init();
    // GCC's checks include the OS's support (XCR0): AVX-512 needs the kernel to save the
    // opmask and upper ZMM state.
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")
        && __builtin_cpu_supports("avx512vl"))
        return 2;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        return 1;
    return 0;
}
#else
int detectIsaLevel()
{
    return 0;
}
#endif

/// Whether every angle is in the kernel's sincos range (always in practice): a reduction that
/// vectorises, unlike a short-circuit test.
bool anglesInRange(const PoseBatch &poses)
{
    int outside = 0;
    for (const auto *v : {&poses.a, &poses.b, &poses.c})
        for (double x : *v)
            outside |= int(!(std::abs(x) <= fastmath::kSinCosRange));
    return outside == 0;
}

} // namespace

int ikBatchIsaLevel()
{
    static const int level = detectIsaLevel();
    return level;
}

void inverseKinematicsBatch(const LegGeometry &g, const PoseBatch &poses, LegBatch &out)
{
    inverseKinematicsBatch(g, poses, out, ikBatchIsaLevel());
}

void inverseKinematicsBatch(const LegGeometry &g, const PoseBatch &poses, LegBatch &out,
                            int isaLevel)
{
    const std::size_t n = poses.size();
    if (!anglesInRange(poses)) {
        // Angles outside the fast range (never in practice) go through the scalar path.
        for (std::size_t k = 0; k < n; ++k) {
            const Pose p{{poses.x[k], poses.y[k], poses.z[k]},
                         {poses.a[k], poses.b[k], poses.c[k]}};
            const LegVector l = inverseKinematics(g, p);
            for (int i = 0; i < 6; ++i)
                out.length[i][k] = l[i];
        }
        return;
    }
    IkBatchView v{poses.x.data(),
                  poses.y.data(),
                  poses.z.data(),
                  poses.a.data(),
                  poses.b.data(),
                  poses.c.data(),
                  {}};
    for (int i = 0; i < 6; ++i)
        v.l[i] = out.length[i].data();
    const IkLegConstants c = constants(g);
    switch (std::clamp(isaLevel, 0, ikBatchIsaLevel())) {
#if defined(HEXAMILL_IK_X86_KERNELS)
    case 2:
        return ikBatchAvx512(c, v, n);
    case 1:
        return ikAvx2(c, v, n);
#endif
    default:
        return ikBaseline(c, v, n);
    }
}

} // namespace hexamill
