#include "hexamill/kinematics/rotation.h"

#include "common/fastmath.h"
#include "hexamill/common/units.h"

#include <algorithm>
#include <cmath>

namespace hexamill {

namespace {

using Double4 = double __attribute__((vector_size(32)));

// ThreadSanitizer instruments the ifunc resolver that target_clones generates, and the dynamic
// loader runs it before the TSan runtime is set up: the test crashed before main(). Under TSan
// there is one generic version.
#if defined(__SANITIZE_THREAD__)
#define HEXAMILL_SINCOS_CLONES
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define HEXAMILL_SINCOS_CLONES
#endif
#endif
#ifndef HEXAMILL_SINCOS_CLONES
#define HEXAMILL_SINCOS_CLONES [[gnu::target_clones("avx2", "default")]]
#endif

/// The three sincos of a rotation in one go, four lanes wide (AVX2 when the CPU has it); the
/// small angles of a milling machine need no range reduction (the same results, bit for bit).
HEXAMILL_SINCOS_CLONES void sincos3(double a, double b, double c, double *s, double *co)
{
    const Double4 x = {a, b, c, 0.0};
    Double4 vs, vc;
    if (std::max({std::abs(a), std::abs(b), std::abs(c)}) <= fastmath::kSinCosSmall)
        fastmath::sincosSmallKernel(x, vs, vc);
    else
        fastmath::sincosKernel(x, vs, vc);
    for (int i = 0; i < 3; ++i) {
        s[i] = vs[i];
        co[i] = vc[i];
    }
}

} // namespace

void sinCos3(const Eigen::Vector3d &angles, double s[3], double c[3])
{
    if (angles.cwiseAbs().maxCoeff() <= fastmath::kSinCosRange) {
        sincos3(angles.x(), angles.y(), angles.z(), s, c);
        return;
    }
    for (int i = 0; i < 3; ++i) {
        s[i] = std::sin(angles[i]);
        c[i] = std::cos(angles[i]);
    }
}

namespace {

Eigen::Matrix3d rotationFrom(const double s[3], const double c[3])
{
    const double sa = s[0], ca = c[0], sb = s[1], cb = c[1], sc = s[2], cc = c[2];
    Eigen::Matrix3d r;
    r << cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa, //
        sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa,  //
        -sb, cb * sa, cb * ca;
    return r;
}

Eigen::Matrix3d eulerRateFrom(const double s[3], const double c[3])
{
    const double sb = s[1], cb = c[1], sc = s[2], cc = c[2];
    Eigen::Matrix3d e;
    e << cc * cb, -sc, 0.0, //
        sc * cb, cc, 0.0,   //
        -sb, 0.0, 1.0;
    return e;
}

} // namespace

Eigen::Matrix3d rotationMatrix(const Eigen::Vector3d &angles)
{
    double s[3], c[3];
    sinCos3(angles, s, c);
    return rotationFrom(s, c);
}

Eigen::Matrix3d eulerRateMatrix(const Eigen::Vector3d &angles)
{
    double s[3], c[3];
    sinCos3(angles, s, c);
    return eulerRateFrom(s, c);
}

void rotationAndEulerRate(const Eigen::Vector3d &angles, Eigen::Matrix3d &rotation,
                          Eigen::Matrix3d &eulerRate)
{
    double s[3], c[3];
    sinCos3(angles, s, c);
    rotation = rotationFrom(s, c);
    eulerRate = eulerRateFrom(s, c);
}

void rotationAndEulerRate(const double s[3], const double c[3], Eigen::Matrix3d &rotation,
                          Eigen::Matrix3d &eulerRate)
{
    rotation = rotationFrom(s, c);
    eulerRate = eulerRateFrom(s, c);
}

Eigen::Vector3d anglesFromRotation(const Eigen::Matrix3d &r)
{
    const double sb = -r(2, 0);
    if (std::abs(sb) >= 1.0 - 1e-12) {
        // Gimbal lock: only a ± c is defined; put it all in c.
        const double b = std::copysign(kPi / 2.0, sb);
        const double c = std::atan2(-r(0, 1), r(1, 1));
        return {0.0, b, c};
    }
    const double a = std::atan2(r(2, 1), r(2, 2));
    const double b = std::asin(sb);
    const double c = std::atan2(r(1, 0), r(0, 0));
    return {a, b, c};
}

} // namespace hexamill
