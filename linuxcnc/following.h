#pragma once

#include "hexamill/control/simulation.h"
#include "hexamill/motion/trajectory.h"

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace hexamill::linuxcnc {

/// One poll of LinuxCNC during a run.
struct RunSample
{
    double timeS = 0.0;             ///< since Cycle Start [s]
    int line = 0;                   ///< LinuxCNC's executing line (1-based)
    std::array<double, 6> joints{}; ///< LinuxCNC's joint positions [mm]
    std::array<double, 6> pose{};   ///< abs_act_pos X Y Z [mm] A B C [deg]
};

/// HexaMill's planned leg lengths, sampled densely and grouped by source line, to measure
/// how far LinuxCNC's joints are from them.
///
/// The matching: LinuxCNC plans its own timing (its trajectory planner, its blending, its
/// acceleration limits), so "the planned set point at the same time" does not exist; what
/// both share is the path and the line being executed. Each LinuxCNC sample is compared with
/// the nearest point, in joint space, of HexaMill's planned leg-length path over the line
/// LinuxCNC reports and its neighbouring motion lines (the report lags at a line change and
/// corner blends span two lines). Between two planned samples the path is interpolated
/// linearly, so the sampling step (1 ms of planned time) adds no error of its own beyond the
/// chord of the curve. The result is the deviation of the real joints from the planned
/// joint path: what a following error shows on a machine that keeps to its path.
class PlannedLegPath
{
public:
    explicit PlannedLegPath(const motion::Trajectory &trajectory, double stepS = 1e-3);

    struct Match
    {
        LegVector length;    ///< the nearest planned leg lengths [mm]
        LegVector rate;      ///< planned leg rates there [mm/s]
        Eigen::Vector3d tip; ///< planned tool tip there [mm]
        double timeS = 0.0;  ///< HexaMill's planned time there [s]
        bool found = false;
    };
    /// The nearest planned point to `joints` on `line` and its neighbouring motion lines.
    Match nearest(int line, const LegVector &joints) const;
    /// HexaMill's planned duration of the whole program [s].
    double durationS() const { return m_durationS; }

private:
    std::vector<motion::TrajectorySample> m_samples;
    double m_durationS = 0.0;
    std::vector<int> m_motionLines;                     ///< sorted
    std::map<int, std::vector<std::uint32_t>> m_byLine; ///< line -> sample indices, in time
};

/// Simulate's metrics with LinuxCNC as the machine: each leg's error is planned − LinuxCNC
/// (PlannedLegPath matching), rates by finite differences between polls, the tool-tip error
/// |planned tip − forward kinematics of LinuxCNC's joints| (not its abs_act_pos, which a poll
/// reads a moment after the joints: at rapid speed that alone is tenths of a mm);
/// cycleTimeS and samples from the run, no voltage.
control::Metrics linuxcncMetrics(const MachineModel &machine, const PlannedLegPath &plan,
                                 const std::vector<RunSample> &run, double cycleTimeS);

} // namespace hexamill::linuxcnc
