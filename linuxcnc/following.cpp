#include "linuxcnc/following.h"

#include "hexamill/common/units.h"
#include "hexamill/kinematics/forward_kinematics.h"

#include <algorithm>
#include <cmath>

namespace hexamill::linuxcnc {

PlannedLegPath::PlannedLegPath(const motion::Trajectory &trajectory, double stepS)
{
    motion::TrajectoryCursor cursor;
    const double end = trajectory.duration();
    m_durationS = end;
    const auto count = static_cast<std::size_t>(std::ceil(end / stepS)) + 1;
    m_samples.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        motion::TrajectorySample s;
        trajectory.sample(std::min(end, double(i) * stepS), s, cursor);
        m_byLine[int(s.line)].push_back(std::uint32_t(m_samples.size()));
        m_samples.push_back(s);
    }
    for (const auto &[line, indices] : m_byLine)
        m_motionLines.push_back(line);
}

namespace {

/// Closest point to p on the chord a-b, as the fraction along it.
double chordFraction(const LegVector &a, const LegVector &b, const LegVector &p)
{
    const LegVector ab = b - a;
    const double len2 = ab.squaredNorm();
    return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

} // namespace

PlannedLegPath::Match PlannedLegPath::nearest(int line, const LegVector &joints) const
{
    Match best;
    if (m_motionLines.empty())
        return best;
    const auto it = std::lower_bound(m_motionLines.begin(), m_motionLines.end(), line);
    const auto k = it - m_motionLines.begin();
    const bool exact = it != m_motionLines.end() && *it == line;
    const auto first = std::max<std::ptrdiff_t>(0, k - 1);
    const auto last
        = std::min<std::ptrdiff_t>(std::ptrdiff_t(m_motionLines.size()) - 1, exact ? k + 1 : k);
    double bestD2 = INFINITY;
    std::uint32_t bestIndex = 0;
    for (auto li = first; li <= last; ++li) {
        for (std::uint32_t i : m_byLine.at(m_motionLines[std::size_t(li)])) {
            const double d2 = (m_samples[i].length - joints).squaredNorm();
            if (d2 < bestD2) {
                bestD2 = d2;
                bestIndex = i;
            }
        }
    }
    // Refine on the chords to the neighbouring samples (in time, whatever their line).
    const motion::TrajectorySample &s = m_samples[bestIndex];
    best = Match{s.length, s.rate, s.pose.position, s.time, true};
    for (int side : {-1, 1}) {
        const std::int64_t j = std::int64_t(bestIndex) + side;
        if (j < 0 || j >= std::int64_t(m_samples.size()))
            continue;
        const motion::TrajectorySample &n = m_samples[std::size_t(j)];
        const double f = chordFraction(s.length, n.length, joints);
        const LegVector onChord = s.length + f * (n.length - s.length);
        const double d2 = (onChord - joints).squaredNorm();
        if (d2 < bestD2) {
            bestD2 = d2;
            best.length = onChord;
            best.rate = s.rate + f * (n.rate - s.rate);
            best.tip = s.pose.position + f * (n.pose.position - s.pose.position);
            best.timeS = s.time + f * (n.time - s.time);
        }
    }
    return best;
}

control::Metrics linuxcncMetrics(const MachineModel &machine, const PlannedLegPath &plan,
                                 const std::vector<RunSample> &run, double cycleTimeS)
{
    control::Metrics m;
    m.cycleTimeS = cycleTimeS;
    std::array<double, 6> sum{}, sumAbs{}, sumSq{}, rateAbs{}, rateSum{};
    int rateCount = 0, count = 0;
    double tipSum = 0.0, tipSq = 0.0;
    for (std::size_t i = 0; i < run.size(); ++i) {
        const LegVector joints = Eigen::Map<const LegVector>(run[i].joints.data());
        const PlannedLegPath::Match match = plan.nearest(run[i].line, joints);
        if (!match.found)
            continue;
        ++count;
        const bool hasRate = i > 0 && run[i].timeS > run[i - 1].timeS;
        LegVector rate = LegVector::Zero();
        if (hasRate) {
            const LegVector previous = Eigen::Map<const LegVector>(run[i - 1].joints.data());
            rate = (joints - previous) / (run[i].timeS - run[i - 1].timeS);
            ++rateCount;
        }
        for (int k = 0; k < kLegCount; ++k) {
            const double e = match.length[k] - joints[k];
            control::ActuatorMetrics &a = m.legs[std::size_t(k)];
            sum[k] += e;
            sumAbs[k] += std::abs(e);
            sumSq[k] += e * e;
            a.maxAbsErrorMm = std::max(a.maxAbsErrorMm, std::abs(e));
            if (hasRate) {
                const double re = match.rate[k] - rate[k];
                rateSum[k] += re;
                rateAbs[k] += std::abs(re);
                a.maxAbsRateErrorMmPerS = std::max(a.maxAbsRateErrorMmPerS, std::abs(re));
            }
        }
        const auto &p = run[i].pose;
        const Pose reported{{p[0], p[1], p[2]}, {degToRad(p[3]), degToRad(p[4]), degToRad(p[5])}};
        const FkResult fk = forwardKinematics(machine, joints, reported);
        const Eigen::Vector3d tip = fk.ok() ? fk.pose.position : reported.position;
        const double tipError = (match.tip - tip).norm();
        tipSum += tipError;
        tipSq += tipError * tipError;
        if (tipError > m.maxTipErrorMm) {
            m.maxTipErrorMm = tipError;
            m.maxTipErrorLine = std::uint32_t(run[i].line);
        }
    }
    m.samples = std::uint64_t(count);
    if (count == 0)
        return m;
    control::ActuatorMetrics &all = m.overall;
    for (int k = 0; k < kLegCount; ++k) {
        control::ActuatorMetrics &a = m.legs[std::size_t(k)];
        a.meanErrorMm = sum[k] / count;
        a.meanAbsErrorMm = sumAbs[k] / count;
        a.rmsErrorMm = std::sqrt(sumSq[k] / count);
        if (rateCount > 0) {
            a.meanRateErrorMmPerS = rateSum[k] / rateCount;
            a.meanAbsRateErrorMmPerS = rateAbs[k] / rateCount;
        }
        all.meanErrorMm += a.meanErrorMm / kLegCount;
        all.meanAbsErrorMm += a.meanAbsErrorMm / kLegCount;
        all.rmsErrorMm += a.rmsErrorMm * a.rmsErrorMm / kLegCount;
        all.maxAbsErrorMm = std::max(all.maxAbsErrorMm, a.maxAbsErrorMm);
        all.meanRateErrorMmPerS += a.meanRateErrorMmPerS / kLegCount;
        all.meanAbsRateErrorMmPerS += a.meanAbsRateErrorMmPerS / kLegCount;
        all.maxAbsRateErrorMmPerS = std::max(all.maxAbsRateErrorMmPerS, a.maxAbsRateErrorMmPerS);
    }
    all.rmsErrorMm = std::sqrt(all.rmsErrorMm);
    m.meanTipErrorMm = tipSum / count;
    m.rmsTipErrorMm = std::sqrt(tipSq / count);
    return m;
}

} // namespace hexamill::linuxcnc
