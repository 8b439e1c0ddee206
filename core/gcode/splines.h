#pragma once

// The splines of G5 (cubic), G5.1 (quadratic) and G5.2/G5.3 (NURBS), all in the XY plane, and
// their approximation by tangent-continuous arcs (biarcs) within a stated tolerance. The
// interpreter emits those arcs as ordinary G2/G3 motions, so the planner, the validator and the
// 3D view see nothing but lines and arcs (docs/ARCHITECTURE.md §4.4). Pure maths: no
// interpreter state, no diagnostics.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexamill::gcode::splines {

/// Largest distance between a spline and the arcs that replace it [mm].
inline constexpr double kToleranceMm = 0.001;
/// Beyond 10 m the tolerance grows with the curve (this fraction of its control points' extent),
/// so that a curve of kilometres (nothing a machine can cut, but a program can say) costs no
/// more pieces than one of 10 m.
inline constexpr double kRelativeTolerance = 1e-7;
/// At most this many arcs and lines per spline, plus kMaxPiecesPerSpan per knot span of a
/// NURBS: a curve that needs more is refused rather than planned for hours.
inline constexpr std::size_t kMaxPieces = 200000;
inline constexpr std::size_t kMaxPiecesPerSpan = 64;
/// The highest NURBS order (L) evaluated; LinuxCNC has no limit, but nobody needs one beyond a
/// handful, and the cost of a point grows with its square.
inline constexpr int kMaxOrder = 32;

/// A NURBS curve in the plane with LinuxCNC's knot vector: clamped and uniform (order k, n + 1
/// control points: k zeros, 1 ... n - k + 1, k times n - k + 2), so the curve starts at the
/// first control point and ends at the last one. A cubic (G5) or quadratic (G5.1) Bézier curve
/// is the case of k control points.
class Nurbs
{
public:
    struct Jet
    {
        Eigen::Vector2d point;
        Eigen::Vector2d derivative; ///< d point / d u
    };

    /// `points.size() >= order`, `2 <= order <= kMaxOrder`, `weights.size() == points.size()`,
    /// every weight > 0: the caller checks (the interpreter reports the violations).
    Nurbs(std::vector<Eigen::Vector2d> points, std::vector<double> weights, int order);
    /// G5: start, first control point, second control point, end.
    static Nurbs cubic(const Eigen::Vector2d &p0, const Eigen::Vector2d &p1,
                       const Eigen::Vector2d &p2, const Eigen::Vector2d &p3);
    /// G5.1: start, control point, end.
    static Nurbs quadratic(const Eigen::Vector2d &p0, const Eigen::Vector2d &p1,
                           const Eigen::Vector2d &p2);

    /// The parameter runs over [0, parameterEnd()] (= the number of knot spans).
    double parameterEnd() const { return double(m_spans); }
    int spans() const { return m_spans; }
    int order() const { return m_order; }
    const Eigen::Vector2d &start() const { return m_points.front(); }
    const Eigen::Vector2d &end() const { return m_points.back(); }
    const std::vector<Eigen::Vector2d> &points() const { return m_points; }

    /// Point and derivative at u (clamped to the range). At a knot, `fromLeft` takes the span
    /// that ends there (the one-sided derivative from below), else the one that starts there.
    Jet evaluate(double u, bool fromLeft = false) const;

private:
    double knot(int i) const;

    std::vector<Eigen::Vector2d> m_points;
    std::vector<double> m_weights;
    int m_order = 4;
    int m_spans = 1;
};

/// One arc or line of the approximation, from the previous piece's end (or the curve's start).
struct Piece
{
    Eigen::Vector2d end = Eigen::Vector2d::Zero();
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< arcs only
    int turn = 0; ///< 0: line; +1: counter-clockwise arc (G3); -1: clockwise arc (G2)
};

struct Approximation
{
    std::vector<Piece> pieces;
    bool complete = true; ///< false: pieceLimit() was not enough (the pieces are unusable)
};

/// Arcs and lines from curve.start() to exactly curve.end(), tangent to the curve at every
/// junction where the curve is smooth, no farther than the tolerance from it (and it no
/// farther from them). A curve of length zero gives one line of length zero.
Approximation approximate(const Nurbs &curve, double toleranceMm = kToleranceMm);
/// The most pieces approximate() makes of `curve` before it gives up.
std::size_t pieceLimit(const Nurbs &curve);
/// That tolerance: `toleranceMm`, or kRelativeTolerance of the curve's extent if larger [mm].
double effectiveTolerance(const Nurbs &curve, double toleranceMm = kToleranceMm);

/// The point at `fraction` (0 ... 1) of the way along a piece that starts at `from`.
Eigen::Vector2d piecePoint(const Eigen::Vector2d &from, const Piece &piece, double fraction);
/// The unit direction of motion there.
Eigen::Vector2d pieceTangent(const Eigen::Vector2d &from, const Piece &piece, double fraction);
/// The distance from `p` to a piece that starts at `from`.
double distanceToPiece(const Eigen::Vector2d &p, const Eigen::Vector2d &from, const Piece &piece);
/// Its length [mm].
double pieceLength(const Eigen::Vector2d &from, const Piece &piece);

} // namespace hexamill::gcode::splines

namespace hexamill::gcode::splines {

/// What the interpreter keeps between spline lines (interpreter_splines.cpp).
struct SplineState
{
    /// P and Q of the last G5, as written (program units): a G5 without I and J starts in the
    /// direction it ended in (I, J = -P, -Q; 0, 0 before the first G5).
    double lastP = 0.0, lastQ = 0.0;
    // The NURBS block between G5.2 and G5.3.
    bool open = false;
    bool failed = false; ///< an error (reported) or an unknown position: G5.3 emits nothing
    std::uint32_t openLine = 0, openColumn = 0;
    std::vector<Eigen::Vector2d> points; ///< [mm] machine XY, the start first
    std::vector<double> weights;
    int order = 3;
};

} // namespace hexamill::gcode::splines
