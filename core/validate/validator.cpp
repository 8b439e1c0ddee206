#include "hexamill/validate/validator.h"

#include "hexamill/common/units.h"
#include "hexamill/motion/segment.h"
#include "kinematics/jacobian.h"
#include "validate/clearance.h"
#include "validate/codes.h"
#include "validate/piece_check.h"
#include "validate/report_parts.h"
#include "validate/worker_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

// The stages of validateProgram(), in order: the checks' shared context, planning with one
// WorkerChecks per planning worker, merging the workers' partial results, findings and the
// planner's slow-downs to diagnostics, then the summary.

namespace hexamill::validate {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string decimalText(double v, int decimals = 3)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
}

/// An angle [rad] as message text in degrees (the display edge).
std::string degrees(double rad, int decimals)
{
    return decimalText(radToDeg(rad), decimals);
}

} // namespace

CheckContext detail::checkContext(const gcode::Program &program, const MachineModel &machine,
                                  const ValidateOptions &options)
{
    CheckContext c;
    c.program = &program;
    c.machine = &machine;
    c.axes = jointAxes(machine);
    for (int i = 0; i < kLegCount; ++i) {
        c.limits.strokeMin[i] = machine.actuators[i].strokeMinMm;
        c.limits.strokeMax[i] = machine.actuators[i].strokeMaxMm;
        c.limits.maxRate[i] = machine.actuators[i].maxVelocityMmPerS;
    }
    c.limits.setJointLimits(machine.jointLimits.baseMaxRad, machine.jointLimits.platformMaxRad);
    c.lengthScale = characteristicLengthMm(machine);
    c.legGap = machine.planner.legDiameterMm + machine.planner.minLegClearanceMm;
    c.strict = options.strict;
    return c;
}

namespace {} // namespace

namespace detail {

std::uint32_t CommandLines::programLine(std::uint32_t command) const
{
    if (program.runs.empty())
        return line(command);
    const gcode::SourceRun run = program.runOf(command);
    return run.file != 0 ? run.callLine : line(command);
}

Diagnostic CommandLines::at(std::uint32_t command, Severity severity, const char *code,
                            std::string message) const
{
    const gcode::Command &c = program.commands[command];
    return {program.fileOf(command), c.line, c.column, severity, code, std::move(message)};
}

} // namespace detail

namespace {

using detail::CommandFinding;
using detail::CommandLines;

/// Source positions of the trajectory's pieces.
struct PieceLines
{
    CommandLines commands;
    const std::vector<motion::Piece> &pieces;

    std::uint32_t programLine(std::uint32_t piece) const
    {
        return commands.programLine(pieces[piece].command);
    }
};

/// Per piece: the smallest stroke margin [mm]; pieces that do not move keep the one before.
std::vector<float> pieceStrokeMargins(std::vector<std::unique_ptr<WorkerChecks>> &workers,
                                      const std::vector<motion::Piece> &pieces)
{
    constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> margins;
    // The workers' chunks in order, each freed once copied (a single worker's is taken as is).
    for (const auto &worker : workers) {
        Partial &part = worker->partial();
        if (margins.empty() && part.marginsBegin == 0) {
            margins = std::move(part.strokeMargins);
            margins.reserve(pieces.size());
        } else {
            margins.resize(std::max(margins.size(), part.marginsBegin), kNone);
            margins.insert(margins.end(), part.strokeMargins.begin(), part.strokeMargins.end());
        }
        std::vector<float>().swap(part.strokeMargins); // freed (`= {}` keeps the capacity)
    }
    margins.resize(pieces.size(), kNone);
    for (std::size_t p = 0; p < pieces.size(); ++p)
        if (!pieces[p].moves())
            margins[p] = p > 0 ? margins[p - 1] : 0.0f;
    return margins;
}

/// " (actuators 2, 5 too)": the other legs in `mask` than `worst`.
std::string otherLegs(std::uint8_t mask, int worst)
{
    std::string list;
    for (int i = 0; i < kLegCount; ++i)
        if ((mask >> i) & 1u && i != worst)
            list += (list.empty() ? "" : ", ") + std::to_string(i + 1);
    return list.empty() ? std::string() : " (actuators " + list + " too)";
}

} // namespace

namespace detail {

/// The error for the worst finding of one command and kind; `mask`: every leg with it.
Diagnostic findingDiagnostic(const Finding &worst, std::uint32_t command, std::uint8_t mask,
                             const CommandLines &lines, const MachineModel &machine)
{
    const int leg = worst.leg;
    const std::string actuator = std::to_string(leg + 1);
    const ActuatorLimits &a = machine.actuators[leg];
    const PlannerParameters &pp = machine.planner;
    auto error = [&](const char *code, std::string message) {
        return lines.at(command, Severity::Error, code, std::move(message));
    };
    switch (worst.kind) {
    case Finding::Kind::StrokeMax:
        return error(codes::kStrokeMax, "out of reach: actuator " + actuator + " would need "
                                            + decimalText(worst.value) + " mm, "
                                            + decimalText(worst.value - a.strokeMaxMm)
                                            + " mm beyond its stroke maximum "
                                            + decimalText(a.strokeMaxMm, 1) + " mm"
                                            + otherLegs(mask, leg));
    case Finding::Kind::StrokeMin:
        return error(codes::kStrokeMin, "out of reach: actuator " + actuator + " would need "
                                            + decimalText(worst.value) + " mm, "
                                            + decimalText(a.strokeMinMm - worst.value)
                                            + " mm below its stroke minimum "
                                            + decimalText(a.strokeMinMm, 1) + " mm"
                                            + otherLegs(mask, leg));
    case Finding::Kind::BaseJoint:
        return error(codes::kJointBase,
                     "the base joint of actuator " + actuator + " would tilt "
                         + degrees(worst.value, 1) + "°, beyond its limit of "
                         + decimalText(degreesOf(machine.jointLimits.baseMaxRad), 1) + "°"
                         + otherLegs(mask, leg));
    case Finding::Kind::PlatformJoint:
        return error(codes::kJointPlatform,
                     "the platform joint of actuator " + actuator + " would tilt "
                         + degrees(worst.value, 1) + "°, beyond its limit of "
                         + decimalText(degreesOf(machine.jointLimits.platformMaxRad), 1) + "°"
                         + otherLegs(mask, leg));
    case Finding::Kind::Rate:
        return error(
            codes::kRateStrict,
            "the programmed feed asks actuator " + actuator + " for " + decimalText(worst.value, 2)
                + " mm/s; its limit is " + decimalText(a.maxVelocityMmPerS, 2)
                + " mm/s (strict mode"
                + ((lines.program.commands[command].flags & gcode::kInverseTime) ? ", G93" : "")
                + ")" + otherLegs(mask, leg));
    case Finding::Kind::Singular:
        return error(codes::kSingularity,
                     "too close to a singularity: Jacobian condition number "
                         + (std::isfinite(worst.value) ? decimalText(worst.value, 1)
                                                       : std::string("infinite"))
                         + " exceeds " + decimalText(pp.maxConditionNumber, 1)
                         + "; the platform would lose stiffness");
    case Finding::Kind::Clearance:
        return error(codes::kClearance,
                     "legs " + std::to_string(worst.leg + 1) + " and "
                         + std::to_string(worst.other + 1) + " come within "
                         + decimalText(worst.value, 1)
                         + " mm of each other (surface to surface); the minimum is "
                         + decimalText(pp.minLegClearanceMm, 1) + " mm");
    }
    return error(codes::kStrokeMax, {}); // not reached: every kind is handled above
}

/// One error per command and kind of finding: the worst piece of that command.
void findingsToDiagnostics(std::vector<CommandFinding> &findings, const CommandLines &lines,
                           const MachineModel &machine, std::vector<Diagnostic> &diags)
{
    // By command, then kind, then piece: the merge below joins the findings of one command and
    // kind into one diagnostic, so they must be next to each other even when the command has
    // several pieces (sorting by piece first interleaved the kinds and repeated diagnostics).
    std::sort(findings.begin(), findings.end(),
              [](const CommandFinding &a, const CommandFinding &b) {
                  if (a.command != b.command)
                      return a.command < b.command;
                  return a.finding.kind != b.finding.kind ? a.finding.kind < b.finding.kind
                                                          : a.finding.piece < b.finding.piece;
              });
    for (std::size_t k = 0; k < findings.size();) {
        std::size_t e = k + 1;
        Finding worst = findings[k].finding;
        std::uint8_t mask = findings[k].finding.legsMask;
        const std::uint32_t command = findings[k].command;
        while (e < findings.size() && findings[e].command == command
               && findings[e].finding.kind == findings[k].finding.kind) {
            mask |= findings[e].finding.legsMask;
            if (findings[e].finding.severity > worst.severity)
                worst = findings[e].finding;
            ++e;
        }
        diags.push_back(findingDiagnostic(worst, command, mask, lines, machine));
        k = e;
    }
}

/// How many moving pieces each limit bound, and for how long.
void addBindingLimit(const motion::Piece &piece, std::map<motion::LimitKey, LimitUse> &uses)
{
    if (!piece.moves())
        return;
    LimitUse &use = uses[motion::LimitKey(piece.limit, piece.actuator)];
    ++use.pieces;
    use.seconds += piece.duration();
}

bool SlowdownRuns::slowed(const motion::Piece &piece) const
{
    return motion::isActuatorLimit(piece.limit) && piece.kind == motion::PieceKind::Segment
           && piece.feedRatio < 0.98f
           && m_lines.program.commands[piece.command].motion != gcode::MotionKind::Rapid;
}

void SlowdownRuns::add(const motion::Piece &piece, std::vector<Diagnostic> &diags)
{
    // A run: consecutive slowed pieces, joined while they share the limit or the line.
    if (m_open) {
        if (slowed(piece)
            && ((piece.limit == m_last.limit && piece.actuator == m_last.actuator)
                || piece.command == m_last.command)) {
            if (piece.feedRatio < m_tightest.feedRatio)
                m_tightest = piece;
            m_weighted += piece.feedRatio * piece.duration();
            m_seconds += piece.duration();
            m_last = piece;
            return;
        }
        finish(diags);
    }
    if (!slowed(piece))
        return;
    m_open = true;
    m_first = m_last = m_tightest = piece;
    m_weighted = piece.feedRatio * piece.duration();
    m_seconds = piece.duration();
}

void SlowdownRuns::finish(std::vector<Diagnostic> &diags)
{
    if (!m_open)
        return;
    m_open = false;
    slowedSeconds += m_seconds;
    const motion::Piece &worst = m_tightest;
    if (m_strict && worst.limit == motion::LimitKind::ActuatorSpeed)
        return;
    const double minRatio = worst.feedRatio;
    const double mean = m_seconds > 0.0 ? m_weighted / m_seconds : minRatio;
    const std::uint32_t first = m_lines.line(m_first.command);
    const std::uint32_t last = m_lines.line(m_last.command);
    const std::string where
        = last != first ? "lines " + std::to_string(first) + "-" + std::to_string(last) + ": "
                        : std::string();
    diags.push_back(m_lines.at(
        m_first.command, Severity::Warning, codes::kFeedLimited,
        where + "feed reduced to " + decimalText(100.0 * mean, 0) + " % of the programmed feed"
            + (minRatio < mean - 0.005 ? " (down to " + decimalText(100.0 * minRatio, 0) + " %)"
                                       : std::string())
            + ", limited by " + motion::limitName(worst.limit, worst.actuator)));
}

} // namespace detail

namespace {

/// Sorts by line (file-level diagnostics first), counts into `s`, then caps each code for
/// listing: a capped class of errors still counts, truncation never hides invalidity.
void finishDiagnostics(std::vector<Diagnostic> &diags, std::size_t maxPerCode,
                       const std::string &fileName, Summary &s)
{
    std::stable_sort(diags.begin(), diags.end(), [](const Diagnostic &a, const Diagnostic &b) {
        return a.line != b.line ? a.line < b.line : a.column < b.column;
    });
    const DiagnosticCounts counts = countDiagnostics(diags);
    s.errors = counts.errors;
    s.warnings = counts.warnings;
    std::map<std::string, std::size_t> perCode;
    std::vector<Diagnostic> kept;
    kept.reserve(diags.size());
    for (Diagnostic &d : diags)
        if (++perCode[d.code] <= maxPerCode)
            kept.push_back(std::move(d));
    for (const auto &[code, count] : perCode)
        if (count > maxPerCode)
            kept.push_back({fileName, 0, 0, Severity::Note, codes::kTruncated,
                            std::to_string(count - maxPerCode) + " more '" + code
                                + "' diagnostics not listed"});
    diags = std::move(kept);
    diags.shrink_to_fit(); // reserved for all of them, capped to a few hundred per code
}

} // namespace

namespace detail {

/// Envelope, angles and legs from the merged extremes; a program that does not move has
/// those of its start pose.
void summarizeExtremes(const Partial &total, const Pose &startPose, const LegGeometry &geometry,
                       const std::function<std::uint32_t(std::uint32_t)> &programLine,
                       const MachineModel &machine, Summary &s)
{
    const bool any = std::isfinite(total.envMin.x());
    const Eigen::Vector3d start = startPose.position;
    s.envelopeMin = any ? total.envMin : start;
    s.envelopeMax = any ? total.envMax : start;
    const Eigen::Vector3d startAngles = startPose.angles;
    s.anglesMinRad = any ? total.angMin : startAngles;
    s.anglesMaxRad = any ? total.angMax : startAngles;
    const LegVector home = inverseKinematics(geometry, startPose);
    s.worstStrokeMarginMm = kInf;
    for (int i = 0; i < kLegCount; ++i) {
        LegSummary &leg = s.legs[i];
        leg.minMm = any ? total.legMin[i] : home[i];
        leg.maxMm = any ? total.legMax[i] : home[i];
        leg.marginMm = any ? total.legMargin[i]
                           : std::min(home[i] - machine.actuators[i].strokeMinMm,
                                      machine.actuators[i].strokeMaxMm - home[i]);
        leg.marginLine = any ? programLine(total.legMarginPiece[i]) : 0;
        if (leg.marginMm < s.worstStrokeMarginMm) {
            s.worstStrokeMarginMm = leg.marginMm;
            s.worstStrokeLeg = i;
            s.worstStrokeLine = leg.marginLine;
        }
    }
}

/// Joint margin, condition number and leg clearance from the merged extremes (at the start
/// pose when no piece was evaluated).
void summarizeMargins(const Partial &total, const Pose &startPose, const LegGeometry &geometry,
                      const std::function<std::uint32_t(std::uint32_t)> &programLine,
                      const CheckContext &context, Summary &s)
{
    // The smaller of the two margins (base, platform joints), each at its largest angle.
    double jointMargin = kInf;
    std::uint32_t jointMarginPiece = 0;
    if (std::isfinite(total.minCosBase)) {
        jointMargin = context.limits.baseMaxRad - PieceCheck::cosineToAngle(total.minCosBase);
        jointMarginPiece = total.minCosBasePiece;
    }
    if (std::isfinite(total.minCosPlatform)) {
        const double m
            = context.limits.platformMaxRad - PieceCheck::cosineToAngle(total.minCosPlatform);
        if (m < jointMargin) {
            jointMargin = m;
            jointMarginPiece = total.minCosPlatformPiece;
        }
    }
    s.worstJointMarginRad = std::isfinite(jointMargin) ? jointMargin : 0.0;
    s.worstJointLine = std::isfinite(jointMargin) ? programLine(jointMarginPiece) : 0;
    if (total.maxCondition > 0.0) {
        s.maxConditionNumber = total.maxCondition;
        s.maxConditionLine = programLine(total.maxConditionPiece);
    } else {
        s.maxConditionNumber = conditionNumber(geometry, startPose, context.lengthScale);
    }
    if (std::isfinite(total.minClearance)) {
        s.minLegClearanceMm = total.minClearance;
        s.minLegClearanceLine = programLine(total.minClearancePiece);
        s.minLegClearancePair = total.minClearancePair;
    } else {
        const LegClearance lc = legClearance(geometry, startPose);
        s.minLegClearanceMm = lc.distanceMm - context.machine->planner.legDiameterMm;
        s.minLegClearancePair = {lc.legA, lc.legB};
    }
}

} // namespace detail

std::vector<std::pair<motion::LimitKey, LimitUse>> bindingLimitsInReportOrder(const Summary &s)
{
    std::vector<std::pair<motion::LimitKey, LimitUse>> out(s.bindingLimits.begin(),
                                                           s.bindingLimits.end());
    std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) {
        return motion::limitName(a.first) < motion::limitName(b.first);
    });
    return out;
}

gcode::ParseOptions parseOptionsFor(const MachineModel &machine, const gcode::Position &workOffset)
{
    gcode::ParseOptions o;
    o.start = motion::toPosition(machine.home);
    o.home = o.start;
    o.baseToolOffset = machine.toolOffset;
    o.workOffsets[0] = workOffset;
    return o;
}

Validation validateProgram(std::shared_ptr<const gcode::Program> program,
                           const MachineModel &machine, const ValidateOptions &options)
{
    Validation out;
    Report &report = out.report;
    report.program = program;
    const gcode::Program &prog = *program;
    const CheckContext context = detail::checkContext(prog, machine, options);

    // The checks run inside the planner, on every moving piece as soon as it is bounded, with
    // the curve and the samples the planner has already made (no second pass over the path).
    std::vector<std::unique_ptr<WorkerChecks>> workers;
    motion::PlanOptions plan;
    plan.paperMode = options.paperMode;
    plan.threads
        = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    plan.progress = [&](double f) { return !options.progress || options.progress(f); };
    plan.checkerFor = [&](unsigned worker) -> motion::PieceChecker & {
        if (workers.size() <= worker)
            workers.resize(worker + 1);
        if (!workers[worker])
            workers[worker] = std::make_unique<WorkerChecks>(context);
        return *workers[worker];
    };
    motion::PlanResult planned = motion::planTrajectory(program, machine, plan);
    if (planned.cancelled) {
        report.cancelled = true;
        return out;
    }
    out.trajectory = planned.trajectory;
    report.planned = true;
    const motion::Trajectory &traj = *planned.trajectory;
    const PieceLines lines{CommandLines{prog}, traj.pieces()};
    report.pieceStrokeMargin = pieceStrokeMargins(workers, traj.pieces());

    // Merge the workers in order (deterministic whatever the split).
    Partial total;
    for (const auto &worker : workers)
        total.merge(worker->partial());
    workers.clear();

    Summary &s = report.summary;
    std::vector<Diagnostic> &diags = report.diagnostics;
    diags = prog.diagnostics;
    diags.insert(diags.end(), planned.diagnostics.begin(), planned.diagnostics.end());
    {
        std::vector<CommandFinding> findings;
        findings.reserve(total.findings.size());
        for (const Finding &f : total.findings)
            findings.push_back({traj.pieces()[f.piece].command, f});
        std::vector<Finding>().swap(total.findings);
        detail::findingsToDiagnostics(findings, lines.commands, machine, diags);
    }
    detail::SlowdownRuns slowdowns(lines.commands, options.strict);
    for (const motion::Piece &piece : traj.pieces()) {
        detail::addBindingLimit(piece, s.bindingLimits);
        slowdowns.add(piece, diags);
    }
    slowdowns.finish(diags);
    s.slowedSeconds = slowdowns.slowedSeconds;
    finishDiagnostics(diags, options.maxDiagnosticsPerCode, prog.fileName, s);
    s.valid = s.errors == 0 && !prog.cancelled;

    s.cycleTimeS = traj.duration();
    s.pathLengthMm = traj.pathLengthMm();
    s.lines = prog.lineCount;
    s.motions = prog.motionCount();
    const auto programLine = [&](std::uint32_t piece) { return lines.programLine(piece); };
    detail::summarizeExtremes(total, traj.startPose(), traj.geometry(0), programLine, machine, s);
    detail::summarizeMargins(total, traj.startPose(), traj.geometry(0), programLine, context, s);
    return out;
}

Validation validateFile(const std::string &path, const MachineModel &machine,
                        const gcode::ParseOptions &parseOptions, const ValidateOptions &options)
{
    gcode::ParseOptions po = parseOptions;
    if (po.fileName.empty())
        po.fileName = path;
    auto program = std::make_shared<gcode::Program>(gcode::parseFile(path, po));
    return validateProgram(std::move(program), machine, options);
}

} // namespace hexamill::validate
