#include "hexamill/motion/planner.h"

#include "hexamill/common/parallel.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/motion/legs.h"
#include "hexamill/motion/segment.h"
#include "motion/codes.h"
#include "motion/trajectory_builder.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>

namespace hexamill::motion {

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
    m_diagnostics.push_back(
        {p.fileOf(command), c.line, c.column, Severity::Warning, code, message});
}

void TrajectoryBuilder::addEvent(std::uint32_t index, PieceKind kind, double seconds,
                                 std::uint16_t tool)
{
    Piece p;
    p.kind = kind;
    p.command = index;
    p.tool = tool;
    p.profile.tCruise = std::max(0.0, seconds);
    m_events.emplace_back(std::uint32_t(m_segments.size()), p);
}

void TrajectoryBuilder::addSegment(std::uint32_t index, const gcode::Command &cmd,
                                   CollectState &state)
{
    const gcode::Program &prog = *m_traj->m_program;
    const PlannerParameters &pp = m_machine.planner;
    const Curve curve = makeSegmentCurve(prog, state.pos, cmd);
    if (curve.length <= kMinParameterLength) {
        state.pos = cmd.end;
        return;
    }
    SegmentInfo s;
    s.length = curve.length;
    s.rotaryOnly = curve.rotaryOnly;
    s.tool = state.tool;
    s.breakBefore = state.broken;
    s.tolerance = state.tolerance;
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
    if (state.pendingOverride) {
        m_traj->m_startOverrides.emplace_back(std::uint32_t(m_segments.size()), state.pos);
        state.pendingOverride = false;
    }
    m_traj->m_segmentCommands.push_back(index);
    m_segments.push_back(s);
    if (!curve.rotaryOnly)
        m_traj->m_pathLengthMm += curve.length;
    state.broken = false;
    state.pos = cmd.end;
}

void TrajectoryBuilder::changeToolOffset(std::uint32_t index, const gcode::Command &cmd,
                                         CollectState &state)
{
    gcode::Position &pos = state.pos;
    const Eigen::Vector3d newC = cmd.toolOffset();
    const Eigen::Vector3d oldC = m_traj->m_toolOffsets[state.tool];
    const Pose here = toPose(pos);
    // The platform does not move: the tool tip it carries is now somewhere else.
    const Eigen::Vector3d shift = rotationMatrix(here.angles) * (oldC - newC);
    const bool tilted = here.angles.cwiseAbs().maxCoeff() > 1e-9;
    if (tilted && (shift - Eigen::Vector3d(0, 0, shift.z())).norm() > 1e-6) {
        std::ostringstream msg;
        msg.precision(4);
        msg << "tool offset changed while the platform is tilted (A" << pos[3] << " B" << pos[4]
            << " C" << pos[5] << "): the tool tip moves by (" << shift.x() << ", " << shift.y()
            << ", " << shift.z() << ") mm, not only along Z; change tools with the platform level";
        warn(index, codes::kToolOffsetTilted, msg.str());
    }
    for (int k = 0; k < 3; ++k)
        pos[k] += shift[k];
    state.tool = toolIndex(newC);
    state.pendingOverride = true;
    addEvent(index, PieceKind::Event, 0.0, state.tool);
    state.broken = true;
}

void TrajectoryBuilder::collectSegments()
{
    const gcode::Program &prog = *m_traj->m_program;
    CollectState state;
    state.pos = prog.start;
    m_traj->m_startPose = toPose(prog.start);
    state.tool = toolIndex(prog.startToolOffset);
    m_traj->m_segmentCommands.reserve(prog.motionCount());
    m_segments.reserve(prog.motionCount());

    for (std::uint32_t i = 0; i < prog.commands.size(); ++i) {
        if ((i & 0xFFFF) == 0 && !progress(0.2 * double(i) / double(prog.commands.size())))
            return;
        if (!collectCommand(i, state))
            return;
    }
}

bool TrajectoryBuilder::collectCommand(std::uint32_t i, CollectState &state)
{
    const gcode::Command &cmd = m_traj->m_program->commands[i];
    // Commands that stop the motion (dwell, stop, tool change, ...) break the blending.
    switch (cmd.kind) {
    case gcode::CommandKind::Motion:
        addSegment(i, cmd, state);
        break;
    case gcode::CommandKind::ToolOffset:
        changeToolOffset(i, cmd, state);
        break;
    case gcode::CommandKind::PathMode:
        state.tolerance = cmd.value < 0.0 ? m_machine.planner.blendToleranceMm : cmd.value;
        break;
    case gcode::CommandKind::Dwell:
        addEvent(i, PieceKind::Dwell, cmd.value, state.tool);
        state.broken = true;
        break;
    case gcode::CommandKind::Stop:
        addEvent(i, PieceKind::Stop, 0.0, state.tool);
        state.broken = true;
        break;
    case gcode::CommandKind::End:
        addEvent(i, PieceKind::End, 0.0, state.tool);
        return false;
    case gcode::CommandKind::Spindle:
    case gcode::CommandKind::ToolChange:
        addEvent(i, PieceKind::Event, 0.0, state.tool);
        state.broken = true;
        break;
    case gcode::CommandKind::Message:
        // Messages do not stop the motion (the text is in the program listing).
        break;
    }
    return true;
}

namespace {

/// Corners turning by more than this are not blended [rad] (120°, 2π/3 exactly as before).
constexpr double kMaxBlendedTurnRad = 2.0 * kPi / 3.0;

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
    // trims[k]: how much the blend at the corner after segment k cuts from both segments (0:
    // no blend there).
    std::vector<double> trims(n - 1, 0.0);
    std::atomic<bool> cancel{false};
    parallelFor(n - 1, m_options.threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end && !cancel; ++k)
            trims[k] = blendTrim(k); // each junction writes only its own element
    });
    auto &blends = m_traj->m_blends;
    std::size_t count = 0;
    for (std::size_t k = 0; k + 1 < n; ++k)
        count += trims[k] > 0.0;
    blends.reserve(count);
    for (std::size_t k = 0; k + 1 < n; ++k)
        if (trims[k] > 0.0)
            blends.push_back({std::uint32_t(k), trims[k]});
}

double TrajectoryBuilder::blendTrim(std::size_t k) const
{
    const SegmentInfo &a = m_segments[k];
    const SegmentInfo &b = m_segments[k + 1];
    if (b.breakBefore || a.tolerance <= 0.0 || a.rotaryOnly || b.rotaryOnly)
        return 0.0;
    const Curve from = m_traj->segmentCurve(k);
    const Curve to = m_traj->segmentCurve(k + 1);
    // Corners sharper than 120° (reversals) stop exactly: a blend inside the tolerance
    // would be a tiny loop taken at a crawl, no faster than stopping.
    const Eigen::Vector3d tIn = from.jet(from.length).dp.normalized();
    const Eigen::Vector3d tOut = to.jet(0.0).dp.normalized();
    if (tIn.dot(tOut) < std::cos(kMaxBlendedTurnRad))
        return 0.0;
    const double tol = a.tolerance;
    const double angleTol = tol / 50.0; // a point 50 mm up the tool stays within tol
    double d = 0.5 * std::min(from.length, to.length);
    for (int it = 0; it < 12 && d > 1e-6; ++it) {
        const Blend blend = makeCornerBlend(from, d, to, d);
        const Deviation dev = blendDeviation(blend, from, d, to, d);
        const double ratio = std::max(dev.position / (0.85 * tol), dev.angle / (0.85 * angleTol));
        if (ratio <= 1.0)
            return d;
        d *= std::clamp(0.95 / ratio, 0.05, 0.9);
    }
    return 0.0;
}

int TrajectoryBuilder::partsOf(double u0, double u1) const
{
    const double maxLen = std::max(1e-3, m_options.maxPieceLength);
    return u1 - u0 > kMinParameterLength ? int(std::min(1000.0, std::ceil((u1 - u0) / maxLen))) : 0;
}

void TrajectoryBuilder::pushSegmentPieces(std::size_t k, double u0, double u1, std::ptrdiff_t blend)
{
    auto &pieces = m_traj->m_pieces;
    const SegmentInfo &s = m_segments[k];
    const std::uint32_t command = m_traj->m_segmentCommands[k];
    if (const int parts = partsOf(u0, u1); parts > 0) {
        for (int p = 0; p < parts; ++p) {
            Piece piece;
            piece.kind = PieceKind::Segment;
            piece.curve = std::uint32_t(k);
            piece.command = command;
            piece.tool = s.tool;
            piece.u0 = u0 + (u1 - u0) * double(p) / parts;
            piece.u1 = p + 1 == parts ? u1 : u0 + (u1 - u0) * double(p + 1) / parts;
            storeFeed(piece, s.feed, s.feedKind);
            pieces.push_back(piece);
        }
    }
    if (blend >= 0) {
        Piece piece;
        piece.kind = PieceKind::Blend;
        piece.curve = std::uint32_t(blend);
        // The blend belongs to the line it leads into.
        piece.command = m_traj->m_segmentCommands[k + 1];
        piece.tool = s.tool;
        piece.u0 = 0.0;
        piece.u1 = 1.0;
        // The slower of the two segments' feeds.
        const SegmentInfo &b = m_segments[k + 1];
        storeFeed(piece, std::min(s.feed, b.feed), s.feed <= b.feed ? s.feedKind : b.feedKind);
        pieces.push_back(piece);
    }
}

void TrajectoryBuilder::buildPieces()
{
    auto &pieces = m_traj->m_pieces;
    // Each segment's parameter range without its blends' trims: blends are in segment order, at
    // most one after each segment (blend b leads from segment blends[b].from into the next).
    const std::vector<BlendRef> &blends = m_traj->m_blends;
    auto forEachRange = [&](auto fn) {
        std::size_t nextBlend = 0;
        double trimStart = 0.0;
        for (std::size_t k = 0; k < m_segments.size(); ++k) {
            const bool blendAfter = nextBlend < blends.size() && blends[nextBlend].from == k;
            const double trimEnd = blendAfter ? blends[nextBlend].trim : 0.0;
            fn(k, trimStart, m_segments[k].length - trimEnd,
               blendAfter ? std::ptrdiff_t(nextBlend) : std::ptrdiff_t(-1));
            nextBlend += blendAfter;
            trimStart = trimEnd;
        }
    };
    // The exact count first: the largest array of a plan is never grown (nor copied to
    // shrink it).
    std::size_t count = blends.size() + m_events.size();
    forEachRange([&](std::size_t, double u0, double u1, std::ptrdiff_t) {
        count += std::size_t(partsOf(u0, u1));
    });
    pieces.reserve(count);
    std::size_t nextEvent = 0;
    auto flushEvents = [&](std::size_t segment) {
        while (nextEvent < m_events.size() && m_events[nextEvent].first <= segment)
            pieces.push_back(m_events[nextEvent++].second);
    };
    forEachRange([&](std::size_t k, double u0, double u1, std::ptrdiff_t blend) {
        flushEvents(k);
        pushSegmentPieces(k, u0, u1, blend);
    });
    flushEvents(std::numeric_limits<std::size_t>::max());
    // Everything the bounds need is in the pieces now. (Swapped with empty vectors: `v = {}`
    // would keep the capacity.)
    std::vector<std::pair<std::uint32_t, Piece>>().swap(m_events);
    std::vector<SegmentInfo>().swap(m_segments);
}

void TrajectoryBuilder::computeBounds()
{
    auto &pieces = m_traj->m_pieces;
    // One checker per worker, made here on the planning thread (PlanOptions::checkerFor).
    std::vector<PieceChecker *> checkers(workerCount(pieces.size(), m_options.threads), nullptr);
    if (m_options.checkerFor)
        for (unsigned w = 0; w < checkers.size(); ++w)
            checkers[w] = &m_options.checkerFor(w);
    std::atomic<std::size_t> done{0};
    std::atomic<bool> cancel{false};
    parallelForWorkers(
        pieces.size(), m_options.threads, [&](unsigned worker, std::size_t begin, std::size_t end) {
            if (checkers[worker])
                checkers[worker]->beginChunk(begin, end);
            for (std::size_t p = begin; p < end && !cancel; ++p) {
                if (pieces[p].moves())
                    storeBound(pieces[p], boundsFor(pieces[p], p, checkers[worker]));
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

void TrajectoryBuilder::planPaperSpeeds(std::size_t count)
{
    // The paper: constant programmed speed on every segment, velocity jumps between.
    auto &pieces = m_traj->m_pieces;
    for (std::size_t p = 0; p < count; ++p) {
        Piece &piece = pieces[p];
        if (!piece.moves())
            continue;
        const double v = boundOf(piece).v;
        Profile &pr = piece.profile;
        pr.v0 = pr.vp = pr.v1 = v;
        pr.amax = pr.jmax = 0.0f;
        pr.tCruise = (piece.u1 - piece.u0) / v;
    }
}

bool TrajectoryBuilder::connected(std::size_t p) const
{
    const auto &pieces = m_traj->m_pieces;
    if (p + 1 >= pieces.size())
        return false;
    const Piece &a = pieces[p];
    const Piece &b = pieces[p + 1];
    return a.moves() && b.moves()
           && ((a.kind == PieceKind::Segment && b.kind == PieceKind::Segment && a.curve == b.curve)
               || a.kind == PieceKind::Blend || b.kind == PieceKind::Blend);
}

double TrajectoryBuilder::kappa(std::size_t p) const
{
    if (m_options.paperMode || !connected(p))
        return 1.0;
    const auto &pieces = m_traj->m_pieces;
    return boundOf(pieces[p]).scale / boundOf(pieces[p + 1]).scale;
}

double TrajectoryBuilder::backwardIn(std::size_t p, double after) const
{
    const Piece &piece = m_traj->m_pieces[p];
    const PieceBound b = boundOf(piece);
    const double out = after / kappa(p);
    return reachableVelocity(out, piece.u1 - piece.u0, b.a, b.j, b.v);
}

double TrajectoryBuilder::forwardOut(std::size_t p, double before) const
{
    const Piece &piece = m_traj->m_pieces[p];
    const PieceBound b = boundOf(piece);
    const double out = reachableVelocity(before, piece.u1 - piece.u0, b.a, b.j, b.v);
    return out * kappa(p);
}

double TrajectoryBuilder::junctionBound(std::size_t p) const
{
    const auto &pieces = m_traj->m_pieces;
    if (!connected(p) || m_options.paperMode)
        return 0.0;
    return std::min(boundOf(pieces[p]).v * kappa(p), boundOf(pieces[p + 1]).v);
}

void TrajectoryBuilder::lookAhead(std::vector<double> &junction) const
{
    const auto &pieces = m_traj->m_pieces;
    const std::size_t n = pieces.size();
    // Backward: every piece must be able to slow down to what follows.
    for (std::size_t p = n; p-- > 0;) {
        if (!pieces[p].moves())
            continue;
        const double in = backwardIn(p, junction[p]);
        if (p > 0)
            junction[p - 1] = std::min(junction[p - 1], in);
    }
    // Forward: and speed up only as far as it can.
    for (std::size_t p = 0; p < n; ++p) {
        if (!pieces[p].moves())
            continue;
        const double in = p > 0 ? junction[p - 1] : 0.0;
        junction[p] = std::min(junction[p], forwardOut(p, in));
    }
}

bool TrajectoryBuilder::planProfiles(const std::vector<double> &junction, std::size_t count,
                                     double in0)
{
    auto &pieces = m_traj->m_pieces;
    // Each piece's end speed in its own units, in place of its scale (kappa(p) reads the next
    // piece's scale, which a parallel neighbour would overwrite; in order, nothing is read
    // after it is written).
    for (std::size_t p = 0; p < count; ++p)
        if (pieces[p].moves())
            pieces[p].profile.v1 = junction[p] / kappa(p);
    std::atomic<bool> infeasible{false};
    parallelFor(count, m_options.threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t p = begin; p < end; ++p) {
            Piece &piece = pieces[p];
            if (!piece.moves())
                continue;
            const PieceBound b = boundOf(piece);
            const double in = p > 0 ? junction[p - 1] : in0;
            const double out = piece.profile.v1;
            bool ok = true;
            piece.profile = planProfile(piece.u1 - piece.u0, in, out, b.v, b.a, b.j, &ok);
            if (!ok)
                infeasible = true;
            // Feed-override headroom: a piece that changes speed uses its (a, j) bounds.
            const Profile &pr = piece.profile;
            const bool accelerates = pr.vp != pr.v0 || pr.vp != pr.v1;
            piece.overrideHeadroom = accelerates ? b.headAccel : b.headCruise;
        }
    });
    return !infeasible;
}

void TrajectoryBuilder::addInfeasibleError()
{
    m_diagnostics.push_back({m_traj->m_program->fileName, 0, 0, Severity::Error, codes::kInternal,
                             "internal planner error: a profile could not meet its end "
                             "speed (please report this program)"});
}

void TrajectoryBuilder::planSpeeds()
{
    auto &pieces = m_traj->m_pieces;
    const std::size_t n = pieces.size();
    if (n == 0)
        return;
    // J[p]: speed at the junction after piece p, in units of piece p+1's parameter (kappa(p)
    // converts from piece p's).
    std::vector<double> junction(n, 0.0);
    for (std::size_t p = 0; p + 1 < n; ++p)
        junction[p] = junctionBound(p);
    junction[n - 1] = 0.0;

    if (m_options.paperMode) {
        planPaperSpeeds(n);
    } else {
        lookAhead(junction);
        if (!planProfiles(junction, n, 0.0))
            addInfeasibleError();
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
