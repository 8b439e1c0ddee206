#pragma once

#include "hexamill/motion/curve.h"
#include "hexamill/motion/trajectory.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace hexamill::motion {

/// Default upper bound on the chords of one piece.
inline constexpr int kMaxChordsPerPiece = 128;

/// Samples the tool path of a trajectory, piece by piece, as chords: a line is one chord; an arc
/// or a corner blend is split into equal parameter steps so that no chord is farther than the
/// tolerance from the curve (or into at most `maxChords` chords). Streams the points to a
/// callback (no storage); samplePath() below collects them for a whole trajectory.
///
/// Keeps the last two segment curves it built: a blend needs the segments on both sides, and
/// the pieces around it use the same ones. Not thread-safe: one per thread (cheap to make).
class PathSampler
{
public:
    /// `toleranceMm`: the largest distance of a chord from its curve [mm] (at least 1e-6);
    /// `maxChords`: at least 1.
    PathSampler(const Trajectory &trajectory, double toleranceMm,
                int maxChords = kMaxChordsPerPiece);

    /// Calls `point(u, position)` for the chord end points of the moving piece `piece`
    /// (chords + 1 of them: the start at exactly u0 first, the last at exactly u1; u in the
    /// curve's parameter, increasing; position the tool tip [mm]) and returns the piece's length
    /// along the path [mm]: its parameter length for segments (0 for rotary-only moves), the
    /// sum of its chords for blends. The piece must move (Piece::moves()).
    template<typename Point>
    double samplePiece(const Piece &piece, Point &&point);

    /// Tool tip at the end (u1) of the moving piece `piece` [mm].
    Eigen::Vector3d endPoint(const Piece &piece);

    const Trajectory &trajectory() const { return m_traj; }

private:
    /// The curve of segment `index`, from the two-slot cache.
    const Curve &segment(std::uint32_t index);
    Blend blend(const Piece &piece);
    /// Chords of a segment piece of parameter length `du` on `curve`.
    int segmentChords(const Curve &curve, double du) const;
    /// Chords of a blend piece of parameter length `du` on `blend`.
    int blendChords(const Blend &blend, double du) const;

    struct Slot
    {
        std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
        Curve curve;
    };
    const Trajectory &m_traj;
    double m_tolerance;
    int m_maxChords;
    Slot m_slots[2];
    int m_next = 0;
};

template<typename Point>
double PathSampler::samplePiece(const Piece &piece, Point &&point)
{
    const double du = piece.u1 - piece.u0;
    if (piece.kind == PieceKind::Segment) {
        const Curve &c = segment(piece.curve);
        const int chords = segmentChords(c, du);
        for (int i = 0; i <= chords; ++i) {
            const double u = i == chords ? piece.u1 : piece.u0 + du * double(i) / chords;
            point(u, c.position(u));
        }
        return c.rotaryOnly ? 0.0 : du;
    }
    const Blend b = blend(piece);
    const int chords = blendChords(b, du);
    double length = 0.0;
    Eigen::Vector3d previous;
    for (int i = 0; i <= chords; ++i) {
        const double u = i == chords ? piece.u1 : piece.u0 + du * double(i) / chords;
        const Eigen::Vector3d p = b.position(u);
        if (i > 0)
            length += (p - previous).norm();
        previous = p;
        point(u, p);
    }
    return length;
}

/// One point of a sampled path.
struct PathPoint
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< tool tip [mm]
    double u = 0.0;          ///< curve parameter on its piece (Piece::u0 ... u1)
    double distanceMm = 0.0; ///< along the path from its start, rapids and feeds together [mm]
    std::uint32_t piece = 0; ///< trajectory piece index
};

/// The tool path of a whole trajectory as points (PathSampler's chord end points).
struct SampledPath
{
    /// Every moving piece's points, in piece order, its start first: a piece's start repeats
    /// the previous piece's end (or starts a new stretch after a jump).
    std::vector<PathPoint> points;
    /// Per piece and one more: its points are [pieceFirst[p], pieceFirst[p + 1]) (empty for
    /// pieces that do not move).
    std::vector<std::uint32_t> pieceFirst;
    double lengthMm = 0.0; ///< path length, the sum of the pieces' lengths [mm]
};

/// Samples every moving piece of `trajectory` with PathSampler. A point's distance runs
/// linearly in u over its piece from the piece's start distance to its end distance (so it
/// never decreases).
SampledPath samplePath(const Trajectory &trajectory, double toleranceMm,
                       int maxChordsPerPiece = kMaxChordsPerPiece);

} // namespace hexamill::motion
