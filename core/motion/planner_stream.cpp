// The plan of planTrajectory() in bounded windows (planStreaming(); ARCHITECTURE.md §5,
// "Streaming"): segments are collected, blended, cut into pieces and bounded a step at a time;
// a window is planned up to its last junction whose backward-pass speed cannot depend on what
// follows, handed to the sink and dropped. Every stage does the whole plan's arithmetic on the
// same values, in the same order, so the pieces are the same bit for bit.

#include "hexamill/common/parallel.h"
#include "hexamill/motion/planner.h"
#include "hexamill/motion/segment.h"
#include "motion/trajectory_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexamill::motion {

namespace {

/// An upper bound of velocityChangeTime(dv, a, j) in floating point over every dv in
/// [0, dvMax]: each of its two formulas is monotone in dv (IEEE division, addition and sqrt
/// round monotonically), so neither exceeds its value at dvMax, whichever one is taken.
double changeTimeUpTo(double dvMax, double a, double j)
{
    if (!(dvMax > 0.0))
        return 0.0;
    return std::max(dvMax / a + a / j, 2.0 * std::sqrt(dvMax / j));
}

/// True when reachableVelocity(out, distance, a, j, vcap) returns vcap exactly for every
/// out ≥ outLo: for out ≥ vcap by its first test; below, its second test computes
/// 0.5 (out + vcap) · T(vcap − out) ≤ vcap · T(vcap − outLo) ≤ distance, every operation
/// rounded monotonically.
bool reachesCapFromAny(double outLo, double distance, double a, double j, double vcap)
{
    if (!(distance > 0.0))
        return false;
    if (outLo >= vcap)
        return true;
    return vcap * changeTimeUpTo(vcap - outLo, a, j) <= distance;
}

/// A lower bound of reachableVelocity(out, distance, a, j, vcap) over every out ≥ outLo: the
/// largest w ≤ vcap with w · T(w − outLo) ≤ distance is reachable from any out in [outLo, w]
/// (the change out → w needs 0.5 (out + w) T(w − out) ≤ w T(w − outLo)), and from out > w the
/// result is at least min(out, vcap). Found by bisection, then lowered by 10⁻⁶ for the
/// rounding of reachableVelocity() (whose error is ~10⁻¹², tst_scurve): a bound for choosing
/// where to close a window, confirmed by the next window (streamPlan()).
double reachLowerBound(double outLo, double distance, double a, double j, double vcap)
{
    const double floor = std::min(outLo, vcap);
    if (!(distance > 0.0))
        return floor;
    auto fits = [&](double w) {
        return w * velocityChangeTime(w - outLo, a, j) * (1.0 + 1e-9) <= distance;
    };
    double lo = floor, hi = vcap;
    if (fits(hi)) {
        lo = hi;
    } else {
        for (int i = 0; i < 64 && hi - lo > 1e-12 * hi; ++i) {
            const double mid = 0.5 * (lo + hi);
            (fits(mid) ? lo : hi) = mid;
        }
    }
    return std::max(floor, lo * (1.0 - 1e-6));
}

} // namespace

void TrajectoryBuilder::streamCollect(std::size_t batch)
{
    // Up to `batch` more segments (or events, for a program of events).
    const auto &commands = m_traj->m_program->commands;
    Stream &st = m_stream;
    const std::size_t segments = m_segments.size() + batch, events = m_events.size() + batch;
    while (!st.collected && m_segments.size() < segments && m_events.size() < events) {
        if (st.command >= commands.size()) {
            st.collected = true;
            break;
        }
        if (!collectCommand(st.command++, st.collect))
            st.collected = true;
    }
}

void TrajectoryBuilder::streamBlend()
{
    Stream &st = m_stream;
    const std::size_t n = m_segments.size();
    // Junctions [blended, n − 1) have both their segments now.
    const std::size_t end = n > 0 ? n - 1 : 0;
    if (end > st.blended) {
        if (!m_options.paperMode) {
            std::vector<double> trims(end - st.blended, 0.0);
            const std::size_t first = st.blended;
            parallelFor(trims.size(), m_options.threads, [&](std::size_t begin, std::size_t stop) {
                for (std::size_t k = begin; k < stop; ++k)
                    trims[k] = blendTrim(first + k);
            });
            for (std::size_t k = 0; k < trims.size(); ++k)
                if (trims[k] > 0.0)
                    m_traj->m_blends.push_back({std::uint32_t(first + k), trims[k]});
        }
        st.blended = end;
    }
    if (st.collected)
        st.blended = n; // the last segment has no junction after it
}

void TrajectoryBuilder::streamPieces()
{
    Stream &st = m_stream;
    auto &pieces = m_traj->m_pieces;
    const std::vector<BlendRef> &blends = m_traj->m_blends;
    auto flushEvents = [&](std::size_t segment) {
        while (st.nextEvent < m_events.size() && m_events[st.nextEvent].first <= segment)
            pieces.push_back(m_events[st.nextEvent++].second);
    };
    // As buildPieces(): a segment once the junction after it is decided.
    for (; st.pieced < st.blended; ++st.pieced) {
        const std::size_t k = st.pieced;
        flushEvents(k);
        const bool blendAfter = st.nextBlend < blends.size() && blends[st.nextBlend].from == k;
        const double trimEnd = blendAfter ? blends[st.nextBlend].trim : 0.0;
        pushSegmentPieces(k, st.trimStart, m_segments[k].length - trimEnd,
                          blendAfter ? std::ptrdiff_t(st.nextBlend) : std::ptrdiff_t(-1));
        st.nextBlend += blendAfter;
        st.trimStart = trimEnd;
    }
    if (st.collected && st.pieced == m_segments.size())
        flushEvents(std::numeric_limits<std::size_t>::max());
}

void TrajectoryBuilder::streamBound(PlanSink &sink)
{
    Stream &st = m_stream;
    auto &pieces = m_traj->m_pieces;
    const std::size_t from = st.bounded, count = pieces.size() - from;
    if (count == 0)
        return;
    // The checkers as computeBounds() asks for them, once per step (the caller keeps them).
    std::vector<PieceChecker *> checkers(workerCount(count, m_options.threads), nullptr);
    if (m_options.checkerFor)
        for (unsigned w = 0; w < checkers.size(); ++w)
            checkers[w] = &m_options.checkerFor(w);
    const std::size_t base = st.pieceBase + from;
    parallelForWorkers(
        count, m_options.threads, [&](unsigned worker, std::size_t begin, std::size_t end) {
            if (checkers[worker])
                checkers[worker]->beginChunk(base + begin, base + end);
            for (std::size_t p = from + begin; p < from + end; ++p)
                if (pieces[p].moves())
                    storeBound(pieces[p], boundsFor(pieces[p], st.pieceBase + p, checkers[worker]));
        });
    st.bounded = pieces.size();
    sink.bounded(base, pieces.data() + from, count);
}

std::ptrdiff_t TrajectoryBuilder::closingJunction(std::size_t scan, bool &exact) const
{
    // Walking back from the window's end, a lower bound `lo` of the backward speed at each
    // junction, whatever comes after the window (the end speed of its last piece is unknown:
    // ≥ 0). The backward pass gives junction q min(bound(q), reach of piece q + 1 from its end
    // speed) ≤ bound(q); once the reach is proven ≥ bound(q), junction q has bound(q) whatever
    // follows.
    const auto &pieces = m_traj->m_pieces;
    const std::size_t m = pieces.size();
    if (m < 2)
        return -1;
    const std::size_t stop = m - 1 > scan ? m - 1 - scan : 0;
    double lo = 0.0;
    bool loExact = true;
    for (std::size_t q = m - 1; q-- > stop;) {
        const std::size_t p = q + 1;
        const double bound = junctionBound(q);
        if (bound == 0.0 || !pieces[p].moves()) { // a stop: 0 whatever follows
            exact = true;
            return std::ptrdiff_t(q);
        }
        const PieceBound b = boundOf(pieces[p]);
        const double a = b.a, j = b.j, length = pieces[p].u1 - pieces[p].u0;
        const double outLo = p + 1 == m ? 0.0 : lo / kappa(p);
        // reachableVelocity() never returns less than min(out, vcap) ...
        if (std::min(outLo, b.v) >= bound) {
            exact = loExact;
            return std::ptrdiff_t(q);
        }
        // ... and returns vcap (≥ bound) when its own test says the change fits ...
        if (reachesCapFromAny(outLo, length, a, j, b.v)) {
            exact = loExact;
            return std::ptrdiff_t(q);
        }
        // ... and, in exact arithmetic, at least what the bound of the change's length allows.
        const double w = reachLowerBound(outLo, length, a, j, b.v);
        if (w >= bound) {
            exact = false;
            return std::ptrdiff_t(q);
        }
        loExact = loExact && w <= std::min(outLo, b.v);
        lo = std::min(bound, w);
    }
    return -1;
}

bool TrajectoryBuilder::streamPlan(std::size_t last, double closing, PlanSink &sink)
{
    Stream &st = m_stream;
    auto &pieces = m_traj->m_pieces;
    const std::size_t count = last + 1;
    std::vector<double> junction(count, 0.0);
    for (std::size_t p = 0; p < last; ++p)
        junction[p] = junctionBound(p);
    junction[last] = closing;
    if (m_options.paperMode) {
        planPaperSpeeds(count);
    } else {
        // lookAhead() on the window: backward from its closing junction ...
        bool firstMoves = false;
        double firstIn = 0.0;
        for (std::size_t p = count; p-- > 0;) {
            if (!pieces[p].moves())
                continue;
            const double in = backwardIn(p, junction[p]);
            if (p > 0) {
                junction[p - 1] = std::min(junction[p - 1], in);
            } else {
                firstMoves = true;
                firstIn = in;
            }
        }
        // ... which must give the junction before it the speed the last window closed with
        // (min(bound, firstIn) == bound): then that window's pieces were final. Wrong only if
        // a bound-closure was wrong (closingJunction()).
        if (st.closedAt >= 0.0 && firstMoves && !(std::min(st.closedAt, firstIn) == st.closedAt))
            return false;
        // ... then forward from the last window's final speed.
        for (std::size_t p = 0; p < count; ++p) {
            if (!pieces[p].moves())
                continue;
            const double in = p > 0 ? junction[p - 1] : st.in0;
            junction[p] = std::min(junction[p], forwardOut(p, in));
        }
        if (!planProfiles(junction, count, st.in0))
            st.infeasible = true;
    }
    for (std::size_t p = 0; p < count; ++p) {
        Piece &piece = pieces[p];
        piece.t0 = st.time;
        st.time += piece.duration();
        if (piece.kind == PieceKind::Segment)
            piece.curve += std::uint32_t(st.segBase);
        else if (piece.kind == PieceKind::Blend)
            piece.curve += std::uint32_t(st.blendBase);
    }
    sink.planned(st.pieceBase, pieces.data(), count);
    st.in0 = junction[last];
    st.closedAt = m_options.paperMode ? -1.0 : closing;
    streamDrop(count);
    return true;
}

void TrajectoryBuilder::streamDrop(std::size_t count)
{
    Stream &st = m_stream;
    auto &pieces = m_traj->m_pieces;
    pieces.erase(pieces.begin(), pieces.begin() + std::ptrdiff_t(count));
    st.pieceBase += count;
    st.bounded -= count;
    m_events.erase(m_events.begin(), m_events.begin() + std::ptrdiff_t(st.nextEvent));
    st.nextEvent = 0;
    // The first segment still needed: that of the first moving piece left, else the first not
    // made into pieces; at least the last segment stays (the next one starts at its end).
    auto &blends = m_traj->m_blends;
    std::size_t keep = st.pieced;
    for (const Piece &p : pieces)
        if (p.moves()) {
            keep = p.kind == PieceKind::Segment ? p.curve : blends[p.curve].from;
            break;
        }
    if (!m_segments.empty())
        keep = std::min(keep, m_segments.size() - 1);
    if (keep == 0)
        return;
    auto &commands = m_traj->m_segmentCommands;
    auto &overrides = m_traj->m_startOverrides;
    // Segment `keep` becomes segment 0: its start, unless it has its own, is where the segment
    // before it ended (as segmentCurve() would take it).
    std::vector<std::pair<std::uint32_t, gcode::Position>> moved;
    const bool own = std::any_of(overrides.begin(), overrides.end(),
                                 [&](const auto &o) { return o.first == keep; });
    if (!own)
        moved.emplace_back(0u, m_traj->m_program->commands[commands[keep - 1]].end);
    for (const auto &[segment, start] : overrides)
        if (segment >= keep)
            moved.emplace_back(std::uint32_t(segment - keep), start);
    overrides.swap(moved);
    commands.erase(commands.begin(), commands.begin() + std::ptrdiff_t(keep));
    m_segments.erase(m_segments.begin(), m_segments.begin() + std::ptrdiff_t(keep));
    std::size_t dropBlends = 0;
    while (dropBlends < blends.size() && blends[dropBlends].from < keep)
        ++dropBlends;
    blends.erase(blends.begin(), blends.begin() + std::ptrdiff_t(dropBlends));
    for (BlendRef &b : blends)
        b.from -= std::uint32_t(keep);
    for (Piece &p : pieces) {
        if (p.kind == PieceKind::Segment)
            p.curve -= std::uint32_t(keep);
        else if (p.kind == PieceKind::Blend)
            p.curve -= std::uint32_t(dropBlends);
    }
    for (auto &event : m_events)
        event.first -= std::uint32_t(keep);
    st.nextBlend -= dropBlends;
    st.blended -= keep;
    st.pieced -= keep;
    st.segBase += keep;
    st.blendBase += dropBlends;
}

StreamResult TrajectoryBuilder::runStreaming(const StreamOptions &stream, PlanSink &sink)
{
    StreamResult result;
    StreamStats &stats = result.stats;
    const gcode::Program &prog = *m_traj->m_program;
    Stream &st = m_stream;
    st.collect.pos = prog.start;
    m_traj->m_startPose = toPose(prog.start);
    st.collect.tool = toolIndex(prog.startToolOffset);
    const std::size_t batch = std::max<std::size_t>(1, stream.batchSegments);
    const std::size_t scan = stream.scanPieces ? stream.scanPieces : 2 * batch + 64;
    auto flushDiagnostics = [&] {
        for (Diagnostic &d : m_diagnostics)
            sink.diagnostic(std::move(d));
        m_diagnostics.clear();
    };
    auto &pieces = m_traj->m_pieces;
    for (;;) {
        const double done
            = prog.commands.empty() ? 1.0 : double(st.command) / double(prog.commands.size());
        if (!progress(0.99 * done)) {
            result.cancelled = true;
            return result;
        }
        streamCollect(batch);
        streamBlend();
        streamPieces();
        streamBound(sink);
        flushDiagnostics();
        stats.largestWindow = std::max(stats.largestWindow, pieces.size());
        if (pieces.size() > stream.largeWindowPieces)
            ++stats.oversizedWindows;
        const bool end
            = st.collected && st.pieced == m_segments.size() && st.nextEvent == m_events.size();
        if (end) {
            // The program's last junction is a stop (junction[n − 1] = 0).
            if (!pieces.empty()) {
                ++stats.windows;
                if (!streamPlan(pieces.size() - 1, 0.0, sink)) {
                    result.verified = false;
                    return result;
                }
            }
            break;
        }
        bool exact = false;
        const std::ptrdiff_t closing = stream.closeAnywhere && pieces.size() >= 2
                                           ? std::ptrdiff_t(pieces.size() - 2)
                                           : closingJunction(scan, exact);
        if (closing < 0) {
            ++stats.grownWindows;
            continue;
        }
        ++(exact ? stats.exactClosures : stats.boundClosures);
        ++stats.windows;
        if (!streamPlan(std::size_t(closing), junctionBound(std::size_t(closing)), sink)) {
            result.verified = false;
            return result;
        }
    }
    if (st.infeasible)
        addInfeasibleError();
    flushDiagnostics();
    progress(1.0);
    result.duration = st.time;
    result.pathLengthMm = m_traj->m_pathLengthMm;
    result.startPose = m_traj->m_startPose;
    result.startGeometry = m_traj->m_geometries.front();
    result.pieces = st.pieceBase;
    return result;
}

StreamResult planStreaming(std::shared_ptr<const gcode::Program> program,
                           const MachineModel &machine, const PlanOptions &options,
                           const StreamOptions &stream, PlanSink &sink)
{
    TrajectoryBuilder builder(std::move(program), machine, options);
    return builder.runStreaming(stream, sink);
}

} // namespace hexamill::motion
