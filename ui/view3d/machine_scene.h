#pragma once

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/machine/pose.h"

#include <Qt3DCore/QEntity>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <utility>

namespace Qt3DCore {
class QTransform;
}
namespace Qt3DRender {
class QMaterial;
}

namespace hexamill::ui {

/// Where one leg is drawn: from its base (universal) joint to its platform (spherical) joint.
struct LegPlacement
{
    Eigen::Vector3d baseJoint = Eigen::Vector3d::Zero();     ///< b_i = B_i + M [mm]
    Eigen::Vector3d platformJoint = Eigen::Vector3d::Zero(); ///< b_i + L_i = P + R(T_i + C) [mm]
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();    ///< L_i / l_i
    double lengthMm = 0.0;                                   ///< l_i, joint to joint [mm]
    double bodyLengthMm = 0.0; ///< cylinder body, fixed, from the base joint [mm]
    double rodLengthMm = 0.0;  ///< visible rod from the body's end to the platform joint [mm]
};

/// Rod shorter than this is drawn this long (a pose far outside the stroke) [mm].
inline constexpr double kMinRodLengthMm = 1.0;

/// The legs at `pose`, from the inverse kinematics (one geometry with the IK).
std::array<LegPlacement, 6> legPlacements(const LegGeometry &geometry, const Pose &pose,
                                          double bodyLengthMm);

/// Length of a leg's cylinder body for a machine: the stroke plus room for the motor and the
/// bearings, never more than the shortest leg less a little visible rod [mm].
double legBodyLength(const MachineModel &machine);

/// The machine as a Qt3D entity tree, built from a MachineModel: floor grid and axes, frame
/// (posts, top beams), table, base ring with its six universal joints, platform with its six
/// spherical joints, six legs (cylinder body from the base joint plus a rod to the platform
/// joint, whose visible length follows the leg length) and the spindle with the tool, whose tip
/// is at the pose's tool tip. setPose() only moves transforms; setMachine() rebuilds.
///
/// The entities exist without a Qt3D engine (tests build the scene offscreen).
class MachineScene : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    explicit MachineScene(const MachineModel &machine, Qt3DCore::QNode *parent = nullptr);
    ~MachineScene() override;

    /// Rebuilds every entity for another machine (the pose stays).
    void setMachine(const MachineModel &machine);
    const MachineModel &machine() const { return m_machine; }

    /// Moves the platform and the legs to `pose` (tool tip and orientation).
    void setPose(const Pose &pose);
    const Pose &pose() const { return m_pose; }
    /// Tool offset C (tool tip -> platform centre, platform frame) [mm]: moves the spindle and
    /// the tool and changes the legs' geometry. Default: the machine's.
    void setToolOffset(const Eigen::Vector3d &toolOffset);
    const Eigen::Vector3d &toolOffset() const { return m_toolOffset; }

    /// A box around everything drawn except the floor grid [mm].
    std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;

    struct Leg
    {
        Qt3DCore::QEntity *body = nullptr;
        Qt3DCore::QEntity *rod = nullptr;
        Qt3DCore::QTransform *bodyTransform = nullptr;
        Qt3DCore::QTransform *rodTransform = nullptr;
    };
    const std::array<Leg, 6> &legs() const { return m_legs; }
    const std::array<LegPlacement, 6> &legPlacements() const { return m_placements; }
    double bodyLength() const { return m_bodyLength; }
    /// Joint entities (each a child with its own transform).
    const std::array<Qt3DCore::QEntity *, 6> &baseJoints() const { return m_baseJoints; }
    const std::array<Qt3DCore::QEntity *, 6> &platformJoints() const { return m_platformJoints; }
    Qt3DCore::QEntity *grid() const { return m_grid; }
    Qt3DCore::QEntity *axes() const { return m_axes; }
    Qt3DCore::QEntity *frame() const { return m_frame; }
    Qt3DCore::QEntity *table() const { return m_table; }
    Qt3DCore::QEntity *base() const { return m_base; }
    /// The platform entity: its transform puts the platform frame at P + R·C with rotation R;
    /// joints, spindle and tool are its children.
    Qt3DCore::QEntity *platform() const { return m_platform; }
    Qt3DCore::QTransform *platformTransform() const { return m_platformTransform; }
    Qt3DCore::QEntity *spindle() const { return m_spindle; }
    /// The tool; its tip (mesh end) is at the platform-frame point −C.
    Qt3DCore::QEntity *tool() const { return m_tool; }
    /// Tool length drawn [mm] (from the tip up along the platform's z axis).
    double toolLength() const { return m_toolLength; }

private:
    enum class Role : std::uint8_t; ///< what a part is made of (defined in the .cpp)
    static constexpr int kRoleCount = 13;

    void build();
    /// Bed, posts, beams and brackets; sets the frame's size (m_frameHalfWidth, ...).
    void buildFrame(Qt3DCore::QEntity *parent);
    void buildTable(Qt3DCore::QEntity *parent);
    void buildGrid(Qt3DCore::QEntity *parent);
    void buildAxes(Qt3DCore::QEntity *parent);
    void buildBase(Qt3DCore::QEntity *parent);
    void buildPlatform(Qt3DCore::QEntity *parent);
    void buildLegs(Qt3DCore::QEntity *parent);
    void placeTool();
    void updateTransforms();
    Qt3DRender::QMaterial *material(Role role) const;

    MachineModel m_machine;
    LegGeometry m_geometry;
    Pose m_pose;
    Eigen::Vector3d m_toolOffset = Eigen::Vector3d::Zero();
    double m_bodyLength = 0.0;
    double m_toolLength = 0.0;
    double m_frameHalfWidth = 0.0, m_frameTop = 0.0, m_floorZ = 0.0;

    Qt3DCore::QEntity *m_model = nullptr; ///< everything built from the machine
    std::array<Qt3DRender::QMaterial *, kRoleCount> m_materials{}; ///< per Role
    std::array<Leg, 6> m_legs{};
    std::array<LegPlacement, 6> m_placements{};
    std::array<Qt3DCore::QEntity *, 6> m_baseJoints{};
    std::array<Qt3DCore::QEntity *, 6> m_platformJoints{};
    Qt3DCore::QEntity *m_grid = nullptr, *m_axes = nullptr, *m_frame = nullptr, *m_table = nullptr,
                      *m_base = nullptr, *m_platform = nullptr, *m_spindle = nullptr,
                      *m_tool = nullptr;
    Qt3DCore::QTransform *m_platformTransform = nullptr;
    Qt3DCore::QTransform *m_spindleTransform = nullptr, *m_nutTransform = nullptr,
                         *m_toolTransform = nullptr;
};

} // namespace hexamill::ui
