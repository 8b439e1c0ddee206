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

HEXAMILL_IK_CLONES void legLengths(const LegGeometry &g, const Pose &pose, double *lengths,
                                   LegFrame *frame)
{
    // sinCos3(): the fast kernel four lanes wide in range, the library outside.
    // Angles of a milling machine are small: then the kernel needs no range reduction.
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
    const double r00 = cc * cb, r01 = cc * sb * sa - sc * ca, r02 = cc * sb * ca + sc * sa;
    const double r10 = sc * cb, r11 = sc * sb * sa + cc * ca, r12 = sc * sb * ca - cc * sa;
    const double r20 = -sb, r21 = cb * sa, r22 = cb * ca;
    const double px = pose.position.x(), py = pose.position.y(), pz = pose.position.z();
    // The six legs in two vectors of four lanes (legs 4 and 5 in the second, its idle lanes a
    // copy of leg 0), each lane with the scalar formula's operations in its order. Vectors by
    // reference only: passed by value they would change the default clone's ABI.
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
        const IkLanes ax = r00 * tx + r01 * ty + r02 * tz;
        const IkLanes ay = r10 * tx + r11 * ty + r12 * tz;
        const IkLanes az = r20 * tx + r21 * ty + r22 * tz;
        const IkLanes lx = ax + px - bx, ly = ay + py - by, lz = az + pz - bz;
        const IkLanes sq = lx * lx + ly * ly + lz * lz;
        for (int k = 0; k < 4 && 4 * h + k < kLegCount; ++k) {
            const int i = 4 * h + k;
            lengths[i] = std::sqrt(sq[k]);
            if (frame) {
                frame->arm[i] = {ax[k], ay[k], az[k]};
                frame->leg[i] = {lx[k], ly[k], lz[k]};
            }
        }
    }
    if (frame)
        frame->rotation << r00, r01, r02, r10, r11, r12, r20, r21, r22;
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
