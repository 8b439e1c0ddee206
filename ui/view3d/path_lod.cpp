#include "ui/view3d/path_lod.h"

#include "hexamill/common/parallel.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

namespace hexamill::ui {

namespace {

constexpr float kLodInfinity = std::numeric_limits<float>::infinity();

Eigen::Vector3d lodPoint(const PathBuffer &b, std::size_t v)
{
    const float *p = b.data.data() + v * kPathFloatsPerVertex;
    return {double(p[0]), double(p[1]), double(p[2])};
}

float lodClass(const PathBuffer &b, std::size_t v)
{
    return b.data[v * kPathFloatsPerVertex + 4];
}

/// Distance from `p` to the segment [a, b].
double lodSegmentDistance(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                          const Eigen::Vector3d &b)
{
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

/// A float not below `d`: a vertex DP keeps at tolerance d must not be dropped by rounding.
float lodRoundUp(double d)
{
    float f = float(d);
    if (double(f) < d)
        f = std::nextafter(f, kLodInfinity);
    return f;
}

/// The always-kept vertices of `b`, increasing: ends, gaps, colour-run ends, block bounds.
std::vector<std::uint32_t> anchorVertices(const PathBuffer &b)
{
    const std::size_t n = b.vertexCount();
    constexpr float kGap = float(int(PathClass::Gap));
    std::vector<std::uint32_t> anchors;
    std::size_t last = 0;
    for (std::size_t v = 0; v < n; ++v) {
        const bool end = v == 0 || v + 1 == n;
        const float cls = lodClass(b, v);
        const bool runEnd = v + 1 < n && lodClass(b, v + 1) != cls;
        if (end || runEnd || cls == kGap || v - last >= kLodBlockVertices) {
            anchors.push_back(std::uint32_t(v));
            last = v;
        }
    }
    return anchors;
}

/// DP down to tolerance zero between two anchors [a, b]: keep[v] of every vertex strictly
/// inside, = min(its own split distance, its parent's) so that "keep > t" is exactly DP at t.
void douglasPeuckerBlock(const PathBuffer &b, std::size_t first, std::size_t last,
                         std::vector<float> &keep)
{
    struct Range
    {
        std::size_t a, b;
        float parent;
    };
    std::vector<Range> stack{{first, last, kLodInfinity}};
    while (!stack.empty()) {
        const Range r = stack.back();
        stack.pop_back();
        if (r.b <= r.a + 1)
            continue;
        const Eigen::Vector3d pa = lodPoint(b, r.a), pb = lodPoint(b, r.b);
        double worst = -1.0;
        std::size_t at = r.a + 1;
        for (std::size_t v = r.a + 1; v < r.b; ++v) {
            const double d = lodSegmentDistance(lodPoint(b, v), pa, pb);
            if (d > worst) {
                worst = d;
                at = v;
            }
        }
        if (worst <= 0.0) {
            // Exactly on the chord: dropped at every tolerance ≥ 0.
            std::fill(keep.begin() + std::ptrdiff_t(r.a + 1), keep.begin() + std::ptrdiff_t(r.b),
                      0.0f);
            continue;
        }
        const float k = std::min(lodRoundUp(worst), r.parent);
        keep[at] = k;
        stack.push_back({r.a, at, k});
        stack.push_back({at, r.b, k});
    }
}

/// The smallest float in [lo, hi] (both ≥ 0) where `fits` holds, given fits(hi) and that
/// fits is monotone: bisection on the bit patterns, which order like the values.
template<class Fits>
float smallestFloatWhere(float lo, float hi, Fits fits)
{
    auto bits = [](float f) {
        std::uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return u;
    };
    std::uint32_t a = bits(std::max(0.0f, lo)), b = bits(hi);
    while (a < b) {
        const std::uint32_t m = a + (b - a) / 2;
        float f;
        std::memcpy(&f, &m, sizeof f);
        if (fits(f))
            b = m;
        else
            a = m + 1;
    }
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}

} // namespace

std::size_t PathLodIndex::countAt(double toleranceMm) const
{
    // sortedDescending[i] > t for i < count.
    const auto it = std::partition_point(sortedDescending.begin(), sortedDescending.end(),
                                         [t = toleranceMm](float k) { return double(k) > t; });
    return alwaysKept + std::size_t(it - sortedDescending.begin());
}

PathLodIndex buildPathLodIndex(const PathBuffer &buffer, unsigned threads)
{
    PathLodIndex index;
    const std::size_t n = buffer.vertexCount();
    index.keep.assign(n, 0.0f);
    if (n == 0)
        return index;
    const std::vector<std::uint32_t> anchors = anchorVertices(buffer);
    for (const std::uint32_t a : anchors)
        index.keep[a] = kLodInfinity;
    index.alwaysKept = anchors.size();
    const std::size_t blocks = anchors.size() - 1;
    // parallelFor gives one worker per 256 items; the blocks are large, so ask per block.
    parallelForWorkers(blocks * 256, threads, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t k = (begin + 255) / 256; k < (end + 255) / 256 && k < blocks; ++k)
            douglasPeuckerBlock(buffer, anchors[k], anchors[k + 1], index.keep);
    });
    index.sortedDescending.reserve(n - anchors.size());
    for (const float k : index.keep) {
        if (k != kLodInfinity)
            index.sortedDescending.push_back(k);
    }
    std::sort(index.sortedDescending.begin(), index.sortedDescending.end(), std::greater<>());
    return index;
}

VertexRange SimplifiedBuffer::map(VertexRange range) const
{
    if (range.empty() || original.empty())
        return {};
    const std::uint32_t lastVertex = range.first + range.count - 1;
    // Last kept vertex ≤ first, first kept vertex ≥ last (vertex 0 and the end are kept).
    auto lo = std::upper_bound(original.begin(), original.end(), range.first);
    const std::size_t a = lo == original.begin() ? 0 : std::size_t(lo - original.begin()) - 1;
    auto hi = std::lower_bound(original.begin(), original.end(), lastVertex);
    const std::size_t b
        = hi == original.end() ? original.size() - 1 : std::size_t(hi - original.begin());
    return {std::uint32_t(a), std::uint32_t(b - a + 1)};
}

SimplifiedBuffer simplifyPathBuffer(const PathBuffer &buffer, const PathLodIndex &index,
                                    double toleranceMm)
{
    SimplifiedBuffer out;
    const std::size_t n = buffer.vertexCount();
    out.original.reserve(index.countAt(toleranceMm));
    for (std::size_t v = 0; v < n && v < index.keep.size(); ++v) {
        if (double(index.keep[v]) > toleranceMm)
            out.original.push_back(std::uint32_t(v));
    }
    out.buffer.data.resize(out.original.size() * kPathFloatsPerVertex);
    float *dst = out.buffer.data.data();
    for (const std::uint32_t v : out.original) {
        std::copy_n(buffer.data.data() + std::size_t(v) * kPathFloatsPerVertex,
                    kPathFloatsPerVertex, dst);
        dst += kPathFloatsPerVertex;
    }
    return out;
}

double lodTolerance(const PathLodIndex &rapids, const PathLodIndex &feeds, double requestedMm,
                    std::size_t maxVertices, bool *capped, bool *capExceeded)
{
    const double requested = std::max(0.0, requestedMm);
    auto count = [&](double t) { return rapids.countAt(t) + feeds.countAt(t); };
    bool raised = false, exceeded = false;
    double t = requested;
    if (count(t) > maxVertices) {
        raised = true;
        float top = 0.0f; // the largest finite value: above it only the anchors are kept
        for (const PathLodIndex *index : {&rapids, &feeds})
            if (!index->sortedDescending.empty())
                top = std::max(top, index->sortedDescending.front());
        if (count(double(top)) > maxVertices) {
            exceeded = true;
            t = std::max(requested, double(top));
        } else {
            t = std::max(requested, double(smallestFloatWhere(float(requested), top, [&](float k) {
                             return count(double(k)) <= maxVertices;
                         })));
        }
    }
    if (capped)
        *capped = raised;
    if (capExceeded)
        *capExceeded = exceeded;
    return t;
}

PathLevel buildPathLevel(const PathGeometry &geometry, const PathLodIndex &rapids,
                         const PathLodIndex &feeds, double requestedMm, std::size_t maxVertices)
{
    PathLevel level;
    level.requestedMm = requestedMm;
    level.toleranceMm
        = lodTolerance(rapids, feeds, requestedMm, maxVertices, &level.capped, &level.capExceeded);
    level.rapids = simplifyPathBuffer(geometry.rapids, rapids, level.toleranceMm);
    level.feeds = simplifyPathBuffer(geometry.feeds, feeds, level.toleranceMm);
    return level;
}

double pixelFootprintMm(const Eigen::Matrix4f &view, const Eigen::Vector3f &lo,
                        const Eigen::Vector3f &hi, double fovYDeg, double heightPx,
                        double nearPlane)
{
    // A linear function's minimum over a box is at a corner.
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector4f corner(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                     k & 4 ? hi.z() : lo.z(), 1.0f);
        nearest = std::min(nearest, -double((view * corner).z()));
    }
    nearest = std::max(nearest, nearPlane);
    constexpr double kPi = 3.14159265358979323846;
    const double halfFov = fovYDeg * kPi / 360.0;
    return 2.0 * nearest * std::tan(halfFov) / std::max(1.0, heightPx);
}

double lodRequest(const PathGeometry &geometry, const LodView &view)
{
    return kLodPixelFraction
           * pixelFootprintMm(view.view, geometry.boundsMin, geometry.boundsMax, view.fovYDeg,
                              view.heightPx, view.nearPlane);
}

bool lodLevelStale(double builtMm, double wantedMm)
{
    if (builtMm <= 0.0 || wantedMm <= 0.0)
        return builtMm != wantedMm;
    const double ratio = wantedMm / builtMm;
    return ratio < 0.5 || ratio > 2.0;
}

double simplificationError(const PathBuffer &original, const SimplifiedBuffer &simplified,
                           int samplesPerChord)
{
    double worst = 0.0;
    const auto &kept = simplified.original;
    for (std::size_t j = 0; j + 1 < kept.size(); ++j) {
        const std::size_t a = kept[j], b = kept[j + 1];
        const Eigen::Vector3d pa = lodPoint(original, a), pb = lodPoint(original, b);
        // Original vertices from the chord that replaces them.
        for (std::size_t v = a + 1; v < b; ++v)
            worst = std::max(worst, lodSegmentDistance(lodPoint(original, v), pa, pb));
        // Points of the chord from the original polyline it replaces.
        for (int s = 1; s < samplesPerChord; ++s) {
            const Eigen::Vector3d p = pa + (pb - pa) * (double(s) / samplesPerChord);
            double nearest = std::numeric_limits<double>::infinity();
            for (std::size_t v = a; v < b; ++v)
                nearest = std::min(nearest, lodSegmentDistance(p, lodPoint(original, v),
                                                               lodPoint(original, v + 1)));
            worst = std::max(worst, nearest);
        }
    }
    return worst;
}

} // namespace hexamill::ui
