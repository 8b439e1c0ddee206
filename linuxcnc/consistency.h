#pragma once

#include "hexamill/machine/machine_model.h"

#include <array>
#include <string>

namespace hexamill::linuxcnc {

/// Whether LinuxCNC's joints agree with HexaMill's inverse kinematics of LinuxCNC's pose
/// (issue 18 item 3): if they do not, LinuxCNC's configuration was not exported from this
/// machine file (other geometry, offsets or home) and a program validated here would move
/// the real machine elsewhere.
struct ConsistencyCheck
{
    bool ok = false;
    int worstJoint = 0;       ///< 0-based
    double worstDiffMm = 0.0; ///< |LinuxCNC joint − HexaMill IK| of the worst joint [mm]
    std::array<double, 6> expectedMm{}; ///< HexaMill's IK of the pose [mm]
    std::string message;                ///< empty when ok
};

inline constexpr double kConsistencyToleranceMm = 0.01;

/// Compares `jointsMm` (LinuxCNC's joint_pos) with inverseKinematics(machine, pose) of
/// `poseMmDeg` (abs_act_pos: X Y Z [mm] A B C [deg]). `machineName` (the machine file) and
/// `linuxcncName` (host:port) are named in the message.
ConsistencyCheck checkConsistency(const MachineModel &machine,
                                  const std::array<double, 6> &jointsMm,
                                  const std::array<double, 6> &poseMmDeg,
                                  const std::string &machineName, const std::string &linuxcncName,
                                  double toleranceMm = kConsistencyToleranceMm);

} // namespace hexamill::linuxcnc
