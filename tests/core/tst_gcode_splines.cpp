// Splines (G5, G5.1, G5.2 ... G5.3; ARCHITECTURE.md §4.4): the NURBS maths against closed forms,
// finite differences and LinuxCNC's own preview; the arcs that replace a curve (end points,
// tangents, deviation within the tolerance both ways); the interpreter's reading of the codes,
// on the one pass and on the language path, and its errors with line and column.

#include "gcode/diagnostic_codes.h"
#include "gcode/splines.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/validator.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace hexamill;
using namespace hexamill::gcode;
using splines::Nurbs;
using V2 = Eigen::Vector2d;

namespace {

Program parse(const std::string &text)
{
    ParseOptions options;
    options.fileName = "spline.ngc";
    return parseProgram(text, options);
}

QString describe(const Program &p)
{
    QString s;
    for (const Diagnostic &d : p.diagnostics)
        s += QString::fromStdString(std::string(severityName(d.severity)) + " " + d.code + "@"
                                    + std::to_string(d.line) + ":" + std::to_string(d.column) + " "
                                    + d.message + "\n");
    return s;
}

bool hasError(const Program &p)
{
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity == Severity::Error)
            return true;
    return false;
}

std::vector<Command> motions(const Program &p)
{
    std::vector<Command> out;
    for (const Command &c : p.commands)
        if (c.isMotion())
            out.push_back(c);
    return out;
}

/// The arcs and lines of a program's motions as pieces (XY), from `start`.
std::vector<splines::Piece> piecesOf(const Program &p, std::size_t first, std::size_t count)
{
    std::vector<splines::Piece> out;
    for (std::size_t i = first; i < first + count; ++i) {
        const Command &c = p.commands[i];
        splines::Piece piece;
        piece.end = {c.end[0], c.end[1]};
        if (c.isArc()) {
            piece.centre = p.arcs[c.aux].centre.head<2>();
            piece.turn = c.motion == MotionKind::ArcCCW ? 1 : -1;
        }
        out.push_back(piece);
    }
    return out;
}

struct Fidelity
{
    double curveToPieces = 0.0; ///< farthest curve point from the pieces [mm]
    double piecesToCurve = 0.0; ///< farthest piece point from the curve [mm]
    double worstKink = 0.0;     ///< largest tangent change at a junction of pieces [rad]
};

/// Measured densely: 4000 curve points, 40 points per piece.
Fidelity measure(const Nurbs &curve, const std::vector<splines::Piece> &pieces)
{
    Fidelity f;
    constexpr int kDense = 4000;
    std::vector<V2> dense;
    for (int i = 0; i <= kDense; ++i)
        dense.push_back(curve.evaluate(curve.parameterEnd() * i / kDense).point);
    for (const V2 &p : dense) {
        double best = 1e300;
        V2 from = curve.start();
        for (const splines::Piece &piece : pieces) {
            best = std::min(best, splines::distanceToPiece(p, from, piece));
            from = piece.end;
        }
        f.curveToPieces = std::max(f.curveToPieces, best);
    }
    V2 from = curve.start();
    V2 previous = V2::Zero();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const splines::Piece &piece = pieces[k];
        if (k > 0) {
            const double c = splines::pieceTangent(from, piece, 0.0).dot(previous);
            f.worstKink = std::max(f.worstKink, std::acos(std::clamp(c, -1.0, 1.0)));
        }
        for (int s = 0; s <= 40; ++s) {
            const V2 p = splines::piecePoint(from, piece, s / 40.0);
            double best = 1e300;
            for (int i = 1; i <= kDense; ++i) {
                const V2 d = dense[std::size_t(i)] - dense[std::size_t(i - 1)];
                const double l2 = d.squaredNorm();
                const double t
                    = l2 > 0 ? std::clamp((p - dense[std::size_t(i - 1)]).dot(d) / l2, 0.0, 1.0)
                             : 0.0;
                best = std::min(best, (dense[std::size_t(i - 1)] + t * d - p).norm());
            }
            f.piecesToCurve = std::max(f.piecesToCurve, best);
        }
        previous = splines::pieceTangent(from, piece, 1.0);
        from = piece.end;
    }
    return f;
}

V2 bezier(const std::array<V2, 4> &p, double t)
{
    const double s = 1.0 - t;
    return s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
}

V2 bezierDerivative(const std::array<V2, 4> &p, double t)
{
    const double s = 1.0 - t;
    return 3 * s * s * (p[1] - p[0]) + 6 * s * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
}

} // namespace

class TestGcodeSplines : public QObject
{
    Q_OBJECT

private slots:
    // The maths
    void cubicIsTheBezierCurve();
    void quadraticIsTheBezierCurve();
    void derivativeMatchesFiniteDifferences();
    void nurbsMatchesLinuxCncPreview();
    void approximation_data();
    void approximation();
    void cuspKeepsItsCorner();
    void hugeCurveCostsFewPieces();
    // The interpreter
    void g5EmitsArcsToTheEndPoint();
    void g5WithoutIjContinuesThePreviousDirection();
    void g5KeepsTheMotionMode();
    void g5InIncrementalAndInchUnits();
    void g5_1Quadratic();
    void nurbsBlock();
    void nurbsIncrementalPointsAreFromTheStart();
    void nurbsOrderIsTheHighestL();
    void nurbsDroppedByAnotherMotion();
    void languagePathRunsSplines();
    void splineProgramPlansAndValidates();
    void errors_data();
    void errors();
};

void TestGcodeSplines::cubicIsTheBezierCurve()
{
    const std::array<V2, 4> p{V2(0, 0), V2(0, 3), V2(1, -2), V2(1, 1)};
    const Nurbs c = Nurbs::cubic(p[0], p[1], p[2], p[3]);
    QCOMPARE(c.parameterEnd(), 1.0);
    for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0;
        const Nurbs::Jet j = c.evaluate(t);
        QVERIFY2((j.point - bezier(p, t)).norm() < 1e-12, qPrintable(QString::number(t)));
        QVERIFY2((j.derivative - bezierDerivative(p, t)).norm() < 1e-11,
                 qPrintable(QString::number(t)));
    }
}

void TestGcodeSplines::quadraticIsTheBezierCurve()
{
    const V2 a(-2, 4), b(0, -4), e(2, 4);
    const Nurbs c = Nurbs::quadratic(a, b, e);
    for (int i = 0; i <= 20; ++i) {
        const double t = i / 20.0, s = 1.0 - t;
        const V2 expected = s * s * a + 2 * s * t * b + t * t * e;
        QVERIFY((c.evaluate(t).point - expected).norm() < 1e-12);
        QVERIFY((c.evaluate(t).derivative - (2 * s * (b - a) + 2 * t * (e - b))).norm() < 1e-11);
    }
    QVERIFY((c.evaluate(0.5).point - V2(0, 0)).norm() < 1e-12); // through the origin
}

void TestGcodeSplines::derivativeMatchesFiniteDifferences()
{
    std::mt19937_64 rng(515);
    std::uniform_real_distribution<double> coord(-50, 50), weight(0.2, 5.0), u01(0.01, 0.99);
    for (int order = 2; order <= 7; ++order) {
        const int count = order + 4;
        std::vector<V2> points;
        std::vector<double> weights;
        for (int i = 0; i < count; ++i) {
            points.emplace_back(coord(rng), coord(rng));
            weights.push_back(weight(rng));
        }
        const Nurbs c(points, weights, order);
        QCOMPARE(c.spans(), count - order + 1);
        QVERIFY((c.evaluate(0).point - points.front()).norm() < 1e-12);
        QVERIFY((c.evaluate(c.parameterEnd()).point - points.back()).norm() < 1e-12);
        for (int k = 0; k < 20; ++k) {
            // Inside a span (the derivative of order 2 jumps at the knots).
            const double u = std::floor(c.parameterEnd() * u01(rng)) + u01(rng);
            const double h = 1e-6;
            const V2 fd = (c.evaluate(u + h).point - c.evaluate(u - h).point) / (2 * h);
            const V2 d = c.evaluate(u).derivative;
            QVERIFY2((fd - d).norm() < 1e-5 * (1.0 + d.norm()),
                     qPrintable(QStringLiteral("order %1 u %2").arg(order).arg(u)));
        }
    }
}

void TestGcodeSplines::nurbsMatchesLinuxCncPreview()
{
    // "G5.2 X1 Y1 P1 L3 / X2 Y3 P1 / X3 Y1 P2 / X4 Y1 P1 / G5.3" from (6, 1): the points
    // LinuxCNC 2.9's preview (its gcode module) draws at u = 3 i / 75, printed to 6 decimals.
    const Nurbs c({V2(6, 1), V2(1, 1), V2(2, 3), V2(3, 1), V2(4, 1)}, {1, 1, 1, 2, 1}, 3);
    const std::pair<int, V2> preview[] = {
        {1, V2(5.608800, 1.001600)},  {15, V2(1.980000, 1.360000)}, {30, V2(1.725490, 2.294118)},
        {45, V2(2.469697, 2.000000)}, {60, V2(2.987952, 1.216867)}, {75, V2(4.000000, 1.000000)},
    };
    for (const auto &[i, expected] : preview)
        QVERIFY2((c.evaluate(3.0 * i / 75).point - expected).norm() < 1e-6,
                 qPrintable(QString::number(i)));
}

void TestGcodeSplines::approximation_data()
{
    QTest::addColumn<std::vector<V2>>("points");
    QTest::addColumn<std::vector<double>>("weights");
    QTest::addColumn<int>("order");
    QTest::addColumn<bool>("smooth");
    using P = std::vector<V2>;
    using W = std::vector<double>;
    QTest::newRow("G5 curvy N") << P{{0, 0}, {0, 3}, {1, -2}, {1, 1}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5 S") << P{{0, 0}, {-1, 4}, {3, 1}, {0, 20}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5 loop") << P{{0, 0}, {4, 0}, {9, 5}, {5, 5}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5 closed") << P{{5, 5}, {9, 5}, {9, 9}, {5, 5}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5 straight") << P{{0, 0}, {0, 0}, {5, 5}, {5, 5}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5 zero length")
        << P{{1, 1}, {1, 1}, {1, 1}, {1, 1}} << W{1, 1, 1, 1} << 4 << true;
    QTest::newRow("G5.1 parabola") << P{{-2, 4}, {0, -4}, {2, 4}} << W{1, 1, 1} << 3 << true;
    QTest::newRow("G5.1 big") << P{{-200, 400}, {0, -400}, {200, 400}} << W{1, 1, 1} << 3 << true;
    QTest::newRow("G5.1 tiny") << P{{-0.002, 0.004}, {0, -0.004}, {0.002, 0.004}} << W{1, 1, 1} << 3
                               << true;
    QTest::newRow("G5.2 weights") << P{{6, 1}, {1, 1}, {2, 3}, {3, 1}, {4, 1}} << W{1, 1, 1, 2, 1}
                                  << 3 << true;
    QTest::newRow("G5.2 quartic") << P{{24, 20}, {26, 24}, {28, 22}, {30, 26},
                                       {31, 21}, {33, 25}, {34, 20}}
                                  << W{1, 1, 0.5, 2, 1, 1, 1} << 5 << true;
    QTest::newRow("order 2 polyline")
        << P{{0, 0}, {1, 1}, {5, 1}, {6, 2}} << W{1, 1, 1, 1} << 2 << false;
}

void TestGcodeSplines::approximation()
{
    QFETCH(std::vector<V2>, points);
    QFETCH(std::vector<double>, weights);
    QFETCH(int, order);
    QFETCH(bool, smooth);
    const Nurbs curve(points, weights, order);
    const splines::Approximation a = splines::approximate(curve);
    QVERIFY(a.complete);
    QVERIFY(!a.pieces.empty());
    // Exactly at the last control point: the machine position after it is the programmed one.
    QCOMPARE(a.pieces.back().end.x(), points.back().x());
    QCOMPARE(a.pieces.back().end.y(), points.back().y());
    const Fidelity f = measure(curve, a.pieces);
    QVERIFY2(f.curveToPieces <= splines::kToleranceMm,
             qPrintable(QString::number(f.curveToPieces)));
    // (The dense polyline of the curve itself cuts corners by up to ~1e-5 mm.)
    QVERIFY2(f.piecesToCurve <= splines::kToleranceMm + 1e-5,
             qPrintable(QString::number(f.piecesToCurve)));
    if (smooth) {
        QVERIFY2(f.worstKink < 1e-6, qPrintable(QString::number(f.worstKink)));
        // ... and tangent to the curve where it starts and ends.
        const V2 t0 = curve.evaluate(0).derivative,
                 t1 = curve.evaluate(curve.parameterEnd()).derivative;
        if (t0.norm() > 1e-9)
            QVERIFY(splines::pieceTangent(curve.start(), a.pieces.front(), 0).dot(t0.normalized())
                    > 1 - 1e-9);
        V2 from = a.pieces.size() > 1 ? a.pieces[a.pieces.size() - 2].end : curve.start();
        if (t1.norm() > 1e-9)
            QVERIFY(splines::pieceTangent(from, a.pieces.back(), 1).dot(t1.normalized())
                    > 1 - 1e-9);
    }
    for (const splines::Piece &piece : a.pieces)
        QVERIFY(std::isfinite(piece.end.x()) && std::isfinite(piece.end.y())
                && std::isfinite(piece.centre.x()) && std::isfinite(piece.centre.y()));
}

void TestGcodeSplines::cuspKeepsItsCorner()
{
    // Control points crossed over: the curve stops and turns back (a cusp). The arcs follow it
    // on both sides, with the corner where the curve has it.
    const Nurbs curve = Nurbs::cubic(V2(0, 0), V2(3, 3), V2(0, 3), V2(3, 0));
    const splines::Approximation a = splines::approximate(curve);
    QVERIFY(a.complete);
    const Fidelity f = measure(curve, a.pieces);
    QVERIFY(f.curveToPieces <= splines::kToleranceMm);
    QVERIFY(f.worstKink > 3.0); // it reverses
    QVERIFY(a.pieces.size() < 200);
}

void TestGcodeSplines::hugeCurveCostsFewPieces()
{
    // Within the interpreter's ±10^6 mm: the tolerance grows with the size beyond 10 m, so the
    // piece count stays that of a 10 m curve of the same shape.
    const auto shape = [](double s) {
        return Nurbs::cubic(V2(-s, -s), V2(s, 3 * s), V2(3 * s, -5 * s), V2(s, s));
    };
    const splines::Approximation small = splines::approximate(shape(2000));
    const splines::Approximation huge = splines::approximate(shape(200000));
    QVERIFY(small.complete && huge.complete);
    QVERIFY2(huge.pieces.size() <= small.pieces.size() + 8,
             qPrintable(QStringLiteral("%1 %2").arg(huge.pieces.size()).arg(small.pieces.size())));
    QCOMPARE(splines::effectiveTolerance(shape(1)), splines::kToleranceMm);
    const double tolerance = splines::effectiveTolerance(shape(200000));
    QVERIFY(tolerance > splines::kToleranceMm && tolerance < 0.2);
    QVERIFY(measure(shape(200000), huge.pieces).curveToPieces <= tolerance);
}

void TestGcodeSplines::g5EmitsArcsToTheEndPoint()
{
    const Program p = parse("G21 G17 G90\nG0 X0 Y0 Z5\nF300\nG5 I0 J3 P0 Q-3 X1 Y1\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    QCOMPARE(p.splines.size(), std::size_t(1));
    const SplineRun &run = p.splines.front();
    QCOMPARE(run.controlPoints, 4u);
    QCOMPARE(run.firstCommand, 1u);
    QVERIFY(run.commandCount > 4);
    for (std::size_t i = run.firstCommand; i < run.firstCommand + run.commandCount; ++i) {
        const Command &c = p.commands[i];
        QVERIFY(c.isMotion() && c.motion != MotionKind::Rapid);
        QCOMPARE(c.line, 4u);
        QCOMPARE(c.column, 1u);
        QCOMPARE(c.value, 300.0);
        QCOMPARE(c.end[2], 5.0); // Z stays
        QVERIFY(c.plane == Plane::XY);
    }
    const Command &last = p.commands[run.firstCommand + run.commandCount - 1];
    QCOMPARE(last.end[0], 1.0);
    QCOMPARE(last.end[1], 1.0);
    // Leaves along I J (+Y) and arrives along -P -Q (+Y), within the tolerance of the curve.
    const Nurbs curve = Nurbs::cubic(V2(0, 0), V2(0, 3), V2(1, -2), V2(1, 1));
    const auto pieces = piecesOf(p, run.firstCommand, run.commandCount);
    QVERIFY(splines::pieceTangent(V2(0, 0), pieces.front(), 0).dot(V2(0, 1)) > 1 - 1e-9);
    const Fidelity f = measure(curve, pieces);
    QVERIFY(f.curveToPieces <= splines::kToleranceMm && f.worstKink < 1e-6);
}

void TestGcodeSplines::g5WithoutIjContinuesThePreviousDirection()
{
    // I J of a G5 without them = -P -Q of the last G5, even across a G1 and a G5.1; before the
    // first G5 they are 0 (LinuxCNC's rs274 accepts a first G5 without I and J).
    const Program p = parse("G21 G17\nF100\nG5 P0 Q-3 X1 Y1\nG5 P4 Q1 X3 Y1\nG1 X4\n"
                            "G5.1 I1 J1 X5 Y3\nG5 P1 Q1 X6 Y6\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    QCOMPARE(p.splines.size(), std::size_t(4));
    const auto startTangent = [&](std::size_t s) {
        const SplineRun &r = p.splines[s];
        V2 from(0, 0);
        if (r.firstCommand > 0)
            from = V2(p.commands[r.firstCommand - 1].end[0], p.commands[r.firstCommand - 1].end[1]);
        const auto pieces = piecesOf(p, r.firstCommand, 1);
        return splines::pieceTangent(from, pieces.front(), 0);
    };
    // The first: I J = 0 0, so it leaves towards the second control point (1, -2).
    QVERIFY(startTangent(0).dot(V2(1, -2).normalized()) > 1 - 1e-6);
    // The second continues the first: I J = 0 3.
    QVERIFY(startTangent(1).dot(V2(0, 1)) > 1 - 1e-9);
    // The fourth: I J = -4 -1 from the second's P Q.
    QVERIFY(startTangent(3).dot(V2(-4, -1).normalized()) > 1 - 1e-9);
}

void TestGcodeSplines::g5KeepsTheMotionMode()
{
    // rs274: G5 and G5.1 leave the modal motion as it was, G5.3 leaves none.
    const Program p = parse("G21 G17\nF100\nG1 X1\nG5 I1 J1 P1 Q1 X3 Y1\nX6 Y6\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    QVERIFY(p.commands[p.commands.size() - 2].motion == MotionKind::Linear);
    QCOMPARE(p.commands[p.commands.size() - 2].end[0], 6.0);
    const Program none = parse("G21 G17\nF100\nG5 I1 J1 P1 Q1 X3 Y1\nX6 Y6\nM2\n");
    QCOMPARE(QString::fromStdString(none.diagnostics.at(0).code),
             QString::fromUtf8(code::kNoMotionMode.data()));
    QCOMPARE(none.diagnostics.at(0).line, 4u);
}

void TestGcodeSplines::g5InIncrementalAndInchUnits()
{
    const Program p = parse("G20 G17 G91\nG0 X1 Y1\nF10\nG5 I0.5 J0 P0 Q0.5 X1 Y1\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    const Command &last = p.commands[p.splines[0].firstCommand + p.splines[0].commandCount - 1];
    QCOMPARE(last.end[0], 2 * 25.4);
    QCOMPARE(last.end[1], 2 * 25.4);
    QCOMPARE(last.value, 10 * 25.4);
    const Nurbs curve
        = Nurbs::cubic(V2(25.4, 25.4), V2(38.1, 25.4), V2(50.8, 63.5), V2(50.8, 50.8));
    const Fidelity f
        = measure(curve, piecesOf(p, p.splines[0].firstCommand, p.splines[0].commandCount));
    QVERIFY(f.curveToPieces <= splines::kToleranceMm);
}

void TestGcodeSplines::g5_1Quadratic()
{
    const Program p = parse("G21 G17\nG0 X-2 Y4\nF200\nG5.1 X2 I2 J-8\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    QCOMPARE(p.splines.at(0).controlPoints, 3u);
    const Fidelity f = measure(Nurbs::quadratic(V2(-2, 4), V2(0, -4), V2(2, 4)),
                               piecesOf(p, p.splines[0].firstCommand, p.splines[0].commandCount));
    QVERIFY(f.curveToPieces <= splines::kToleranceMm && f.worstKink < 1e-6);
}

void TestGcodeSplines::nurbsBlock()
{
    // The manual's example: the current point is the first control point ("G5.2 P1" its
    // weight); the arcs carry the G5.2 line; a message inside the block comes first.
    const Program p = parse("G21 G17\nG0 X0 Y0\nF10\nG5.2 P1 L3\nX0 Y1 P1\nX2 Y2 P1\n"
                            "(MSG, inside)\nX2 Y0 P1\nX0 Y0 P2\nG5.3\nG0 X5\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    QCOMPARE(p.splines.size(), std::size_t(1));
    const SplineRun &run = p.splines[0];
    QCOMPARE(run.controlPoints, 5u);
    QVERIFY(p.commands[run.firstCommand - 1].kind == CommandKind::Message);
    QCOMPARE(p.commands[run.firstCommand].line, 4u);
    const Command &last = p.commands[run.firstCommand + run.commandCount - 1];
    QCOMPARE(last.end[0], 0.0);
    QCOMPARE(last.end[1], 0.0);
    QCOMPARE(last.value, 10.0);
    const Nurbs curve({V2(0, 0), V2(0, 1), V2(2, 2), V2(2, 0), V2(0, 0)}, {1, 1, 1, 1, 2}, 3);
    const Fidelity f = measure(curve, piecesOf(p, run.firstCommand, run.commandCount));
    QVERIFY2(f.curveToPieces <= splines::kToleranceMm,
             qPrintable(QString::number(f.curveToPieces)));
    QVERIFY(f.worstKink < 1e-6);
    QVERIFY(p.commands[run.firstCommand + run.commandCount].motion == MotionKind::Rapid);
}

void TestGcodeSplines::nurbsIncrementalPointsAreFromTheStart()
{
    // rs274: in G91 every control point is relative to the block's start (X2 Y0 ends at 12 10).
    const Program p = parse("G21 G17\nG0 X10 Y10\nF100\nG91\nG5.2 X1 Y1 P1\nX5 Y1 P1\n"
                            "X2 Y0 P1\nG5.3\nM2\n");
    QVERIFY2(!hasError(p), qPrintable(describe(p)));
    const Command &last = p.commands[p.splines[0].firstCommand + p.splines[0].commandCount - 1];
    QCOMPARE(last.end[0], 12.0);
    QCOMPARE(last.end[1], 10.0);
}

void TestGcodeSplines::nurbsOrderIsTheHighestL()
{
    // Measured with LinuxCNC's preview: an L on a later line raises the order, a lower one
    // does not lower it, and an order below 3 is 3.
    const auto points = std::vector<V2>{{0, 0}, {1, 1}, {5, 1}, {6, 2}, {7, 2}};
    const std::pair<const char *, int> cases[] = {
        {"G5.2 X1 Y1 P1\nX5 Y1 P1 L4\nX6 Y2 P1\nX7 Y2 P1\nG5.3\n", 4},
        {"G5.2 X1 Y1 P1 L4\nX5 Y1 P1 L3\nX6 Y2 P1\nX7 Y2 P1\nG5.3\n", 4},
        {"G5.2 X1 Y1 P1 L2\nX5 Y1 P1\nX6 Y2 P1\nX7 Y2 P1\nG5.3\n", 3},
    };
    for (const auto &[text, order] : cases) {
        const Program p = parse(std::string("G21 G17\nF100\n") + text + "M2\n");
        QVERIFY2(!hasError(p), qPrintable(describe(p)));
        const Nurbs curve(points, std::vector<double>(5, 1.0), order);
        const Fidelity f
            = measure(curve, piecesOf(p, p.splines[0].firstCommand, p.splines[0].commandCount));
        QVERIFY2(f.curveToPieces <= splines::kToleranceMm, text);
        const Nurbs other(points, std::vector<double>(5, 1.0), order == 3 ? 4 : 3);
        QVERIFY2(measure(other, piecesOf(p, p.splines[0].firstCommand, p.splines[0].commandCount))
                         .curveToPieces
                     > 0.01,
                 text);
    }
}

void TestGcodeSplines::nurbsDroppedByAnotherMotion()
{
    // A G1 inside the block drops it (rs274 does so silently; HexaMill warns), so G5.3 then
    // closes nothing; so does the end of the program.
    const Program p = parse("G21 G17\nF100\nG5.2 X2 Y2 P1\nX3 Y1 P1\nG1 X5 Y5\nG5.3\nM2\n");
    QVERIFY(p.splines.empty());
    QCOMPARE(describe(p).count(QStringLiteral("gcode.ignored@5:1")), 1);
    QCOMPARE(describe(p).count(QStringLiteral("error gcode.spline@6:1")), 1);
    QCOMPARE(motions(p).size(), std::size_t(1));
    const Program end = parse("G21 G17\nF100\nG5.2 X2 Y2 P1\nX3 Y1 P1\nX4 Y0 P1\nM2\n");
    QVERIFY(end.splines.empty() && !hasError(end));
    QCOMPARE(describe(end).count(QStringLiteral("warning gcode.ignored@6:1")), 1);
}

void TestGcodeSplines::languagePathRunsSplines()
{
    // Parameters make the program take the language path: the same curves, the same arcs.
    const std::string plain = "G21 G17\nF100\nG5 I0 J3 P0 Q-3 X1 Y1\nG5.2 X2 Y2 P1\nX3 Y0 P2\n"
                              "X4 Y1 P1\nG5.3\nM2\n";
    const std::string language = "#1 = 3\nG21 G17\nF100\nG5 I0 J#1 P0 Q-#1 X1 Y1\n"
                                 "G5.2 X2 Y2 P1\no1 repeat [1]\nX#1 Y0 P2\no1 endrepeat\n"
                                 "X4 Y[#1 - 2] P1\nG5.3\nM2\n";
    const Program a = parse(plain), b = parse(language);
    QVERIFY2(!hasError(a), qPrintable(describe(a)));
    QVERIFY2(!hasError(b), qPrintable(describe(b)));
    QCOMPARE(b.splines.size(), a.splines.size());
    QCOMPARE(b.splines.size(), std::size_t(2));
    const auto ma = motions(a), mb = motions(b);
    QCOMPARE(mb.size(), ma.size());
    for (std::size_t i = 0; i < ma.size(); ++i) {
        QVERIFY(ma[i].motion == mb[i].motion);
        for (std::size_t k = 0; k < 6; ++k)
            QCOMPARE(mb[i].end[k], ma[i].end[k]);
    }
}

void TestGcodeSplines::splineProgramPlansAndValidates()
{
    // The arcs plan and validate like any others: no NaN, and under G64 the tool runs through
    // the junctions of a smooth chain of splines without slowing down (they meet tangentially).
    const std::string text = "G21 G90 G94 G64 P0.02\nG0 X0 Y0 Z400\nG1 X-20 Y-20 F600\n"
                             "G5 I0 J30 P0 Q-30 X0 Y0\nG5 P0 Q-30 X20 Y20\nG5.1 I0 J10 X30 Y-10\n"
                             "G5.2 P1 L3\nX10 Y-40 P1\nX-30 Y-35 P2\nX-20 Y-20 P1\nG5.3\n"
                             "G0 X0 Y0\nG0 Z500\nM30\n";
    const MachineModel &machine = defaultMachine();
    ParseOptions options = validate::parseOptionsFor(machine);
    options.fileName = "splines.ngc";
    auto program = std::make_shared<const Program>(parseProgram(text, options));
    QVERIFY2(!hasError(*program), qPrintable(describe(*program)));
    const validate::Validation v = validate::validateProgram(program, machine);
    QVERIFY(v.report.planned);
    QVERIFY2(v.report.valid(), qPrintable(QString::number(v.report.diagnostics.size())));
    QVERIFY(v.trajectory);
    motion::TrajectorySample sample;
    motion::TrajectoryCursor cursor;
    double slowest = 1e300; // [mm/s] along the second G5 (line 5), smooth at both ends
    for (double t = 0.0; t <= v.trajectory->duration(); t += 0.002) {
        v.trajectory->sample(t, sample, cursor);
        QVERIFY(sample.pose.position.allFinite() && std::isfinite(sample.pathSpeed));
        if (sample.line == 5)
            slowest = std::min(slowest, sample.pathSpeed);
    }
    QVERIFY2(slowest > 0.8 * 10.0, qPrintable(QString::number(slowest))); // F600 = 10 mm/s
}

void TestGcodeSplines::errors_data()
{
    // LinuxCNC refuses each of these at the same line (tests/data/ngc/spline_err_*.ngc are the
    // oracle's copies); HexaMill names the word where it can.
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("expected"); ///< "code@line:column"
    const QString h = QStringLiteral("G21 G17 G90\nF100\n");
    QTest::newRow("G5 in G18") << h + "G18\nG5 I1 J1 P1 Q1 X3 Y2\n"
                               << "gcode.spline@4:1";
    QTest::newRow("G5.1 in G19") << h + "G19 G5.1 I1 J1 X3 Y2\n"
                                 << "gcode.spline@3:5";
    QTest::newRow("G5 without Q") << h + "G5 I1 J1 P4 X3 Y2\n"
                                  << "gcode.missing-word@3:1";
    QTest::newRow("G5 I alone") << h + "G5 I1 P4 Q-3 X3 Y2\n"
                                << "gcode.missing-word@3:4";
    QTest::newRow("G5 with Z") << h + "G5 I1 J1 P1 Q1 X3 Y2 Z1\n"
                               << "gcode.spline@3:22";
    QTest::newRow("G5 with A") << h + "G5 I1 J1 P1 Q1 X3 Y2 A1\n"
                               << "gcode.spline@3:22";
    QTest::newRow("G5 no end") << h + "G5 I1 J1 P1 Q1\n"
                               << "gcode.missing-axis@3:1";
    QTest::newRow("G5 no feed") << "G21 G17\nG5 I1 J1 P1 Q1 X3 Y2\n"
                                << "gcode.missing-feed@2:1";
    QTest::newRow("G5 G93 no F") << "G21 G17 G93\nG5 I1 J1 P1 Q1 X3 Y2 F1\nG5 P1 Q1 X4 Y4\n"
                                 << "gcode.missing-feed@3:1";
    QTest::newRow("G53 G5") << h + "G53 G5 I1 J1 P1 Q1 X3 Y2\n"
                            << "gcode.modal-conflict@3:5";
    QTest::newRow("G5.1 I alone") << h + "G5.1 I1 X3 Y2\n"
                                  << "gcode.missing-word@3:1";
    QTest::newRow("G5.1 none") << h + "G5.1 X3 Y2\n"
                               << "gcode.missing-word@3:1";
    QTest::newRow("NURBS too few points") << h + "G5.2 X2 Y2 P1 L4\nX3 Y1 P1\nG5.3\n"
                                          << "gcode.spline@5:1";
    QTest::newRow("NURBS default order") << h + "G5.2 X2 Y2 P1\nG5.3\n"
                                         << "gcode.spline@4:1";
    QTest::newRow("NURBS point without P") << h + "G5.2 X2 Y2 P1\nX3 Y1\nX4 Y3 P1\nG5.3\n"
                                           << "gcode.missing-word@4:1";
    QTest::newRow("NURBS weight 0") << h + "G5.2 X2 Y2 P1\nX3 Y1 P0\nX4 Y3 P1\nG5.3\n"
                                    << "gcode.number-range@4:7";
    QTest::newRow("NURBS X alone") << h + "G5.2 X2 Y2 P1\nX3 P1\nX4 Y3 P1\nG5.3\n"
                                   << "gcode.missing-axis@4:1";
    QTest::newRow("G5.2 X alone") << h + "G5.2 X2 P1\nX3 Y1 P1\nX4 Y3 P1\nG5.3\n"
                                  << "gcode.missing-axis@3:1";
    QTest::newRow("G5.3 alone") << h + "G5.3\n"
                                << "gcode.spline@3:1";
    QTest::newRow("NURBS no feed") << "G21 G17\nG5.2 X2 Y2 P1\nX3 Y1 P1\nX4 Y3 P1\nG5.3\n"
                                   << "gcode.missing-feed@2:1";
    QTest::newRow("G5 inside NURBS") << h + "G5.2 X2 Y2 P1\nG5 I1 J1 P1 Q1 X3 Y3\nG5.3\n"
                                     << "gcode.spline@4:1";
    QTest::newRow("order too high") << h + "G5.2 X2 Y2 P1 L40\nG5.3\n"
                                    << "gcode.number-range@3:15";
}

void TestGcodeSplines::errors()
{
    QFETCH(QString, text);
    QFETCH(QString, expected);
    const Program p = parse((text + "M2\n").toStdString());
    QString first;
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity == Severity::Error) {
            first = QString::fromStdString(d.code + "@" + std::to_string(d.line) + ":"
                                           + std::to_string(d.column));
            break;
        }
    QVERIFY2(first == expected, qPrintable(describe(p)));
}

QTEST_GUILESS_MAIN(TestGcodeSplines)
#include "tst_gcode_splines.moc"
