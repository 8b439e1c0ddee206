#include "linuxcnc/consistency.h"

#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"

#include <cmath>
#include <cstdio>

namespace hexamill::linuxcnc {

ConsistencyCheck checkConsistency(const MachineModel &machine,
                                  const std::array<double, 6> &jointsMm,
                                  const std::array<double, 6> &poseMmDeg,
                                  const std::string &machineName, const std::string &linuxcncName,
                                  double toleranceMm)
{
    ConsistencyCheck c;
    const Pose pose{{poseMmDeg[0], poseMmDeg[1], poseMmDeg[2]},
                    {degToRad(poseMmDeg[3]), degToRad(poseMmDeg[4]), degToRad(poseMmDeg[5])}};
    const LegVector expected = inverseKinematics(machine, pose);
    for (int i = 0; i < kLegCount; ++i) {
        c.expectedMm[i] = expected[i];
        const double diff = std::abs(jointsMm[i] - expected[i]);
        // NaN (IK without a solution) counts as the worst possible mismatch.
        if (!(diff <= c.worstDiffMm)) {
            c.worstDiffMm = std::isnan(diff) ? INFINITY : diff;
            c.worstJoint = i;
        }
    }
    c.ok = c.worstDiffMm <= toleranceMm;
    if (!c.ok) {
        char buf[640];
        std::snprintf(
            buf, sizeof buf,
            "the LinuxCNC configuration at %s does not match the machine file %s: at "
            "LinuxCNC's pose X%.4f Y%.4f Z%.4f A%.4f B%.4f C%.4f, joint %d (actuator %d) is "
            "%.4f mm "
            "but HexaMill's inverse kinematics gives %.4f mm (differs by %.4f mm, "
            "more than %.3g mm); export the configuration again from this machine "
            "file (hexamill export-linuxcnc)",
            linuxcncName.c_str(), machineName.c_str(), poseMmDeg[0], poseMmDeg[1], poseMmDeg[2],
            poseMmDeg[3], poseMmDeg[4], poseMmDeg[5], c.worstJoint, c.worstJoint + 1,
            jointsMm[c.worstJoint], c.expectedMm[c.worstJoint], c.worstDiffMm, toleranceMm);
        c.message = buf;
    }
    return c;
}

} // namespace hexamill::linuxcnc
