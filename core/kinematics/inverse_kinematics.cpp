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
    // Written out per component: this is the hot path of validation and simulation.
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d &t = g.platform[i];
        const Eigen::Vector3d &b = g.base[i];
        const double ax = r00 * t.x() + r01 * t.y() + r02 * t.z();
        const double ay = r10 * t.x() + r11 * t.y() + r12 * t.z();
        const double az = r20 * t.x() + r21 * t.y() + r22 * t.z();
        const double lx = ax + px - b.x(), ly = ay + py - b.y(), lz = az + pz - b.z();
        lengths[i] = std::sqrt(lx * lx + ly * ly + lz * lz);
        if (frame) {
            frame->arm[i] = {ax, ay, az};
            frame->leg[i] = {lx, ly, lz};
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
