#pragma once

#include "ui/view3d/path_geometry.h"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexamill::ui {

/// Display level of detail for huge tool paths (no Qt in here; docs/ARCHITECTURE.md §7).
///
/// A path buffer is simplified Douglas–Peucker style in world space: a vertex is dropped when
/// it lies within the tolerance of the chord that replaces it. DP is run once per buffer down
/// to tolerance zero (PathLodIndex) and records, per vertex, the largest tolerance at which DP
/// still keeps it; any level is then one pass over that array. Some vertices are always kept:
/// the two ends, the gap vertices that join stretches, the last vertex of each colour run (so
/// every chord keeps its class: the shader takes a chord's class from its end vertex) and a
/// block boundary every kLodBlockVertices (bounds DP's cost and lets blocks run in parallel).
/// Kept vertices keep their attributes (distance along the path, class), so the executed split
/// (a distance uniform) and the dashes work on the simplified strip unchanged.

/// DP runs on blocks of at most this many vertices (their ends are kept).
inline constexpr std::size_t kLodBlockVertices = 16384;
/// Default cap on the vertices drawn (rapids and feeds together).
inline constexpr std::size_t kLodDefaultMaxVertices = 200'000;

/// Per vertex of one PathBuffer: the tolerance [mm] up to which DP keeps it.
struct PathLodIndex
{
    /// keep[v] > tolerance ⇔ vertex v is kept at that tolerance (+inf: always kept).
    std::vector<float> keep;
    /// The finite values of `keep`, largest first (how many vertices a tolerance keeps).
    std::vector<float> sortedDescending;
    std::size_t alwaysKept = 0; ///< vertices with keep = +inf

    /// Vertices kept at `toleranceMm`.
    std::size_t countAt(double toleranceMm) const;
};

/// Builds the index of `buffer` (parallel over DP blocks; 0 threads = all cores).
PathLodIndex buildPathLodIndex(const PathBuffer &buffer, unsigned threads = 0);

/// One buffer simplified at a tolerance.
struct SimplifiedBuffer
{
    PathBuffer buffer;                   ///< the kept vertices, attributes unchanged
    std::vector<std::uint32_t> original; ///< per kept vertex: its index in the original buffer

    /// The simplified vertex range drawing original range `range`: from the last kept vertex
    /// at or before its first vertex to the first kept vertex at or after its last one (it
    /// covers the range; empty in, empty out).
    VertexRange map(VertexRange range) const;
};

/// Keeps the vertices of `buffer` with index.keep > toleranceMm.
SimplifiedBuffer simplifyPathBuffer(const PathBuffer &buffer, const PathLodIndex &index,
                                    double toleranceMm);

/// Both buffers of a path at one tolerance.
struct PathLevel
{
    SimplifiedBuffer rapids, feeds;
    double toleranceMm = 0.0; ///< the bound used: no drawn point is farther from the path
    double requestedMm = 0.0; ///< what the view asked for (the pixel footprint)
    bool capped = false;      ///< the tolerance was raised above the request for the cap
    bool capExceeded = false; ///< even so, the always-kept vertices exceed the cap
    std::size_t vertexCount() const { return rapids.original.size() + feeds.original.size(); }
};

/// The smallest tolerance ≥ requestedMm at which rapids and feeds together keep at most
/// maxVertices (as far as the always-kept vertices allow; `capped`/`capExceeded` say so).
double lodTolerance(const PathLodIndex &rapids, const PathLodIndex &feeds, double requestedMm,
                    std::size_t maxVertices, bool *capped = nullptr, bool *capExceeded = nullptr);

/// The level of `geometry` for a request: lodTolerance() then simplifyPathBuffer() on both.
PathLevel buildPathLevel(const PathGeometry &geometry, const PathLodIndex &rapids,
                         const PathLodIndex &feeds, double requestedMm, std::size_t maxVertices);

/// The size [mm] of one pixel at the nearest depth of the box [lo, hi] seen by a perspective
/// camera with `view` (world to eye, OpenGL: looking down −z), vertical field of view
/// `fovYDeg` on a viewport `heightPx` high. Nothing of the box is nearer than `nearPlane`
/// (the camera inside the box: the near plane): a world error of this size is at most one
/// pixel anywhere in the box.
double pixelFootprintMm(const Eigen::Matrix4f &view, const Eigen::Vector3f &lo,
                        const Eigen::Vector3f &hi, double fovYDeg, double heightPx,
                        double nearPlane);

/// What a level is chosen from: the camera and the viewport.
struct LodView
{
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity(); ///< world to eye (OpenGL)
    double fovYDeg = 35.0;                              ///< vertical field of view
    double heightPx = 800.0;                            ///< viewport height
    double nearPlane = 1.0;                             ///< [mm]
};

/// Levels are built at this fraction of the pixel footprint, so that zooming in up to this
/// factor keeps the drawn path within a pixel before a rebuild is due.
inline constexpr double kLodPixelFraction = 0.5;

/// The tolerance [mm] a view asks for: kLodPixelFraction of pixelFootprintMm() over the
/// geometry's bounds.
double lodRequest(const PathGeometry &geometry, const LodView &view);

/// Both buffers' indexes.
struct PathLod
{
    PathLodIndex rapids, feeds;
};

/// Whether a level built at `builtMm` should be rebuilt for a view whose tolerance (after the
/// cap) is `wantedMm`: when they differ by more than a factor of 2 either way (zoom ×2).
bool lodLevelStale(double builtMm, double wantedMm);

/// The largest distance [mm] between `original` and `simplified` (both ways: each original
/// vertex from the simplified chord across it, and points along each simplified chord from
/// the original vertices it replaces' polyline). For tests and the benchmark: O(n · samples).
double simplificationError(const PathBuffer &original, const SimplifiedBuffer &simplified,
                           int samplesPerChord = 8);

} // namespace hexamill::ui
