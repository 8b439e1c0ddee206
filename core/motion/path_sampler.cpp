#include "hexamill/motion/path_sampler.h"

namespace hexamill::motion {

PathSampler::PathSampler(const Trajectory &trajectory, double toleranceMm, int maxChords)
    : m_traj(trajectory)
    , m_tolerance(std::max(1e-6, toleranceMm))
    , m_maxChords(std::max(1, maxChords))
{}

Eigen::Vector3d PathSampler::endPoint(const Piece &piece)
{
    if (piece.kind == PieceKind::Segment)
        return segment(piece.curve).position(piece.u1);
    return blend(piece).position(piece.u1);
}

const Curve &PathSampler::segment(std::uint32_t index)
{
    for (Slot &s : m_slots) {
        if (s.index == index)
            return s.curve;
    }
    Slot &s = m_slots[m_next];
    m_next ^= 1;
    s.index = index;
    s.curve = m_traj.segmentCurve(index);
    return s.curve;
}

Blend PathSampler::blend(const Piece &piece)
{
    // Trajectory::blendCurve() with the segments from the cache.
    const BlendRef &ref = m_traj.blends()[piece.curve];
    return makeCornerBlend(segment(ref.from), ref.trim, segment(ref.to()), ref.trim);
}

int PathSampler::segmentChords(const Curve &c, double du) const
{
    if (c.kind != Curve::Kind::Arc || !(c.length > 0.0))
        return 1;
    // A chord of angle φ is ρ (1 − cos(φ/2)) from the arc at its middle: φ ≤ 2 acos(1 − tol/ρ).
    const double span = std::abs(c.sweep) * du / c.length;
    const double ratio = std::clamp(1.0 - m_tolerance / std::max(c.radius, 1e-9), -1.0, 1.0);
    const double step = 2.0 * std::acos(ratio);
    const int chords
        = step > 0.0 ? int(std::min<double>(m_maxChords, std::ceil(span / step))) : m_maxChords;
    return std::max(1, chords);
}

int PathSampler::blendChords(const Blend &blend, double du) const
{
    // |p(u) − chord| ≤ max|p''| h² / 8 over a chord of parameter length h.
    const double curvature = blend.bounds().dp[1];
    const double h = std::sqrt(8.0 * m_tolerance / std::max(curvature, 1e-12));
    return std::clamp(int(std::ceil(du / h)), 1, m_maxChords);
}

SampledPath samplePath(const Trajectory &trajectory, double toleranceMm, int maxChordsPerPiece)
{
    SampledPath out;
    const std::vector<Piece> &pieces = trajectory.pieces();
    out.pieceFirst.reserve(pieces.size() + 1);
    PathSampler sampler(trajectory, toleranceMm, maxChordsPerPiece);
    std::vector<std::pair<double, Eigen::Vector3d>> piecePoints; // reused
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        out.pieceFirst.push_back(std::uint32_t(out.points.size()));
        const Piece &piece = pieces[p];
        if (!piece.moves())
            continue;
        piecePoints.clear();
        const double length = sampler.samplePiece(
            piece, [&](double u, const Eigen::Vector3d &q) { piecePoints.emplace_back(u, q); });
        // The piece's length is known only once it is sampled (blends: the chord sum).
        const double du = piece.u1 - piece.u0;
        const double perU = du > 0.0 ? length / du : 0.0;
        for (const auto &[u, q] : piecePoints) {
            const double d
                = u >= piece.u1 ? out.lengthMm + length : out.lengthMm + (u - piece.u0) * perU;
            out.points.push_back({q, u, d, std::uint32_t(p)});
        }
        out.lengthMm += length;
    }
    out.pieceFirst.push_back(std::uint32_t(out.points.size()));
    return out;
}

} // namespace hexamill::motion
