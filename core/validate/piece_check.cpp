#include "validate/piece_check.h"

#include "hexamill/common/units.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/motion/legs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hexamill::validate {

JointAxes jointAxes(const MachineModel &machine)
{
    JointAxes axes;
    LegFrame frame;
    const LegGeometry g = legGeometry(machine);
    const LegVector l = inverseKinematics(g, machine.home, &frame);
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d u = frame.leg[i] / l[i];
        axes.base[i] = u;
        axes.platform[i] = frame.rotation.transpose() * u;
    }
    return axes;
}

namespace {

double angleBetween(const Eigen::Vector3d &unitA, const Eigen::Vector3d &unitB)
{
    // atan2 of |a×b| and a·b is accurate at small angles, unlike acos.
    return std::atan2(unitA.cross(unitB).norm(), unitA.dot(unitB));
}

struct Point
{
    double u = 0.0;
    LegVector l, dl;
    LegVector cosBase, cosPlatform; ///< cos of the joint angles (angles only at the end)
};

Point fromSample(const JointAxes &axes, const motion::PieceSample &s, PieceCheck &out)
{
    Point p;
    p.u = s.u;
    p.l = s.legs.l;
    p.dl = s.legs.dl;
    for (int i = 0; i < kLegCount; ++i) {
        const double inv = 1.0 / s.legs.l[i];
        p.cosBase[i] = s.legs.leg[i].dot(axes.base[i]) * inv;
        p.cosPlatform[i] = s.legs.leg[i].dot(s.legs.rotation * axes.platform[i]) * inv;
    }
    out.minLength = out.minLength.cwiseMin(p.l);
    out.maxLength = out.maxLength.cwiseMax(p.l);
    out.minCosBase = out.minCosBase.cwiseMin(p.cosBase);
    out.minCosPlatform = out.minCosPlatform.cwiseMin(p.cosPlatform);
    out.maxRate = out.maxRate.cwiseMax(p.dl.cwiseAbs());
    out.envelopeMin = out.envelopeMin.cwiseMin(s.p);
    out.envelopeMax = out.envelopeMax.cwiseMax(s.p);
    out.anglesMin = out.anglesMin.cwiseMin(s.th);
    out.anglesMax = out.anglesMax.cwiseMax(s.th);
    ++out.evaluations;
    return p;
}

motion::PieceSample sampleAt(const LegGeometry &g,
                             const std::function<motion::PoseJet(double)> &jet, double u)
{
    motion::PieceSample s;
    s.u = u;
    const motion::PoseJet j = jet(u);
    s.p = j.p;
    s.th = j.th;
    motion::legRates(g, j, s.legs);
    return s;
}

} // namespace

void jointAngles(const LegGeometry &g, const JointAxes &axes, const Pose &pose,
                 LegVector &baseAngle, LegVector &platformAngle, LegVector *lengths)
{
    LegFrame frame;
    const LegVector l = inverseKinematics(g, pose, &frame);
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d unit = frame.leg[i] / l[i];
        baseAngle[i] = angleBetween(unit, axes.base[i]);
        platformAngle[i] = angleBetween(frame.rotation.transpose() * unit, axes.platform[i]);
    }
    if (lengths)
        *lengths = l;
}

PieceCheck checkPiece(const LegGeometry &g, const JointAxes &axes,
                      const std::function<motion::PoseJet(double)> &jet,
                      const motion::JetBounds &bounds, double u0, double u1, const CheckLimits &lim)
{
    const std::array<motion::PieceSample, 2> ends{sampleAt(g, jet, u0), sampleAt(g, jet, u1)};
    return checkPiece(g, axes, jet, bounds, ends.data(), ends.size(), lim);
}

namespace {

/// What the interval checks compare with, over the whole piece: |l''| ≤ K2, |l'''| ≤ K3 (from
/// a lower bound of l on the piece), |dθ/du| ≤ Lip for the joint angles, the limits' cosines.
struct IntervalBounds
{
    motion::LegCurvatureBounds cb;
    LegVector lipBase, lipPlatform;
    double cosBaseLimit = 0.0, cosPlatformLimit = 0.0;
};

IntervalBounds intervalBounds(const LegGeometry &g, const motion::JetBounds &bounds,
                              const CheckLimits &lim, const LegVector &minLength, double spacing,
                              const std::array<double, 3> *rotationBounds,
                              const motion::LegCurvatureBounds *curvature)
{
    IntervalBounds b;
    const std::array<double, 3> w
        = rotationBounds ? *rotationBounds : motion::rotationDerivativeBounds(bounds);
    LegVector lower;
    for (int i = 0; i < kLegCount; ++i) {
        const double dL = bounds.dp[0] + w[0] * g.platform[i].norm();
        lower[i] = minLength[i] - dL * 0.5 * spacing;
        const double l = std::max(lower[i], 1e-6);
        b.lipBase[i] = dL / l;
        b.lipPlatform[i] = w[0] + dL / l;
    }
    b.cb = curvature ? *curvature : motion::legCurvatureBounds(g, bounds, lower);
    b.cosBaseLimit = std::isnan(lim.cosBaseMax) ? std::cos(lim.baseMaxRad) : lim.cosBaseMax;
    b.cosPlatformLimit
        = std::isnan(lim.cosPlatformMax) ? std::cos(lim.platformMaxRad) : lim.cosPlatformMax;
    return b;
}

/// Marks what the interval's end points violate; true when a limit is neither proven to hold
/// on the interval nor violated (subdivide it).
bool checkInterval(const Point &pa, const Point &pb, const IntervalBounds &b,
                   const CheckLimits &lim, PieceCheck &out)
{
    const double width = pb.u - pa.u;
    const double sq = width * width / 8.0;
    bool unresolved = false;
    for (int i = 0; i < kLegCount; ++i) {
        const double hiL = std::max(pa.l[i], pb.l[i]);
        const double loL = std::min(pa.l[i], pb.l[i]);
        if (hiL > lim.strokeMax[i])
            out.overStroke[i] = true;
        else if (!out.overStroke[i] && hiL + b.cb.d2[i] * sq > lim.strokeMax[i])
            unresolved = true;
        if (loL < lim.strokeMin[i])
            out.underStroke[i] = true;
        else if (!out.underStroke[i] && loL - b.cb.d2[i] * sq < lim.strokeMin[i])
            unresolved = true;

        // |d cos θ/du| ≤ |dθ/du| ≤ Lip: the same bound on the cosines, no angles needed.
        const double loB = std::min(pa.cosBase[i], pb.cosBase[i]);
        if (loB < b.cosBaseLimit)
            out.baseJointOver[i] = true;
        else if (!out.baseJointOver[i] && loB - b.lipBase[i] * 0.5 * width < b.cosBaseLimit)
            unresolved = true;
        const double loP = std::min(pa.cosPlatform[i], pb.cosPlatform[i]);
        if (loP < b.cosPlatformLimit)
            out.platformJointOver[i] = true;
        else if (!out.platformJointOver[i]
                 && loP - b.lipPlatform[i] * 0.5 * width < b.cosPlatformLimit)
            unresolved = true;

        if (lim.feed > 0.0) {
            const double hiR = std::max(std::abs(pa.dl[i]), std::abs(pb.dl[i])) * lim.feed;
            if (hiR > lim.maxRate[i])
                out.rateOver[i] = true;
            else if (!out.rateOver[i] && hiR + b.cb.d3[i] * sq * lim.feed > lim.maxRate[i])
                unresolved = true;
        }
    }
    return unresolved;
}

/// Could not prove the limits hold this close to them: report them as violated, with the
/// bound as the value (conservative: never accept an unproven program).
void markUnproven(const Point &pa, const Point &pb, const IntervalBounds &b, const CheckLimits &lim,
                  PieceCheck &out)
{
    const double width = pb.u - pa.u;
    const double sq = width * width / 8.0;
    for (int i = 0; i < kLegCount; ++i) {
        const double hiL = std::max(pa.l[i], pb.l[i]) + b.cb.d2[i] * sq;
        const double loL = std::min(pa.l[i], pb.l[i]) - b.cb.d2[i] * sq;
        if (hiL > lim.strokeMax[i]) {
            out.overStroke[i] = true;
            out.maxLength[i] = std::max(out.maxLength[i], hiL);
        }
        if (loL < lim.strokeMin[i]) {
            out.underStroke[i] = true;
            out.minLength[i] = std::min(out.minLength[i], loL);
        }
        if (std::min(pa.cosBase[i], pb.cosBase[i]) - b.lipBase[i] * 0.5 * width < b.cosBaseLimit)
            out.baseJointOver[i] = true;
        if (std::min(pa.cosPlatform[i], pb.cosPlatform[i]) - b.lipPlatform[i] * 0.5 * width
            < b.cosPlatformLimit)
            out.platformJointOver[i] = true;
        if (lim.feed > 0.0
            && (std::max(std::abs(pa.dl[i]), std::abs(pb.dl[i])) + b.cb.d3[i] * sq) * lim.feed
                   > lim.maxRate[i])
            out.rateOver[i] = true;
    }
}

/// Nothing found yet: extremes at their identities.
PieceCheck emptyCheck()
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    PieceCheck out;
    out.minLength.setConstant(kInf);
    out.maxLength.setConstant(-kInf);
    out.minCosBase.setConstant(1.0);
    out.minCosPlatform.setConstant(1.0);
    out.maxRate.setZero();
    out.envelopeMin.setConstant(kInf);
    out.envelopeMax.setConstant(-kInf);
    out.anglesMin.setConstant(kInf);
    out.anglesMax.setConstant(-kInf);
    return out;
}

} // namespace

PieceCheck checkPiece(const LegGeometry &g, const JointAxes &axes,
                      const std::function<motion::PoseJet(double)> &jet,
                      const motion::JetBounds &bounds, const motion::PieceSample *samples,
                      std::size_t sampleCount, const CheckLimits &lim,
                      const std::array<double, 3> *rotationBounds,
                      const motion::LegCurvatureBounds *curvature)
{
    PieceCheck out = emptyCheck();
    if (sampleCount < 2)
        return out;

    // Unresolved checks per interval, subdivided depth first with an explicit stack; the
    // given samples' intervals go on it last first, so that they are taken in order.
    // The points in one array, the intervals as pairs of indices into it: no 400-byte copy of
    // two points per interval pushed and popped.
    thread_local std::vector<Point> points; // reused: no allocation per piece
    thread_local std::vector<std::pair<std::uint32_t, std::uint32_t>> stack;
    points.clear();
    double spacing = 0.0;
    for (std::size_t k = 0; k < sampleCount; ++k) {
        points.push_back(fromSample(axes, samples[k], out));
        if (k > 0)
            spacing = std::max(spacing, samples[k].u - samples[k - 1].u);
    }
    stack.clear();
    for (std::size_t k = sampleCount - 1; k > 0; --k)
        stack.emplace_back(std::uint32_t(k - 1), std::uint32_t(k));
    const double u1 = samples[sampleCount - 1].u;
    const IntervalBounds b
        = intervalBounds(g, bounds, lim, out.minLength, spacing, rotationBounds, curvature);

    const double minWidth = std::max(1e-6, 1e-12 * std::abs(u1));
    constexpr int kMaxEvaluations = 4096;
    while (!stack.empty()) {
        const auto [ia, ib] = stack.back();
        stack.pop_back();
        const Point &pa = points[ia], &pb = points[ib];
        if (!checkInterval(pa, pb, b, lim, out))
            continue;
        if (pb.u - pa.u <= minWidth || out.evaluations >= kMaxEvaluations) {
            markUnproven(pa, pb, b, lim, out);
            continue;
        }
        const double mid = 0.5 * (pa.u + pb.u);
        points.push_back(fromSample(axes, sampleAt(g, jet, mid), out)); // (pa, pb invalid now)
        const auto im = std::uint32_t(points.size() - 1);
        stack.emplace_back(im, ib);
        stack.emplace_back(ia, im);
    }

    out.minMargin = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegCount; ++i)
        out.minMargin = std::min({out.minMargin, out.minLength[i] - lim.strokeMin[i],
                                  lim.strokeMax[i] - out.maxLength[i]});
    return out;
}

} // namespace hexamill::validate
