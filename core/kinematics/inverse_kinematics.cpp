#include "hexamill/kinematics/inverse_kinematics.h"

#include "common/fastmath.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"

#include <cmath>

namespace hexamill {

LegGeometry legGeometry(const MachineModel &machine, const Eigen::Vector3d &toolOffset)
{
    LegGeometry g;
    for (int i = 0; i < kLegCount; ++i) {
        g.base[i] = machine.baseJoints[i] + machine.machineOffset;
        g.platform[i] = machine.platformJoints[i] + toolOffset;
    }
    return g;
}

LegGeometry legGeometry(const MachineModel &machine)
{
    return legGeometry(machine, machine.toolOffset);
}

namespace {

using IkLanes = double __attribute__((vector_size(32)));

// The whole scalar IK in an AVX2 version too, chosen at load time: the sines and cosines in one
// register and the legs without the calls of rotationMatrix(). No FMA, so that every operation
// rounds as in the default version and as rotationMatrix() does: the lengths are bit for bit
// those of R·t + P − b with R = rotationMatrix(angles). ThreadSanitizer crashes on the ifunc
// resolver (see rotation.cpp): one generic version there.
#if defined(__SANITIZE_THREAD__)
#define HEXAMILL_IK_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HEXAMILL_IK_CLONES
#endif
#endif
#ifndef HEXAMILL_IK_CLONES
#define HEXAMILL_IK_CLONES [[gnu::target_clones("avx2", "default")]]
#endif

/// The lengths (and the leg vectors) one leg at a time: with the vectors (the Jacobian's
/// callers) lanes would only be taken apart again. `r` is R row by row.
[[gnu::always_inline]] inline void legsOneByOne(const LegGeometry &g, const double *r,
                                                const Eigen::Vector3d &p, double *lengths,
                                                LegFrame &frame)
{
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d &t = g.platform[i];
        const Eigen::Vector3d &b = g.base[i];
        const double ax = r[0] * t.x() + r[1] * t.y() + r[2] * t.z();
        const double ay = r[3] * t.x() + r[4] * t.y() + r[5] * t.z();
        const double az = r[6] * t.x() + r[7] * t.y() + r[8] * t.z();
        const double lx = ax + p.x() - b.x(), ly = ay + p.y() - b.y(), lz = az + p.z() - b.z();
        lengths[i] = std::sqrt(lx * lx + ly * ly + lz * lz);
        frame.arm[i] = {ax, ay, az};
        frame.leg[i] = {lx, ly, lz};
    }
    frame.rotation << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
}

/// The lengths with the six legs in two vectors of four lanes (legs 4 and 5 in the second, its
/// idle lanes a copy of leg 0), each lane with legsOneByOne's operations in their order.
[[gnu::always_inline]] inline void legsInLanes(const LegGeometry &g, const double *r,
                                               const Eigen::Vector3d &p, double *lengths)
{
    // Vectors by reference only: passed by value they would change the default clone's ABI.
    auto lanes = [](IkLanes &v, int h, auto &&value) {
        if (h == 0)
            v = IkLanes{value(0), value(1), value(2), value(3)};
        else
            v = IkLanes{value(4), value(5), value(0), value(0)};
    };
    for (int h = 0; h < 2; ++h) {
        IkLanes tx, ty, tz, bx, by, bz;
        lanes(tx, h, [&](int i) { return g.platform[i].x(); });
        lanes(ty, h, [&](int i) { return g.platform[i].y(); });
        lanes(tz, h, [&](int i) { return g.platform[i].z(); });
        lanes(bx, h, [&](int i) { return g.base[i].x(); });
        lanes(by, h, [&](int i) { return g.base[i].y(); });
        lanes(bz, h, [&](int i) { return g.base[i].z(); });
        const IkLanes ax = r[0] * tx + r[1] * ty + r[2] * tz;
        const IkLanes ay = r[3] * tx + r[4] * ty + r[5] * tz;
        const IkLanes az = r[6] * tx + r[7] * ty + r[8] * tz;
        const IkLanes lx = ax + p.x() - bx, ly = ay + p.y() - by, lz = az + p.z() - bz;
        const IkLanes sq = lx * lx + ly * ly + lz * lz;
        for (int k = 0; k < 4 && 4 * h + k < kLegCount; ++k)
            lengths[4 * h + k] = std::sqrt(sq[k]);
    }
}

HEXAMILL_IK_CLONES void legLengths(const LegGeometry &g, const Pose &pose, double *lengths,
                                   LegFrame *frame)
{
    // sinCos3(): the fast kernel four lanes wide in range, the library outside. Angles of a
    // milling machine are small: then the kernel needs no range reduction.
    double sn[3], cs[3];
    const double largest = pose.angles.cwiseAbs().maxCoeff();
    if (largest <= fastmath::kSinCosRange) {
        const IkLanes x = {pose.angles.x(), pose.angles.y(), pose.angles.z(), 0.0};
        IkLanes vs, vc;
        if (largest <= fastmath::kSinCosSmall)
            fastmath::sincosSmallKernel(x, vs, vc);
        else
            fastmath::sincosKernel(x, vs, vc);
        for (int i = 0; i < 3; ++i) {
            sn[i] = vs[i];
            cs[i] = vc[i];
        }
    } else {
        for (int i = 0; i < 3; ++i) {
            sn[i] = std::sin(pose.angles[i]);
            cs[i] = std::cos(pose.angles[i]);
        }
    }
    // rotationMatrix()'s entries, in its order of operations.
    const double sa = sn[0], ca = cs[0], sb = sn[1], cb = cs[1], sc = sn[2], cc = cs[2];
    const double r[9] = {cc * cb,
                         cc * sb * sa - sc * ca,
                         cc * sb * ca + sc * sa,
                         sc * cb,
                         sc * sb * sa + cc * ca,
                         sc * sb * ca - cc * sa,
                         -sb,
                         cb * sa,
                         cb * ca};
    if (frame)
        legsOneByOne(g, r, pose.position, lengths, *frame);
    else
        legsInLanes(g, r, pose.position, lengths);
}

} // namespace

LegVector inverseKinematics(const LegGeometry &g, const Pose &pose, LegFrame *frame)
{
    LegVector lengths;
    legLengths(g, pose, lengths.data(), frame);
    return lengths;
}

LegVector inverseKinematics(const MachineModel &machine, const Pose &pose, LegFrame *frame)
{
    return inverseKinematics(legGeometry(machine), pose, frame);
}

} // namespace hexamill
