#include "ui/view3d/machine_scene.h"

#include "hexamill/kinematics/rotation.h"
#include "ui/view3d/path_geometry.h"
#include "ui/view3d/scene_nodes.h"
#include "ui/view3d/workspace_mesh.h"

#include <QQuaternion>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DRender/QGeometryRenderer>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexamill::ui {

namespace {

// Drawn sizes [mm]. The kinematic points (joint centres, tool tip) come from the machine;
// these only give the parts some body around them.
constexpr double kPostSection = 80.0;
constexpr double kBeamHeight = 80.0;
constexpr double kPlateGap = 25.0; // base joint centre -> underside of the base ring
constexpr double kPlateThickness = 40.0;
constexpr double kPlatformGap = 20.0; // platform joint centre -> top of the platform disc
constexpr double kPlatformThickness = 24.0;
constexpr double kTableThickness = 45.0;
constexpr double kPedestalBottom = -200.0;
constexpr double kBedThickness = 80.0;
constexpr double kBodyRadius = 21.0;
constexpr double kRodRadius = 12.0;
constexpr double kBaseJointRadius = 27.0;
constexpr double kPlatformJointRadius = 19.0;
constexpr double kSpindleRadius = 48.0;
constexpr double kToolRadius = 4.0;

QVector3D vec(double x, double y, double z)
{
    return QVector3D(float(x), float(y), float(z));
}

Qt3DExtras::QCuboidMesh *box(double sx, double sy, double sz, Qt3DCore::QNode *parent)
{
    auto *m = new Qt3DExtras::QCuboidMesh(parent);
    m->setXExtent(float(sx));
    m->setYExtent(float(sy));
    m->setZExtent(float(sz));
    return m;
}

Qt3DExtras::QCylinderMesh *cylinder(double radius, double length, Qt3DCore::QNode *parent,
                                    int slices = 32)
{
    auto *m = new Qt3DExtras::QCylinderMesh(parent);
    m->setRadius(float(radius));
    m->setLength(float(length));
    m->setSlices(slices);
    m->setRings(2);
    return m;
}

Qt3DExtras::QSphereMesh *sphere(double radius, Qt3DCore::QNode *parent)
{
    auto *m = new Qt3DExtras::QSphereMesh(parent);
    m->setRadius(float(radius));
    m->setSlices(24);
    m->setRings(16);
    return m;
}

Qt3DCore::QTransform *translation(const QVector3D &t, Qt3DCore::QNode *parent)
{
    auto *tr = new Qt3DCore::QTransform(parent);
    tr->setTranslation(t);
    return tr;
}

/// A hollow cylinder about Z (the base ring): outer and inner walls, top and bottom.
std::vector<float> tubeMesh(double rIn, double rOut, double zLo, double zHi, int slices)
{
    std::vector<float> v;
    auto vertex = [&v](double x, double y, double z, double nx, double ny, double nz) {
        v.insert(v.end(), {float(x), float(y), float(z), float(nx), float(ny), float(nz)});
    };
    for (int i = 0; i < slices; ++i) {
        const double a0 = 2.0 * std::numbers::pi * i / slices;
        const double a1 = 2.0 * std::numbers::pi * (i + 1) / slices;
        const double c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
        // Outer wall (normal out), inner wall (normal in), top (+Z), bottom (−Z).
        vertex(rOut * c0, rOut * s0, zLo, c0, s0, 0);
        vertex(rOut * c1, rOut * s1, zLo, c1, s1, 0);
        vertex(rOut * c1, rOut * s1, zHi, c1, s1, 0);
        vertex(rOut * c0, rOut * s0, zLo, c0, s0, 0);
        vertex(rOut * c1, rOut * s1, zHi, c1, s1, 0);
        vertex(rOut * c0, rOut * s0, zHi, c0, s0, 0);

        vertex(rIn * c0, rIn * s0, zLo, -c0, -s0, 0);
        vertex(rIn * c1, rIn * s1, zHi, -c1, -s1, 0);
        vertex(rIn * c1, rIn * s1, zLo, -c1, -s1, 0);
        vertex(rIn * c0, rIn * s0, zLo, -c0, -s0, 0);
        vertex(rIn * c0, rIn * s0, zHi, -c0, -s0, 0);
        vertex(rIn * c1, rIn * s1, zHi, -c1, -s1, 0);

        vertex(rIn * c0, rIn * s0, zHi, 0, 0, 1);
        vertex(rOut * c0, rOut * s0, zHi, 0, 0, 1);
        vertex(rOut * c1, rOut * s1, zHi, 0, 0, 1);
        vertex(rIn * c0, rIn * s0, zHi, 0, 0, 1);
        vertex(rOut * c1, rOut * s1, zHi, 0, 0, 1);
        vertex(rIn * c1, rIn * s1, zHi, 0, 0, 1);

        vertex(rIn * c0, rIn * s0, zLo, 0, 0, -1);
        vertex(rOut * c1, rOut * s1, zLo, 0, 0, -1);
        vertex(rOut * c0, rOut * s0, zLo, 0, 0, -1);
        vertex(rIn * c0, rIn * s0, zLo, 0, 0, -1);
        vertex(rIn * c1, rIn * s1, zLo, 0, 0, -1);
        vertex(rOut * c1, rOut * s1, zLo, 0, 0, -1);
    }
    return v;
}

Qt3DRender::QGeometryRenderer *surfaceRenderer(const std::vector<float> &data,
                                               Qt3DCore::QNode *parent)
{
    auto *renderer = new Qt3DRender::QGeometryRenderer(parent);
    auto *buffer = new Qt3DCore::QBuffer(renderer);
    buffer->setData(floatBytes(data));
    const std::size_t count = data.size() / kSurfaceFloatsPerVertex;
    renderer->setGeometry(makeSurfaceGeometry(buffer, count, renderer));
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setVertexCount(int(count));
    return renderer;
}

} // namespace

std::array<LegPlacement, 6> legPlacements(const LegGeometry &geometry, const Pose &pose,
                                          double bodyLengthMm)
{
    LegFrame frame;
    const LegVector lengths = inverseKinematics(geometry, pose, &frame);
    std::array<LegPlacement, 6> out;
    for (int i = 0; i < kLegCount; ++i) {
        LegPlacement &p = out[i];
        p.baseJoint = geometry.base[i];
        p.platformJoint = geometry.base[i] + frame.leg[i];
        p.lengthMm = lengths[i];
        p.direction = p.lengthMm > 0.0 ? Eigen::Vector3d(frame.leg[i] / p.lengthMm)
                                       : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
        p.bodyLengthMm = bodyLengthMm;
        p.rodLengthMm = std::max(kMinRodLengthMm, p.lengthMm - bodyLengthMm);
    }
    return out;
}

double legBodyLength(const MachineModel &machine)
{
    double strokeMin = machine.actuators[0].strokeMinMm, stroke = 0.0;
    for (const ActuatorLimits &a : machine.actuators) {
        strokeMin = std::min(strokeMin, a.strokeMinMm);
        stroke = std::max(stroke, a.strokeMaxMm - a.strokeMinMm);
    }
    const double upper = std::max(10.0, strokeMin - 60.0);
    return std::clamp(stroke + 60.0, std::min(upper, 0.35 * strokeMin), upper);
}

/// What a part is made of: one material each.
enum class MachineScene::Role : std::uint8_t {
    Frame,    ///< posts, beams, brackets, joint housings: painted steel
    Bed,      ///< the bed and the table's pedestal
    Table,    ///< the table top
    Slot,     ///< the table's T-slots
    Plate,    ///< the base ring: aluminium
    Joint,    ///< universal and spherical joint balls
    Body,     ///< leg cylinder bodies
    Rod,      ///< leg rods: chrome
    Platform, ///< the platform disc and its joint posts
    Spindle,  ///< the spindle body
    Nut,      ///< the collet nut
    Tool,     ///< the tool: TiN coated
    Motor,    ///< the leg motors
};

MachineScene::MachineScene(const MachineModel &machine, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent)
{
    static_assert(int(Role::Motor) + 1 == kRoleCount);
    const QColor colors[kRoleCount] = {
        QColor(96, 108, 128),  // frame: painted steel
        QColor(70, 76, 88),    // bed
        QColor(158, 164, 172), // table
        QColor(92, 97, 106),   // T-slots
        QColor(178, 184, 192), // base ring: aluminium
        QColor(236, 142, 36),  // joints
        QColor(84, 90, 102),   // leg bodies
        QColor(214, 218, 224), // rods: chrome
        QColor(190, 196, 204), // platform
        QColor(226, 229, 233), // spindle
        QColor(150, 154, 160), // collet nut
        QColor(222, 178, 62),  // tool: TiN coated
        QColor(46, 78, 128),   // motors
    };
    const float shininess[kRoleCount] = {20, 10, 40, 10, 60, 50, 30, 120, 60, 40, 80, 90, 40};
    for (int r = 0; r < kRoleCount; ++r) {
        const bool shiny = Role(r) == Role::Rod || Role(r) == Role::Tool;
        m_materials[r] = makeSolidMaterial(colors[r], shininess[r], this, shiny ? 0.8f : 0.3f);
    }
    m_machine = machine;
    m_pose = machine.home;
    m_toolOffset = machine.toolOffset;
    build();
}

MachineScene::~MachineScene() = default;

Qt3DRender::QMaterial *MachineScene::material(Role role) const
{
    return m_materials[std::size_t(role)];
}

void MachineScene::setMachine(const MachineModel &machine)
{
    m_machine = machine;
    m_toolOffset = machine.toolOffset;
    build();
}

void MachineScene::setPose(const Pose &pose)
{
    m_pose = pose;
    updateTransforms();
}

void MachineScene::setToolOffset(const Eigen::Vector3d &toolOffset)
{
    if (toolOffset == m_toolOffset)
        return;
    m_toolOffset = toolOffset;
    m_geometry = legGeometry(m_machine, m_toolOffset);
    placeTool();
    updateTransforms();
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> MachineScene::bounds() const
{
    const Eigen::Vector3d &m = m_machine.machineOffset;
    const double w = m_frameHalfWidth + kPostSection / 2;
    return {Eigen::Vector3d(m.x() - w, m.y() - w, m_floorZ),
            Eigen::Vector3d(m.x() + w, m.y() + w, m_frameTop)};
}

void MachineScene::build()
{
    delete m_model;
    m_machine.update();
    m_geometry = legGeometry(m_machine, m_toolOffset);
    m_bodyLength = legBodyLength(m_machine);
    m_model = new Qt3DCore::QEntity(this);
    buildFrame(m_model);
    buildTable(m_model);
    buildGrid(m_model);
    buildAxes(m_model);
    buildBase(m_model);
    buildPlatform(m_model);
    buildLegs(m_model);
    placeTool();
    updateTransforms();
}

void MachineScene::buildFrame(Qt3DCore::QEntity *parent)
{
    const Eigen::Vector3d &m = m_machine.machineOffset;
    double rb = 0.0, baseZ = -1e300;
    for (const Eigen::Vector3d &b : m_machine.baseJoints) {
        rb = std::max(rb, b.head<2>().norm());
        baseZ = std::max(baseZ, b.z());
    }
    baseZ += m.z();
    const double w = m_frameHalfWidth = std::max(rb + 160.0, 300.0);
    const double beamLo = baseZ + kPlateGap + kPlateThickness;
    const double top = m_frameTop = beamLo + kBeamHeight;
    const double bedTop = kPedestalBottom;
    m_floorZ = bedTop - kBedThickness;
    const double cx = m.x(), cy = m.y();

    // Frame: bed, four posts, four top beams, brackets to the base ring.
    m_frame = new Qt3DCore::QEntity(parent);
    const double span = 2.0 * w + kPostSection;
    makeEntity(m_frame, {box(span + 60.0, span + 60.0, kBedThickness, m_frame),
                         translation(vec(cx, cy, bedTop - kBedThickness / 2), m_frame),
                         material(Role::Bed)});
    auto *post = box(kPostSection, kPostSection, top - bedTop, m_frame);
    for (int i = 0; i < 4; ++i) {
        const double x = cx + (i & 1 ? w : -w), y = cy + (i & 2 ? w : -w);
        makeEntity(m_frame, {post, translation(vec(x, y, 0.5 * (top + bedTop)), m_frame),
                             material(Role::Frame)});
    }
    auto *beamX = box(span, kPostSection, kBeamHeight, m_frame);
    auto *beamY = box(kPostSection, span, kBeamHeight, m_frame);
    for (const double s : {-1.0, 1.0}) {
        makeEntity(m_frame,
                   {beamX, translation(vec(cx, cy + s * w, beamLo + kBeamHeight / 2), m_frame),
                    material(Role::Frame)});
        makeEntity(m_frame,
                   {beamY, translation(vec(cx + s * w, cy, beamLo + kBeamHeight / 2), m_frame),
                    material(Role::Frame)});
    }
    const double ringOut = rb + 60.0;
    const double bracketLen = w - ringOut + 30.0;
    const double bracketMid = ringOut - 30.0 + bracketLen / 2;
    const double plateMid = baseZ + kPlateGap + kPlateThickness / 2;
    auto *bracketX = box(bracketLen, 90.0, kPlateThickness, m_frame);
    auto *bracketY = box(90.0, bracketLen, kPlateThickness, m_frame);
    for (const double s : {-1.0, 1.0}) {
        makeEntity(m_frame, {bracketX, translation(vec(cx + s * bracketMid, cy, plateMid), m_frame),
                             material(Role::Frame)});
        makeEntity(m_frame, {bracketY, translation(vec(cx, cy + s * bracketMid, plateMid), m_frame),
                             material(Role::Frame)});
    }
}

void MachineScene::buildTable(Qt3DCore::QEntity *parent)
{
    // Table (top at z = 0) with T-slots, on a pedestal.
    const double w = m_frameHalfWidth;
    m_table = new Qt3DCore::QEntity(parent);
    const double half = std::clamp(0.62 * w, 150.0, 450.0);
    makeEntity(m_table,
               {box(2 * half, 2 * half, kTableThickness, m_table),
                translation(vec(0, 0, -kTableThickness / 2), m_table), material(Role::Table)});
    const double pedestalHeight = -kTableThickness - kPedestalBottom;
    makeEntity(m_table, {box(1.3 * half, 1.3 * half, pedestalHeight, m_table),
                         translation(vec(0, 0, kPedestalBottom + pedestalHeight / 2), m_table),
                         material(Role::Bed)});
    auto *slot = box(2 * half, 14.0, 1.2, m_table);
    for (int i = -2; i <= 2; ++i)
        makeEntity(m_table, {slot, translation(vec(0, i * half * 0.38, 0.3), m_table),
                             material(Role::Slot)});
}

void MachineScene::buildGrid(Qt3DCore::QEntity *parent)
{
    // Floor grid, 100 mm pitch, around the machine.
    const double w = m_frameHalfWidth;
    const double cx = m_machine.machineOffset.x(), cy = m_machine.machineOffset.y();
    const double extent = std::ceil((w + 700.0) / 100.0) * 100.0;
    std::vector<float> lines;
    const float z = float(m_floorZ + 0.5);
    for (double g = -extent; g <= extent + 1e-9; g += 100.0) {
        lines.insert(lines.end(), {float(cx + g), float(cy - extent), z, 0, 0});
        lines.insert(lines.end(), {float(cx + g), float(cy + extent), z, 0, 0});
        lines.insert(lines.end(), {float(cx - extent), float(cy + g), z, 0, 0});
        lines.insert(lines.end(), {float(cx + extent), float(cy + g), z, 0, 0});
    }
    auto *renderer = new Qt3DRender::QGeometryRenderer(parent);
    auto *buffer = new Qt3DCore::QBuffer(renderer);
    buffer->setData(floatBytes(lines));
    const std::size_t count = lines.size() / kPathFloatsPerVertex;
    renderer->setGeometry(makePathGeometry(buffer, count, renderer));
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    renderer->setVertexCount(int(count));
    auto *gridMaterial = new LineMaterial(false, parent);
    gridMaterial->setFlatColor(QColor(74, 82, 96));
    m_grid = makeEntity(parent, {renderer, gridMaterial});
}

void MachineScene::buildAxes(Qt3DCore::QEntity *parent)
{
    // Axes at the machine origin (table top centre): X red, Y green, Z blue.
    m_axes = new Qt3DCore::QEntity(parent);
    const double axisLength = 110.0;
    auto *shaft = cylinder(3.0, axisLength, m_axes, 12);
    auto *tip = new Qt3DExtras::QConeMesh(m_axes);
    tip->setBottomRadius(8.0f);
    tip->setTopRadius(0.0f);
    tip->setLength(24.0f);
    tip->setSlices(16);
    const QColor axisColors[3] = {QColor(230, 70, 60), QColor(80, 200, 90), QColor(70, 130, 240)};
    for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d dir = Eigen::Vector3d::Unit(a);
        auto *mat = makeSolidMaterial(axisColors[a], 30.0f, m_axes, 0.2f, 0.5f);
        auto *t1 = new Qt3DCore::QTransform(m_axes);
        placeAlong(t1, dir * (axisLength / 2 + 1.0), dir);
        makeEntity(m_axes, {shaft, t1, mat});
        auto *t2 = new Qt3DCore::QTransform(m_axes);
        placeAlong(t2, dir * (axisLength + 12.0), dir);
        makeEntity(m_axes, {tip, t2, mat});
    }
}

void MachineScene::buildBase(Qt3DCore::QEntity *parent)
{
    const Eigen::Vector3d &m = m_machine.machineOffset;
    double rb = 0.0, rbMin = 1e300, baseZ = -1e300;
    for (const Eigen::Vector3d &b : m_machine.baseJoints) {
        rb = std::max(rb, b.head<2>().norm());
        rbMin = std::min(rbMin, b.head<2>().norm());
        baseZ = std::max(baseZ, b.z());
    }
    m_base = new Qt3DCore::QEntity(parent);
    m_base->addComponent(translation(vec(m.x(), m.y(), m.z()), m_base));
    // The ring in the base frame (origin M, parallel to the machine frame).
    const double rIn = std::max(20.0, rbMin - 70.0), rOut = rb + 60.0;
    makeEntity(m_base, {surfaceRenderer(tubeMesh(rIn, rOut, baseZ + kPlateGap,
                                                 baseZ + kPlateGap + kPlateThickness, 96),
                                        m_base),
                        material(Role::Plate)});
    auto *ball = sphere(kBaseJointRadius, m_base);
    auto *housing = cylinder(0.7 * kBaseJointRadius, kPlateGap + 2.0, m_base, 20);
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d &b = m_machine.baseJoints[i];
        auto *joint = new Qt3DCore::QEntity(m_base);
        joint->setObjectName(QStringLiteral("baseJoint%1").arg(i + 1));
        joint->addComponent(translation(vec(b.x(), b.y(), b.z()), joint));
        makeEntity(joint, {ball, material(Role::Joint)});
        auto *t = new Qt3DCore::QTransform(joint);
        placeAlong(t, Eigen::Vector3d(0, 0, kPlateGap / 2 + 1.0), Eigen::Vector3d::UnitZ());
        makeEntity(joint, {housing, t, material(Role::Frame)});
        m_baseJoints[i] = joint;
    }
}

void MachineScene::buildPlatform(Qt3DCore::QEntity *parent)
{
    double rp = 0.0, jointZ = 1e300;
    for (const Eigen::Vector3d &t : m_machine.platformJoints) {
        rp = std::max(rp, t.head<2>().norm());
        jointZ = std::min(jointZ, t.z());
    }
    m_platform = new Qt3DCore::QEntity(parent);
    m_platformTransform = new Qt3DCore::QTransform(m_platform);
    m_platform->addComponent(m_platformTransform);

    // Disc below the joint plane.
    const double discTop = jointZ - kPlatformGap;
    auto *disc = cylinder(rp + 38.0, kPlatformThickness, m_platform, 64);
    auto *discT = new Qt3DCore::QTransform(m_platform);
    placeAlong(discT, Eigen::Vector3d(0, 0, discTop - kPlatformThickness / 2),
               Eigen::Vector3d::UnitZ());
    makeEntity(m_platform, {disc, discT, material(Role::Platform)});

    auto *ball = sphere(kPlatformJointRadius, m_platform);
    auto *post = cylinder(0.7 * kPlatformJointRadius, kPlatformGap + 2.0, m_platform, 20);
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d &t = m_machine.platformJoints[i];
        auto *joint = new Qt3DCore::QEntity(m_platform);
        joint->setObjectName(QStringLiteral("platformJoint%1").arg(i + 1));
        joint->addComponent(translation(vec(t.x(), t.y(), t.z()), joint));
        makeEntity(joint, {ball, material(Role::Joint)});
        auto *pt = new Qt3DCore::QTransform(joint);
        placeAlong(pt, Eigen::Vector3d(0, 0, discTop - t.z() + kPlatformGap / 2 - 1.0),
                   Eigen::Vector3d::UnitZ());
        makeEntity(joint, {post, pt, material(Role::Platform)});
        m_platformJoints[i] = joint;
    }

    // Spindle (body and collet nut) and tool: meshes of unit length, placed by placeTool().
    m_spindle = new Qt3DCore::QEntity(m_platform);
    m_spindleTransform = new Qt3DCore::QTransform(m_spindle);
    makeEntity(m_spindle, {cylinder(kSpindleRadius, 1.0, m_spindle, 48), m_spindleTransform,
                           material(Role::Spindle)});
    auto *nut = new Qt3DExtras::QConeMesh(m_spindle);
    nut->setTopRadius(float(0.55 * kSpindleRadius));
    nut->setBottomRadius(float(3.5 * kToolRadius));
    nut->setLength(1.0f);
    nut->setSlices(32);
    nut->setHasTopEndcap(true);
    nut->setHasBottomEndcap(true);
    m_nutTransform = new Qt3DCore::QTransform(m_spindle);
    makeEntity(m_spindle, {nut, m_nutTransform, material(Role::Nut)});
    m_tool = new Qt3DCore::QEntity(m_platform);
    m_toolTransform = new Qt3DCore::QTransform(m_tool);
    m_tool->addComponent(cylinder(kToolRadius, 1.0, m_tool, 16));
    m_tool->addComponent(m_toolTransform);
    m_tool->addComponent(material(Role::Tool));
}

void MachineScene::placeTool()
{
    if (!m_platform)
        return;
    double jointZ = 1e300;
    for (const Eigen::Vector3d &t : m_machine.platformJoints)
        jointZ = std::min(jointZ, t.z());
    const double discBottom = jointZ - kPlatformGap - kPlatformThickness;
    // Platform frame: the tool tip is at −C, the tool axis is the platform's z axis.
    const Eigen::Vector3d tip = -m_toolOffset;
    const double room = std::max(6.0, discBottom - tip.z());
    m_toolLength = std::clamp(0.32 * room, 2.0, 70.0);
    const double nut = std::clamp(0.12 * room, 1.0, 20.0);
    const double spindle = std::max(1.0, room - m_toolLength - nut);
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    placeAlong(m_toolTransform, tip + z * (m_toolLength / 2), z, m_toolLength);
    placeAlong(m_nutTransform, tip + z * (m_toolLength + nut / 2), z, nut);
    placeAlong(m_spindleTransform, tip + z * (m_toolLength + nut + spindle / 2), z, spindle);
}

void MachineScene::buildLegs(Qt3DCore::QEntity *parent)
{
    auto *body = cylinder(kBodyRadius, m_bodyLength, parent, 32);
    auto *rod = cylinder(kRodRadius, 1.0, parent, 24);
    // The motor: a thicker can at the body's upper end, just clear of the joint.
    const double motorLength = std::min(90.0, 0.3 * m_bodyLength);
    auto *motor = cylinder(kBodyRadius + 5.0, motorLength, parent, 32);
    const double motorCentre = -0.5 * m_bodyLength + kBaseJointRadius + 0.5 * motorLength;
    for (int i = 0; i < kLegCount; ++i) {
        Leg &leg = m_legs[i];
        leg.bodyTransform = new Qt3DCore::QTransform(parent);
        leg.rodTransform = new Qt3DCore::QTransform(parent);
        leg.body = makeEntity(parent, {body, leg.bodyTransform, material(Role::Body)});
        makeEntity(leg.body,
                   {motor, translation(vec(0, motorCentre, 0), leg.body), material(Role::Motor)});
        leg.rod = makeEntity(parent, {rod, leg.rodTransform, material(Role::Rod)});
        leg.body->setObjectName(QStringLiteral("legBody%1").arg(i + 1));
        leg.rod->setObjectName(QStringLiteral("legRod%1").arg(i + 1));
    }
}

void MachineScene::updateTransforms()
{
    if (!m_platformTransform)
        return;
    const Eigen::Matrix3d r = rotationMatrix(m_pose.angles);
    const Eigen::Vector3d centre = m_pose.position + r * m_toolOffset;
    const Eigen::Quaterniond q(r);
    m_platformTransform->setTranslation(toQt(centre));
    m_platformTransform->setRotation(
        QQuaternion(float(q.w()), float(q.x()), float(q.y()), float(q.z())));

    m_placements = hexamill::ui::legPlacements(m_geometry, m_pose, m_bodyLength);
    for (int i = 0; i < kLegCount; ++i) {
        const LegPlacement &p = m_placements[i];
        placeAlong(m_legs[i].bodyTransform, p.baseJoint + p.direction * (p.bodyLengthMm / 2),
                   p.direction);
        placeAlong(m_legs[i].rodTransform, p.platformJoint - p.direction * (p.rodLengthMm / 2),
                   p.direction, p.rodLengthMm);
    }
}

} // namespace hexamill::ui
