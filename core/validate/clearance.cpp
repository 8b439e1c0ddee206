#include "validate/clearance.h"

#include "hexamill/kinematics/rotation.h"

#include <algorithm>
#include <limits>

namespace hexamill::validate {

double segmentDistance(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1,
                       const Eigen::Vector3d &q0, const Eigen::Vector3d &q1)
{
    // Closest points of two segments (clamped parameters, both orders of clamping).
    const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0.0, t = 0.0;
    if (a <= 1e-18 && e <= 1e-18)
        return r.norm();
    if (a <= 1e-18) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= 1e-18) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            s = denom > 1e-18 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

LegClearance legClearance(const LegGeometry &g, const Pose &pose)
{
    const Eigen::Matrix3d r = rotationMatrix(pose.angles);
    std::array<Eigen::Vector3d, 6> top;
    for (int i = 0; i < 6; ++i)
        top[i] = r * g.platform[i] + pose.position;
    LegClearance best;
    best.distanceMm = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j) {
            const double d = segmentDistance(g.base[i], top[i], g.base[j], top[j]);
            if (d < best.distanceMm) {
                best.distanceMm = d;
                best.legA = i;
                best.legB = j;
            }
        }
    return best;
}

} // namespace hexamill::validate
