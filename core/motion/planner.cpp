#include "motion/planner.h"

#include "common/parallel.h"
#include "common/units.h"
#include "kinematics/rotation.h"
#include "motion/legs.h"
#include "motion/segment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

namespace hexamill::motion {

/// Builds a Trajectory (friend of the class). One instance per planTrajectory() call.
class TrajectoryBuilder
{
public:
    TrajectoryBuilder(std::shared_ptr<const gcode::Program> program, const MachineModel &machine,
                      const PlanOptions &options)
        : m_machine(machine)
        , m_options(options)
    {
        m_traj = std::make_shared<Trajectory>();
        m_traj->m_program = std::move(program);
    }

    PlanResult run();

private:
    /// Per-segment data needed while planning (transient).
    struct SegmentInfo
    {
        double length = 0.0;
        double feed = 0.0;      ///< parameter units per second
        double tolerance = 0.0; ///< blend tolerance at its end [mm], 0 = exact stop
        double trimStart = 0.0, trimEnd = 0.0;
        LimitKind feedKind = LimitKind::Feed;
        std::uint16_t tool = 0;
        bool rotaryOnly = false;
        bool breakBefore = true;      ///< no blend with the previous segment possible
        std::int32_t blendAfter = -1; ///< index of the blend to the next segment
    };
    /// Per-piece planning bounds (transient).
    struct PieceBound
    {
        double v = 0.0;         ///< speed bound
        double scale = 1.0;     ///< d(arclength)/d(piece parameter) at both ends
        float a = 0.f, j = 0.f; ///< acceleration, jerk bounds (floats, as the profile stores)
        /// Feed-override headroom at the speed bound: cruising, and accelerating at (a, j).
        float headCruise = 1.f, headAccel = 1.f;
    };

    void collectSegments();
    void computeBlends();
    void buildPieces();
    void computeBounds();
    void planSpeeds();
    bool progress(double fraction)
    {
        if (!m_options.progress)
            return true;
        if (!m_options.progress(fraction))
            m_cancelled = true;
        return !m_cancelled;
    }
    std::uint16_t toolIndex(const Eigen::Vector3d &c);
    void warn(std::uint32_t command, const std::string &code, const std::string &message);
    PieceBound boundsFor(Piece &piece, std::size_t index, unsigned worker) const;

    const MachineModel &m_machine;
    PlanOptions m_options;
    std::shared_ptr<Trajectory> m_traj;
    std::vector<SegmentInfo> m_segments;
    /// Non-motion pieces to insert before segment k (k = segment count: after the last).
    std::vector<std::pair<std::uint32_t, Piece>> m_events;
    std::vector<PieceBound> m_bounds;
    std::vector<Diagnostic> m_diagnostics;
    bool m_cancelled = false;
};

std::uint16_t TrajectoryBuilder::toolIndex(const Eigen::Vector3d &c)
{
    auto &offsets = m_traj->m_toolOffsets;
    for (std::size_t i = 0; i < offsets.size(); ++i)
        if ((offsets[i] - c).norm() <= 1e-12)
            return std::uint16_t(i);
    if (offsets.size() >= 0xFFFF)
        return std::uint16_t(offsets.size() - 1);
    offsets.push_back(c);
    m_traj->m_geometries.push_back(legGeometry(m_machine, c));
    return std::uint16_t(offsets.size() - 1);
}

void TrajectoryBuilder::warn(std::uint32_t command, const std::string &code,
                             const std::string &message)
{
    const gcode::Program &p = *m_traj->m_program;
    const gcode::Command &c = p.commands[command];
    m_diagnostics.push_back({p.fileName, c.line, c.column, Severity::Warning, code, message});
}

void TrajectoryBuilder::collectSegments()
{
    const gcode::Program &prog = *m_traj->m_program;
    const PlannerParameters &pp = m_machine.planner;
    gcode::Position pos = prog.start;
    m_traj->m_startPose = toPose(prog.start);
    std::uint16_t tool = toolIndex(prog.startToolOffset);
    double tolerance = 0.0; // G61 until the program says G64
    bool broken = true;     // the next segment cannot blend with the previous
    bool pendingOverride = false;
    m_traj->m_segmentCommands.reserve(prog.motionCount());
    m_segments.reserve(prog.motionCount());

    auto event = [&](std::uint32_t index, PieceKind kind, double seconds) {
        Piece p;
        p.kind = kind;
        p.command = index;
        p.tool = tool;
        p.profile.tCruise = std::max(0.0, seconds);
        m_events.emplace_back(std::uint32_t(m_segments.size()), p);
    };

    for (std::uint32_t i = 0; i < prog.commands.size(); ++i) {
        const gcode::Command &cmd = prog.commands[i];
        if ((i & 0xFFFF) == 0 && !progress(0.2 * double(i) / double(prog.commands.size())))
            return;
        switch (cmd.kind) {
        case gcode::CommandKind::Motion: {
            const Curve curve = makeSegmentCurve(prog, pos, cmd);
            if (curve.length <= kMinParameterLength) {
                pos = cmd.end;
                continue;
            }
            SegmentInfo s;
            s.length = curve.length;
            s.rotaryOnly = curve.rotaryOnly;
            s.tool = tool;
            s.breakBefore = broken;
            s.tolerance = tolerance;
            const bool rapid = cmd.motion == gcode::MotionKind::Rapid;
            if (rapid) {
                s.feed = pp.rapidFeedMmPerMin / 60.0;
                s.feedKind = LimitKind::Rapid;
            } else if (cmd.flags & gcode::kInverseTime) {
                // G93: the move takes 1/F minutes.
                s.feed = cmd.value > 0.0 ? curve.length * cmd.value / 60.0 : 0.0;
                s.feedKind = LimitKind::Feed;
            } else {
                s.feed = cmd.value / 60.0;
                s.feedKind = LimitKind::Feed;
            }
            if (!rapid && s.feed > pp.maxFeedMmPerMin / 60.0 && !curve.rotaryOnly
                && !(cmd.flags & gcode::kInverseTime)) {
                s.feed = pp.maxFeedMmPerMin / 60.0;
                s.feedKind = LimitKind::MaxFeed;
            }
            if (!(s.feed > 0.0)) {
                // A feed move without a feed is a parse error; plan it at a crawl rather than
                // divide by zero (such a program cannot be started anyway).
                s.feed = 1.0 / 60.0;
            }
            if (pendingOverride) {
                m_traj->m_startOverrides.emplace_back(std::uint32_t(m_segments.size()), pos);
                pendingOverride = false;
            }
            m_traj->m_segmentCommands.push_back(i);
            m_segments.push_back(s);
            if (!curve.rotaryOnly)
                m_traj->m_pathLengthMm += curve.length;
            broken = false;
            pos = cmd.end;
            break;
        }
        case gcode::CommandKind::ToolOffset: {
            const Eigen::Vector3d newC = cmd.toolOffset();
            const Eigen::Vector3d oldC = m_traj->m_toolOffsets[tool];
            const Pose here = toPose(pos);
            // The platform does not move: the tool tip it carries is now somewhere else.
            const Eigen::Vector3d shift = rotationMatrix(here.angles) * (oldC - newC);
            const bool tilted = here.angles.cwiseAbs().maxCoeff() > 1e-9;
            if (tilted && (shift - Eigen::Vector3d(0, 0, shift.z())).norm() > 1e-6) {
                std::ostringstream msg;
                msg.precision(4);
                msg << "tool offset changed while the platform is tilted (A" << pos[3] << " B"
                    << pos[4] << " C" << pos[5] << "): the tool tip moves by (" << shift.x() << ", "
                    << shift.y() << ", " << shift.z()
                    << ") mm, not only along Z; change tools with the platform level";
                warn(i, "path.tool-offset-tilted", msg.str());
            }
            for (int k = 0; k < 3; ++k)
                pos[k] += shift[k];
            tool = toolIndex(newC);
            pendingOverride = true;
            event(i, PieceKind::Event, 0.0);
            broken = true;
            break;
        }
        case gcode::CommandKind::PathMode:
            tolerance = cmd.value < 0.0 ? pp.blendToleranceMm : cmd.value;
            break;
        case gcode::CommandKind::Dwell:
            event(i, PieceKind::Dwell, cmd.value);
            broken = true;
            break;
        case gcode::CommandKind::Stop:
            event(i, PieceKind::Stop, 0.0);
            broken = true;
            break;
        case gcode::CommandKind::End:
            event(i, PieceKind::End, 0.0);
            return;
        case gcode::CommandKind::Spindle:
        case gcode::CommandKind::ToolChange:
            event(i, PieceKind::Event, 0.0);
            broken = true;
            break;
        case gcode::CommandKind::Message:
            // Messages do not stop the motion (the text is in the program listing).
            break;
        }
    }
}

namespace {

/// The part [ua, ub] of a curve as a polyline (chords; arcs also remember their sagitta), to
/// measure distances to it quickly and without underestimating them.
struct Polyline
{
    std::array<Eigen::Vector3d, 9> points;
    int count = 0;
    double sagitta = 0.0;

    Polyline(const Curve &curve, double ua, double ub)
    {
        const int n = curve.kind == Curve::Kind::Line ? 1 : 8;
        for (int k = 0; k <= n; ++k)
            points[k] = curve.position(ua + (ub - ua) * double(k) / n);
        count = n + 1;
        if (curve.kind == Curve::Kind::Arc && curve.length > 0.0) {
            const double dphi = std::abs(curve.sweep) * (ub - ua) / curve.length / n;
            sagitta = curve.radius * (1.0 - std::cos(0.5 * dphi));
        }
    }

    double distance(const Eigen::Vector3d &x) const
    {
        double best = std::numeric_limits<double>::infinity();
        for (int k = 1; k < count; ++k) {
            const Eigen::Vector3d d = points[k] - points[k - 1];
            const double len2 = d.squaredNorm();
            const double t
                = len2 > 0.0 ? std::clamp((x - points[k - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
            best = std::min(best, (points[k - 1] + t * d - x).norm());
        }
        return std::max(0.0, best - sagitta);
    }
};

/// Largest deviation of a corner blend from the programmed path (position [mm], and angles
/// [rad] against the programmed orientation at the same fraction of the way).
struct Deviation
{
    double position = 0.0;
    double angle = 0.0;
};

Deviation blendDeviation(const Blend &blend, const Curve &from, double trimFrom, const Curve &to,
                         double trimTo)
{
    Deviation dev;
    const Polyline a(from, from.length - trimFrom, from.length), b(to, 0.0, trimTo);
    const double total = trimFrom + trimTo;
    for (int k = 1; k < 8; ++k) {
        const double u = double(k) / 8.0;
        const Eigen::Vector3d p = blend.position(u);
        dev.position = std::max(dev.position, std::min(a.distance(p), b.distance(p)));
        const double along = u * total;
        const Eigen::Vector3d programmed = along <= trimFrom
                                               ? from.angles(from.length - trimFrom + along)
                                               : to.angles(along - trimFrom);
        dev.angle = std::max(dev.angle, (blend.angles(u) - programmed).cwiseAbs().maxCoeff());
    }
    return dev;
}

} // namespace

void TrajectoryBuilder::computeBlends()
{
    if (m_options.paperMode || m_segments.size() < 2)
        return;
    const std::size_t n = m_segments.size();
    std::atomic<bool> cancel{false};
    parallelFor(n - 1, m_options.threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end && !cancel; ++k) {
            const SegmentInfo &a = m_segments[k];
            const SegmentInfo &b = m_segments[k + 1];
            if (b.breakBefore || a.tolerance <= 0.0 || a.rotaryOnly || b.rotaryOnly)
                continue;
            const Curve from = m_traj->segmentCurve(k);
            const Curve to = m_traj->segmentCurve(k + 1);
            // Corners sharper than 120° (reversals) stop exactly: a blend inside the tolerance
            // would be a tiny loop taken at a crawl, no faster than stopping.
            const Eigen::Vector3d tIn = from.jet(from.length).dp.normalized();
            const Eigen::Vector3d tOut = to.jet(0.0).dp.normalized();
            if (tIn.dot(tOut) < std::cos(degToRad(120.0)))
                continue;
            const double tol = a.tolerance;
            const double angleTol = tol / 50.0; // a point 50 mm up the tool stays within tol
            double d = 0.5 * std::min(from.length, to.length);
            for (int it = 0; it < 12 && d > 1e-6; ++it) {
                const Blend blend = makeCornerBlend(from, d, to, d);
                const Deviation dev = blendDeviation(blend, from, d, to, d);
                const double ratio
                    = std::max(dev.position / (0.85 * tol), dev.angle / (0.85 * angleTol));
                if (ratio <= 1.0) {
                    // Each junction writes only its own two trims (distinct fields).
                    m_segments[k].trimEnd = d;
                    m_segments[k + 1].trimStart = d;
                    break;
                }
                d *= std::clamp(0.95 / ratio, 0.05, 0.9);
            }
        }
    });
    auto &blends = m_traj->m_blends;
    std::size_t count = 0;
    for (std::size_t k = 0; k + 1 < n; ++k)
        count += m_segments[k].trimEnd > 0.0;
    blends.reserve(count);
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (!(m_segments[k].trimEnd > 0.0))
            continue;
        m_segments[k].blendAfter = std::int32_t(blends.size());
        blends.push_back({std::uint32_t(k), std::uint32_t(k + 1), m_segments[k].trimEnd,
                          m_segments[k + 1].trimStart});
    }
}

void TrajectoryBuilder::buildPieces()
{
    auto &pieces = m_traj->m_pieces;
    const double maxLen = std::max(1e-3, m_options.maxPieceLength);
    auto partsOf = [maxLen](double u0, double u1) {
        return u1 - u0 > kMinParameterLength ? int(std::min(1000.0, std::ceil((u1 - u0) / maxLen)))
                                             : 0;
    };
    // The exact count first: the largest array of a plan is never grown (nor copied to
    // shrink it).
    std::size_t count = m_traj->m_blends.size() + m_events.size();
    for (const SegmentInfo &s : m_segments)
        count += std::size_t(partsOf(s.trimStart, s.length - s.trimEnd));
    pieces.reserve(count);
    std::size_t nextEvent = 0;
    auto flushEvents = [&](std::size_t segment) {
        while (nextEvent < m_events.size() && m_events[nextEvent].first <= segment)
            pieces.push_back(m_events[nextEvent++].second);
    };
    for (std::size_t k = 0; k < m_segments.size(); ++k) {
        flushEvents(k);
        const SegmentInfo &s = m_segments[k];
        const std::uint32_t command = m_traj->m_segmentCommands[k];
        const double u0 = s.trimStart, u1 = s.length - s.trimEnd;
        if (const int parts = partsOf(u0, u1); parts > 0) {
            for (int p = 0; p < parts; ++p) {
                Piece piece;
                piece.kind = PieceKind::Segment;
                piece.curve = std::uint32_t(k);
                piece.command = command;
                piece.tool = s.tool;
                piece.u0 = u0 + (u1 - u0) * double(p) / parts;
                piece.u1 = p + 1 == parts ? u1 : u0 + (u1 - u0) * double(p + 1) / parts;
                pieces.push_back(piece);
            }
        }
        if (s.blendAfter >= 0) {
            Piece piece;
            piece.kind = PieceKind::Blend;
            piece.curve = std::uint32_t(s.blendAfter);
            // The blend belongs to the line it leads into.
            piece.command = m_traj->m_segmentCommands[k + 1];
            piece.tool = s.tool;
            piece.u0 = 0.0;
            piece.u1 = 1.0;
            pieces.push_back(piece);
        }
    }
    flushEvents(std::numeric_limits<std::size_t>::max());
}

TrajectoryBuilder::PieceBound TrajectoryBuilder::boundsFor(Piece &piece, std::size_t index,
                                                           unsigned worker) const
{
    PieceBound out;
    const LegGeometry &g = m_traj->m_geometries[piece.tool];
    const SegmentInfo *seg = nullptr;
    Curve curve;
    Blend blend;
    JetBounds jb;
    double feed = 0.0;
    LimitKind feedKind = LimitKind::Feed;
    if (piece.kind == PieceKind::Segment) {
        seg = &m_segments[piece.curve];
        curve = m_traj->segmentCurve(piece.curve);
        jb = curve.bounds();
        feed = seg->feed;
        feedKind = seg->feedKind;
    } else {
        const BlendRef &ref = m_traj->m_blends[piece.curve];
        const Curve from = m_traj->segmentCurve(ref.from);
        const Curve to = m_traj->segmentCurve(ref.to);
        blend = makeCornerBlend(from, ref.trimFrom, to, ref.trimTo);
        const double scale = blendScale(from, ref.trimFrom, to, ref.trimTo);
        out.scale = scale;
        jb = blend.bounds();
        const SegmentInfo &a = m_segments[ref.from];
        const SegmentInfo &b = m_segments[ref.to];
        feed = std::min(a.feed, b.feed);
        feedKind = a.feed <= b.feed ? a.feedKind : b.feedKind;
    }
    // The piece's curve, for the samples here and the visitor's checks.
    struct JetSource
    {
        bool segment;
        const Curve *curve;
        const Blend *blend;
        PoseJet operator()(double u) const { return segment ? curve->jet(u) : blend->jet(u); }
    } const jetAt{piece.kind == PieceKind::Segment, &curve, &blend};

    const double h = piece.u1 - piece.u0;
    const int maxIntervals = 64;
    int intervals = 2;
    thread_local std::vector<PieceSample> samples; // reused: no allocation per piece
    LegVector maxRate, minLength;
    double maxSpeed = 0.0; // max |dp/du| on the samples
    LegCurvatureBounds cb;
    const std::array<double, 3> w = rotationDerivativeBounds(jb);
    for (;;) {
        maxRate.setZero();
        minLength.setConstant(std::numeric_limits<double>::infinity());
        maxSpeed = 0.0;
        samples.resize(std::size_t(intervals) + 1);
        for (int k = 0; k <= intervals; ++k) {
            PieceSample &s = samples[std::size_t(k)];
            s.u = k == intervals ? piece.u1 : piece.u0 + h * double(k) / intervals;
            const PoseJet jet = jetAt(s.u);
            s.p = jet.p;
            s.th = jet.th;
            legRates(g, jet, s.legs);
            maxRate = maxRate.cwiseMax(s.legs.dl.cwiseAbs());
            minLength = minLength.cwiseMin(s.legs.l);
            maxSpeed = std::max(maxSpeed, jet.dp.norm());
        }
        const double spacing = h / intervals;
        LegVector lower;
        for (int i = 0; i < kLegCount; ++i)
            lower[i] = minLength[i] - (jb.dp[0] + w[0] * g.platform[i].norm()) * 0.5 * spacing;
        cb = legCurvatureBounds(g, jb, lower);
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
        if (vBound >= 0.995 * vSampled || intervals >= maxIntervals || m_options.paperMode) {
            for (int i = 0; i < kLegCount; ++i)
                maxRate[i] += cb.d3[i] * slackFactor;
            maxSpeed += jb.dp[1] * 0.5 * spacing;
            break;
        }
        intervals *= 2;
    }
    if (m_options.pieceVisitor) {
        // One pointer captured: std::function keeps it inline (no allocation per piece).
        const std::function<PoseJet(double)> jet
            = [source = &jetAt](double u) { return (*source)(u); };
        PieceVisit visit;
        visit.index = index;
        visit.worker = worker;
        visit.piece = &piece;
        visit.geometry = &g;
        visit.jet = &jet;
        visit.bounds = &jb;
        visit.rotationBounds = &w;
        visit.curvature = &cb;
        visit.samples = samples.data();
        visit.sampleCount = samples.size();
        visit.curveLength = piece.kind == PieceKind::Segment ? curve.length : 0.0;
        m_options.pieceVisitor(visit);
    }

    // Feed: tool-tip speed |dp/du| u̇ ≤ F (segments are parameterised by arclength: 1).
    double v = feed;
    if (piece.kind == PieceKind::Blend)
        v = maxSpeed > 0.0 ? feed / maxSpeed : feed;
    const double feedBound = v;
    LimitKind limit = feedKind;
    int actuator = 0;
    if (m_options.paperMode) {
        out.v = v;
        out.a = out.j = std::numeric_limits<double>::infinity();
        piece.limit = LimitKind::Unlimited;
        return out;
    }
    // Share of each actuator's acceleration and jerk given to the path terms (d2l*v^2,
    // d3l*v^3) versus the tangential ones (dl*a, dl*j). Blends are short and taken at nearly
    // constant speed, so they give most to the path; segments keep more for speed changes.
    const bool isBlend = piece.kind == PieceKind::Blend;
    const double pathAccShare = isBlend ? 0.7 : 0.5;
    const double pathJerkShare = isBlend ? 0.6 : 0.25;
    const double crossJerkShare = isBlend ? 0.2 : 0.25;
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
    out.v = v;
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
    piece.limit = limit;
    piece.actuator = std::uint8_t(actuator);
    piece.feedRatio = float(std::min(1.0, v / std::max(feedBound, 1e-300)));
    return out;
}

void TrajectoryBuilder::computeBounds()
{
    auto &pieces = m_traj->m_pieces;
    m_bounds.assign(pieces.size(), PieceBound{});
    std::atomic<std::size_t> done{0};
    std::atomic<bool> cancel{false};
    parallelForWorkers(
        pieces.size(), m_options.threads, [&](unsigned worker, std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end && !cancel; ++p) {
                if (pieces[p].moves())
                    m_bounds[p] = boundsFor(pieces[p], p, worker);
                if (((p - begin) & 0x3FFF) == 0x3FFF) {
                    const std::size_t d = done.fetch_add(0x4000) + 0x4000;
                    if (begin == 0 && !progress(0.3 + 0.5 * double(d) / double(pieces.size())))
                        cancel = true;
                }
            }
        });
    if (cancel)
        m_cancelled = true;
}

void TrajectoryBuilder::planSpeeds()
{
    auto &pieces = m_traj->m_pieces;
    const std::size_t n = pieces.size();
    if (n == 0)
        return;
    // J[p]: speed at the junction after piece p, in units of piece p+1's parameter.
    // kappa[p]: multiplies a speed in piece p's units at its end into piece p+1's units.
    std::vector<double> junction(n, 0.0), kappa(n, 1.0);
    for (std::size_t p = 0; p + 1 < n; ++p) {
        const Piece &a = pieces[p];
        const Piece &b = pieces[p + 1];
        const bool connected = a.moves() && b.moves()
                               && ((a.kind == PieceKind::Segment && b.kind == PieceKind::Segment
                                    && a.curve == b.curve)
                                   || a.kind == PieceKind::Blend || b.kind == PieceKind::Blend);
        if (!connected || m_options.paperMode) {
            junction[p] = 0.0;
            continue;
        }
        kappa[p] = m_bounds[p].scale / m_bounds[p + 1].scale;
        junction[p] = std::min(m_bounds[p].v * kappa[p], m_bounds[p + 1].v);
    }
    junction[n - 1] = 0.0;

    if (m_options.paperMode) {
        // The paper: constant programmed speed on every segment, velocity jumps between.
        for (std::size_t p = 0; p < n; ++p) {
            Piece &piece = pieces[p];
            if (!piece.moves())
                continue;
            const double v = m_bounds[p].v;
            Profile &pr = piece.profile;
            pr.length = piece.u1 - piece.u0;
            pr.v0 = pr.vp = pr.v1 = v;
            pr.amax = pr.jmax = 0.0f;

            pr.tCruise = pr.length / v;
        }
    } else {
        auto length = [&](std::size_t p) { return pieces[p].u1 - pieces[p].u0; };
        // Backward: every piece must be able to slow down to what follows.
        for (std::size_t p = n; p-- > 0;) {
            if (!pieces[p].moves())
                continue;
            const PieceBound &b = m_bounds[p];
            const double out = junction[p] / kappa[p];
            const double in = reachableVelocity(out, length(p), b.a, b.j, b.v);
            if (p > 0)
                junction[p - 1] = std::min(junction[p - 1], in);
        }
        // Forward: and speed up only as far as it can.
        for (std::size_t p = 0; p < n; ++p) {
            if (!pieces[p].moves())
                continue;
            const PieceBound &b = m_bounds[p];
            const double in = p > 0 ? junction[p - 1] : 0.0;
            const double out = reachableVelocity(in, length(p), b.a, b.j, b.v);
            junction[p] = std::min(junction[p], out * kappa[p]);
        }
        std::atomic<bool> infeasible{false};
        parallelFor(n, m_options.threads, [&](std::size_t begin, std::size_t end) {
            for (std::size_t p = begin; p < end; ++p) {
                Piece &piece = pieces[p];
                if (!piece.moves())
                    continue;
                const PieceBound &b = m_bounds[p];
                const double in = p > 0 ? junction[p - 1] : 0.0;
                const double out = junction[p] / kappa[p];
                bool ok = true;
                piece.profile = planProfile(length(p), in, out, b.v, b.a, b.j, &ok);
                if (!ok)
                    infeasible = true;
                // Feed-override headroom: a piece that changes speed uses its (a, j) bounds.
                const Profile &pr = piece.profile;
                const bool accelerates = pr.vp != pr.v0 || pr.vp != pr.v1;
                piece.overrideHeadroom = accelerates ? b.headAccel : b.headCruise;
            }
        });
        if (infeasible) {
            m_diagnostics.push_back({m_traj->m_program->fileName, 0, 0, Severity::Error,
                                     "plan.internal",
                                     "internal planner error: a profile could not meet its end "
                                     "speed (please report this program)"});
        }
    }
    double t = 0.0;
    for (Piece &piece : pieces) {
        piece.t0 = t;
        t += piece.duration();
    }
}

PlanResult TrajectoryBuilder::run()
{
    PlanResult result;
    collectSegments();
    if (!m_cancelled && progress(0.2))
        computeBlends();
    if (!m_cancelled && progress(0.3)) {
        buildPieces();
        computeBounds();
    }
    if (!m_cancelled && progress(0.8))
        planSpeeds();
    if (m_cancelled) {
        result.cancelled = true;
        return result;
    }
    progress(1.0);
    m_traj->m_pieces.shrink_to_fit();
    result.trajectory = m_traj;
    result.diagnostics = std::move(m_diagnostics);
    return result;
}

PlanResult planTrajectory(std::shared_ptr<const gcode::Program> program,
                          const MachineModel &machine, const PlanOptions &options)
{
    TrajectoryBuilder builder(std::move(program), machine, options);
    return builder.run();
}

} // namespace hexamill::motion
