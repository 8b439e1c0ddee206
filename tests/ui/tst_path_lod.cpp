// The display level of detail of the tool path (ui/view3d/path_lod.h), without Qt3D: the
// simplified strip never leaves the tolerance of the original (measured both ways), the ends,
// gaps and colour runs stay, the kept set is exactly Douglas–Peucker's at that tolerance,
// vertex ranges map to covering ranges, and the vertex cap holds with the smallest tolerance.

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "ui/view3d/path_geometry.h"
#include "ui/view3d/path_lod.h"

#include <QTest>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

void putVertex(PathBuffer &b, const Eigen::Vector3d &p, double distance, PathClass cls)
{
    b.data.insert(b.data.end(),
                  {float(p.x()), float(p.y()), float(p.z()), float(distance), float(int(cls))});
}

/// A strip like a CAM path: helical passes with noise of a few µm, zig-zags, long straight
/// runs of collinear points, colour changes and gaps (a pair of hidden vertices).
PathBuffer syntheticPath(std::size_t n, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.003);
    PathBuffer b;
    Eigen::Vector3d previous(0, 0, 0);
    double distance = 0.0;
    PathClass cls = PathClass::Normal;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = double(i) * 0.002;
        Eigen::Vector3d p;
        switch ((i / 3000) % 3) {
        case 0: // helix
            p = {40.0 * std::cos(t), 40.0 * std::sin(t), 300.0 + 0.5 * t};
            break;
        case 1: // zig-zag of 0.2 mm
            p = {double(i % 3000) * 0.05, (i % 2) * 0.2, 300.0};
            break;
        default: // straight, exactly collinear
            p = {-50.0 + double(i % 3000) * 0.03, -20.0, 310.0};
            break;
        }
        p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        if (i % 7919 == 0 && i > 0)
            cls = PathClass((int(cls) + 1) % 3);
        if (i % 10007 == 0 && i > 0) {
            putVertex(b, previous, distance, PathClass::Gap);
            putVertex(b, p, distance, PathClass::Gap);
        } else if (i > 0) {
            distance += (p - previous).norm();
        }
        putVertex(b, p, distance, cls);
        previous = p;
    }
    return b;
}

Eigen::Vector3d at(const PathBuffer &b, std::size_t v)
{
    return b.position(v).cast<double>();
}

double pointSegment(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    const Eigen::Vector3d ab = b - a;
    const double t
        = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

/// Textbook recursive Douglas–Peucker at `tol` between two vertices (kept[v] = true).
void referenceDp(const PathBuffer &b, std::size_t a, std::size_t e, double tol,
                 std::vector<bool> &kept)
{
    if (e <= a + 1)
        return;
    double worst = -1;
    std::size_t m = a + 1;
    for (std::size_t v = a + 1; v < e; ++v) {
        const double d = pointSegment(at(b, v), at(b, a), at(b, e));
        if (d > worst) {
            worst = d;
            m = v;
        }
    }
    if (worst <= tol)
        return;
    kept[m] = true;
    referenceDp(b, a, m, tol, kept);
    referenceDp(b, m, e, tol, kept);
}

std::shared_ptr<const motion::Trajectory> planText(const std::string &text)
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = "test.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
    motion::PlanOptions options;
    options.threads = 2;
    return motion::planTrajectory(program, defaultMachine(), options).trajectory;
}

} // namespace

class TestPathLod : public QObject
{
    Q_OBJECT

private slots:
    void neverFartherThanTheTolerance();
    void keepsEndsGapsColoursAndAttributes();
    void sameAsDouglasPeucker();
    void rangesMapToCoveringRanges();
    void capRaisesTheTolerance();
    void capBelowTheAnchors();
    void pixelFootprint();
    void rebuildOnlyWhenTheViewChangesEnough();
    void plannedPath();
};

void TestPathLod::neverFartherThanTheTolerance()
{
    const PathBuffer b = syntheticPath(40000, 1);
    const PathLodIndex index = buildPathLodIndex(b, 2);
    std::size_t previousCount = b.vertexCount() + 1;
    for (const double tol : {0.0, 0.002, 0.01, 0.05, 0.3, 2.0, 50.0}) {
        const SimplifiedBuffer s = simplifyPathBuffer(b, index, tol);
        QCOMPARE(s.original.size(), index.countAt(tol));
        QCOMPARE(s.buffer.vertexCount(), s.original.size());
        const double error = simplificationError(b, s, 8);
        QVERIFY2(error <= tol + 1e-9,
                 qPrintable(QStringLiteral("tol %1: error %2").arg(tol).arg(error)));
        QVERIFY(s.original.size() <= previousCount);
        previousCount = s.original.size();
    }
    // Not a copy: at 0.3 mm (above the noise and the 0.2 mm zig-zag) most vertices go; at
    // 0.05 mm the zig-zag (a third of the path) stays.
    QVERIFY(index.countAt(0.3) < b.vertexCount() / 10);
    QVERIFY(index.countAt(0.05) > b.vertexCount() / 3);
    QVERIFY(index.countAt(0.05) < b.vertexCount() / 2);
    // And not everything: the helix needs vertices at 0.01 mm.
    QVERIFY(index.countAt(0.01) > index.alwaysKept + 100);
}

void TestPathLod::keepsEndsGapsColoursAndAttributes()
{
    const PathBuffer b = syntheticPath(40000, 2);
    const SimplifiedBuffer s = simplifyPathBuffer(b, buildPathLodIndex(b, 1), 1.0);
    QCOMPARE(s.original.front(), 0u);
    QCOMPARE(std::size_t(s.original.back()), b.vertexCount() - 1);
    std::size_t gaps = 0;
    for (std::size_t v = 0; v < b.vertexCount(); ++v)
        gaps += b.pathClass(v) == PathClass::Gap;
    std::size_t keptGaps = 0;
    for (std::size_t j = 0; j < s.original.size(); ++j) {
        // Attributes bit for bit.
        for (int f = 0; f < kPathFloatsPerVertex; ++f)
            QCOMPARE(s.buffer.data[j * kPathFloatsPerVertex + f],
                     b.data[std::size_t(s.original[j]) * kPathFloatsPerVertex + f]);
        keptGaps += s.buffer.pathClass(j) == PathClass::Gap;
        if (j == 0)
            continue;
        QVERIFY(s.original[j] > s.original[j - 1]);
        // A chord is drawn in its end vertex's class: every original chord it replaces had it.
        for (std::uint32_t v = s.original[j - 1] + 1; v <= s.original[j]; ++v)
            QCOMPARE(b.pathClass(v), s.buffer.pathClass(j));
    }
    QVERIFY(gaps > 0);
    QCOMPARE(keptGaps, gaps);
}

void TestPathLod::sameAsDouglasPeucker()
{
    // One block (below kLodBlockVertices), one class, no gaps: the kept set is DP's.
    PathBuffer b;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> step(-1.0, 1.0);
    Eigen::Vector3d p(0, 0, 0);
    for (int i = 0; i < 3000; ++i) {
        p += Eigen::Vector3d(1.0 + step(rng) * 0.2, step(rng), 0.3 * step(rng));
        putVertex(b, p, double(i), PathClass::Normal);
    }
    const PathLodIndex index = buildPathLodIndex(b, 2);
    QCOMPARE(index.alwaysKept, std::size_t(2));
    for (const double tol : {0.05, 0.3, 1.0, 3.0}) {
        std::vector<bool> kept(b.vertexCount(), false);
        kept.front() = kept.back() = true;
        referenceDp(b, 0, b.vertexCount() - 1, tol, kept);
        const SimplifiedBuffer s = simplifyPathBuffer(b, index, tol);
        std::vector<std::uint32_t> expected;
        for (std::size_t v = 0; v < kept.size(); ++v)
            if (kept[v])
                expected.push_back(std::uint32_t(v));
        QCOMPARE(s.original, expected);
    }
}

void TestPathLod::rangesMapToCoveringRanges()
{
    const PathBuffer b = syntheticPath(20000, 4);
    const SimplifiedBuffer s = simplifyPathBuffer(b, buildPathLodIndex(b, 2), 0.5);
    QVERIFY(s.original.size() < b.vertexCount() / 2);
    QVERIFY(s.map({}).empty());
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::uint32_t> first(0, std::uint32_t(b.vertexCount() - 1));
    for (int i = 0; i < 2000; ++i) {
        const std::uint32_t f = first(rng);
        const std::uint32_t count
            = std::min<std::uint32_t>(1 + first(rng) % 300, std::uint32_t(b.vertexCount()) - f);
        const VertexRange r = s.map({f, count});
        QVERIFY(!r.empty());
        const std::uint32_t a = s.original[r.first], e = s.original[r.first + r.count - 1];
        // Covers the range, and no more than the kept vertices around it.
        QVERIFY(a <= f);
        QVERIFY(e >= f + count - 1);
        QVERIFY(r.first + 1 >= s.original.size() || s.original[r.first + 1] > f);
        QVERIFY(r.count < 2 || s.original[r.first + r.count - 2] < f + count - 1);
    }
    // The whole buffer maps to the whole simplified buffer.
    const VertexRange all = s.map({0, std::uint32_t(b.vertexCount())});
    QCOMPARE(all.first, 0u);
    QCOMPARE(std::size_t(all.count), s.original.size());
}

void TestPathLod::capRaisesTheTolerance()
{
    PathGeometry g;
    g.feeds = syntheticPath(60000, 6);
    g.rapids = syntheticPath(9000, 7);
    const PathLodIndex feeds = buildPathLodIndex(g.feeds, 2),
                       rapids = buildPathLodIndex(g.rapids, 2);
    // A request the cap allows: as asked.
    const PathLevel loose = buildPathLevel(g, rapids, feeds, 0.5, 1'000'000);
    QVERIFY(!loose.capped);
    QCOMPARE(loose.toleranceMm, 0.5);
    // One it does not: raised to the smallest tolerance that fits.
    constexpr std::size_t kCap = 2000;
    const PathLevel level = buildPathLevel(g, rapids, feeds, 0.001, kCap);
    QVERIFY(level.capped);
    QVERIFY(!level.capExceeded);
    QVERIFY(level.vertexCount() <= kCap);
    QVERIFY(level.toleranceMm > 0.001);
    const double below = std::nextafter(float(level.toleranceMm), 0.0f);
    QVERIFY(rapids.countAt(below) + feeds.countAt(below) > kCap);
    QVERIFY(simplificationError(g.feeds, level.feeds, 4) <= level.toleranceMm + 1e-9);
    QVERIFY(simplificationError(g.rapids, level.rapids, 4) <= level.toleranceMm + 1e-9);
}

void TestPathLod::capBelowTheAnchors()
{
    PathGeometry g;
    g.feeds = syntheticPath(30000, 8);
    const PathLodIndex feeds = buildPathLodIndex(g.feeds, 1), rapids = buildPathLodIndex(g.rapids);
    const PathLevel level = buildPathLevel(g, rapids, feeds, 0.0, feeds.alwaysKept - 1);
    QVERIFY(level.capped);
    QVERIFY(level.capExceeded);
    QCOMPARE(level.vertexCount(), feeds.alwaysKept);
}

void TestPathLod::pixelFootprint()
{
    // Camera on +z at 1000 mm looking down at a box whose top is 900 mm away.
    Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
    view(2, 3) = -1000.0f;
    const Eigen::Vector3f lo(-50, -50, -100), hi(50, 50, 100);
    const double fov = 35.0, height = 800.0;
    const double px = pixelFootprintMm(view, lo, hi, fov, height, 1.0);
    QVERIFY(std::abs(px - 2.0 * 900.0 * std::tan(fov * M_PI / 360.0) / height) < 1e-9);
    // An error of that size at the top of the box projects to one pixel.
    const double f = height / (2.0 * std::tan(fov * M_PI / 360.0));
    QVERIFY(std::abs(px * f / 900.0 - 1.0) < 1e-9);
    // Inside the box: the near plane.
    view(2, 3) = 0.0f;
    QCOMPARE(pixelFootprintMm(view, lo, hi, fov, height, 2.5),
             2.0 * 2.5 * std::tan(fov * M_PI / 360.0) / height);
}

void TestPathLod::rebuildOnlyWhenTheViewChangesEnough()
{
    QVERIFY(!lodLevelStale(1.0, 1.0));
    QVERIFY(!lodLevelStale(1.0, 0.6));
    QVERIFY(!lodLevelStale(1.0, 1.9));
    QVERIFY(lodLevelStale(1.0, 0.49)); // zoomed in ×2: the level would pass a pixel
    QVERIFY(lodLevelStale(1.0, 2.1));  // zoomed out ×2: more vertices than needed
    QVERIFY(lodLevelStale(0.0, 0.3));
    // The request is half a pixel at the nearest depth; nearer camera, finer request.
    PathGeometry g;
    g.boundsMin = Eigen::Vector3f(-10, -10, 0);
    g.boundsMax = Eigen::Vector3f(10, 10, 20);
    LodView view;
    view.view(2, 3) = -500.0f;
    const double far = lodRequest(g, view);
    QCOMPARE(far, kLodPixelFraction
                      * pixelFootprintMm(view.view, g.boundsMin, g.boundsMax, view.fovYDeg,
                                         view.heightPx, view.nearPlane));
    view.view(2, 3) = -250.0f;
    QVERIFY(lodRequest(g, view) < 0.6 * far);
    view.heightPx *= 2.0; // a taller viewport: smaller pixels
    QVERIFY(lodRequest(g, view) < 0.3 * far);
}

void TestPathLod::plannedPath()
{
    // Arcs and lines through the real builder: a circle of 2000 segments is a few vertices
    // at 0.5 mm and the bound holds on both buffers.
    std::string text = "G21 G90 G64\nG0 X0 Y0 Z400\n";
    for (int i = 0; i <= 2000; ++i) {
        const double a = i * 2 * M_PI / 2000;
        text += "G1 X" + std::to_string(60 * std::cos(a)) + " Y" + std::to_string(60 * std::sin(a))
                + " F1200\n";
    }
    text += "G0 Z420\nG2 X10 Y0 I5 J0\nM30\n";
    const auto trajectory = planText(text);
    QVERIFY(trajectory);
    const PathGeometry g = buildPathGeometry(*trajectory, {});
    QVERIFY(g.feeds.vertexCount() > 2000);
    const PathLodIndex rapids = buildPathLodIndex(g.rapids), feeds = buildPathLodIndex(g.feeds);
    const PathLevel level = buildPathLevel(g, rapids, feeds, 0.5, kLodDefaultMaxVertices);
    QVERIFY(level.feeds.original.size() < 300);
    QVERIFY(simplificationError(g.feeds, level.feeds) <= 0.5 + 1e-9);
    QVERIFY(simplificationError(g.rapids, level.rapids) <= 0.5 + 1e-9);
    QCOMPARE(level.feeds.buffer.distance(level.feeds.original.size() - 1),
             g.feeds.distance(g.feeds.vertexCount() - 1));
}

QTEST_GUILESS_MAIN(TestPathLod)
#include "tst_path_lod.moc"
