// The planner's per-piece speed, acceleration and jerk bounds: the piece's curve, samples of
// its legs' rates refined until they bound tightly enough, the piece checker's visit, then
// the bounds mapped through the kinematics.

#include "hexamill/motion/legs.h"
#include "motion/leg_rates.h"
#include "motion/trajectory_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hexamill::motion {

struct TrajectoryBuilder::PieceCurve
{
    const LegGeometry *geometry = nullptr;
    bool segment = true;
    Curve curve; ///< segment pieces
    Blend blend; ///< blend pieces
    JetBounds bounds;
    double curveLength = 0.0; ///< the whole segment curve's length (blends: 0)
    double feed = 0.0;        ///< parameter units per second
    LimitKind feedKind = LimitKind::Feed;
    double scale = 1.0; ///< d(arclength)/d(piece parameter) at both ends

    PoseJet jet(double u) const { return segment ? curve.jet(u) : blend.jet(u); }
};

struct TrajectoryBuilder::PieceRates
{
    /// The samples taken (the worker's own buffer: valid until its next piece).
    const std::vector<PieceSample> *samples = nullptr;
    LegVector maxRate;     ///< ≥ max |dl/du| on the piece (samples plus slack)
    double maxSpeed = 0.0; ///< ≥ max |dp/du| on the piece
    LegCurvatureBounds curvature;
    std::array<double, 3> rotationBounds{};
    bool blend = false; ///< a corner blend (the bounds share the limits differently)
};

TrajectoryBuilder::PieceCurve TrajectoryBuilder::pieceCurve(const Piece &piece) const
{
    PieceCurve pc;
    pc.geometry = &m_traj->m_geometries[piece.tool];
    pc.segment = piece.kind == PieceKind::Segment;
    // The feed and its kind, as buildPieces() stored them in the piece (storeFeed()).
    pc.feed = piece.profile.tCruise;
    pc.feedKind = piece.limit;
    if (pc.segment) {
        pc.curve = m_traj->segmentCurve(piece.curve);
        pc.bounds = pc.curve.bounds();
        pc.curveLength = pc.curve.length;
        return pc;
    }
    const BlendRef &ref = m_traj->m_blends[piece.curve];
    const Curve from = m_traj->segmentCurve(ref.from);
    const Curve to = m_traj->segmentCurve(ref.to());
    pc.blend = makeCornerBlend(from, ref.trim, to, ref.trim);
    pc.scale = blendScale(from, ref.trim, to, ref.trim);
    pc.bounds = pc.blend.bounds();
    return pc;
}

namespace {

/// How far a leg's length may bend away from the chord between a piece's two end samples,
/// K2 h²/8, for them to be its only samples [mm].
constexpr double kOneIntervalSlackMm = 1e-3;

} // namespace

TrajectoryBuilder::PieceRates TrajectoryBuilder::sampleRates(const Piece &piece,
                                                             const PieceCurve &pc) const
{
    const LegGeometry &g = *pc.geometry;
    const JetBounds &jb = pc.bounds;
    const double feed = pc.feed;
    const double h = piece.u1 - piece.u0;
    const int maxIntervals = 64;
    // The ends first: a short piece is often bounded tightly enough by them alone (see the
    // test below; ARCHITECTURE §5, "Bounds and samples").
    int intervals = 1;
    thread_local std::vector<PieceSample> samples; // reused: no allocation per piece
    PieceRates r;
    r.samples = &samples;
    r.blend = piece.kind == PieceKind::Blend;
    LegVector &maxRate = r.maxRate;
    LegVector minLength;
    double &maxSpeed = r.maxSpeed; // max |dp/du| on the samples
    LegCurvatureBounds &cb = r.curvature;
    const std::array<double, 3> &w = r.rotationBounds = rotationDerivativeBounds(jb);
    const LegLanes lanes = legLanes(g); // once per piece, not per sample
    // K2 (legCurvatureBounds) is at least |p''| + w2 |t_i|, whatever the lengths: where that
    // alone bends a leg by more than kOneIntervalSlackMm over the piece, the test below would
    // refine one interval to two. Start at two then, as it would have ended (the same bits).
    for (int i = 0; i < kLegCount; ++i)
        if ((jb.dp[1] + w[1] * lanes.tNorm[i]) * (h * h / 8.0) > kOneIntervalSlackMm)
            intervals = 2;
    maxRate.setZero();
    minLength.setConstant(std::numeric_limits<double>::infinity());
    maxSpeed = 0.0;
    samples.resize(std::size_t(intervals) + 1);
    for (int first = 0, step = 1;;) {
        // Samples first, first + step, ... (every one at the start, the new odd ones after a
        // refinement: the others are the previous samples, moved to their even places).
        for (int k = first; k <= intervals; k += step) {
            PieceSample &s = samples[std::size_t(k)];
            s.u = k == intervals ? piece.u1 : piece.u0 + h * double(k) / intervals;
            const PoseJet jet = pc.jet(s.u);
            s.p = jet.p;
            s.th = jet.th;
            legRates(lanes, jet, s.legs);
            maxRate = maxRate.cwiseMax(s.legs.dl.cwiseAbs());
            minLength = minLength.cwiseMin(s.legs.l);
            maxSpeed = std::max(maxSpeed, jet.dp.norm());
        }
        const double spacing = h / intervals;
        LegVector lower;
        for (int i = 0; i < kLegCount; ++i)
            lower[i] = minLength[i] - (jb.dp[0] + w[0] * lanes.tNorm[i]) * 0.5 * spacing;
        cb = legCurvatureBounds(lanes, jb, w, lower);
        // max |l'| ≤ max of the samples + K3 h²/8 (l' has |l'''| ≤ K3 between samples).
        // Sample more finely only while that slack lowers an actuator speed bound that decides
        // the piece's speed by more than 0.5 %: elsewhere a loose bound costs nothing.
        const double slackFactor = spacing * spacing / 8.0;
        double accRatio = std::numeric_limits<double>::infinity(), jerkRatio = accRatio;
        for (int i = 0; i < kLegCount; ++i) {
            const ActuatorLimits &lim = m_machine.actuators[i];
            if (cb.d2[i] > 0.0)
                accRatio = std::min(accRatio, lim.maxAccelerationMmPerS2 / cb.d2[i]);
            if (cb.d3[i] > 0.0)
                jerkRatio = std::min(jerkRatio, lim.maxJerkMmPerS3 / cb.d3[i]);
        }
        const double others
            = std::min({piece.kind == PieceKind::Blend && maxSpeed > 0.0 ? feed / maxSpeed : feed,
                        std::sqrt(0.7 * accRatio), std::cbrt(0.6 * jerkRatio)});
        double vSampled = others, vBound = others;
        for (int i = 0; i < kLegCount; ++i) {
            const double vmax = m_machine.actuators[i].maxVelocityMmPerS;
            if (maxRate[i] > 0.0)
                vSampled = std::min(vSampled, vmax / maxRate[i]);
            vBound = std::min(vBound, vmax / (maxRate[i] + cb.d3[i] * slackFactor));
        }
        // One interval only where the lengths' own slack between the samples, K2 h²/8, stays
        // within kOneIntervalSlackMm: the checks' sampled extremes (the margins reported) are
        // then within that of the true ones, as with the three samples taken before. Longer
        // pieces take at least those three, the same samples as before, bit for bit.
        double lengthSlack = 0.0;
        for (int i = 0; i < kLegCount; ++i)
            lengthSlack = std::max(lengthSlack, cb.d2[i] * slackFactor);
        const bool fineEnough = intervals > 1 || lengthSlack <= kOneIntervalSlackMm;
        if (fineEnough
            && (vBound >= 0.995 * vSampled || intervals >= maxIntervals || m_options.paperMode)) {
            for (int i = 0; i < kLegCount; ++i)
                maxRate[i] += cb.d3[i] * slackFactor;
            maxSpeed += jb.dp[1] * 0.5 * spacing;
            break;
        }
        // Twice as many intervals. Sample k moves to 2k: u0 + h·2k/2n rounds as u0 + h·k/n
        // (both scaled by a power of two), and the maxima and minima over the samples do not
        // depend on their order: the same samples and extremes, bit for bit, as when every
        // sample was taken again.
        samples.resize(std::size_t(2 * intervals) + 1);
        for (int k = intervals; k > 0; --k)
            samples[std::size_t(2 * k)] = samples[std::size_t(k)];
        intervals *= 2;
        first = 1;
        step = 2;
    }
    return r;
}

namespace {

/// The programmed feed as a bound on the piece parameter's speed: tool-tip speed
/// |dp/du| u̇ ≤ F (segments are parameterised by arclength: 1).
double feedBound(const Piece &piece, double feed, double maxSpeed)
{
    if (piece.kind == PieceKind::Blend)
        return maxSpeed > 0.0 ? feed / maxSpeed : feed;
    return feed;
}

} // namespace

double TrajectoryBuilder::speedBound(Piece &piece, const PieceCurve &pc,
                                     const PieceRates &rates) const
{
    const LegVector &maxRate = rates.maxRate;
    const LegCurvatureBounds &cb = rates.curvature;
    double v = feedBound(piece, pc.feed, rates.maxSpeed);
    const double feedV = v;
    LimitKind limit = pc.feedKind;
    int actuator = 0;
    // Share of each actuator's acceleration and jerk given to the path terms (d2l*v^2,
    // d3l*v^3) versus the tangential ones (dl*a, dl*j). Blends are short and taken at nearly
    // constant speed, so they give most to the path; segments keep more for speed changes.
    const bool isBlend = piece.kind == PieceKind::Blend;
    const double pathAccShare = isBlend ? 0.7 : 0.5;
    const double pathJerkShare = isBlend ? 0.6 : 0.25;
    auto lower = [&](double candidate, LimitKind kind, int leg) {
        if (candidate < v) {
            v = candidate;
            limit = kind;
            actuator = leg;
        }
    };
    // The tightest leg for each kind of limit first, so only one root is taken per kind.
    double accRatio = std::numeric_limits<double>::infinity(), jerkRatio = accRatio;
    int accLeg = 0, jerkLeg = 0;
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &lim = m_machine.actuators[i];
        if (maxRate[i] > 0.0)
            lower(lim.maxVelocityMmPerS / maxRate[i], LimitKind::ActuatorSpeed, i);
        if (cb.d2[i] > 0.0 && lim.maxAccelerationMmPerS2 / cb.d2[i] < accRatio) {
            accRatio = lim.maxAccelerationMmPerS2 / cb.d2[i];
            accLeg = i;
        }
        if (cb.d3[i] > 0.0 && lim.maxJerkMmPerS3 / cb.d3[i] < jerkRatio) {
            jerkRatio = lim.maxJerkMmPerS3 / cb.d3[i];
            jerkLeg = i;
        }
    }
    if (std::isfinite(accRatio))
        lower(std::sqrt(pathAccShare * accRatio), LimitKind::ActuatorAcceleration, accLeg);
    if (std::isfinite(jerkRatio))
        lower(std::cbrt(pathJerkShare * jerkRatio), LimitKind::ActuatorJerk, jerkLeg);
    v = std::max(v, 1e-9);
    piece.limit = limit;
    piece.actuator = std::uint8_t(actuator);
    piece.feedRatio = float(std::min(1.0, v / std::max(feedV, 1e-300)));
    return v;
}

void TrajectoryBuilder::accelerationBounds(const PieceRates &rates, PieceBound &out) const
{
    const LegVector &maxRate = rates.maxRate;
    const LegCurvatureBounds &cb = rates.curvature;
    const double v = out.v;
    // The blend/segment share of the jerk for the cross term d2l*v*a (see speedBound()).
    const double crossJerkShare = rates.blend ? 0.2 : 0.25;
    double a = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &lim = m_machine.actuators[i];
        if (maxRate[i] > 0.0)
            a = std::min(a, (lim.maxAccelerationMmPerS2 - cb.d2[i] * v * v) / maxRate[i]);
        if (cb.d2[i] > 0.0)
            a = std::min(a, crossJerkShare * lim.maxJerkMmPerS3 / (3.0 * cb.d2[i] * v));
    }
    if (!std::isfinite(a))
        a = 1e9;
    a = std::max(a, 1e-9);
    double j = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &lim = m_machine.actuators[i];
        if (maxRate[i] > 0.0)
            j = std::min(j, (lim.maxJerkMmPerS3 - cb.d3[i] * v * v * v - 3.0 * cb.d2[i] * v * a)
                                / maxRate[i]);
    }
    if (!std::isfinite(j))
        j = 1e12;
    j = std::max(j, 1e-9);
    out.a = floatBelow(a); // the profiles store floats: plan with exactly those
    out.j = floatBelow(j);
    // Feed-override headroom: time scaling by k multiplies each actuator's speed use by k, its
    // acceleration use by k², its jerk use by k³. Use at the speed bound (≥ the profile's
    // peak), relative to each limit, cruising and accelerating.
    double usedV = 0.0, usedA = 0.0, usedAacc = 0.0, usedJ = 0.0, usedJacc = 0.0;
    for (int i = 0; i < kLegCount; ++i) {
        const ActuatorLimits &lim = m_machine.actuators[i];
        usedV = std::max(usedV, maxRate[i] * v / lim.maxVelocityMmPerS);
        usedA = std::max(usedA, cb.d2[i] * v * v / lim.maxAccelerationMmPerS2);
        usedAacc
            = std::max(usedAacc, (cb.d2[i] * v * v + maxRate[i] * a) / lim.maxAccelerationMmPerS2);
        usedJ = std::max(usedJ, cb.d3[i] * v * v * v / lim.maxJerkMmPerS3);
        usedJacc
            = std::max(usedJacc, (cb.d3[i] * v * v * v + 3.0 * cb.d2[i] * v * a + maxRate[i] * j)
                                     / lim.maxJerkMmPerS3);
    }
    auto headroom = [&](double ua, double uj) {
        double head = 2.0;
        if (usedV > 0.0)
            head = std::min(head, 1.0 / usedV);
        if (ua > 0.0)
            head = std::min(head, 1.0 / std::sqrt(ua));
        if (uj > 0.0)
            head = std::min(head, 1.0 / std::cbrt(uj));
        return float(std::max(1.0, head * (1.0 - 1e-6)));
    };
    out.headCruise = headroom(usedA, usedJ);
    out.headAccel = headroom(usedAacc, usedJacc);
}

TrajectoryBuilder::PieceBound TrajectoryBuilder::boundsFor(Piece &piece, std::size_t index,
                                                           PieceChecker *checker) const
{
    const PieceCurve pc = pieceCurve(piece);
    const PieceRates rates = sampleRates(piece, pc);
    if (checker) {
        // One pointer captured: std::function keeps it inline (no allocation per piece).
        const std::function<PoseJet(double)> jet
            = [curve = &pc](double u) { return curve->jet(u); };
        PieceVisit visit;
        visit.index = index;
        visit.piece = &piece;
        visit.geometry = pc.geometry;
        visit.jet = &jet;
        visit.bounds = &pc.bounds;
        visit.rotationBounds = &rates.rotationBounds;
        visit.curvature = &rates.curvature;
        visit.samples = rates.samples->data();
        visit.sampleCount = rates.samples->size();
        visit.curveLength = pc.curveLength;
        checker->checkPiece(visit);
    }

    PieceBound out;
    out.scale = pc.scale;
    if (m_options.paperMode) {
        out.v = feedBound(piece, pc.feed, rates.maxSpeed);
        out.a = out.j = std::numeric_limits<double>::infinity();
        piece.limit = LimitKind::Unlimited;
        return out;
    }
    out.v = speedBound(piece, pc, rates);
    accelerationBounds(rates, out);
    return out;
}

} // namespace hexamill::motion
