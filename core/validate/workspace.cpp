#include "hexamill/validate/workspace.h"

#include "hexamill/common/parallel.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/motion/planner.h"
#include "validate/piece_check.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace hexamill::validate {

std::pair<Eigen::Vector3d, Eigen::Vector3d> defaultWorkspaceBox(const MachineModel &m)
{
    double rb = 0.0, rp = 0.0, lmax = 0.0;
    for (const Eigen::Vector3d &b : m.baseJoints)
        rb = std::max(rb, b.head<2>().norm());
    for (const Eigen::Vector3d &t : m.platformJoints)
        rp = std::max(rp, (t + m.toolOffset).norm());
    for (const ActuatorLimits &a : m.actuators)
        lmax = std::max(lmax, a.strokeMaxMm);
    // Horizontally the platform centre stays within the base circle plus a leg's reach less
    // the vertical drop; a box of base + platform radius covers what a mill uses. Vertically
    // the tool tip is at most one stroke plus the arm below the base.
    const double r = rb + rp;
    const double top = m.machineOffset.z() + rp;
    const double bottom = m.machineOffset.z() - lmax - rp;
    return {Eigen::Vector3d(m.machineOffset.x() - r, m.machineOffset.y() - r, bottom),
            Eigen::Vector3d(m.machineOffset.x() + r, m.machineOffset.y() + r, top)};
}

Workspace computeWorkspace(const MachineModel &machine, const WorkspaceOptions &options)
{
    Workspace ws;
    const auto box = options.box ? *options.box : defaultWorkspaceBox(machine);
    ws.stepMm = std::max(options.stepMm, 1e-3);
    ws.origin = box.first;
    const Eigen::Vector3d size = (box.second - box.first).cwiseMax(0.0);
    ws.nx = int(std::floor(size.x() / ws.stepMm + 1e-9)) + 1;
    ws.ny = int(std::floor(size.y() / ws.stepMm + 1e-9)) + 1;
    ws.nz = int(std::floor(size.z() / ws.stepMm + 1e-9)) + 1;
    const std::uint64_t total = std::uint64_t(ws.nx) * std::uint64_t(ws.ny) * std::uint64_t(ws.nz);
    if (total > options.maxPoints) {
        ws.tooLarge = true;
        ws.nx = ws.ny = ws.nz = 0;
        return ws;
    }
    ws.margin.assign(total, -1.0f);

    const LegGeometry g
        = legGeometry(machine, options.toolOffset ? *options.toolOffset : machine.toolOffset);
    const Eigen::Matrix3d r = rotationMatrix(options.angles);
    // The orientation is fixed: R·t_i − b_i is one vector per leg; a grid point only adds P.
    std::array<Eigen::Vector3d, 6> armMinusBase;
    for (int i = 0; i < kLegCount; ++i)
        armMinusBase[i] = r * g.platform[i] - g.base[i];
    const JointAxes axes = jointAxes(machine);
    const double baseCos = std::cos(machine.jointLimits.baseMaxRad);
    const double platCos = std::cos(machine.jointLimits.platformMaxRad);
    std::array<Eigen::Vector3d, 6> platformAxisInMachine;
    for (int i = 0; i < kLegCount; ++i)
        platformAxisInMachine[i] = r * axes.platform[i];

    std::mutex merge;
    ws.min.setConstant(std::numeric_limits<double>::infinity());
    ws.max.setConstant(-std::numeric_limits<double>::infinity());
    parallelFor(std::size_t(ws.nz), options.threads, [&](std::size_t z0, std::size_t z1) {
        std::uint64_t count = 0;
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d hi = -lo;
        for (std::size_t z = z0; z < z1; ++z) {
            for (int y = 0; y < ws.ny; ++y) {
                for (int x = 0; x < ws.nx; ++x) {
                    const Eigen::Vector3d p = ws.point(x, y, int(z));
                    float margin = std::numeric_limits<float>::infinity();
                    bool jointsOk = true;
                    for (int i = 0; i < kLegCount; ++i) {
                        const Eigen::Vector3d leg = armMinusBase[i] + p;
                        const double l = leg.norm();
                        const ActuatorLimits &a = machine.actuators[i];
                        margin = std::min(margin,
                                          float(std::min(l - a.strokeMinMm, a.strokeMaxMm - l)));
                        if (options.checkJoints) {
                            // cos of the angle to each mounting axis, against the limit's cos.
                            jointsOk = jointsOk && leg.dot(axes.base[i]) >= baseCos * l
                                       && leg.dot(platformAxisInMachine[i]) >= platCos * l;
                        }
                    }
                    if (!jointsOk)
                        margin = std::numeric_limits<float>::quiet_NaN();
                    ws.margin[ws.index(x, y, int(z))] = margin;
                    if (margin >= 0.0f) {
                        ++count;
                        lo = lo.cwiseMin(p);
                        hi = hi.cwiseMax(p);
                    }
                }
            }
        }
        std::lock_guard lock(merge);
        ws.reachableCount += count;
        ws.min = ws.min.cwiseMin(lo);
        ws.max = ws.max.cwiseMax(hi);
    });
    if (ws.reachableCount == 0) {
        ws.min.setZero();
        ws.max.setZero();
    }
    ws.volumeMm3 = double(ws.reachableCount) * ws.stepMm * ws.stepMm * ws.stepMm;
    return ws;
}

OrientationRange orientationRange(const MachineModel &machine, const Eigen::Vector3d &position,
                                  double stepDeg, double maxDeg, double cRad)
{
    OrientationRange out;
    out.stepDeg = std::max(stepDeg, 0.01);
    out.maxDeg = std::max(maxDeg, 0.0);
    out.n = 2 * int(std::floor(out.maxDeg / out.stepDeg + 1e-9)) + 1;
    out.reachable.assign(std::size_t(out.n) * out.n, 0);
    const LegGeometry g = legGeometry(machine);
    const JointAxes axes = jointAxes(machine);
    const int half = out.n / 2;
    auto ok = [&](double aDeg, double bDeg) {
        const Pose pose{position, {degToRad(aDeg), degToRad(bDeg), cRad}};
        LegVector base, plat, l;
        jointAngles(g, axes, pose, base, plat, &l);
        for (int i = 0; i < kLegCount; ++i) {
            const ActuatorLimits &a = machine.actuators[i];
            if (l[i] < a.strokeMinMm || l[i] > a.strokeMaxMm
                || base[i] > machine.jointLimits.baseMaxRad
                || plat[i] > machine.jointLimits.platformMaxRad)
                return false;
        }
        return true;
    };
    for (int ia = 0; ia < out.n; ++ia)
        for (int ib = 0; ib < out.n; ++ib)
            out.reachable[std::size_t(ia) * out.n + ib]
                = ok((ia - half) * out.stepDeg, (ib - half) * out.stepDeg) ? 1 : 0;
    // Largest tilt reachable in all directions: walk out along 72 directions.
    if (!ok(0.0, 0.0))
        return out;
    double tilt = out.maxDeg;
    for (int k = 0; k < 72; ++k) {
        const double dir = 2.0 * kPi * k / 72.0;
        double reached = 0.0;
        for (double t = out.stepDeg; t <= out.maxDeg + 1e-9; t += out.stepDeg) {
            if (!ok(t * std::cos(dir), t * std::sin(dir)))
                break;
            reached = t;
        }
        tilt = std::min(tilt, reached);
    }
    out.maxTiltDeg = tilt;
    return out;
}

} // namespace hexamill::validate
