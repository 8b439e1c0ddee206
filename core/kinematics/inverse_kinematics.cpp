#include "hexamill/kinematics/inverse_kinematics.h"

#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"

#include <cmath>

namespace hexamill {

LegGeometry legGeometry(const MachineModel &machine, const Eigen::Vector3d &toolOffset)
{
    LegGeometry g;
    for (int i = 0; i < kLegCount; ++i) {
        g.base[i] = machine.baseJoints[i] + machine.machineOffset;
        g.platform[i] = machine.platformJoints[i] + toolOffset;
    }
    return g;
}

LegGeometry legGeometry(const MachineModel &machine)
{
    return legGeometry(machine, machine.toolOffset);
}

LegVector inverseKinematics(const LegGeometry &g, const Pose &pose, LegFrame *frame)
{
    const Eigen::Matrix3d r = rotationMatrix(pose.angles);
    const double px = pose.position.x(), py = pose.position.y(), pz = pose.position.z();
    LegVector lengths;
    // Written out per component: this is the hot path of validation and simulation.
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d &t = g.platform[i];
        const Eigen::Vector3d &b = g.base[i];
        const double ax = r(0, 0) * t.x() + r(0, 1) * t.y() + r(0, 2) * t.z();
        const double ay = r(1, 0) * t.x() + r(1, 1) * t.y() + r(1, 2) * t.z();
        const double az = r(2, 0) * t.x() + r(2, 1) * t.y() + r(2, 2) * t.z();
        const double lx = ax + px - b.x(), ly = ay + py - b.y(), lz = az + pz - b.z();
        lengths[i] = std::sqrt(lx * lx + ly * ly + lz * lz);
        if (frame) {
            frame->arm[i] = {ax, ay, az};
            frame->leg[i] = {lx, ly, lz};
        }
    }
    if (frame)
        frame->rotation = r;
    return lengths;
}

LegVector inverseKinematics(const MachineModel &machine, const Pose &pose, LegFrame *frame)
{
    return inverseKinematics(legGeometry(machine), pose, frame);
}

} // namespace hexamill
