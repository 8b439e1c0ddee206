#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"

#include <array>
#include <cstddef>
#include <vector>

namespace hexamill {

/// Many poses in structure-of-arrays form (mm, rad), for the batched inverse kinematics.
struct PoseBatch
{
    explicit PoseBatch(std::size_t n = 0) { resize(n); }
    void resize(std::size_t n)
    {
        for (auto *v : {&x, &y, &z, &a, &b, &c})
            v->assign(n, 0.0);
    }
    std::size_t size() const { return x.size(); }
    void set(std::size_t i, const Pose &p)
    {
        x[i] = p.position.x();
        y[i] = p.position.y();
        z[i] = p.position.z();
        a[i] = p.angles.x();
        b[i] = p.angles.y();
        c[i] = p.angles.z();
    }
    std::vector<double> x, y, z, a, b, c;
};

/// Six leg lengths per pose, one array per leg [mm].
struct LegBatch
{
    explicit LegBatch(std::size_t n = 0)
    {
        for (auto &l : length)
            l.assign(n, 0.0);
    }
    std::array<std::vector<double>, 6> length;
};

/// Leg lengths of every pose of the batch: the same equations as inverseKinematics(), several
/// poses per SIMD register (vectorised sincos and sqrt), with AVX2+FMA or AVX-512 chosen at run
/// time when the CPU has it. `out` must be as large as `poses`.
void inverseKinematicsBatch(const LegGeometry &geometry, const PoseBatch &poses, LegBatch &out);
/// The same with the kernel of `isaLevel` (ikBatchIsaLevel()'s numbering), or the best this CPU
/// has below it: for tests that check every kernel against the scalar path.
void inverseKinematicsBatch(const LegGeometry &geometry, const PoseBatch &poses, LegBatch &out,
                            int isaLevel);

/// Which kernel the batch uses on this CPU: 0 = baseline x86-64 (SSE2), 1 = AVX2 + FMA,
/// 2 = AVX-512 (F, DQ, VL).
int ikBatchIsaLevel();

} // namespace hexamill
