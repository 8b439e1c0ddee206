#pragma once

#include "hexamill/machine/machine_model.h"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace hexamill::validate {

struct WorkspaceOptions
{
    Eigen::Vector3d angles = Eigen::Vector3d::Zero(); ///< tool orientation a, b, c [rad]
    double stepMm = 10.0;                             ///< grid spacing [mm]
    /// Grid box in machine coordinates [mm]; default: a box that contains every reachable
    /// tool tip of the machine (defaultWorkspaceBox()).
    std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> box;
    bool checkJoints = true; ///< also require the joint angles within their limits
    std::optional<Eigen::Vector3d> toolOffset; ///< C; default the machine's
    unsigned threads = 0;                      ///< 0 = all cores
    std::uint64_t maxPoints = 200'000'000;     ///< refuse grids larger than this
};

/// Reachable tool-tip positions at one orientation on a regular grid.
struct Workspace
{
    Eigen::Vector3d origin = Eigen::Vector3d::Zero(); ///< grid point (0, 0, 0) [mm]
    double stepMm = 0.0;
    int nx = 0, ny = 0, nz = 0;
    /// Per grid point (index = x + nx·(y + ny·z)): the smallest stroke margin of the six legs
    /// [mm], negative when unreachable (NaN when a joint limit is exceeded).
    std::vector<float> margin;
    std::uint64_t reachableCount = 0;
    double volumeMm3 = 0.0;
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero(); ///< bounds
    bool tooLarge = false; ///< the grid exceeded maxPoints: nothing computed

    std::size_t index(int x, int y, int z) const
    {
        return std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * z);
    }
    Eigen::Vector3d point(int x, int y, int z) const
    {
        return origin + stepMm * Eigen::Vector3d(x, y, z);
    }
    bool reachable(std::size_t i) const { return margin[i] >= 0.0f; }
};

/// A box that contains every tool tip the machine can reach at any orientation [mm].
std::pair<Eigen::Vector3d, Eigen::Vector3d> defaultWorkspaceBox(const MachineModel &machine);

/// The reachable workspace on a grid, in parallel over z-slices.
Workspace computeWorkspace(const MachineModel &machine, const WorkspaceOptions &options = {});

/// Orientations reachable at one tool-tip position: a (about X) and b (about Y) on a grid of
/// `stepDeg` within ±maxDeg, at c = `cRad`.
struct OrientationRange
{
    double stepDeg = 0.0, maxDeg = 0.0;
    int n = 0;                           ///< grid is n × n, a-major
    std::vector<std::uint8_t> reachable; ///< 1 = reachable
    double maxTiltDeg = 0.0; ///< largest tilt angle sqrt(a² + b²) reachable in every direction
};
OrientationRange orientationRange(const MachineModel &machine, const Eigen::Vector3d &position,
                                  double stepDeg = 1.0, double maxDeg = 45.0, double cRad = 0.0);

} // namespace hexamill::validate
