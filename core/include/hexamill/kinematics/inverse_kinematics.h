#pragma once

#include "hexamill/machine/pose.h"

#include <Eigen/Core>
#include <array>

namespace hexamill {

struct MachineModel;

/// The joint centres as the kinematics use them: base joints in machine coordinates
/// (b_i = B_i + M) and platform joints relative to the tool tip in the platform frame
/// (t_i = T_i + C). Prepared once per machine and tool offset.
struct LegGeometry
{
    std::array<Eigen::Vector3d, 6> base;     ///< b_i [mm], machine frame
    std::array<Eigen::Vector3d, 6> platform; ///< t_i [mm], platform frame, from the tool tip
};

/// Geometry for the machine's own tool offset C.
LegGeometry legGeometry(const MachineModel &machine);
/// Geometry for another tool offset C (tool changes, G43).
LegGeometry legGeometry(const MachineModel &machine, const Eigen::Vector3d &toolOffset);

/// Optional outputs of the inverse kinematics.
struct LegFrame
{
    Eigen::Matrix3d rotation;           ///< R of the pose
    std::array<Eigen::Vector3d, 6> leg; ///< L_i = R t_i + P − b_i [mm]
    std::array<Eigen::Vector3d, 6> arm; ///< R t_i: tool tip -> platform joint [mm]
};

/// Modified inverse kinematics (paper, Eq. 15-16): l_i = ‖R·(T_i + C) + P − B_i − M‖ [mm].
LegVector inverseKinematics(const LegGeometry &geometry, const Pose &pose,
                            LegFrame *frame = nullptr);
/// Same, with the machine's geometry and tool offset.
LegVector inverseKinematics(const MachineModel &machine, const Pose &pose,
                            LegFrame *frame = nullptr);

} // namespace hexamill
