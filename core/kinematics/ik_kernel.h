#pragma once

// The batched IK kernel, shared by the translation units that compile it for different
// instruction sets (ik_batch.cpp: baseline and AVX2 + FMA; ik_batch_avx512.cpp: AVX-512).
// Everything here has internal linkage or is always inlined, so that no out-of-line copy built
// with one unit's instruction set can be picked by the linker for another unit's callers.

#include "common/fastmath.h"

#include <cmath>
#include <cstddef>

namespace hexamill {

/// Per-leg constants of the kernel.
struct IkLegConstants
{
    double tx[6], ty[6], tz[6], bx[6], by[6], bz[6];
};

/// The pose arrays in and the leg arrays out of one batch (structure of arrays).
struct IkBatchView
{
    const double *x, *y, *z, *a, *b, *c;
    double *l[6];
};

namespace {

/// The kernel, written as a plain loop of independent lanes without branches (and with
/// restrict pointers, so that no alias checks are needed) so that the compiler vectorises it;
/// instantiated once per instruction set.
[[gnu::always_inline]] inline void ikKernel(
    const IkLegConstants &g, const double *__restrict px, const double *__restrict py,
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

[[gnu::always_inline]] inline void ikKernel(const IkLegConstants &g, const IkBatchView &v,
                                            std::size_t n)
{
    ikKernel(g, v.x, v.y, v.z, v.a, v.b, v.c, v.l[0], v.l[1], v.l[2], v.l[3], v.l[4], v.l[5], n);
}

} // namespace

/// The AVX-512 kernel (ik_batch_avx512.cpp); call only when ikBatchHaveAvx512().
void ikBatchAvx512(const IkLegConstants &g, const IkBatchView &v, std::size_t n);

} // namespace hexamill
