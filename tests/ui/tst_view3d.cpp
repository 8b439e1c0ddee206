// The 3D view without a display (QT_QPA_PLATFORM=offscreen): the machine scene graph against
// the inverse kinematics, the path geometry against the trajectory and the validation, the
// highlight ranges, picking, the workspace hull and camera maths, and the widget's
// placeholder. No Qt3DWindow is created here: Qt3D entities exist without an aspect engine.

#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "testutil.h"
#include "ui/view3d/gl_probe.h"
#include "ui/view3d/machine_scene.h"
#include "ui/view3d/machine_view3d.h"
#include "ui/view3d/orbit_camera.h"
#include "ui/view3d/path_entity.h"
#include "ui/view3d/path_geometry.h"
#include "ui/view3d/path_lod.h"
#include "ui/view3d/scene_nodes.h"
#include "ui/view3d/workspace_entity.h"
#include "ui/view3d/workspace_mesh.h"

#include <QApplication>
#include <QLabel>
#include <QPointer>
#include <QSignalSpy>
#include <QTest>
#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

Q_DECLARE_METATYPE(hexamill::Pose)

using namespace hexamill;
using namespace hexamill::ui;

namespace {

std::shared_ptr<const gcode::Program> parse(const std::string &text)
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = "test.nc";
    return std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
}

std::shared_ptr<const motion::Trajectory> plan(const std::string &text)
{
    motion::PlanOptions options;
    options.threads = 2;
    return motion::planTrajectory(parse(text), defaultMachine(), options).trajectory;
}

/// A rapid to the start, then `n` straight 1 mm feed moves along X at z = 400 (exact stop:
/// no blends), on source lines 3 … n + 2.
std::string straightLines(int n)
{
    std::string s = "G21 G90 G61\nG0 X-10 Y0 Z400\n";
    for (int i = 0; i < n; ++i)
        s += "G1 X" + std::to_string(i - 9) + " F600\n";
    s += "M30\n";
    return s;
}

Eigen::Vector3d transformPoint(const QMatrix4x4 &m, const Eigen::Vector3d &p)
{
    return toEigen(m.map(toQt(p)));
}

Eigen::Vector3d rotateY(const Qt3DCore::QTransform *t)
{
    return toEigen(t->rotation().rotatedVector(QVector3D(0, 1, 0)));
}

std::size_t piecesIn(const motion::Trajectory &t, PathBufferKind kind, const PathGeometry &g)
{
    std::size_t n = 0;
    for (std::size_t p = 0; p < t.pieces().size(); ++p)
        n += g.pieces[p].buffer == kind && t.pieces()[p].moves();
    return n;
}

} // namespace

class TestView3D : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();

    // Machine scene graph.
    void sceneHasEveryPart();
    void legsFollowTheInverseKinematics_data();
    void legsFollowTheInverseKinematics();
    void toolTipIsAtThePose();
    void toolOffsetMovesThePlatform();
    void machineChangeRebuilds();

    // Path geometry.
    void straightLinesGiveOneVertexEach();
    void rapidsAndFeedsInTheirBuffers();
    void arcsWithinChordTolerance();
    void blendsAreSampled();
    void colourClassesMatchValidation();
    void colourClassesFromMargins();
    void highlightedLineRange();
    void distanceAlongThePath();
    void pickingFindsTheLine();
    void pathEntityUsesTheBuffers();
    void pathEntityDrawsALevel();
    void pathEntityPassLimits();

    // Workspace and camera.
    void workspaceHull();
    void workspaceHullWithinATriangleBudget();
    void orbitCameraFit();

    // The widget offscreen.
    void placeholderOffscreen();
    void softwareRenderersAreRecognised();
    void settersAreSafeWithoutScene();

private:
    std::shared_ptr<const motion::Trajectory> m_example;
    std::vector<float> m_exampleMargins;
};

void TestView3D::initTestCase()
{
    const std::string text
        = test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/five-axis-tilt.nc");
    QVERIFY(!text.empty());
    validate::ValidateOptions options;
    options.threads = 2;
    const validate::Validation validation
        = validate::validateProgram(parse(text), defaultMachine(), options);
    QVERIFY(validation.trajectory);
    m_example = validation.trajectory;
    m_exampleMargins = validation.report.pieceStrokeMargin;
}

void TestView3D::sceneHasEveryPart()
{
    MachineScene scene(defaultMachine());
    int joints = 0;
    for (Qt3DCore::QEntity *e : scene.baseJoints())
        joints += e != nullptr;
    for (Qt3DCore::QEntity *e : scene.platformJoints())
        joints += e != nullptr;
    QCOMPARE(joints, 12);
    for (const MachineScene::Leg &leg : scene.legs()) {
        QVERIFY(leg.body && leg.rod && leg.bodyTransform && leg.rodTransform);
        QVERIFY(leg.body != leg.rod);
    }
    QVERIFY(scene.platform() && scene.platformTransform());
    QVERIFY(scene.base() && scene.spindle() && scene.tool());
    QVERIFY(scene.frame() && scene.table() && scene.grid() && scene.axes());
    // Platform joints, spindle and tool move with the platform.
    for (Qt3DCore::QEntity *e : scene.platformJoints())
        QCOMPARE(e->parentEntity(), scene.platform());
    QCOMPARE(scene.tool()->parentEntity(), scene.platform());
    QCOMPARE(scene.spindle()->parentEntity(), scene.platform());
    // Base joints hang below the base at z = 1093.
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d p
            = transformPoint(worldMatrix(scene.baseJoints()[i]), Eigen::Vector3d::Zero());
        const Eigen::Vector3d expected
            = defaultMachine().baseJoints[i] + defaultMachine().machineOffset;
        QVERIFY2((p - expected).norm() < 1e-3, qPrintable(QString::number((p - expected).norm())));
    }
}

void TestView3D::legsFollowTheInverseKinematics_data()
{
    QTest::addColumn<Pose>("pose");
    QTest::newRow("home") << defaultMachine().home;
    std::mt19937_64 rng(7);
    for (int k = 0; k < 8; ++k)
        QTest::newRow(qPrintable(QStringLiteral("random %1").arg(k)))
            << test::randomReachablePose(rng, defaultMachine(), 12.0);
    Pose tilted = defaultMachine().home;
    tilted.position = Eigen::Vector3d(40, -30, 420);
    tilted.angles = Eigen::Vector3d(degToRad(8), degToRad(-6), degToRad(15));
    QTest::newRow("tilted and twisted") << tilted;
}

void TestView3D::legsFollowTheInverseKinematics()
{
    QFETCH(Pose, pose);
    const MachineModel &m = defaultMachine();
    MachineScene scene(m);
    scene.setPose(pose);
    const LegVector lengths = inverseKinematics(m, pose);
    const Eigen::Matrix3d r = rotationMatrix(pose.angles);
    const QMatrix4x4 platform = worldMatrix(scene.platform());
    for (int i = 0; i < 6; ++i) {
        const LegPlacement &p = scene.legPlacements()[i];
        const MachineScene::Leg &leg = scene.legs()[i];
        QVERIFY(std::abs(p.lengthMm - lengths[i]) < 1e-9);
        // Rod: visible length = leg length − body length, along the leg vector, ending at
        // the platform joint.
        const double rod = lengths[i] - scene.bodyLength();
        QVERIFY2(std::abs(leg.rodTransform->scale3D().y() - rod) < 1e-3,
                 qPrintable(QStringLiteral("leg %1: rod %2, expected %3")
                                .arg(i + 1)
                                .arg(leg.rodTransform->scale3D().y())
                                .arg(rod)));
        const Eigen::Vector3d platformJoint
            = pose.position + r * (m.platformJoints[i] + m.toolOffset);
        const Eigen::Vector3d base = m.baseJoints[i] + m.machineOffset;
        const Eigen::Vector3d dir = (platformJoint - base).normalized();
        QVERIFY((rotateY(leg.rodTransform) - dir).norm() < 1e-5);
        QVERIFY((rotateY(leg.bodyTransform) - dir).norm() < 1e-5);
        // Mesh axis ends: the body starts at the base joint, the rod ends at the platform
        // joint, and they meet.
        const QMatrix4x4 rodM = leg.rodTransform->matrix(), bodyM = leg.bodyTransform->matrix();
        const double halfBody = 0.5 * scene.bodyLength();
        QVERIFY((transformPoint(rodM, Eigen::Vector3d(0, 0.5, 0)) - platformJoint).norm() < 1e-3);
        QVERIFY((transformPoint(bodyM, Eigen::Vector3d(0, -halfBody, 0)) - base).norm() < 1e-3);
        QVERIFY((transformPoint(rodM, Eigen::Vector3d(0, -0.5, 0))
                 - transformPoint(bodyM, Eigen::Vector3d(0, halfBody, 0)))
                    .norm()
                < 1e-3);
        // Platform joint entities: P + R·(T_i + C).
        const Eigen::Vector3d jointWorld
            = transformPoint(worldMatrix(scene.platformJoints()[i]), Eigen::Vector3d::Zero());
        QVERIFY2((jointWorld - platformJoint).norm() < 1e-3,
                 qPrintable(QString::number((jointWorld - platformJoint).norm())));
        QVERIFY((transformPoint(platform, m.platformJoints[i]) - platformJoint).norm() < 1e-3);
    }
}

void TestView3D::toolTipIsAtThePose()
{
    MachineScene scene(defaultMachine());
    Pose pose;
    pose.position = Eigen::Vector3d(25, 10, 380);
    pose.angles = Eigen::Vector3d(degToRad(6), degToRad(4), 0);
    scene.setPose(pose);
    // The tool mesh is a unit cylinder along Y: its lower end is the tool tip.
    const Eigen::Vector3d tip
        = transformPoint(worldMatrix(scene.tool()), Eigen::Vector3d(0, -0.5, 0));
    QVERIFY2((tip - pose.position).norm() < 1e-3,
             qPrintable(QString::number((tip - pose.position).norm())));
    // The tool points down along the platform's −z axis.
    const Eigen::Vector3d top
        = transformPoint(worldMatrix(scene.tool()), Eigen::Vector3d(0, 0.5, 0));
    const Eigen::Vector3d axis = (top - tip).normalized();
    QVERIFY((axis - rotationMatrix(pose.angles) * Eigen::Vector3d::UnitZ()).norm() < 1e-5);
    QVERIFY(std::abs((top - tip).norm() - scene.toolLength()) < 1e-3);
    // Below the platform and the base.
    const QMatrix4x4 platform = worldMatrix(scene.platform());
    QVERIFY(transformPoint(platform, Eigen::Vector3d::Zero()).z() > top.z());
    QVERIFY(transformPoint(platform, Eigen::Vector3d::Zero()).z()
            < defaultMachine().machineOffset.z());
    // The spindle (body and collet nut) sits on the tool axis between the tool and the
    // platform, end to end.
    const Eigen::Matrix3d r = rotationMatrix(pose.angles);
    const auto parts
        = scene.spindle()->findChildren<Qt3DCore::QEntity *>(QString(), Qt::FindDirectChildrenOnly);
    QCOMPARE(parts.size(), 2);
    double covered = 0.0;
    for (const Qt3DCore::QEntity *part : parts) {
        const QMatrix4x4 m = worldMatrix(part);
        const Eigen::Vector3d lo = transformPoint(m, Eigen::Vector3d(0, -0.5, 0));
        const Eigen::Vector3d hi = transformPoint(m, Eigen::Vector3d(0, 0.5, 0));
        const double a = (lo - pose.position).dot(r.col(2)), b = (hi - pose.position).dot(r.col(2));
        QVERIFY(a >= scene.toolLength() - 1e-3 && b > a);
        QVERIFY(((lo - pose.position) - a * r.col(2)).norm() < 1e-3);
        QVERIFY(b <= defaultMachine().toolOffset.z() + 1e-3);
        covered += b - a;
    }
    QVERIFY(covered > 0.3 * (defaultMachine().toolOffset.z() - scene.toolLength()));
}

void TestView3D::toolOffsetMovesThePlatform()
{
    MachineScene scene(defaultMachine());
    const Pose home = defaultMachine().home;
    const Eigen::Vector3d longer(0, 0, 190);
    scene.setToolOffset(longer);
    scene.setPose(home);
    const Eigen::Vector3d centre
        = transformPoint(worldMatrix(scene.platform()), Eigen::Vector3d::Zero());
    QVERIFY((centre - (home.position + longer)).norm() < 1e-3);
    const Eigen::Vector3d tip
        = transformPoint(worldMatrix(scene.tool()), Eigen::Vector3d(0, -0.5, 0));
    QVERIFY((tip - home.position).norm() < 1e-3);
    const LegVector l = inverseKinematics(legGeometry(defaultMachine(), longer), home);
    for (int i = 0; i < 6; ++i)
        QVERIFY(std::abs(scene.legPlacements()[i].lengthMm - l[i]) < 1e-9);
}

void TestView3D::machineChangeRebuilds()
{
    MachineScene scene(defaultMachine());
    Qt3DCore::QEntity *oldJoint = scene.baseJoints()[0];
    QPointer<Qt3DCore::QEntity> guard(oldJoint);
    MachineModel wide = defaultMachine();
    wide.base.radiusMm = 420.0;
    wide.update();
    scene.setMachine(wide);
    QVERIFY(guard.isNull()); // the old entities are gone
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d p
            = transformPoint(worldMatrix(scene.baseJoints()[i]), Eigen::Vector3d::Zero());
        QVERIFY((p - (wide.baseJoints[i] + wide.machineOffset)).norm() < 1e-3);
        QVERIFY(std::abs(p.head<2>().norm() - 420.0) < 1e-3);
    }
    const LegVector l = inverseKinematics(wide, scene.pose());
    for (int i = 0; i < 6; ++i)
        QVERIFY(std::abs(scene.legs()[i].rodTransform->scale3D().y() - (l[i] - scene.bodyLength()))
                < 1e-3);
}

void TestView3D::straightLinesGiveOneVertexEach()
{
    const int n = 40;
    const auto traj = plan(straightLines(n));
    QVERIFY(traj);
    const PathGeometry g = buildPathGeometry(*traj, {});
    QCOMPARE(g.pieces.size(), traj->pieces().size());
    // One strip: the start point, then one vertex per 1 mm line (one piece, one chord each).
    QCOMPARE(g.feeds.vertexCount(), std::size_t(n + 1));
    QCOMPARE(piecesIn(*traj, PathBufferKind::Feed, g), std::size_t(n));
    // The rapid (long moves are split into several pieces): one vertex per piece + its start.
    QCOMPARE(g.rapids.vertexCount(), piecesIn(*traj, PathBufferKind::Rapid, g) + 1);
    QVERIFY(g.rapids.vertexCount() >= 2);
    QVERIFY((g.feeds.position(0) - Eigen::Vector3f(-10, 0, 400)).norm() < 1e-4f);
    for (int i = 0; i < n; ++i) {
        QVERIFY((g.feeds.position(i + 1) - Eigen::Vector3f(float(i - 9), 0, 400)).norm() < 1e-4f);
        QCOMPARE(g.feeds.pathClass(i + 1), PathClass::Normal);
    }
    QVERIFY((g.boundsMax - Eigen::Vector3f(float(n - 10), 0, 500)).norm() < 1e-3f);
    QVERIFY(g.boundsMin.x() <= -10.0f + 1e-4f);
    QVERIFY(g.linesSorted);
    QCOMPARE(g.feedRuns.size(), std::size_t(1));
    QCOMPARE(g.rapidRuns.size(), std::size_t(1));
}

void TestView3D::rapidsAndFeedsInTheirBuffers()
{
    // The example: a rapid, feeds, a rapid retract. Plus a program alternating rapids and
    // feeds, so both strips have gaps.
    const auto hops = plan("G21 G90 G61\nG0 X0 Y0 Z400\nG1 X10 F600\nG0 Z410\nG0 X20\n"
                           "G1 Z400\nG1 X30\nG0 Z420\nG0 X-5 Y5\nG1 Z400\nM30\n");
    QVERIFY(hops);
    for (const auto &traj : {m_example, hops}) {
        const PathGeometry g = buildPathGeometry(*traj, {});
        const auto &commands = traj->program().commands;
        std::size_t counter[2] = {0, 0};
        Eigen::Vector3f previousEnd[2];
        std::size_t gaps = 0;
        for (std::size_t p = 0; p < g.pieces.size(); ++p) {
            const motion::Piece &piece = traj->pieces()[p];
            const PieceVertices &v = g.pieces[p];
            if (!piece.moves()) {
                QCOMPARE(v.buffer, PathBufferKind::None);
                QCOMPARE(v.count, 0u);
                continue;
            }
            const bool rapid = commands[piece.command].motion == gcode::MotionKind::Rapid;
            QCOMPARE(v.buffer, rapid ? PathBufferKind::Rapid : PathBufferKind::Feed);
            const int k = rapid ? 0 : 1;
            QVERIFY(v.count >= 1);
            // Contiguous: the piece's slots follow the previous one's.
            QCOMPARE(std::size_t(v.first - v.prefix), counter[k]);
            QVERIFY(v.prefix == (counter[k] == 0 ? 1 : 0) || (counter[k] > 0 && v.prefix == 3));
            const PathBuffer &b = g.buffer(v.buffer);
            if (v.prefix == 3) {
                ++gaps;
                // Gap: the previous end again, then this start, both hidden.
                QCOMPARE(b.pathClass(v.first - 3), PathClass::Gap);
                QCOMPARE(b.pathClass(v.first - 2), PathClass::Gap);
                QVERIFY((b.position(v.first - 3) - previousEnd[k]).norm() < 1e-4f);
                QVERIFY((b.position(v.first - 2) - b.position(v.first - 1)).norm() < 1e-6f);
            }
            counter[k] = v.first + v.count;
            // The vertices are the piece's curve: start and end.
            motion::TrajectoryCursor cursor;
            const Pose start = traj->poseAt(p, piece.u0, cursor);
            const Pose end = traj->poseAt(p, piece.u1, cursor);
            QVERIFY((b.position(v.first - 1).cast<double>() - start.position).norm() < 1e-3);
            QVERIFY((b.position(v.first + v.count - 1).cast<double>() - end.position).norm()
                    < 1e-3);
            previousEnd[k] = b.position(v.first + v.count - 1);
            for (std::uint32_t i = v.first; i < v.first + v.count; ++i)
                QCOMPARE(g.pieceOfVertex(v.buffer, i), p);
        }
        QCOMPARE(g.rapids.vertexCount(), counter[0]);
        QCOMPARE(g.feeds.vertexCount(), counter[1]);
        QVERIFY(counter[0] > 0 && counter[1] > 0);
        if (traj == hops)
            QCOMPARE(gaps, std::size_t(4)); // two more stretches in each buffer
    }
}

void TestView3D::arcsWithinChordTolerance()
{
    // A full circle of radius 30 and a helix, exact stop.
    const auto traj = plan("G21 G90 G61\nG0 X30 Y0 Z400\nG3 X30 Y0 I-30 J0 F600\n"
                           "G2 X0 Y-30 Z390 I-30 J0\nM30\n");
    QVERIFY(traj);
    PathGeometryOptions options;
    options.chordToleranceMm = 0.01;
    const PathGeometry g = buildPathGeometry(*traj, {}, options);
    // 2π·30 mm in pieces of at most 25 mm; chords within 0.01 mm of the circle.
    const double step = 2.0 * std::acos(1.0 - 0.01 / 30.0);
    const auto expectedMin = std::size_t(std::floor(2.0 * M_PI / step));
    std::size_t circleVertices = 0;
    for (std::size_t p = 0; p < g.pieces.size(); ++p) {
        const PieceVertices &v = g.pieces[p];
        if (v.buffer != PathBufferKind::Feed)
            continue;
        for (std::uint32_t k = v.first; k < v.first + v.count; ++k) {
            const Eigen::Vector3d a = g.feeds.position(k - 1).cast<double>();
            const Eigen::Vector3d b = g.feeds.position(k).cast<double>();
            // Ends on the cylinder of radius 30 about the Z axis through (0, 0).
            QVERIFY(std::abs(a.head<2>().norm() - 30.0) < 1e-3);
            QVERIFY(std::abs(b.head<2>().norm() - 30.0) < 1e-3);
            // The chord's midpoint is at most the tolerance inside the circle.
            const double sagitta = 30.0 - (0.5 * (a + b)).head<2>().norm();
            QVERIFY2(sagitta <= 0.01 + 1e-4, qPrintable(QString::number(sagitta)));
        }
        if (traj->program().commands[traj->pieces()[p].command].line == 3)
            circleVertices += v.count;
    }
    QVERIFY(circleVertices >= expectedMin);
    QVERIFY(circleVertices <= expectedMin + 8); // one extra chord per piece at most
}

void TestView3D::blendsAreSampled()
{
    // G64 corners become blends; their vertices join the trimmed segments.
    const auto traj = plan("G21 G90 G64 P0.5\nG0 X0 Y0 Z400\nG1 X20 F900\nG1 Y20\nG1 X0\n"
                           "G1 Y0\nM30\n");
    QVERIFY(traj);
    QVERIFY(!traj->blends().empty());
    const PathGeometry g = buildPathGeometry(*traj, {});
    std::size_t blendChords = 0;
    const PieceVertices *previous = nullptr;
    for (std::size_t p = 0; p < g.pieces.size(); ++p) {
        const PieceVertices &v = g.pieces[p];
        if (v.buffer != PathBufferKind::Feed)
            continue;
        if (traj->pieces()[p].kind == motion::PieceKind::Blend)
            blendChords += v.count;
        // Consecutive feed pieces join: one strip without gaps.
        QCOMPARE(int(v.prefix), previous ? 0 : 1);
        if (previous)
            QCOMPARE(v.first, previous->first + previous->count);
        previous = &v;
    }
    QVERIFY(blendChords >= traj->blends().size());
}

void TestView3D::colourClassesMatchValidation()
{
    // The paper's program: the rapid to Z200 leaves the stroke.
    const std::string text
        = test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square.nc");
    validate::ValidateOptions options;
    options.threads = 2;
    const auto [trajectory, report]
        = validate::validateProgram(parse(text), defaultMachine(), options);
    QVERIFY(trajectory);
    QCOMPARE(report.pieceStrokeMargin.size(), trajectory->pieces().size());
    const PathGeometry g = buildPathGeometry(*trajectory, report.pieceStrokeMargin);
    std::size_t violating = 0, redVertices = 0, totalRed = 0;
    for (std::size_t p = 0; p < g.pieces.size(); ++p) {
        const PieceVertices &v = g.pieces[p];
        if (v.count == 0)
            continue;
        const bool violation = !(report.pieceStrokeMargin[p] >= 0.0f);
        violating += violation;
        // Its chord end points, and its start point when it adds it itself.
        for (std::uint32_t k = v.first - (v.prefix > 0 ? 1 : 0); k < v.first + v.count; ++k) {
            const PathClass c = g.buffer(v.buffer).pathClass(k);
            QCOMPARE(c == PathClass::Violation, violation);
            QCOMPARE(c, classifyMargin(report.pieceStrokeMargin[p], 5.0));
            redVertices += violation;
        }
    }
    for (const PathBuffer *b : {&g.rapids, &g.feeds})
        for (std::size_t k = 0; k < b->vertexCount(); ++k)
            totalRed += b->pathClass(k) == PathClass::Violation;
    QVERIFY(violating > 0);
    QCOMPARE(totalRed, redVertices); // red exactly on the violating pieces
}

void TestView3D::colourClassesFromMargins()
{
    const int n = 12;
    const auto traj = plan(straightLines(n));
    std::vector<float> margins(traj->pieces().size(), 50.0f);
    std::vector<PathClass> expected(margins.size(), PathClass::Normal);
    int feed = 0;
    for (std::size_t p = 0; p < margins.size(); ++p) {
        if (!traj->pieces()[p].moves())
            continue;
        const int k = feed++;
        if (k % 3 == 1) {
            margins[p] = 2.0f;
            expected[p] = PathClass::SmallMargin;
        } else if (k % 3 == 2) {
            margins[p] = -0.5f;
            expected[p] = PathClass::Violation;
        }
    }
    PathGeometryOptions options;
    options.smallMarginMm = 5.0;
    const PathGeometry g = buildPathGeometry(*traj, margins, options);
    for (std::size_t p = 0; p < margins.size(); ++p) {
        const PieceVertices &v = g.pieces[p];
        for (std::uint32_t k = v.first; k < v.first + v.count; ++k)
            QCOMPARE(g.buffer(v.buffer).pathClass(k), expected[p]);
    }
    QCOMPARE(classifyMargin(std::nanf(""), 5.0), PathClass::Violation);
    QCOMPARE(classifyMargin(0.0f, 5.0), PathClass::SmallMargin);
    QCOMPARE(classifyMargin(5.0f, 5.0), PathClass::Normal);
}

void TestView3D::highlightedLineRange()
{
    const int n = 20;
    const auto traj = plan(straightLines(n));
    const PathGeometry g = buildPathGeometry(*traj, {});
    // Feed line k (source line k + 3) is the chord from vertex k to k + 1.
    for (int k = 0; k < n; ++k) {
        const PathGeometry::LineRanges r = g.lineRanges(std::uint32_t(k + 3));
        QCOMPARE(r.feeds, (VertexRange{std::uint32_t(k), 2}));
        QVERIFY(r.rapids.empty());
        QCOMPARE(g.pieceLine[g.pieceOfVertex(PathBufferKind::Feed, std::size_t(k + 1))],
                 std::uint32_t(k + 3));
    }
    // The rapid on line 2: all its pieces.
    const PathGeometry::LineRanges rapid = g.lineRanges(2);
    QCOMPARE(rapid.rapids.first, 0u);
    QCOMPARE(std::size_t(rapid.rapids.count), g.rapids.vertexCount());
    QVERIFY(rapid.feeds.empty());
    QVERIFY(g.lineRanges(0).feeds.empty());
    QVERIFY(g.lineRanges(1).feeds.empty() && g.lineRanges(1).rapids.empty());
    QVERIFY(g.lineRanges(9999).feeds.empty());

    // The example: every line's ranges cover exactly its pieces' vertices.
    const PathGeometry e = buildPathGeometry(*m_example, m_exampleMargins);
    for (std::uint32_t line = 1; line <= m_example->program().lineCount; ++line) {
        const PathGeometry::LineRanges r = e.lineRanges(line);
        // From the first piece's start point to the last piece's end point, per buffer.
        std::int64_t begin[2] = {-1, -1}, end[2] = {0, 0};
        for (std::size_t p = 0; p < e.pieces.size(); ++p) {
            const PieceVertices &v = e.pieces[p];
            if (e.pieceLine[p] != line || v.buffer == PathBufferKind::None)
                continue;
            const int k = v.buffer == PathBufferKind::Rapid ? 0 : 1;
            if (begin[k] < 0)
                begin[k] = std::int64_t(v.first) - 1;
            end[k] = v.first + v.count;
        }
        for (int k = 0; k < 2; ++k) {
            const VertexRange &range = k == 0 ? r.rapids : r.feeds;
            if (begin[k] < 0) {
                QVERIFY(range.empty());
                continue;
            }
            QCOMPARE(std::int64_t(range.first), begin[k]);
            QCOMPARE(std::int64_t(range.first + range.count), end[k]);
        }
    }
}

void TestView3D::distanceAlongThePath()
{
    const PathGeometry g = buildPathGeometry(*m_example, m_exampleMargins);
    QCOMPARE(g.distanceAt(*m_example, 0.0), 0.0);
    QVERIFY(std::abs(g.distanceAt(*m_example, m_example->duration() + 1.0) - g.totalDistanceMm)
            < 1e-2);
    QVERIFY(std::abs(g.totalDistanceMm - m_example->pathLengthMm())
            < 0.05 * m_example->pathLengthMm());
    // Monotonic in time, and the planned tool tip is at the vertex distance it maps to.
    double previous = -1.0;
    std::size_t hint = 0;
    motion::TrajectoryCursor cursor;
    motion::TrajectorySample sample;
    for (double t = 0.0; t <= m_example->duration(); t += m_example->duration() / 500.0) {
        const double d = g.distanceAt(*m_example, t, &hint);
        QVERIFY(d >= previous - 1e-6);
        previous = d;
        m_example->sample(t, sample, cursor);
        QCOMPARE(std::size_t(sample.piece), hint);
    }
    // Vertex distances never decrease along a buffer.
    for (const PathBuffer *b : {&g.rapids, &g.feeds})
        for (std::size_t k = 1; k < b->vertexCount(); ++k)
            QVERIFY(b->distance(k) >= b->distance(k - 1) - 1e-3f);
}

void TestView3D::pickingFindsTheLine()
{
    const int n = 30;
    const auto traj = plan(straightLines(n));
    const PathGeometry g = buildPathGeometry(*traj, {});
    const double width = 800, height = 600;
    for (const int k : {0, 7, 18, 29}) {
        // Look at the middle of feed line k from the front and above.
        const Eigen::Vector3f mid = 0.5f * (g.feeds.position(k) + g.feeds.position(k + 1));
        OrbitCamera camera;
        camera.setAspectRatio(float(width / height));
        camera.setTarget(QVector3D(mid.x(), mid.y(), mid.z()));
        camera.setDistance(300.0f);
        camera.setAngles(-90.0f, 30.0f);
        const Eigen::Matrix4f vp = toEigen(camera.viewProjectionMatrix());
        const PathPick hit = pickPath(g, vp, width, height, width / 2, height / 2);
        QVERIFY(hit.hit);
        QCOMPARE(hit.buffer, PathBufferKind::Feed);
        QCOMPARE(hit.line, std::uint32_t(k + 3));
        QVERIFY(hit.pixelDistance < 0.5);
        QVERIFY((hit.point - mid).norm() < 0.01f);
        // A few pixels off the line still hits it; far off misses.
        QVERIFY(pickPath(g, vp, width, height, width / 2, height / 2 + 4).hit);
        QVERIFY(!pickPath(g, vp, width, height, width * 0.05, height * 0.05).hit);
    }
}

void TestView3D::pathEntityUsesTheBuffers()
{
    Qt3DCore::QEntity root;
    auto *xray = new Qt3DRender::QLayer(&root);
    auto *overlay = new Qt3DRender::QLayer(&root);
    auto *entity = new PathEntity(xray, overlay, &root);
    auto geometry
        = std::make_shared<const PathGeometry>(buildPathGeometry(*m_example, m_exampleMargins));
    entity->setGeometry(geometry);
    for (const PathBufferKind kind : {PathBufferKind::Rapid, PathBufferKind::Feed}) {
        const PathBuffer &b = geometry->buffer(kind);
        QCOMPARE(entity->renderer(kind)->vertexCount(), int(b.vertexCount()));
        QCOMPARE(entity->renderer(kind)->primitiveType(), Qt3DRender::QGeometryRenderer::LineStrip);
        QCOMPARE(entity->buffer(kind)->data().size(), qsizetype(b.data.size() * sizeof(float)));
        // The highlight shares the geometry (the same buffers).
        QCOMPARE(entity->highlightRenderer(kind)->geometry(), entity->renderer(kind)->geometry());
    }
    const std::uint32_t line = m_example->program().commands[m_example->pieces()[5].command].line;
    entity->setHighlightedLine(line);
    const PathGeometry::LineRanges r = geometry->lineRanges(line);
    QCOMPARE(entity->highlightRanges().feeds, r.feeds);
    QCOMPARE(entity->highlightRenderer(PathBufferKind::Feed)->firstVertex(), int(r.feeds.first));
    QCOMPARE(entity->highlightRenderer(PathBufferKind::Feed)->vertexCount(), int(r.feeds.count));
    entity->setHighlightedLine(0);
    QCOMPARE(entity->highlightRenderer(PathBufferKind::Feed)->vertexCount(), 0);
    entity->setExecutedDistance(12.5);
    QCOMPARE(entity->executedDistance(), 12.5);
    QVERIFY(entity->envelope()->isEnabled());
    QVERIFY(entity->xrayEnabled());
    QCOMPARE(entity->feedThickeningPasses(), 2);
    entity->setEnvelopeVisible(false);
    QVERIFY(!entity->envelope()->isEnabled());
    entity->setGeometry(nullptr);
    QCOMPARE(entity->renderer(PathBufferKind::Feed)->vertexCount(), 0);
}

void TestView3D::pathEntityDrawsALevel()
{
    Qt3DCore::QEntity root;
    auto *entity
        = new PathEntity(new Qt3DRender::QLayer(&root), new Qt3DRender::QLayer(&root), &root);
    auto geometry
        = std::make_shared<const PathGeometry>(buildPathGeometry(*m_example, m_exampleMargins));
    const PathLodIndex rapids = buildPathLodIndex(geometry->rapids);
    const PathLodIndex feeds = buildPathLodIndex(geometry->feeds);
    // A coarse level: fewer vertices than the path.
    auto level = std::make_shared<const PathLevel>(
        buildPathLevel(*geometry, rapids, feeds, 5.0, kLodDefaultMaxVertices));
    const std::size_t full = geometry->rapids.vertexCount() + geometry->feeds.vertexCount();
    QVERIFY(level->vertexCount() < full);
    entity->setGeometry(geometry, level);
    QCOMPARE(entity->drawnVertexCount(), level->vertexCount());
    QCOMPARE(entity->level(), level.get());
    for (const PathBufferKind kind : {PathBufferKind::Rapid, PathBufferKind::Feed}) {
        const SimplifiedBuffer &s = kind == PathBufferKind::Rapid ? level->rapids : level->feeds;
        QCOMPARE(entity->renderer(kind)->vertexCount(), int(s.buffer.vertexCount()));
        QCOMPARE(entity->buffer(kind)->data(), floatBytes(s.buffer.data));
    }
    // The highlighted line: its own vertices of the full path, not the level's chords.
    const std::uint32_t line = m_example->program().commands[m_example->pieces()[5].command].line;
    entity->setHighlightedLine(line);
    const PathGeometry::LineRanges r = geometry->lineRanges(line);
    QVERIFY(!r.feeds.empty());
    QCOMPARE(entity->highlightRanges().feeds, r.feeds);
    Qt3DRender::QGeometryRenderer *highlight = entity->highlightRenderer(PathBufferKind::Feed);
    QVERIFY(highlight->geometry() != entity->renderer(PathBufferKind::Feed)->geometry());
    QCOMPARE(highlight->firstVertex(), 0);
    QCOMPARE(highlight->vertexCount(), int(r.feeds.count));
    const auto attributes = highlight->geometry()->attributes();
    QVERIFY(!attributes.isEmpty());
    QCOMPARE(attributes.front()->buffer()->data(),
             floatBytes(geometry->feeds.data.data() + r.feeds.first * kPathFloatsPerVertex,
                        r.feeds.count * kPathFloatsPerVertex));
    // Back to the whole path: the shared buffers again.
    entity->setLevel(nullptr);
    QCOMPARE(entity->drawnVertexCount(), full);
    QCOMPARE(highlight->geometry(), entity->renderer(PathBufferKind::Feed)->geometry());
    QCOMPARE(highlight->firstVertex(), int(r.feeds.first));
    QCOMPARE(entity->buffer(PathBufferKind::Feed)->data(), floatBytes(geometry->feeds.data));
}

void TestView3D::pathEntityPassLimits()
{
    // A software rasteriser draws each pass of every vertex on the GUI thread: with limits
    // below what is drawn, the feeds are drawn once and the x-ray pass is off.
    Qt3DCore::QEntity root;
    auto *entity
        = new PathEntity(new Qt3DRender::QLayer(&root), new Qt3DRender::QLayer(&root), &root);
    auto geometry
        = std::make_shared<const PathGeometry>(buildPathGeometry(*m_example, m_exampleMargins));
    entity->setGeometry(geometry);
    const std::size_t feeds = geometry->feeds.vertexCount();
    const std::size_t drawn = entity->drawnVertexCount();
    QVERIFY(feeds > 2);
    QCOMPARE(entity->feedThickeningPasses(), 2);
    QVERIFY(entity->xrayEnabled());
    entity->setPassLimits(feeds - 1, drawn - 1);
    QCOMPARE(entity->feedThickeningPasses(), 0);
    QVERIFY(!entity->xrayEnabled());
    // Only the passes change; the buffers stay.
    QCOMPARE(entity->renderer(PathBufferKind::Feed)->vertexCount(), int(feeds));
    const auto enabledPasses = [&] {
        int n = 0;
        for (Qt3DCore::QEntity *e : entity->findChildren<Qt3DCore::QEntity *>())
            n += e->isEnabled() && e->components().contains(entity->renderer(PathBufferKind::Feed));
        return n;
    };
    QCOMPARE(enabledPasses(), 1);
    entity->setPassLimits(feeds, drawn);
    QCOMPARE(entity->feedThickeningPasses(), 2);
    QVERIFY(entity->xrayEnabled());
    QCOMPARE(enabledPasses(), 4); // three feed passes and the x-ray pass
}

void TestView3D::workspaceHullWithinATriangleBudget()
{
    validate::WorkspaceOptions options;
    options.stepMm = 20.0;
    options.threads = 2;
    const validate::Workspace ws = validate::computeWorkspace(defaultMachine(), options);
    const WorkspaceMesh full = buildWorkspaceMesh(ws);
    QCOMPARE(full.stride, 1);
    // No limit, or one the full mesh fits: the full mesh.
    QCOMPARE(buildWorkspaceMesh(ws, 0.0, 0).triangleCount(), full.triangleCount());
    QCOMPARE(buildWorkspaceMesh(ws, 0.0, full.triangleCount()).triangleCount(),
             full.triangleCount());

    // The grid sampled every third point: the same origin, the step three times larger, the
    // far end covered by unreachable points.
    const validate::Workspace coarse = subsampledWorkspace(ws, 3);
    QCOMPARE(coarse.stepMm, 60.0);
    QVERIFY(coarse.origin == ws.origin);
    QCOMPARE(coarse.nx, (ws.nx + 1) / 3 + 1);
    QVERIFY(3 * (coarse.nx - 1) >= ws.nx - 1 && 3 * (coarse.nx - 2) < ws.nx - 1);
    std::uint64_t reachable = 0;
    for (int z = 0; z < coarse.nz; ++z)
        for (int y = 0; y < coarse.ny; ++y)
            for (int x = 0; x < coarse.nx; ++x) {
                const float m = coarse.margin[coarse.index(x, y, z)];
                if (3 * x >= ws.nx || 3 * y >= ws.ny || 3 * z >= ws.nz) {
                    QVERIFY(std::isnan(m));
                    continue;
                }
                const float f = ws.margin[ws.index(3 * x, 3 * y, 3 * z)];
                QVERIFY((std::isnan(m) && std::isnan(f)) || m == f);
                reachable += m >= 0.0f;
            }
    QCOMPARE(coarse.reachableCount, reachable);
    QVERIFY(reachable > 0);

    // A quarter of the triangles: meshed from a coarser grid, still a closed surface around
    // about the same volume.
    const std::size_t budget = full.triangleCount() / 4;
    const WorkspaceMesh mesh = buildWorkspaceMesh(ws, 0.0, budget);
    qInfo("hull: %zu triangles in full, %zu at stride %d (budget %zu)", full.triangleCount(),
          mesh.triangleCount(), mesh.stride, budget);
    QVERIFY(mesh.stride >= 2);
    QVERIFY(mesh.triangleCount() <= budget && mesh.triangleCount() > 20);
    QCOMPARE(mesh.contourSpacingMm, full.contourSpacingMm);
    QVERIFY(mesh.contourSegmentCount() > 10);
    const float pad = float(mesh.stride * ws.stepMm);
    double area = 0.0, volume = 0.0;
    Eigen::Vector3d flux = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) {
            const float *v = mesh.surface.data() + (3 * t + k) * kSurfaceFloatsPerVertex;
            p[k] = Eigen::Vector3d(v[0], v[1], v[2]);
            for (int a = 0; a < 3; ++a)
                QVERIFY(v[a] >= float(ws.min[a]) - pad && v[a] <= float(ws.max[a]) + pad);
        }
        const Eigen::Vector3d n = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]);
        area += n.norm();
        flux += n;
        volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    }
    QVERIFY2(flux.norm() < 1e-3 * area, qPrintable(QString::number(flux.norm() / area)));
    QVERIFY2(std::abs(volume - ws.volumeMm3) < 0.35 * ws.volumeMm3,
             qPrintable(QStringLiteral("%1 vs %2").arg(volume).arg(ws.volumeMm3)));
}

void TestView3D::workspaceHull()
{
    validate::WorkspaceOptions options;
    options.stepMm = 20.0;
    options.threads = 2;
    const validate::Workspace ws = validate::computeWorkspace(defaultMachine(), options);
    QVERIFY(ws.reachableCount > 0);
    const WorkspaceMesh mesh = buildWorkspaceMesh(ws);
    QVERIFY(mesh.triangleCount() > 100);
    QVERIFY(mesh.pointCount() > 0 && mesh.pointCount() <= ws.reachableCount);
    const Eigen::Vector3f lo = (ws.min.array() - ws.stepMm).cast<float>().matrix();
    const Eigen::Vector3f hi = (ws.max.array() + ws.stepMm).cast<float>().matrix();
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        Eigen::Vector3f p[3];
        for (int k = 0; k < 3; ++k) {
            const float *v = mesh.surface.data() + (3 * t + k) * kSurfaceFloatsPerVertex;
            p[k] = Eigen::Vector3f(v[0], v[1], v[2]);
            const Eigen::Vector3f n(v[3], v[4], v[5]);
            QVERIFY(std::abs(n.norm() - 1.0f) < 1e-3f);
            QVERIFY((p[k].array() >= lo.array()).all() && (p[k].array() <= hi.array()).all());
        }
        area += 0.5 * double((p[1] - p[0]).cross(p[2] - p[0]).norm());
    }
    // A closed surface: the outward normals' area-weighted sum vanishes.
    Eigen::Vector3d flux = Eigen::Vector3d::Zero();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) {
            const float *v = mesh.surface.data() + (3 * t + k) * kSurfaceFloatsPerVertex;
            p[k] = Eigen::Vector3d(v[0], v[1], v[2]);
        }
        flux += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]);
    }
    QVERIFY2(flux.norm() < 1e-3 * area, qPrintable(QString::number(flux.norm() / area)));
    // Enclosed volume (divergence theorem) close to the grid's reachable volume.
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) {
            const float *v = mesh.surface.data() + (3 * t + k) * kSurfaceFloatsPerVertex;
            p[k] = Eigen::Vector3d(v[0], v[1], v[2]);
        }
        volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    }
    QVERIFY2(std::abs(volume - ws.volumeMm3) < 0.25 * ws.volumeMm3,
             qPrintable(QStringLiteral("%1 vs %2").arg(volume).arg(ws.volumeMm3)));
    // Contours lie on their levels (multiples of the spacing, twice the grid step).
    QVERIFY(mesh.contourSegmentCount() > 10);
    QCOMPARE(mesh.contourSpacingMm, 40.0);
    for (std::size_t i = 0; i < 2 * mesh.contourSegmentCount(); ++i) {
        const double z = mesh.contours[3 * i + 2];
        QVERIFY(std::abs(z / 40.0 - std::round(z / 40.0)) < 1e-4);
    }

    Qt3DCore::QEntity root;
    auto *layer = new Qt3DRender::QLayer(&root);
    WorkspaceEntity entity(layer, &root);
    entity.setWorkspace(ws);
    QCOMPARE(entity.triangleCount(), mesh.triangleCount());
    QVERIFY(entity.hull()->isEnabled() && entity.contours()->isEnabled());
    QVERIFY(!entity.cloud()->isEnabled());
    QCOMPARE(entity.contourSegmentCount(), mesh.contourSegmentCount());
    entity.setStyle(WorkspaceEntity::Style::Points);
    QVERIFY(!entity.hull()->isEnabled() && entity.cloud()->isEnabled());
    entity.setShown(false);
    QVERIFY(!entity.hull()->isEnabled() && !entity.cloud()->isEnabled());
}

void TestView3D::orbitCameraFit()
{
    OrbitCamera camera;
    camera.setAspectRatio(1.6f);
    camera.setAngles(-90.0f, 0.0f);
    camera.setTarget(QVector3D(0, 0, 0));
    camera.setDistance(1000.0f);
    QVERIFY((camera.position() - QVector3D(0, -1000, 0)).length() < 1e-2f);
    const QVector3D lo(-500, -400, -300), hi(700, 400, 1200);
    for (const float az : {-55.0f, 0.0f, 90.0f}) {
        for (const float el : {-20.0f, 24.0f, 89.5f}) {
            camera.setAngles(az, el);
            camera.fit(lo, hi);
            const QMatrix4x4 vp = camera.viewProjectionMatrix();
            for (int k = 0; k < 8; ++k) {
                const QVector3D c(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                  k & 4 ? hi.z() : lo.z());
                const QVector4D clip = vp * QVector4D(c, 1.0f);
                QVERIFY(clip.w() > 0.0f);
                QVERIFY(std::abs(clip.x() / clip.w()) <= 1.0f);
                QVERIFY(std::abs(clip.y() / clip.w()) <= 1.0f);
                QVERIFY(clip.z() / clip.w() > -1.0f && clip.z() / clip.w() < 1.0f);
            }
        }
    }
    // Pan moves the target in the view plane; zoom scales the distance.
    camera.setAngles(-90.0f, 0.0f);
    const QVector3D before = camera.target();
    const float distance = camera.distance();
    camera.pan(100.0f, 0.0f, 800.0f);
    QVERIFY(camera.target().x() < before.x()); // dragging right moves the scene right
    QVERIFY(std::abs(camera.target().y() - before.y()) < 1e-3f);
    camera.zoom(1.0f);
    QVERIFY(camera.distance() < distance);
}

void TestView3D::placeholderOffscreen()
{
    QCOMPARE(QGuiApplication::platformName(), QStringLiteral("offscreen"));
    QVERIFY(!openGLAvailable());
    QVERIFY(!MachineView3D::openGLAvailable());
    MachineView3D view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(!view.hasScene());
    auto *label = view.findChild<QLabel *>(QStringLiteral("view3dPlaceholder"));
    QVERIFY(label);
    QVERIFY(label->isVisible());
    QVERIFY(label->text().contains(QStringLiteral("3D view unavailable")));
    QVERIFY(label->text().contains(QStringLiteral("offscreen")));
}

void TestView3D::softwareRenderersAreRecognised()
{
    // GL_RENDERER strings as Mesa, SwiftShader and drivers report them.
    QVERIFY(isSoftwareRenderer(QStringLiteral("llvmpipe (LLVM 15.0.6, 256 bits)")));
    QVERIFY(isSoftwareRenderer(QStringLiteral("softpipe")));
    QVERIFY(isSoftwareRenderer(QStringLiteral("Software Rasterizer (swrast)")));
    QVERIFY(isSoftwareRenderer(QStringLiteral("Google SwiftShader")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("Mesa Intel(R) UHD Graphics 620 (KBL GT2)")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("NVIDIA GeForce GTX 1650/PCIe/SSE2")));
    QVERIFY(!isSoftwareRenderer(QStringLiteral("AMD Radeon RX 6600 (radeonsi, navi23, LLVM 15)")));
    QVERIFY(!isSoftwareRenderer(QString()));
    // Offscreen there is no OpenGL, so no software rendering either (unless forced).
    if (qEnvironmentVariableIsEmpty("HEXAMILL_SOFTWARE_GL"))
        QVERIFY(!softwareOpenGL());
    QVERIFY(openGLRenderer().isEmpty());
}

void TestView3D::settersAreSafeWithoutScene()
{
    MachineView3D view;
    view.show();
    QSignalSpy picked(&view, &MachineView3D::linePicked);
    view.setMachine(defaultMachine());
    view.setTrajectory(m_example, m_exampleMargins);
    QVERIFY(view.isPathReady());
    view.setHighlightedLine(5);
    control::ControlSample sample;
    sample.poseActual = sample.poseDesired = defaultMachine().home;
    for (double t = 0.0; t < m_example->duration(); t += 0.5) {
        sample.plannedTime = t;
        view.setSample(sample);
    }
    view.resetToPose(defaultMachine().home);
    validate::WorkspaceOptions options;
    options.stepMm = 40.0;
    options.threads = 2;
    view.setWorkspace(validate::computeWorkspace(defaultMachine(), options));
    view.setWorkspaceVisible(false);
    view.setWorkspaceVisible(true);
    view.setWorkspaceStyle(MachineView3D::WorkspaceStyle::HullAndPoints);
    view.setEnvelopeVisible(false);
    for (const auto preset : {MachineView3D::ViewPreset::Iso, MachineView3D::ViewPreset::Top,
                              MachineView3D::ViewPreset::Front, MachineView3D::ViewPreset::Side})
        view.setViewPreset(preset);
    view.zoomToFit(MachineView3D::FitTarget::Program);
    view.zoomToFit(MachineView3D::FitTarget::Machine);
    QCOMPARE(view.lineAt(QPoint(10, 10)), 0u);
    view.setTrajectory(nullptr, {});
    view.setSample(sample);
    MachineModel other = defaultMachine();
    other.toolOffset = Eigen::Vector3d(0, 0, 180);
    view.setMachine(other);
    QCOMPARE(picked.count(), 0);
    QVERIFY(!view.hasScene());
}

QTEST_MAIN(TestView3D)
#include "tst_view3d.moc"
