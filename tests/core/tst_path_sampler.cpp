// The path sampler (motion/path_sampler.h): the points the 3D view draws. Chords within the
// tolerance of arcs, helices and corner blends, piece end points exact, the distance along the
// path never decreasing, every moving piece (blends included) covered.

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/path_sampler.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"

#include <QTest>

#include <Eigen/Geometry>
#include <cmath>

using namespace hexamill;
using namespace hexamill::motion;

namespace {

std::shared_ptr<const Trajectory> plan(const std::string &text)
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = "test.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
    return planTrajectory(program, defaultMachine()).trajectory;
}

/// A full circle, a helix and a run of G64 corners (blends), with a rapid between them.
const char *const kMixed = "G21 G90 G61\nG0 X30 Y0 Z400\nG3 X30 Y0 I-30 J0 F600\n"
                           "G2 X0 Y-30 Z390 I-30 J0\nG0 X0 Y0 Z400\nG64 P0.5\nG1 X20 F900\n"
                           "G1 Y20\nG1 X0\nG3 X-10 Y10 I0 J-10\nG1 Y0\nM30\n";

/// The trajectory's own curve of a moving piece at u.
Eigen::Vector3d curvePosition(const Trajectory &traj, const Piece &piece, double u)
{
    if (piece.kind == PieceKind::Segment)
        return traj.segmentCurve(piece.curve).position(u);
    return traj.blendCurve(piece.curve).position(u);
}

/// Distance of `x` from the chord a-b.
double distanceToChord(const Eigen::Vector3d &x, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    const Eigen::Vector3d d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((x - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (a + t * d - x).norm();
}

/// Largest distance of the curve from the piece's chords, checked at `probes` points inside
/// every chord.
double largestChordError(const Trajectory &traj, const SampledPath &path, std::size_t p,
                         int probes = 8)
{
    const Piece &piece = traj.pieces()[p];
    double worst = 0.0;
    for (std::uint32_t k = path.pieceFirst[p] + 1; k < path.pieceFirst[p + 1]; ++k) {
        const PathPoint &a = path.points[k - 1], &b = path.points[k];
        for (int i = 1; i < probes; ++i) {
            const double u = a.u + (b.u - a.u) * double(i) / probes;
            worst = std::max(
                worst, distanceToChord(curvePosition(traj, piece, u), a.position, b.position));
        }
    }
    return worst;
}

} // namespace

class TestPathSampler : public QObject
{
    Q_OBJECT

private slots:
    void arcChordsWithinTolerance_data();
    void arcChordsWithinTolerance();
    void endpointsExact();
    void distanceMonotone();
    void blendsCovered();
    void streamingMatchesSamplePath();
};

void TestPathSampler::arcChordsWithinTolerance_data()
{
    QTest::addColumn<double>("tolerance");
    QTest::newRow("0.1 mm") << 0.1;
    QTest::newRow("0.01 mm") << 0.01;
    QTest::newRow("0.001 mm") << 0.001;
}

void TestPathSampler::arcChordsWithinTolerance()
{
    QFETCH(double, tolerance);
    const auto traj = plan(kMixed);
    QVERIFY(traj);
    const SampledPath path = samplePath(*traj, tolerance);
    std::size_t arcs = 0;
    for (std::size_t p = 0; p < traj->pieces().size(); ++p) {
        const Piece &piece = traj->pieces()[p];
        if (piece.kind != PieceKind::Segment)
            continue;
        const Curve c = traj->segmentCurve(piece.curve);
        const std::uint32_t chords = path.pieceFirst[p + 1] - path.pieceFirst[p] - 1;
        if (c.kind == Curve::Kind::Line) {
            QCOMPARE(chords, 1u); // a line is one chord
            continue;
        }
        ++arcs;
        const double error = largestChordError(*traj, path, p);
        QVERIFY2(error <= tolerance * (1.0 + 1e-6), qPrintable(QString::number(error)));
        // No more chords than the tolerance needs (one more for rounding up).
        const double span = std::abs(c.sweep) * (piece.u1 - piece.u0) / c.length;
        const double step = 2.0 * std::acos(1.0 - tolerance / c.radius);
        QVERIFY(chords <= std::uint32_t(std::ceil(span / step)) + 1);
        QVERIFY(chords <= std::uint32_t(kMaxChordsPerPiece));
    }
    QVERIFY(arcs >= 3); // circle (in 25 mm pieces), helix, the G3 between the corners
}

void TestPathSampler::endpointsExact()
{
    const auto traj = plan(kMixed);
    QVERIFY(traj);
    const SampledPath path = samplePath(*traj, 0.01);
    QCOMPARE(path.pieceFirst.size(), traj->pieces().size() + 1);
    TrajectoryCursor cursor;
    for (std::size_t p = 0; p < traj->pieces().size(); ++p) {
        const Piece &piece = traj->pieces()[p];
        const std::uint32_t first = path.pieceFirst[p], last = path.pieceFirst[p + 1];
        if (!piece.moves()) {
            QCOMPARE(first, last);
            continue;
        }
        QVERIFY(last - first >= 2);
        const PathPoint &a = path.points[first], &b = path.points[last - 1];
        QCOMPARE(a.piece, std::uint32_t(p));
        QCOMPARE(b.piece, std::uint32_t(p));
        // The parameter ends exactly, the points are the curve's there.
        QCOMPARE(a.u, piece.u0);
        QCOMPARE(b.u, piece.u1);
        QVERIFY(a.position == curvePosition(*traj, piece, piece.u0));
        QVERIFY(b.position == curvePosition(*traj, piece, piece.u1));
        QVERIFY((a.position - traj->poseAt(p, piece.u0, cursor).position).norm() < 1e-9);
        QVERIFY((b.position - traj->poseAt(p, piece.u1, cursor).position).norm() < 1e-9);
        PathSampler sampler(*traj, 0.01);
        QVERIFY(sampler.endPoint(piece) == b.position);
    }
}

void TestPathSampler::distanceMonotone()
{
    const auto traj = plan(kMixed);
    QVERIFY(traj);
    const SampledPath path = samplePath(*traj, 0.01);
    QVERIFY(!path.points.empty());
    QCOMPARE(path.points.front().distanceMm, 0.0);
    for (std::size_t k = 1; k < path.points.size(); ++k) {
        QVERIFY(path.points[k].distanceMm >= path.points[k - 1].distanceMm);
        QVERIFY(path.points[k].piece >= path.points[k - 1].piece);
        if (path.points[k].piece == path.points[k - 1].piece)
            QVERIFY(path.points[k].u > path.points[k - 1].u);
    }
    QCOMPARE(path.points.back().distanceMm, path.lengthMm);
    // Segments count their parameter length, blends their chords: the blends cut the corners
    // of the programmed path, a little.
    QVERIFY(path.lengthMm <= traj->pathLengthMm() + 1e-9);
    QVERIFY(path.lengthMm > 0.99 * traj->pathLengthMm());
}

void TestPathSampler::blendsCovered()
{
    const double tolerance = 0.001;
    const auto traj = plan(kMixed);
    QVERIFY(traj);
    QVERIFY(traj->blends().size() >= 3);
    const SampledPath path = samplePath(*traj, tolerance);
    std::size_t blends = 0;
    const auto &pieces = traj->pieces();
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        if (pieces[p].kind != PieceKind::Blend)
            continue;
        ++blends;
        const std::uint32_t first = path.pieceFirst[p], last = path.pieceFirst[p + 1];
        QVERIFY(last - first >= 3); // a curve: more than one chord at 1 µm
        const double error = largestChordError(*traj, path, p);
        QVERIFY2(error <= tolerance * (1.0 + 1e-6), qPrintable(QString::number(error)));
        // The blend joins the pieces around it.
        QVERIFY(p > 0 && p + 1 < pieces.size());
        const PathPoint &before = path.points[path.pieceFirst[p] - 1];
        const PathPoint &after = path.points[path.pieceFirst[p + 1]];
        QVERIFY((before.position - path.points[first].position).norm() < 1e-6);
        QVERIFY((after.position - path.points[last - 1].position).norm() < 1e-6);
        // Its length is the sum of its chords.
        double chords = 0.0;
        for (std::uint32_t k = first + 1; k < last; ++k)
            chords += (path.points[k].position - path.points[k - 1].position).norm();
        QVERIFY(
            std::abs((path.points[last - 1].distanceMm - path.points[first].distanceMm) - chords)
            < 1e-9);
    }
    QCOMPARE(blends, traj->blends().size());
}

void TestPathSampler::streamingMatchesSamplePath()
{
    // The streaming sampler (as the 3D view uses it, one per thread and in any piece order)
    // gives the same points as samplePath().
    const auto traj = plan(kMixed);
    QVERIFY(traj);
    const SampledPath path = samplePath(*traj, 0.01);
    PathSampler sampler(*traj, 0.01);
    const auto &pieces = traj->pieces();
    for (std::size_t p = pieces.size(); p-- > 0;) {
        if (!pieces[p].moves())
            continue;
        std::uint32_t k = path.pieceFirst[p];
        sampler.samplePiece(pieces[p], [&](double u, const Eigen::Vector3d &q) {
            QCOMPARE(u, path.points[k].u);
            QVERIFY(q == path.points[k].position);
            ++k;
        });
        QCOMPARE(k, path.pieceFirst[p + 1]);
    }
}

QTEST_APPLESS_MAIN(TestPathSampler)
#include "tst_path_sampler.moc"
