#pragma once

#include "hexamill/motion/path_sampler.h"
#include "hexamill/motion/trajectory.h"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

namespace hexamill::ui {

/// How a stretch of the tool path is coloured (validation of the piece it belongs to).
enum class PathClass : std::uint8_t {
    Normal = 0,      ///< every leg keeps more than the small margin to its stroke ends
    SmallMargin = 1, ///< a leg comes closer than PathGeometryOptions::smallMarginMm (amber)
    Violation = 2,   ///< a leg leaves its stroke on this piece (margin < 0, red)
    Gap = 3,         ///< joins two separate stretches of a line strip: never drawn
};

/// The class of a piece with stroke margin `marginMm` (NaN counts as a violation).
PathClass classifyMargin(float marginMm, double smallMarginMm);

/// Which merged buffer holds a piece's vertices.
enum class PathBufferKind : std::uint8_t {
    None,  ///< the piece does not move (dwell, stop, event): no vertices
    Rapid, ///< G0 moves (and the blends leading into them)
    Feed,  ///< G1/G2/G3 moves (and the blends leading into them)
};

struct PathGeometryOptions
{
    double chordToleranceMm = 0.01; ///< max distance of a chord from an arc or blend [mm]
    /// Upper bound on the chords of one piece.
    int maxChordsPerPiece = motion::kMaxChordsPerPiece;
    double smallMarginMm = 5.0; ///< stroke margin below which a piece is amber [mm]
    unsigned threads = 0;       ///< 0 = all cores
};

/// Floats per vertex in a PathBuffer, interleaved:
///   x, y, z   tool tip in machine coordinates [mm]
///   distance  along the whole path (rapids and feeds together) from its start [mm]
///   class     PathClass as a float (0 … 3)
inline constexpr int kPathFloatsPerVertex = 5;
inline constexpr int kPathVertexBytes = kPathFloatsPerVertex * int(sizeof(float));

/// Allocates without value-initialising: the builder writes every element (in parallel, so
/// the first touch of the pages is spread over the threads too). Large blocks are 2 MB aligned
/// and advised as transparent huge pages on Linux: first-touch page faults are a large share
/// of building a million-line path otherwise.
/// The allocator's storage: operator new below 4 MB, huge-page-advised aligned blocks above.
void *allocateBytes(std::size_t bytes);
void deallocateBytes(void *p, std::size_t bytes) noexcept;

template<typename T>
struct UninitializedAllocator
{
    using value_type = T;

    UninitializedAllocator() = default;
    template<typename U>
    UninitializedAllocator(const UninitializedAllocator<U> &) noexcept
    {}

    T *allocate(std::size_t n) { return static_cast<T *>(allocateBytes(n * sizeof(T))); }
    void deallocate(T *p, std::size_t n) noexcept { deallocateBytes(p, n * sizeof(T)); }

    template<typename U>
    void construct(U *p) noexcept(std::is_nothrow_default_constructible_v<U>)
    {
        ::new (static_cast<void *>(p)) U;
    }
    template<typename U, typename... Args>
    void construct(U *p, Args &&...args)
    {
        ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
    }

    template<typename U>
    bool operator==(const UninitializedAllocator<U> &) const noexcept
    {
        return true;
    }
};
template<typename T>
using UninitializedVector = std::vector<T, UninitializedAllocator<T>>;

/// One merged vertex array, drawn as one line strip. Separate stretches (a feed after a
/// rapid, a jump after a tool change) are joined by two Gap vertices, which the shader drops:
/// ... A, A(gap), B(gap), B, ... so no visible chord links them.
struct PathBuffer
{
    UninitializedVector<float> data;

    std::size_t vertexCount() const { return data.size() / kPathFloatsPerVertex; }
    Eigen::Vector3f position(std::size_t vertex) const
    {
        const float *v = data.data() + vertex * kPathFloatsPerVertex;
        return {v[0], v[1], v[2]};
    }
    float distance(std::size_t vertex) const { return data[vertex * kPathFloatsPerVertex + 3]; }
    PathClass pathClass(std::size_t vertex) const
    {
        return PathClass(int(data[vertex * kPathFloatsPerVertex + 4]));
    }
};

/// Where one trajectory piece's vertices are. A moving piece of n chords adds n vertices,
/// [first, first + n), its chord end points; its start point is vertex first − 1 (the previous
/// piece's end, or the start of a new stretch, which the piece adds itself: `prefix` counts
/// those vertices before `first`, the two gap vertices and the start point).
/// Plain data without initialisers: the builder fills every field.
struct PieceVertices
{
    std::uint32_t first; ///< first chord end point in its buffer (None: the buffer position)
    std::uint32_t count; ///< chords, = vertices from `first` on (0 when the piece does not move)
    float distanceMm;    ///< path distance at the piece's start [mm]
    PathBufferKind buffer;
    std::uint8_t prefix; ///< vertices this piece adds before `first`: 0, 1 (start) or 3 (gap)
};

/// A range of vertices of one buffer (for QGeometryRenderer::firstVertex/vertexCount).
struct VertexRange
{
    std::uint32_t first = 0, count = 0;
    bool empty() const { return count == 0; }
    bool operator==(const VertexRange &) const = default;
};

/// The tool path of a trajectory as two merged line-strip vertex arrays (rapids, feeds), plus
/// the maps from pieces and source lines to vertex ranges. The points are motion::PathSampler's:
/// lines are one chord; arcs and blends are sampled so that no chord is farther than the chord
/// tolerance from the curve (or at most maxChordsPerPiece chords). No Qt3D in here: the view
/// uploads `rapids.data`/`feeds.data`.
struct PathGeometry
{
    PathBuffer rapids, feeds;
    UninitializedVector<PieceVertices> pieces;    ///< per trajectory piece
    UninitializedVector<std::uint32_t> pieceLine; ///< per trajectory piece: its source line
    /// Runs of consecutive moving pieces in one buffer (vertex -> piece lookup): first piece
    /// index of each run, per buffer, in vertex order.
    std::vector<std::uint32_t> rapidRuns, feedRuns;
    bool linesSorted = true;                             ///< pieceLine is non-decreasing
    double totalDistanceMm = 0.0;                        ///< path length of rapids and feeds [mm]
    Eigen::Vector3f boundsMin = Eigen::Vector3f::Zero(); ///< over all drawn vertices [mm]
    Eigen::Vector3f boundsMax = Eigen::Vector3f::Zero();

    bool empty() const { return rapids.data.empty() && feeds.data.empty(); }
    const PathBuffer &buffer(PathBufferKind kind) const
    {
        return kind == PathBufferKind::Rapid ? rapids : feeds;
    }

    /// The vertices drawing every piece of a source line, per buffer: from the start point of
    /// its first piece to the last chord end point (empty when the line has no motion). The
    /// pieces of a line are consecutive, so each range is contiguous.
    struct LineRanges
    {
        VertexRange rapids, feeds;
    };
    LineRanges lineRanges(std::uint32_t line) const;

    /// The piece whose chord ends at `vertex` (a chord end point of buffer `kind`).
    std::size_t pieceOfVertex(PathBufferKind kind, std::size_t vertex) const;

    /// The path distance [mm] reached at planned time `plannedTime` on `trajectory` (the one
    /// this geometry was built from): everything with a smaller distance has been executed.
    /// `pieceHint` (in/out) speeds up sequential calls.
    double distanceAt(const motion::Trajectory &trajectory, double plannedTime,
                      std::size_t *pieceHint = nullptr) const;
};

/// Builds the path geometry of `trajectory`; `pieceStrokeMargin` (one per piece, mm; may be
/// empty) gives the colour classes. Parallel over pieces (hexamill::parallelFor).
PathGeometry buildPathGeometry(const motion::Trajectory &trajectory,
                               const std::vector<float> &pieceStrokeMargin,
                               const PathGeometryOptions &options = {});

/// The result of picking the path on the screen.
struct PathPick
{
    bool hit = false;
    PathBufferKind buffer = PathBufferKind::None;
    std::size_t vertex = 0; ///< the nearer end of the chord that was hit
    std::size_t piece = 0;
    std::uint32_t line = 0;     ///< source line of the piece
    double pixelDistance = 0.0; ///< from the cursor to the chord on the screen [px]
    Eigen::Vector3f point = Eigen::Vector3f::Zero(); ///< closest point on the chord [mm]
};

/// Picks the chord nearest to the cursor on the screen: every chord is projected with
/// `viewProjection` (OpenGL clip conventions, y up) onto a viewport of `width` × `height`
/// pixels (y down, origin top left, like mouse events); the nearest one within `tolerancePx`
/// wins (ties: the one nearer to the camera). Brute force over all vertices, in parallel: meant
/// for a mouse click, not for every mouse move on huge programs.
PathPick pickPath(const PathGeometry &geometry, const Eigen::Matrix4f &viewProjection, double width,
                  double height, double cursorX, double cursorY, double tolerancePx = 6.0,
                  bool includeRapids = true);

} // namespace hexamill::ui
