#include "hexamill/machine/machine_io.h"

#include <algorithm>
#include <string>

namespace hexamill {

namespace {

/// Largest distance of the points from the line through the two points farthest apart; 0 when
/// all points are on one line.
double spreadOffLine(const std::array<Eigen::Vector3d, 6> &pts)
{
    double best = -1.0;
    int ia = 0, ib = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = i + 1; j < 6; ++j)
            if (const double d = (pts[i] - pts[j]).norm(); d > best) {
                best = d;
                ia = i;
                ib = j;
            }
    if (best <= 0.0)
        return 0.0;
    const Eigen::Vector3d dir = (pts[ib] - pts[ia]) / best;
    double spread = 0.0;
    for (const Eigen::Vector3d &p : pts) {
        const Eigen::Vector3d d = p - pts[ia];
        spread = std::max(spread, (d - d.dot(dir) * dir).norm());
    }
    return spread;
}

/// Records the problems of a machine as errors of one file.
struct Failures
{
    const std::string &fileName;
    std::vector<Diagnostic> &out;

    void operator()(const std::string &code, const std::string &message)
    {
        out.push_back({fileName, 0, 0, Severity::Error, code, message});
    }
};

/// Joints at one place, one diagnostic per place ("joints 1, 2 and 3"); true when all six are.
bool checkCoincidentJoints(const std::array<Eigen::Vector3d, 6> &joints, const std::string &body,
                           double scale, Failures &fail)
{
    std::array<bool, 6> grouped{};
    bool allAtOnePlace = false;
    for (int i = 0; i < 6; ++i) {
        if (grouped[i])
            continue;
        std::vector<int> group{i};
        for (int j = i + 1; j < 6; ++j)
            if (!grouped[j] && (joints[i] - joints[j]).norm() <= 1e-6 * std::max(1.0, scale)) {
                grouped[j] = true;
                group.push_back(j);
            }
        if (group.size() < 2)
            continue;
        if (group.size() == 6) {
            allAtOnePlace = true;
            fail("machine.geometry",
                 body + ": all six joints are at one place (geometry degenerate)");
            continue;
        }
        std::string list;
        for (std::size_t k = 0; k < group.size(); ++k)
            list += (k == 0                  ? ""
                     : k + 1 == group.size() ? " and "
                                             : ", ")
                    + std::to_string(group[k] + 1);
        fail("machine.geometry",
             body + ": joints " + list + " are at the same place (geometry degenerate)");
    }
    return allAtOnePlace;
}

/// No two joints of a body at one place, not all on one line; false (and nothing else checked)
/// when a joint is not finite.
bool checkJoints(const std::array<Eigen::Vector3d, 6> &joints, const std::string &body,
                 Failures &fail)
{
    double scale = 0.0;
    for (const Eigen::Vector3d &p : joints) {
        if (!p.allFinite()) {
            fail("machine.geometry", body + ": joint position is not finite");
            return false;
        }
        scale = std::max(scale, p.norm());
    }
    const bool allAtOnePlace = checkCoincidentJoints(joints, body, scale, fail);
    if (!allAtOnePlace && spreadOffLine(joints) <= 1e-6 * std::max(1.0, scale))
        fail("machine.geometry", body + ": all six joints lie on one line (geometry degenerate)");
    return true;
}

void checkActuators(const std::array<ActuatorLimits, 6> &actuators, Failures &fail)
{
    for (int i = 0; i < 6; ++i) {
        const ActuatorLimits &a = actuators[i];
        const std::string leg = "actuator " + std::to_string(i + 1);
        if (!(a.strokeMinMm > 0.0 && a.strokeMinMm < a.strokeMaxMm))
            fail("machine.stroke", leg + ": strokeMinMm must be positive and below strokeMaxMm");
        if (!(a.maxVelocityMmPerS > 0.0 && a.maxAccelerationMmPerS2 > 0.0
              && a.maxJerkMmPerS3 > 0.0))
            fail("machine.limits",
                 leg + ": velocity, acceleration and jerk limits must be positive");
    }
}

void checkSensor(const SensorParameters &s, const std::array<ActuatorLimits, 6> &actuators,
                 Failures &fail)
{
    if (s.noiseLsb > 0.0 && s.adcBits <= 0)
        fail("machine.sensor", "sensor.noiseLsb needs sensor.adcBits > 0 (an LSB is one ADC step)");
    if (s.noiseLsb > 0.0 && s.noiseStdDevMm > 0.0)
        fail("machine.sensor", "give sensor.noiseStdDevMm or sensor.noiseLsb, not both");
    if (s.spanMm > 0.0)
        for (int i = 0; i < 6; ++i)
            if (s.spanMm < actuators[i].strokeMaxMm - actuators[i].strokeMinMm) {
                fail("machine.sensor", "sensor.spanMm is shorter than actuator "
                                           + std::to_string(i + 1) + "'s stroke");
                return;
            }
}

void checkDrive(const DriveParameters &d, Failures &fail)
{
    if (d.staticFrictionNm > 0.0 && d.staticFrictionNm < d.coulombFrictionNm)
        fail("machine.drive", "drive.staticFrictionNm must be 0 (no Stribeck term) or at least "
                              "drive.coulombFrictionNm");
}

void checkLoad(const LoadParameters &l, Failures &fail)
{
    if (!(l.specificCuttingForceNPerMm2 > 0.0))
        return;
    if (!(l.feedPerToothMm > 0.0 && l.depthOfCutMm > 0.0 && l.widthOfCutMm > 0.0))
        fail("machine.load", "load.specificCuttingForceNPerMm2 needs feedPerToothMm, depthOfCutMm "
                             "and widthOfCutMm > 0");
    if (l.widthOfCutMm > l.toolDiameterMm)
        fail("machine.load", "load.widthOfCutMm must not exceed load.toolDiameterMm");
    if (l.cuttingForceN != Eigen::Vector3d::Zero())
        fail("machine.load",
             "give load.cuttingForceN or load.specificCuttingForceNPerMm2, not both");
}

} // namespace

std::vector<Diagnostic> checkMachineModel(const MachineModel &m, const std::string &fileName)
{
    std::vector<Diagnostic> out;
    Failures fail{fileName, out};
    if (!checkJoints(m.baseJoints, "base", fail)
        || !checkJoints(m.platformJoints, "platform", fail))
        return out;
    checkActuators(m.actuators, fail);
    if (!m.machineOffset.allFinite() || !m.toolOffset.allFinite() || !m.home.position.allFinite()
        || !m.home.angles.allFinite())
        fail("machine.offset", "offsets and home pose must be finite");
    checkSensor(m.sensor, m.actuators, fail);
    checkDrive(m.drive, fail);
    checkLoad(m.load, fail);
    return out;
}

} // namespace hexamill
