#pragma once

// Helpers shared by the test suites: seeded random poses, reading test files.

#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"

#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace hexamill::test {

/// A pose drawn uniformly from a box around home: ±range mm in x, y, z and ±angleDeg.
inline Pose randomPose(std::mt19937_64 &rng, const Pose &centre, double rangeMm, double angleDeg)
{
    std::uniform_real_distribution<double> p(-rangeMm, rangeMm);
    std::uniform_real_distribution<double> a(-degToRad(angleDeg), degToRad(angleDeg));
    Pose pose = centre;
    pose.position += Eigen::Vector3d(p(rng), p(rng), p(rng));
    pose.angles += Eigen::Vector3d(a(rng), a(rng), a(rng));
    return pose;
}

inline bool withinStroke(const MachineModel &m, const LegVector &l)
{
    for (int i = 0; i < kLegCount; ++i)
        if (l[i] < m.actuators[i].strokeMinMm || l[i] > m.actuators[i].strokeMaxMm)
            return false;
    return true;
}

/// A random pose with every leg within its stroke (rejection sampling around the middle of
/// the vertical range).
inline Pose randomReachablePose(std::mt19937_64 &rng, const MachineModel &m, double angleDeg = 15.0)
{
    Pose centre = m.home;
    centre.position.z() -= 110.0;
    for (;;) {
        const Pose p = randomPose(rng, centre, 130.0, angleDeg);
        if (withinStroke(m, inverseKinematics(m, p)))
            return p;
    }
}

inline std::string readFile(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace hexamill::test
