#include "ui/view3d/path_geometry.h"

#include "hexamill/common/parallel.h"
#include "hexamill/motion/path_sampler.h"
#include "hexamill/motion/scurve.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace hexamill::ui {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kHugeThreshold = std::size_t(4) << 20;
} // namespace

void *allocateBytes(std::size_t bytes)
{
    if (bytes < kHugeThreshold)
        return ::operator new(bytes);
    const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
    void *p = std::aligned_alloc(kHugePage, rounded);
    if (!p)
        throw std::bad_alloc();
#ifdef __linux__
    ::madvise(p, rounded, MADV_HUGEPAGE); // a hint: failure only costs speed
#endif
    return p;
}

void deallocateBytes(void *p, std::size_t bytes) noexcept
{
    if (bytes < kHugeThreshold)
        ::operator delete(p);
    else
        std::free(p);
}

PathClass classifyMargin(float marginMm, double smallMarginMm)
{
    if (!(marginMm >= 0.0f)) // NaN (joint limit) counts as a violation
        return PathClass::Violation;
    return double(marginMm) < smallMarginMm ? PathClass::SmallMargin : PathClass::Normal;
}

namespace {

PathBufferKind bufferOf(const motion::Trajectory &trajectory, const motion::Piece &piece)
{
    if (!piece.moves())
        return PathBufferKind::None;
    const auto &commands = trajectory.program().commands;
    if (piece.command < commands.size()
        && commands[piece.command].motion == gcode::MotionKind::Rapid)
        return PathBufferKind::Rapid;
    return PathBufferKind::Feed;
}

/// Positions closer than this continue a strip [mm²].
constexpr double kJoinToleranceSq = 1e-8;

int kindIndex(PathBufferKind kind)
{
    return kind == PathBufferKind::Rapid ? 0 : 1;
}

/// A box growing over float positions [mm].
struct Bounds
{
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo;

    void add(const Eigen::Vector3f &q)
    {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    void add(const Bounds &b)
    {
        lo = lo.cwiseMin(b.lo);
        hi = hi.cwiseMax(b.hi);
    }
};

/// Appends interleaved vertices (kPathFloatsPerVertex floats each) at `out`.
struct VertexWriter
{
    float *out;

    void put(const Eigen::Vector3f &q, float distance, float cls)
    {
        out[0] = q.x();
        out[1] = q.y();
        out[2] = q.z();
        out[3] = distance;
        out[4] = cls;
        out += kPathFloatsPerVertex;
    }
};

/// Builds a PathGeometry in three steps, each over all pieces: measure() (parallel: per piece
/// its buffer, chords, length and whether it continues the strip), layout() (serial, light:
/// vertex ranges, start distances, runs) and write() (parallel: the vertices). Both parallel
/// steps sample the pieces with motion::PathSampler, one per chunk.
class GeometryBuilder
{
public:
    GeometryBuilder(const motion::Trajectory &trajectory,
                    const std::vector<float> &pieceStrokeMargin, const PathGeometryOptions &options,
                    PathGeometry &geometry)
        : m_traj(trajectory)
        , m_pieces(trajectory.pieces())
        , m_commands(trajectory.program().commands)
        , m_margins(pieceStrokeMargin)
        , m_haveMargins(pieceStrokeMargin.size() == m_pieces.size())
        , m_options(options)
        , m_g(geometry)
    {}

    void measure();
    void layout();
    void write();

private:
    motion::PathSampler makeSampler() const
    {
        return motion::PathSampler(m_traj, m_options.chordToleranceMm, m_options.maxChordsPerPiece);
    }
    /// The program's line of piece p: a piece from a subroutine file belongs to the line of
    /// the call that led there (the editor shows the program, not the subroutine file).
    std::uint32_t lineOf(std::size_t p) const
    {
        const std::uint32_t c = m_pieces[p].command;
        if (c >= m_commands.size())
            return 0u;
        if (!m_traj.program().runs.empty()) {
            const gcode::SourceRun run = m_traj.program().runOf(c);
            if (run.file != 0)
                return run.callLine;
        }
        return m_commands[c].line;
    }
    /// Measures pieces [begin, end); false when their lines decrease somewhere.
    bool measureChunk(std::size_t begin, std::size_t end);
    /// `previousKind`/`previousEnd` (in/out): the buffer and end of the last moving piece.
    void measurePiece(std::size_t p, motion::PathSampler &sampler, PathBufferKind &previousKind,
                      Eigen::Vector3d &previousEnd);
    void writePiece(std::size_t p, motion::PathSampler &sampler, Bounds &bounds);

    const motion::Trajectory &m_traj;
    const std::vector<motion::Piece> &m_pieces;
    const std::vector<gcode::Command> &m_commands;
    const std::vector<float> &m_margins;
    const bool m_haveMargins;
    const PathGeometryOptions &m_options;
    PathGeometry &m_g;
};

void GeometryBuilder::measure()
{
    const std::size_t n = m_pieces.size();
    m_g.pieces.resize(n);
    m_g.pieceLine.resize(n);
    std::atomic<bool> unsorted{false};
    parallelFor(n, m_options.threads, [&](std::size_t begin, std::size_t end) {
        if (!measureChunk(begin, end))
            unsorted = true;
    });
    m_g.linesSorted = !unsorted;
}

bool GeometryBuilder::measureChunk(std::size_t begin, std::size_t end)
{
    motion::PathSampler sampler = makeSampler();
    // The moving piece before this chunk: where the strip stands.
    PathBufferKind previousKind = PathBufferKind::None;
    Eigen::Vector3d previousEnd = Eigen::Vector3d::Zero();
    for (std::size_t q = begin; q-- > 0;) {
        if (m_pieces[q].moves()) {
            previousKind = bufferOf(m_traj, m_pieces[q]);
            previousEnd = sampler.endPoint(m_pieces[q]);
            break;
        }
    }
    bool sorted = begin == 0 || lineOf(begin - 1) <= lineOf(begin);
    for (std::size_t p = begin; p < end; ++p) {
        m_g.pieceLine[p] = lineOf(p);
        if (p > begin && m_g.pieceLine[p] < m_g.pieceLine[p - 1])
            sorted = false;
        measurePiece(p, sampler, previousKind, previousEnd);
    }
    return sorted;
}

void GeometryBuilder::measurePiece(std::size_t p, motion::PathSampler &sampler,
                                   PathBufferKind &previousKind, Eigen::Vector3d &previousEnd)
{
    PieceVertices &v = m_g.pieces[p];
    v = PieceVertices{0, 0, 0.0f, bufferOf(m_traj, m_pieces[p]), 0};
    if (v.buffer == PathBufferKind::None)
        return;
    std::uint32_t points = 0;
    Eigen::Vector3d start = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
    const double length
        = sampler.samplePiece(m_pieces[p], [&](double, const Eigen::Vector3d &position) {
              if (points++ == 0)
                  start = position;
              last = position;
          });
    // Until layout(): the piece's length, and in `prefix` whether it breaks the strip.
    v.count = points - 1;
    v.distanceMm = float(length);
    v.prefix = v.buffer != previousKind || (start - previousEnd).squaredNorm() > kJoinToleranceSq;
    previousKind = v.buffer;
    previousEnd = last;
}

void GeometryBuilder::layout()
{
    std::size_t counter[2] = {0, 0};
    PathBufferKind lastKind = PathBufferKind::None;
    double distance = 0.0;
    for (std::size_t p = 0; p < m_pieces.size(); ++p) {
        PieceVertices &v = m_g.pieces[p];
        if (v.buffer == PathBufferKind::None) {
            v.first = std::uint32_t(
                lastKind == PathBufferKind::None ? 0 : counter[kindIndex(lastKind)]);
            v.distanceMm = float(distance);
            continue;
        }
        const int k = kindIndex(v.buffer);
        if (v.buffer != lastKind)
            (k == 0 ? m_g.rapidRuns : m_g.feedRuns).push_back(std::uint32_t(p));
        const bool breaks = v.prefix != 0;
        v.prefix = counter[k] == 0 ? 1 : (breaks ? 3 : 0);
        v.first = std::uint32_t(counter[k] + v.prefix);
        counter[k] += v.prefix + v.count;
        const double length = v.distanceMm;
        v.distanceMm = float(distance);
        distance += length;
        lastKind = v.buffer;
    }
    m_g.totalDistanceMm = distance;
    m_g.rapids.data.resize(counter[0] * kPathFloatsPerVertex);
    m_g.feeds.data.resize(counter[1] * kPathFloatsPerVertex);
}

void GeometryBuilder::write()
{
    // Each piece writes its own slots, prefix included.
    std::mutex boundsMutex;
    Bounds all;
    parallelFor(m_pieces.size(), m_options.threads, [&](std::size_t begin, std::size_t end) {
        motion::PathSampler sampler = makeSampler();
        Bounds chunk;
        for (std::size_t p = begin; p < end; ++p) {
            if (m_g.pieces[p].buffer != PathBufferKind::None)
                writePiece(p, sampler, chunk);
        }
        std::lock_guard lock(boundsMutex);
        all.add(chunk);
    });
    if (!m_g.empty()) {
        m_g.boundsMin = all.lo;
        m_g.boundsMax = all.hi;
    }
}

void GeometryBuilder::writePiece(std::size_t p, motion::PathSampler &sampler, Bounds &bounds)
{
    const PieceVertices &v = m_g.pieces[p];
    const motion::Piece &piece = m_pieces[p];
    const float cls
        = float(m_haveMargins ? int(classifyMargin(m_margins[p], m_options.smallMarginMm))
                              : int(PathClass::Normal));
    constexpr float kGap = float(int(PathClass::Gap));
    PathBuffer &buffer = v.buffer == PathBufferKind::Rapid ? m_g.rapids : m_g.feeds;
    VertexWriter out{buffer.data.data() + std::size_t(v.first - v.prefix) * kPathFloatsPerVertex};
    // Distances run linearly in u from this piece's start distance to the next one's.
    const double du = piece.u1 - piece.u0;
    const double d0 = double(v.distanceMm);
    const double length
        = (p + 1 < m_pieces.size() ? double(m_g.pieces[p + 1].distanceMm) : m_g.totalDistanceMm)
          - d0;
    const double perU = du > 0.0 ? length / du : 0.0;
    if (v.prefix == 3) {
        // Gap: a copy of the previous end of this buffer, then of this start, both hidden; the
        // chords into and out of them have no length.
        Eigen::Vector3d previousEnd = Eigen::Vector3d::Zero();
        for (std::size_t q = p; q-- > 0;) {
            if (m_g.pieces[q].buffer == v.buffer) {
                previousEnd = sampler.endPoint(m_pieces[q]);
                break;
            }
        }
        out.put(previousEnd.cast<float>(), float(d0), kGap);
    }
    bool first = true;
    sampler.samplePiece(piece, [&](double u, const Eigen::Vector3d &position) {
        const Eigen::Vector3f q = position.cast<float>();
        const float d = float(d0 + (u - piece.u0) * perU);
        if (first) {
            // The start point: drawn only when this piece starts a stretch.
            first = false;
            if (v.prefix == 3)
                out.put(q, d, kGap);
            if (v.prefix == 0)
                return;
        }
        out.put(q, d, cls);
        bounds.add(q);
    });
}

} // namespace

PathGeometry buildPathGeometry(const motion::Trajectory &trajectory,
                               const std::vector<float> &pieceStrokeMargin,
                               const PathGeometryOptions &options)
{
    PathGeometry g;
    if (trajectory.pieces().empty())
        return g;
    GeometryBuilder builder(trajectory, pieceStrokeMargin, options, g);
    builder.measure();
    builder.layout();
    builder.write();
    return g;
}

PathGeometry::LineRanges PathGeometry::lineRanges(std::uint32_t line) const
{
    LineRanges out;
    if (line == 0 || pieces.empty())
        return out;
    std::size_t begin = 0, end = 0;
    if (linesSorted) {
        const auto range = std::equal_range(pieceLine.begin(), pieceLine.end(), line);
        begin = std::size_t(range.first - pieceLine.begin());
        end = std::size_t(range.second - pieceLine.begin());
    } else {
        begin = pieceLine.size();
        for (std::size_t p = 0; p < pieceLine.size(); ++p) {
            if (pieceLine[p] == line) {
                begin = std::min(begin, p);
                end = p + 1;
            }
        }
    }
    std::uint32_t rangeEnd[2] = {0, 0};
    bool have[2] = {false, false};
    for (std::size_t p = begin; p < end; ++p) {
        const PieceVertices &v = pieces[p];
        if (v.buffer == PathBufferKind::None || pieceLine[p] != line)
            continue;
        const int k = kindIndex(v.buffer);
        VertexRange &r = k == 0 ? out.rapids : out.feeds;
        if (!have[k]) {
            r.first = v.first - 1; // the piece's start point
            have[k] = true;
        }
        rangeEnd[k] = std::max(rangeEnd[k], v.first + v.count);
        r.count = rangeEnd[k] - r.first;
    }
    return out;
}

std::size_t PathGeometry::pieceOfVertex(PathBufferKind kind, std::size_t vertex) const
{
    const std::vector<std::uint32_t> &runs = kind == PathBufferKind::Rapid ? rapidRuns : feedRuns;
    const std::vector<std::uint32_t> &others = kind == PathBufferKind::Rapid ? feedRuns : rapidRuns;
    if (runs.empty())
        return 0;
    // The run holding the vertex: the last one starting at or before it.
    auto run = std::upper_bound(
        runs.begin(), runs.end(), vertex,
        [this](std::size_t v, std::uint32_t piece) { return v < pieces[piece].first; });
    if (run != runs.begin())
        --run;
    const std::size_t runBegin = *run;
    const auto next = std::upper_bound(others.begin(), others.end(), std::uint32_t(runBegin));
    const std::size_t runEnd = next == others.end() ? pieces.size() : std::size_t(*next);
    // In the run the pieces' `first` never decreases: the last piece starting at or before
    // the vertex holds it.
    const auto it = std::upper_bound(
        pieces.begin() + std::ptrdiff_t(runBegin), pieces.begin() + std::ptrdiff_t(runEnd), vertex,
        [](std::size_t v, const PieceVertices &p) { return v < p.first; });
    std::size_t piece = std::size_t(it - pieces.begin());
    piece = piece > runBegin ? piece - 1 : runBegin;
    while (piece > runBegin && pieces[piece].buffer != kind)
        --piece;
    return piece;
}

double PathGeometry::distanceAt(const motion::Trajectory &trajectory, double plannedTime,
                                std::size_t *pieceHint) const
{
    const auto &trajPieces = trajectory.pieces();
    if (trajPieces.empty() || trajPieces.size() != pieces.size())
        return 0.0;
    const std::size_t index = trajectory.pieceAt(plannedTime, pieceHint ? *pieceHint : 0);
    if (pieceHint)
        *pieceHint = index;
    const motion::Piece &piece = trajPieces[index];
    const PieceVertices &v = pieces[index];
    if (v.buffer == PathBufferKind::None || v.count == 0)
        return double(v.distanceMm);
    const PathBuffer &b = buffer(v.buffer);
    const double d0 = double(v.distanceMm);
    const double d1 = double(b.distance(v.first + v.count - 1));
    if (plannedTime >= piece.t1())
        return d1;
    const double du = piece.u1 - piece.u0;
    if (du <= 0.0)
        return d0;
    const double s = motion::profileState(piece.profile, du, plannedTime - piece.t0).s;
    return d0 + std::clamp(s / du, 0.0, 1.0) * (d1 - d0);
}

namespace {

/// What pickPath() looks for, in screen terms.
struct PickQuery
{
    const Eigen::Matrix4f &viewProjection;
    float halfW, halfH; ///< half the viewport [px]
    float cx, cy;       ///< the cursor [px]
    float tol;          ///< tolerancePx as a float (quick reject)
    double tolerancePx;
};

/// The nearest chord found so far (buffer None: none).
struct PickCandidate
{
    double distance = std::numeric_limits<double>::infinity();
    double depth = std::numeric_limits<double>::infinity();
    double t = 0.0;
    std::size_t chord = 0;
    PathBufferKind buffer = PathBufferKind::None;

    void offer(const PickCandidate &o)
    {
        // Nearest on the screen; within half a pixel, nearest to the camera.
        if (o.distance < distance - 0.5 || (o.distance <= distance + 0.5 && o.depth < depth))
            *this = o;
    }
};

/// Vertex `v` on the screen [px] and its depth: false for a gap vertex or one behind the camera.
bool projectVertex(const float *v, const PickQuery &q, float &sx, float &sy, float &sz)
{
    constexpr float kGap = float(int(PathClass::Gap));
    if (v[4] == kGap)
        return false;
    const Eigen::Vector4f clip = q.viewProjection * Eigen::Vector4f(v[0], v[1], v[2], 1.0f);
    if (clip.w() <= 1e-6f)
        return false;
    sx = (clip.x() / clip.w() + 1.0f) * q.halfW;
    sy = (1.0f - clip.y() / clip.w()) * q.halfH;
    sz = clip.z() / clip.w();
    return true;
}

/// Chord `c` of `b` as a candidate (chord, distance, depth, t): false when it is hidden or
/// farther than the tolerance from the cursor.
bool chordCandidate(const PathBuffer &b, std::size_t c, const PickQuery &q, PickCandidate &out)
{
    float sx[2], sy[2], sz[2];
    for (int e = 0; e < 2; ++e) {
        if (!projectVertex(b.data.data() + (c + e) * kPathFloatsPerVertex, q, sx[e], sy[e], sz[e]))
            return false;
    }
    // Quick reject: the cursor is outside the chord's box grown by the tolerance.
    if (q.cx < std::min(sx[0], sx[1]) - q.tol || q.cx > std::max(sx[0], sx[1]) + q.tol
        || q.cy < std::min(sy[0], sy[1]) - q.tol || q.cy > std::max(sy[0], sy[1]) + q.tol)
        return false;
    const float dx = sx[1] - sx[0], dy = sy[1] - sy[0];
    const float len2 = dx * dx + dy * dy;
    float t = len2 > 0.0f ? ((q.cx - sx[0]) * dx + (q.cy - sy[0]) * dy) / len2 : 0.0f;
    t = std::clamp(t, 0.0f, 1.0f);
    const float px = sx[0] + t * dx - q.cx, py = sy[0] + t * dy - q.cy;
    const double d = std::sqrt(double(px * px + py * py));
    if (d > q.tolerancePx)
        return false;
    out.distance = d;
    out.depth = sz[0] + t * (sz[1] - sz[0]);
    out.t = t;
    out.chord = c;
    return true;
}

/// The nearest of chords [begin, end) of buffer `kind`.
PickCandidate nearestChord(const PathBuffer &b, PathBufferKind kind, const PickQuery &q,
                           std::size_t begin, std::size_t end)
{
    PickCandidate best, candidate;
    candidate.buffer = kind;
    for (std::size_t c = begin; c < end; ++c) {
        if (chordCandidate(b, c, q, candidate))
            best.offer(candidate);
    }
    return best;
}

PathPick toPick(const PathGeometry &geometry, const PickCandidate &best)
{
    PathPick pick;
    if (best.buffer == PathBufferKind::None)
        return pick;
    const PathBuffer &b = geometry.buffer(best.buffer);
    pick.hit = true;
    pick.buffer = best.buffer;
    pick.vertex = best.chord + (best.t < 0.5 ? 0 : 1);
    pick.piece = geometry.pieceOfVertex(best.buffer, best.chord + 1);
    pick.line = pick.piece < geometry.pieceLine.size() ? geometry.pieceLine[pick.piece] : 0;
    pick.pixelDistance = best.distance;
    const Eigen::Vector3f a = b.position(best.chord), e = b.position(best.chord + 1);
    pick.point = a + float(best.t) * (e - a);
    return pick;
}

} // namespace

PathPick pickPath(const PathGeometry &geometry, const Eigen::Matrix4f &viewProjection, double width,
                  double height, double cursorX, double cursorY, double tolerancePx,
                  bool includeRapids)
{
    const PickQuery query{viewProjection, float(width) * 0.5f, float(height) * 0.5f, float(cursorX),
                          float(cursorY), float(tolerancePx),  tolerancePx};
    PickCandidate best;
    std::mutex mutex;
    for (const PathBufferKind kind : {PathBufferKind::Feed, PathBufferKind::Rapid}) {
        if (kind == PathBufferKind::Rapid && !includeRapids)
            continue;
        const PathBuffer &b = geometry.buffer(kind);
        const std::size_t chords = b.vertexCount() > 0 ? b.vertexCount() - 1 : 0;
        parallelFor(chords, 0, [&](std::size_t begin, std::size_t end) {
            const PickCandidate local = nearestChord(b, kind, query, begin, end);
            if (local.buffer != PathBufferKind::None) {
                std::lock_guard lock(mutex);
                best.offer(local);
            }
        });
    }
    return toPick(geometry, best);
}

} // namespace hexamill::ui
