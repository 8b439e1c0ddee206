#include "hexamill/validate/placement.h"

#include "hexamill/common/parallel.h"
#include "hexamill/common/units.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/motion/planner.h"
#include "hexamill/motion/segment.h"
#include "hexamill/validate/workspace.h"
#include "validate/piece_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>

namespace hexamill::validate {

namespace {

struct Sample
{
    Eigen::Vector3d p;      ///< tool tip relative to the work zero [mm]
    Eigen::Vector3d angles; ///< [rad]
    std::uint16_t tool = 0;
    std::uint32_t line = 0;
};

/// Joint margins weigh like 10 mm of stroke per degree: both must stay positive.
constexpr double kMmPerJointDegree = 10.0;

class Objective
{
public:
    Objective(const MachineModel &m, std::vector<Sample> samples,
              std::vector<LegGeometry> geometries)
        : m_machine(m)
        , m_samples(std::move(samples))
        , m_geometries(std::move(geometries))
        , m_axes(jointAxes(m))
    {
        m_baseMax = m.jointLimits.baseMaxRad;
        m_platMax = m.jointLimits.platformMaxRad;
    }

    /// Worst margin over all samples at offset (x, y, z, ψ); stops early below `floor`.
    double operator()(const Eigen::Vector4d &x,
                      double floor = -std::numeric_limits<double>::infinity(),
                      std::size_t *worst = nullptr) const
    {
        const double c = std::cos(x[3]), s = std::sin(x[3]);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < m_samples.size(); ++k) {
            const Sample &smp = m_samples[k];
            const Eigen::Vector3d p(c * smp.p.x() - s * smp.p.y() + x[0],
                                    s * smp.p.x() + c * smp.p.y() + x[1], smp.p.z() + x[2]);
            const Pose pose{p, {smp.angles.x(), smp.angles.y(), smp.angles.z() + x[3]}};
            LegVector base, plat, l;
            jointAngles(m_geometries[smp.tool], m_axes, pose, base, plat, &l);
            double margin = std::numeric_limits<double>::infinity();
            for (int i = 0; i < kLegCount; ++i) {
                const ActuatorLimits &a = m_machine.actuators[i];
                margin = std::min({margin, l[i] - a.strokeMinMm, a.strokeMaxMm - l[i],
                                   radToDeg(m_baseMax - base[i]) * kMmPerJointDegree,
                                   radToDeg(m_platMax - plat[i]) * kMmPerJointDegree});
            }
            if (margin < best) {
                best = margin;
                if (worst)
                    *worst = k;
                if (best < floor)
                    return best;
            }
        }
        return best;
    }

    const std::vector<Sample> &samples() const { return m_samples; }

private:
    const MachineModel &m_machine;
    std::vector<Sample> m_samples;
    std::vector<LegGeometry> m_geometries;
    JointAxes m_axes;
    double m_baseMax = 0.0, m_platMax = 0.0;
};

std::vector<Sample> collectSamples(const gcode::Program &prog, const MachineModel &machine,
                                   std::vector<LegGeometry> &geometries, std::size_t maxSamples,
                                   bool &hasOffPlaneArcs)
{
    std::vector<Sample> all;
    std::vector<Eigen::Vector3d> tools{prog.startToolOffset};
    geometries = {legGeometry(machine, prog.startToolOffset)};
    std::uint16_t tool = 0;
    gcode::Position pos = prog.start;
    hasOffPlaneArcs = false;
    for (const gcode::Command &cmd : prog.commands) {
        if (cmd.kind == gcode::CommandKind::ToolOffset) {
            const Eigen::Vector3d c = cmd.toolOffset();
            auto it = std::find_if(tools.begin(), tools.end(), [&](const Eigen::Vector3d &t) {
                return (t - c).norm() < 1e-12;
            });
            if (it == tools.end()) {
                tools.push_back(c);
                geometries.push_back(legGeometry(machine, c));
                it = tools.end() - 1;
            }
            tool = std::uint16_t(it - tools.begin());
            continue;
        }
        if (!cmd.isMotion())
            continue;
        const bool fixed = cmd.flags & (gcode::kMachineCoords | gcode::kHomeMove);
        if (!fixed) {
            if (cmd.isArc()) {
                hasOffPlaneArcs = hasOffPlaneArcs || cmd.plane != gcode::Plane::XY;
                const motion::Curve curve = motion::makeSegmentCurve(prog, pos, cmd);
                for (int k = 1; k < 8; ++k) {
                    const motion::PoseJet j = curve.jet(curve.length * k / 8.0);
                    all.push_back({j.p, j.th, tool, cmd.line});
                }
            }
            const Pose end = motion::toPose(cmd.end);
            all.push_back({end.position, end.angles, tool, cmd.line});
        }
        pos = cmd.end;
    }
    if (all.size() <= maxSamples)
        return all;
    // Keep every extreme (they decide reachability) plus an even spread of the rest.
    std::set<std::size_t> keep;
    for (int axis = 0; axis < 6; ++axis) {
        auto value = [axis](const Sample &s) { return axis < 3 ? s.p[axis] : s.angles[axis - 3]; };
        const auto [lo, hi]
            = std::minmax_element(all.begin(), all.end(), [&](const Sample &a, const Sample &b) {
                  return value(a) < value(b);
              });
        keep.insert(std::size_t(lo - all.begin()));
        keep.insert(std::size_t(hi - all.begin()));
    }
    // Corners of the envelope in XY at the lowest and highest z matter too.
    const std::size_t stride = std::max<std::size_t>(1, all.size() / maxSamples);
    for (std::size_t k = 0; k < all.size(); k += stride)
        keep.insert(k);
    std::vector<Sample> out;
    out.reserve(keep.size());
    for (std::size_t k : keep)
        out.push_back(all[k]);
    return out;
}

/// Hooke–Jeeves pattern search maximising the objective from `x`.
Eigen::Vector4d refine(const Objective &f, Eigen::Vector4d x, double &fx, bool rotate)
{
    double step = 20.0;
    const int dims = rotate ? 4 : 3;
    while (step > 1e-3) {
        bool improved = false;
        for (int d = 0; d < dims; ++d) {
            const double scale = d == 3 ? degToRad(1.0) / 5.0 : 1.0; // 1° per 5 mm step
            for (double sign : {1.0, -1.0}) {
                Eigen::Vector4d y = x;
                y[d] += sign * step * scale;
                const double fy = f(y, fx);
                if (fy > fx) {
                    x = y;
                    fx = fy;
                    improved = true;
                }
            }
        }
        if (!improved)
            step *= 0.5;
    }
    return x;
}

} // namespace

std::string placementGcode(const gcode::Position &offset)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "G10 L2 P1 X%.3f Y%.3f Z%.3f", offset[0], offset[1], offset[2]);
    std::string s(buf);
    if (std::abs(offset[5]) > 5e-4) {
        std::snprintf(buf, sizeof buf, " R%.3f", offset[5]);
        s += buf;
    }
    return s;
}

namespace {

/// An offset (X Y Z [mm], rotation about Z [rad]) and the objective's value there.
struct Candidate
{
    double value;
    Eigen::Vector4d x;
};

/// The offsets the search may take: the program's envelope inside the machine's box (centred
/// on an axis where it does not fit).
std::pair<Eigen::Vector3d, Eigen::Vector3d> searchBox(const MachineModel &machine,
                                                      const std::vector<Sample> &samples,
                                                      Eigen::Vector3d &envMin,
                                                      Eigen::Vector3d &envMax)
{
    envMin = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    envMax = -envMin;
    for (const Sample &s : samples) {
        envMin = envMin.cwiseMin(s.p);
        envMax = envMax.cwiseMax(s.p);
    }
    const auto box = defaultWorkspaceBox(machine);
    Eigen::Vector3d lo = box.first - envMin, hi = box.second - envMax;
    for (int k = 0; k < 3; ++k)
        if (lo[k] > hi[k])
            lo[k] = hi[k] = 0.5 * (box.first[k] + box.second[k]) - 0.5 * (envMin[k] + envMax[k]);
    return {lo, hi};
}

/// The objective on a coarse grid over the box (and `angles` rotations), best first.
std::vector<Candidate> coarseGrid(const Objective &f, const Eigen::Vector3d &lo,
                                  const Eigen::Vector3d &hi, int angles, unsigned threads)
{
    const int n = 9;
    std::vector<Candidate> grid(std::size_t(n) * n * n * angles);
    parallelFor(grid.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            std::size_t r = k;
            const int ix = int(r % n);
            r /= n;
            const int iy = int(r % n);
            r /= n;
            const int iz = int(r % n);
            r /= n;
            const int ia = int(r);
            Eigen::Vector4d x;
            x << lo.x() + (hi.x() - lo.x()) * ix / (n - 1),
                lo.y() + (hi.y() - lo.y()) * iy / (n - 1),
                lo.z() + (hi.z() - lo.z()) * iz / (n - 1), degToRad(360.0 * ia / angles);
            grid[k] = {f(x), x};
        }
    });
    std::sort(grid.begin(), grid.end(),
              [](const Candidate &a, const Candidate &b) { return a.value > b.value; });
    return grid;
}

/// Pattern search from the best few grid points (in parallel): the best result.
Candidate refineBest(const Objective &f, const std::vector<Candidate> &grid, bool rotate,
                     unsigned threads)
{
    Candidate best{-std::numeric_limits<double>::infinity(), Eigen::Vector4d::Zero()};
    const std::size_t starts = std::min<std::size_t>(4, grid.size());
    std::mutex mutex;
    parallelFor(starts, std::min<unsigned>(threads ? threads : 2, unsigned(starts)),
                [&](std::size_t begin, std::size_t end) {
                    for (std::size_t k = begin; k < end; ++k) {
                        double fx = grid[k].value;
                        const Eigen::Vector4d x = refine(f, grid[k].x, fx, rotate);
                        std::lock_guard lock(mutex);
                        if (fx > best.value)
                            best = {fx, x};
                    }
                });
    return best;
}

/// When no offset works: the lines still out of reach at the best one, in words.
void describeObstacle(const Objective &f, const MachineModel &machine,
                      const std::vector<LegGeometry> &geometries, const Candidate &best,
                      const Eigen::Vector3d &span, Placement &result)
{
    std::set<std::uint32_t> lines;
    double worst = std::numeric_limits<double>::infinity();
    std::uint32_t worstLine = 0;
    for (const Sample &s : f.samples()) {
        const Objective one(machine, {s}, geometries);
        const double m = one(best.x);
        if (m < 0.0 && lines.size() < 20)
            lines.insert(s.line);
        if (m < worst) {
            worst = m;
            worstLine = s.line;
        }
    }
    result.obstacleLines.assign(lines.begin(), lines.end());
    std::ostringstream msg;
    msg.setf(std::ios::fixed);
    msg.precision(1);
    msg << "no work offset in the searched range reaches every point: the program spans "
        << span.x() << " x " << span.y() << " x " << span.z()
        << " mm; at the best offset found the worst point (line " << worstLine << ") is " << -worst
        << " mm beyond a limit";
    result.obstacle = msg.str();
}

} // namespace

Placement placeProgram(const gcode::Program &program, const MachineModel &machine,
                       const PlacementOptions &options)
{
    Placement result;
    std::vector<LegGeometry> geometries;
    bool offPlaneArcs = false;
    std::vector<Sample> samples
        = collectSamples(program, machine, geometries, options.maxSamples, offPlaneArcs);
    result.samples = samples.size();
    if (samples.empty()) {
        result.found = true;
        result.obstacle = "the program has no moves in work coordinates";
        return result;
    }
    const bool rotate = options.rotateAboutZ && !offPlaneArcs;
    Eigen::Vector3d envMin, envMax;
    const auto [lo, hi] = searchBox(machine, samples, envMin, envMax);
    const Objective f(machine, samples, geometries);

    // Coarse grid (in parallel), then pattern search from the best few.
    const std::vector<Candidate> grid = coarseGrid(f, lo, hi, rotate ? 8 : 1, options.threads);
    const Candidate best = refineBest(f, grid, rotate, options.threads);

    // The offset as G-code gives it: rotation in degrees within ±180.
    result.offset = {best.x[0], best.x[1], best.x[2], 0.0, 0.0, radToDeg(best.x[3])};
    if (std::abs(result.offset[5]) > 180.0)
        result.offset[5] -= 360.0 * std::round(result.offset[5] / 360.0);
    result.marginMm = best.value;
    result.found = best.value >= 0.0;
    if (!result.found)
        describeObstacle(f, machine, geometries, best, envMax - envMin, result);
    return result;
}

} // namespace hexamill::validate
