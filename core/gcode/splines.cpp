// NURBS evaluation (the basis functions of one knot span, Cox-de Boor) and the biarc fit:
// each stretch of the curve becomes two arcs that meet with a common tangent, tangent to the
// curve at both ends; a stretch whose biarc strays too far is halved.

#include "gcode/splines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace hexamill::gcode::splines {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
/// A curve of one knot span (G5, G5.1) is first cut into this many stretches, a NURBS of more
/// spans into its spans; a stretch that one biarc cannot follow (a loop, a closed curve whose
/// ends meet) is halved from there.
constexpr int kBezierStretches = 2;
/// Curve points compared with a candidate biarc (and biarc points with the curve).
constexpr int kCheckSamples = 16;
/// Halving stops here; what is left is followed by a line.
constexpr int kMaxDepth = 40;
/// A candidate is kept when it is within this fraction of the tolerance at the checked points
/// (the rest of the tolerance covers the stretches between them).
constexpr double kCheckedShare = 0.5;

double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    return a.x() * b.y() - a.y() * b.x();
}

Eigen::Vector2d leftNormal(const Eigen::Vector2d &t)
{
    return {-t.y(), t.x()};
}

/// The sweep of an arc piece from `from` [rad], signed (+ counter-clockwise), in (-2π, 2π).
double arcSweep(const Eigen::Vector2d &from, const Piece &piece)
{
    const Eigen::Vector2d a = from - piece.centre, b = piece.end - piece.centre;
    double sweep = std::atan2(cross(a, b), a.dot(b));
    if (piece.turn > 0 && sweep < 0)
        sweep += kTwoPi;
    if (piece.turn < 0 && sweep > 0)
        sweep -= kTwoPi;
    return sweep;
}

Eigen::Vector2d rotate(const Eigen::Vector2d &v, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double segmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
{
    const Eigen::Vector2d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (a + t * d - p).norm();
}

/// The arc (or, nearly straight, the line) from p tangent to t there, to e.
Piece arcFrom(const Eigen::Vector2d &p, const Eigen::Vector2d &t, const Eigen::Vector2d &e)
{
    Piece piece;
    piece.end = e;
    const Eigen::Vector2d chord = e - p;
    const double len2 = chord.squaredNorm();
    const double len = std::sqrt(len2);
    const double c = cross(t, chord);
    // A line when the tangent is within 1e-8 rad of the chord: the arc's radius would be
    // beyond 10^7 times its chord, and the line's kink in the tangent is below that angle.
    const double sinTheta = len > 0.0 ? c / len : 0.0;
    if (len < 1e-9 || std::abs(sinTheta) < 1e-8)
        return piece;
    const double curvature = 2.0 * c / len2;
    piece.centre = p + leftNormal(t) / curvature;
    piece.turn = c > 0.0 ? 1 : -1;
    return piece;
}

/// The curve's tangent direction at u; where the derivative vanishes (a control point on the
/// end point, a cusp), the direction of the nearby secant on that side.
Eigen::Vector2d tangentAt(const Nurbs &curve, double u, bool fromLeft)
{
    const Nurbs::Jet j = curve.evaluate(u, fromLeft);
    const double scale = 1.0 + j.point.cwiseAbs().maxCoeff();
    if (j.derivative.norm() > 1e-12 * scale)
        return j.derivative.normalized();
    const double h = 1e-7 * curve.parameterEnd();
    const Eigen::Vector2d d
        = fromLeft ? j.point - curve.evaluate(std::max(0.0, u - h)).point
                   : curve.evaluate(std::min(curve.parameterEnd(), u + h)).point - j.point;
    return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
}

class Fitter
{
public:
    Fitter(const Nurbs &curve, double toleranceMm, Approximation &out)
        : m_curve(curve)
        , m_tolerance(toleranceMm)
        , m_out(out)
    {}

    struct End
    {
        double u;
        Eigen::Vector2d point;
        Eigen::Vector2d tangent; ///< the one-sided tangent facing into the stretch
    };

    void fit(const End &a, const End &b, int depth)
    {
        if (!m_out.complete)
            return;
        std::array<Piece, 2> pieces;
        int count = 0;
        const bool fits
            = candidate(a, b, pieces, count) && deviation(a, b, pieces, count) <= limit();
        if (!fits) {
            // A line only where no arc can go: at the halving limit, or over a stretch shorter
            // than the tolerance (a cusp, a curve of length zero) that it follows closely.
            Piece line;
            line.end = b.point;
            const bool shortLine = (b.point - a.point).norm() < limit()
                                   && deviation(a, b, {line, line}, 1) <= limit();
            if (depth < kMaxDepth && !shortLine) {
                split(a, b, depth);
                return;
            }
            pieces[0] = line;
            count = 1;
        }
        for (int i = 0; i < count; ++i)
            push(pieces[std::size_t(i)]);
    }

private:
    double limit() const { return kCheckedShare * m_tolerance; }

    void split(const End &a, const End &b, int depth)
    {
        const double m = 0.5 * (a.u + b.u);
        const Eigen::Vector2d pm = m_curve.evaluate(m).point;
        fit(a, {m, pm, tangentAt(m_curve, m, true)}, depth + 1);
        fit({m, pm, tangentAt(m_curve, m, false)}, b, depth + 1);
    }

    void push(const Piece &piece)
    {
        if (m_out.pieces.size() >= m_limit) {
            m_out.complete = false;
            return;
        }
        auto &pieces = m_out.pieces;
        const Eigen::Vector2d from = pieces.empty() ? m_curve.start() : pieces.back().end;
        if ((piece.end - from).norm() < 1e-12 && !pieces.empty())
            return; // nothing to move
        if (piece.turn == 0 && !pieces.empty() && pieces.back().turn == 0) {
            // A line that continues the previous one in its direction extends it.
            const Eigen::Vector2d before
                = pieces.size() >= 2 ? pieces[pieces.size() - 2].end : m_curve.start();
            const Eigen::Vector2d d1 = from - before, d2 = piece.end - from;
            if (d1.dot(d2) > 0.0 && std::abs(cross(d1, d2)) <= 1e-12 * d1.norm() * d2.norm()) {
                pieces.back().end = piece.end;
                return;
            }
        }
        pieces.push_back(piece);
    }

    /// The biarc with equal tangent legs: control points a + αTa and b − αTb, the junction
    /// halfway between them; α solves |b − a − α(Ta + Tb)| = 2α.
    bool candidate(const End &a, const End &b, std::array<Piece, 2> &pieces, int &count) const
    {
        const Eigen::Vector2d v = b.point - a.point;
        const double c = v.squaredNorm();
        if (c < 1e-24 || a.tangent.isZero() || b.tangent.isZero() || a.tangent.dot(v) <= 0.0
            || b.tangent.dot(v) <= 0.0)
            return false;
        const double bq = -2.0 * v.dot(a.tangent + b.tangent);
        const double aq = 2.0 * (a.tangent.dot(b.tangent) - 1.0);
        const double root = std::sqrt(std::max(0.0, bq * bq - 4.0 * aq * c));
        if (!(root - bq > 0.0))
            return false;
        const double alpha = 2.0 * c / (root - bq);
        const Eigen::Vector2d q0 = a.point + alpha * a.tangent;
        const Eigen::Vector2d q1 = b.point - alpha * b.tangent;
        const Eigen::Vector2d junction = 0.5 * (q0 + q1);
        const Eigen::Vector2d leg = q1 - q0;
        if (!(leg.norm() > 1e-12 * std::sqrt(c)))
            return false;
        const Eigen::Vector2d tj = leg.normalized();
        // Each arc must turn by less than a half circle (its tangent points along its chord).
        if (a.tangent.dot(junction - a.point) <= 0.0 || tj.dot(b.point - junction) <= 0.0)
            return false;
        pieces[0] = arcFrom(a.point, a.tangent, junction);
        pieces[1] = arcFrom(junction, tj, b.point);
        count = 2;
        return true;
    }

    /// A piece prepared for distance queries. Valid for arcs of less than a half circle (all
    /// that candidate() makes): then p lies within the arc's sector iff it is on the inner side
    /// of both radii, with no angle computed.
    struct Span
    {
        Eigen::Vector2d from, end, centre, a, b;
        double radius = 0.0, sweep = 0.0;
        int turn = 0;

        Span(const Eigen::Vector2d &start, const Piece &piece)
            : from(start)
            , end(piece.end)
            , centre(piece.centre)
            , turn(piece.turn)
        {
            if (turn != 0) {
                a = from - centre;
                b = end - centre;
                radius = 0.5 * (a.norm() + b.norm());
                sweep = arcSweep(from, piece);
            }
        }
        double distance(const Eigen::Vector2d &p) const
        {
            if (turn == 0)
                return segmentDistance(p, from, end);
            const Eigen::Vector2d q = p - centre;
            if (turn * cross(a, q) >= 0.0 && turn * cross(q, b) >= 0.0)
                return std::abs(q.norm() - radius);
            return std::min((p - from).norm(), (p - end).norm());
        }
        Eigen::Vector2d point(double fraction) const
        {
            return turn == 0 ? Eigen::Vector2d(from + fraction * (end - from))
                             : Eigen::Vector2d(centre + rotate(a, fraction * sweep));
        }
    };

    /// The larger of: the farthest checked curve point from the pieces, and the farthest
    /// checked piece point from the polyline through the curve points; it stops counting once
    /// beyond the limit (the stretch is halved then anyway).
    double deviation(const End &a, const End &b, const std::array<Piece, 2> &pieces,
                     int count) const
    {
        const Span spans[2]
            = {Span(a.point, pieces[0]), Span(count > 1 ? pieces[0].end : b.point, pieces[1])};
        std::array<Eigen::Vector2d, kCheckSamples + 1> curve;
        curve[0] = a.point;
        curve[kCheckSamples] = b.point;
        double worst = 0.0;
        for (int i = 1; i < kCheckSamples && worst <= limit(); ++i) {
            const Eigen::Vector2d p
                = m_curve.evaluate(a.u + (b.u - a.u) * double(i) / kCheckSamples).point;
            curve[std::size_t(i)] = p;
            double best = spans[0].distance(p);
            if (count > 1)
                best = std::min(best, spans[1].distance(p));
            worst = std::max(worst, best);
        }
        for (int k = 0; k < count && worst <= limit(); ++k) {
            for (int s = 1; s < 4; ++s) {
                const Eigen::Vector2d p = spans[k].point(double(s) / 4.0);
                double best = std::numeric_limits<double>::infinity();
                for (int i = 1; i <= kCheckSamples; ++i)
                    best = std::min(
                        best, segmentDistance(p, curve[std::size_t(i - 1)], curve[std::size_t(i)]));
                worst = std::max(worst, best);
            }
        }
        return worst;
    }

    const Nurbs &m_curve;
    double m_tolerance;
    Approximation &m_out;
    std::size_t m_limit = pieceLimit(m_curve);
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Nurbs

Nurbs::Nurbs(std::vector<Eigen::Vector2d> points, std::vector<double> weights, int order)
    : m_points(std::move(points))
    , m_weights(std::move(weights))
    , m_order(std::clamp(order, 2, kMaxOrder))
{
    m_weights.resize(m_points.size(), 1.0);
    m_spans = std::max(1, int(m_points.size()) - m_order + 1);
}

Nurbs Nurbs::cubic(const Eigen::Vector2d &p0, const Eigen::Vector2d &p1, const Eigen::Vector2d &p2,
                   const Eigen::Vector2d &p3)
{
    return Nurbs({p0, p1, p2, p3}, {1.0, 1.0, 1.0, 1.0}, 4);
}

Nurbs Nurbs::quadratic(const Eigen::Vector2d &p0, const Eigen::Vector2d &p1,
                       const Eigen::Vector2d &p2)
{
    return Nurbs({p0, p1, p2}, {1.0, 1.0, 1.0}, 3);
}

double Nurbs::knot(int i) const
{
    return double(std::clamp(i - (m_order - 1), 0, m_spans));
}

Nurbs::Jet Nurbs::evaluate(double u, bool fromLeft) const
{
    const int p = m_order - 1; // degree
    u = std::clamp(u, 0.0, parameterEnd());
    int span = int(std::floor(u));
    if (fromLeft && span > 0 && double(span) == u)
        --span;
    span = std::clamp(span, 0, m_spans - 1) + p; // knot index: knot(span) <= u <= knot(span + 1)

    // N[r] = N(span - p + r) of rising degree (the triangular scheme); `lower` keeps degree
    // p - 1 for the derivative.
    std::array<double, kMaxOrder> n{}, lower{}, left{}, right{};
    n[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        if (j == p)
            lower = n;
        left[std::size_t(j)] = u - knot(span + 1 - j);
        right[std::size_t(j)] = knot(span + j) - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double denom = right[std::size_t(r + 1)] + left[std::size_t(j - r)];
            const double temp = denom != 0.0 ? n[std::size_t(r)] / denom : 0.0;
            n[std::size_t(r)] = saved + right[std::size_t(r + 1)] * temp;
            saved = left[std::size_t(j - r)] * temp;
        }
        n[std::size_t(j)] = saved;
    }
    // N'(i, p) = p (N(i, p-1) / (t[i+p] - t[i]) - N(i+1, p-1) / (t[i+p+1] - t[i+1])).
    Eigen::Vector2d a = Eigen::Vector2d::Zero(), da = Eigen::Vector2d::Zero();
    double w = 0.0, dw = 0.0;
    for (int r = 0; r <= p; ++r) {
        const int i = span - p + r;
        double dn = 0.0;
        if (r >= 1) {
            const double d = knot(i + p) - knot(i);
            dn += d > 0.0 ? lower[std::size_t(r - 1)] / d : 0.0;
        }
        if (r <= p - 1) {
            const double d = knot(i + p + 1) - knot(i + 1);
            dn -= d > 0.0 ? lower[std::size_t(r)] / d : 0.0;
        }
        dn *= p;
        const double wi = m_weights[std::size_t(i)];
        const Eigen::Vector2d &pi = m_points[std::size_t(i)];
        a += n[std::size_t(r)] * wi * pi;
        w += n[std::size_t(r)] * wi;
        da += dn * wi * pi;
        dw += dn * wi;
    }
    Jet jet;
    jet.point = a / w;
    jet.derivative = (da - dw * jet.point) / w;
    return jet;
}

// ---------------------------------------------------------------------------------------------
// The approximation

std::size_t pieceLimit(const Nurbs &curve)
{
    return kMaxPieces + kMaxPiecesPerSpan * std::size_t(curve.spans());
}

double effectiveTolerance(const Nurbs &curve, double toleranceMm)
{
    Eigen::Vector2d lo = curve.start(), hi = curve.start();
    for (const Eigen::Vector2d &p : curve.points()) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return std::max(toleranceMm, kRelativeTolerance * (hi - lo).norm());
}

Approximation approximate(const Nurbs &curve, double toleranceMm)
{
    Approximation out;
    Fitter fitter(curve, effectiveTolerance(curve, toleranceMm), out);
    const int stretches = curve.spans() == 1 ? kBezierStretches : curve.spans();
    Fitter::End a{0.0, curve.start(), tangentAt(curve, 0.0, false)};
    for (int s = 1; s <= stretches; ++s) {
        const double u = curve.parameterEnd() * double(s) / stretches;
        const bool last = s == stretches;
        const Fitter::End b{u, last ? curve.end() : curve.evaluate(u, true).point,
                            tangentAt(curve, u, true)};
        fitter.fit(a, b, 0);
        a = {u, b.point, tangentAt(curve, u, false)};
    }
    if (out.complete && out.pieces.empty()) {
        Piece still;
        still.end = curve.end();
        out.pieces.push_back(still);
    }
    if (out.complete)
        out.pieces.back().end = curve.end(); // exactly, whatever the rounding
    return out;
}

Eigen::Vector2d piecePoint(const Eigen::Vector2d &from, const Piece &piece, double fraction)
{
    if (piece.turn == 0)
        return from + fraction * (piece.end - from);
    return piece.centre + rotate(from - piece.centre, fraction * arcSweep(from, piece));
}

Eigen::Vector2d pieceTangent(const Eigen::Vector2d &from, const Piece &piece, double fraction)
{
    if (piece.turn == 0) {
        const Eigen::Vector2d d = piece.end - from;
        return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
    }
    const Eigen::Vector2d radial = piecePoint(from, piece, fraction) - piece.centre;
    return (double(piece.turn) * leftNormal(radial)).normalized();
}

double distanceToPiece(const Eigen::Vector2d &p, const Eigen::Vector2d &from, const Piece &piece)
{
    if (piece.turn == 0)
        return segmentDistance(p, from, piece.end);
    const double sweep = arcSweep(from, piece);
    const Eigen::Vector2d a = from - piece.centre, q = p - piece.centre;
    // The angle from the start to p, measured in the arc's direction, in [0, 2π).
    double along = std::atan2(cross(a, q), a.dot(q));
    if (sweep < 0)
        along = -along;
    if (along < 0)
        along += kTwoPi;
    if (along <= std::abs(sweep)) {
        const double radius = 0.5 * (a.norm() + (piece.end - piece.centre).norm());
        return std::abs(q.norm() - radius);
    }
    return std::min((p - from).norm(), (p - piece.end).norm());
}

double pieceLength(const Eigen::Vector2d &from, const Piece &piece)
{
    if (piece.turn == 0)
        return (piece.end - from).norm();
    return (from - piece.centre).norm() * std::abs(arcSweep(from, piece));
}

} // namespace hexamill::gcode::splines
