#include "validate/validator.h"

#include "common/units.h"
#include "kinematics/jacobian.h"
#include "kinematics/rotation.h"
#include "motion/legs.h"
#include "motion/segment.h"
#include "validate/clearance.h"
#include "validate/piece_check.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace hexamill::validate {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string mm(double v, int decimals = 3)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
}

/// A problem found on one piece, before it becomes a diagnostic.
struct Finding
{
    enum Kind : std::uint8_t {
        StrokeMax,
        StrokeMin,
        BaseJoint,
        PlatformJoint,
        Rate,
        Singular,
        Clearance
    };
    std::uint32_t piece = 0;
    Kind kind = StrokeMax;
    std::uint8_t leg = 0, other = 0;
    double value = 0.0;        ///< the length/angle/rate/condition/gap found
    std::uint8_t legsMask = 0; ///< all legs with this kind of problem on the piece
    double severity = 0.0;     ///< larger is worse (how far beyond the limit)
};

/// Per-thread accumulation of the summary.
struct Partial
{
    std::vector<Finding> findings;
    std::vector<std::pair<std::uint32_t, float>> strokeMargins; ///< (piece, margin)
    Eigen::Vector3d envMin = Eigen::Vector3d::Constant(kInf),
                    envMax = Eigen::Vector3d::Constant(-kInf);
    Eigen::Vector3d angMin = Eigen::Vector3d::Constant(kInf),
                    angMax = Eigen::Vector3d::Constant(-kInf);
    LegVector legMin = LegVector::Constant(kInf), legMax = LegVector::Constant(-kInf);
    LegVector legMargin = LegVector::Constant(kInf);
    std::array<std::uint32_t, 6> legMarginPiece{};
    /// Smallest cosine (largest angle) of any base and any platform joint, and where: the
    /// angles and the margin come at the end (acos once, not per piece).
    double minCosBase = kInf, minCosPlatform = kInf;
    std::uint32_t minCosBasePiece = 0, minCosPlatformPiece = 0;
    double maxCondition = 0.0;
    std::uint32_t maxConditionPiece = 0;
    double minClearance = kInf;
    std::uint32_t minClearancePiece = 0;
    std::array<int, 2> minClearancePair{0, 1};
};

} // namespace

gcode::ParseOptions parseOptionsFor(const MachineModel &machine, const gcode::Position &workOffset)
{
    gcode::ParseOptions o;
    o.start = motion::toPosition(machine.home);
    o.home = o.start;
    o.baseToolOffset = machine.toolOffset;
    o.workOffsets[0] = workOffset;
    return o;
}

Report validateProgram(std::shared_ptr<const gcode::Program> program, const MachineModel &machine,
                       const ValidateOptions &options)
{
    Report report;
    report.program = program;
    auto progress = [&](double f) { return !options.progress || options.progress(f); };

    const JointAxes axes = jointAxes(machine);
    CheckLimits limits;
    for (int i = 0; i < kLegCount; ++i) {
        limits.strokeMin[i] = machine.actuators[i].strokeMinMm;
        limits.strokeMax[i] = machine.actuators[i].strokeMaxMm;
        limits.maxRate[i] = machine.actuators[i].maxVelocityMmPerS;
    }
    limits.setJointLimits(machine.jointLimits.baseMaxRad, machine.jointLimits.platformMaxRad);
    const double lengthScale = characteristicLengthMm(machine);
    const double legGap = machine.planner.legDiameterMm + machine.planner.minLegClearanceMm;
    const gcode::Program &prog = *program;

    // The checks run inside the planner, on every moving piece as soon as it is bounded, with
    // the curve and the samples the planner has already made (no second pass over the path).
    const unsigned threads
        = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<Partial> partials(threads);
    auto check = [&](const motion::PieceVisit &visit) {
        Partial &part = partials[visit.worker];
        const motion::Piece &piece = *visit.piece;
        const std::size_t p = visit.index;
        const LegGeometry &g = *visit.geometry;
        const std::function<motion::PoseJet(double)> &jet = *visit.jet;
        CheckLimits lim = limits;
        const gcode::Command &cmd = prog.commands[piece.command];
        // Strict mode: the programmed feed of feed moves (rapids run as fast as the machine
        // can: they are never "asked" for more).
        if (options.strict && piece.kind == motion::PieceKind::Segment
            && cmd.motion != gcode::MotionKind::Rapid) {
            if (cmd.flags & gcode::kInverseTime)
                lim.feed = cmd.value > 0.0 ? visit.curveLength * cmd.value / 60.0 : 0.0;
            else
                lim.feed = cmd.value / 60.0;
        }
        const PieceCheck c
            = checkPiece(g, axes, jet, *visit.bounds, visit.samples, visit.sampleCount, lim,
                         visit.rotationBounds, visit.curvature);
        part.strokeMargins.emplace_back(std::uint32_t(p), float(c.minMargin));

        part.envMin = part.envMin.cwiseMin(c.envelopeMin);
        part.envMax = part.envMax.cwiseMax(c.envelopeMax);
        part.angMin = part.angMin.cwiseMin(c.anglesMin);
        part.angMax = part.angMax.cwiseMax(c.anglesMax);
        part.legMin = part.legMin.cwiseMin(c.minLength);
        part.legMax = part.legMax.cwiseMax(c.maxLength);
        // One finding per kind on this piece: the worst leg by `severity`, reported with
        // `values` of that leg.
        auto addFinding = [&](Finding::Kind kind, const std::array<bool, 6> &flags,
                              const LegVector &severity, auto valueOf) {
            std::uint8_t mask = 0;
            int worst = -1;
            for (int i = 0; i < kLegCount; ++i) {
                if (!flags[i])
                    continue;
                mask |= std::uint8_t(1u << i);
                if (worst < 0 || severity[i] > severity[worst])
                    worst = i;
            }
            if (worst >= 0)
                part.findings.push_back({std::uint32_t(p), kind, std::uint8_t(worst), 0,
                                         valueOf(worst), mask, severity[worst]});
        };
        // Stroke: the worst leg is the one furthest beyond its limit.
        LegVector over, under;
        for (int i = 0; i < kLegCount; ++i) {
            over[i] = c.maxLength[i] - limits.strokeMax[i];
            under[i] = limits.strokeMin[i] - c.minLength[i];
            const double margin = std::min(-over[i], -under[i]);
            if (margin < part.legMargin[i]) {
                part.legMargin[i] = margin;
                part.legMarginPiece[i] = std::uint32_t(p);
            }
        }
        addFinding(Finding::StrokeMax, c.overStroke, over, [&](int i) { return c.maxLength[i]; });
        addFinding(Finding::StrokeMin, c.underStroke, under, [&](int i) { return c.minLength[i]; });
        // Joints: the largest angle is the smallest cosine.
        addFinding(Finding::BaseJoint, c.baseJointOver, -c.minCosBase,
                   [&](int i) { return c.maxBaseAngle(i); });
        addFinding(Finding::PlatformJoint, c.platformJointOver, -c.minCosPlatform,
                   [&](int i) { return c.maxPlatformAngle(i); });
        if (lim.feed > 0.0) {
            const LegVector rates = c.maxRate * lim.feed;
            addFinding(Finding::Rate, c.rateOver, rates, [&](int i) { return rates[i]; });
        }
        if (const double cosBase = c.minCosBase.minCoeff(); cosBase < part.minCosBase) {
            part.minCosBase = cosBase;
            part.minCosBasePiece = std::uint32_t(p);
        }
        if (const double cosPlatform = c.minCosPlatform.minCoeff();
            cosPlatform < part.minCosPlatform) {
            part.minCosPlatform = cosPlatform;
            part.minCosPlatformPiece = std::uint32_t(p);
        }

        // Singularity margin and leg clearance: smooth margins, evaluated at the end of every
        // 32nd piece and along every piece longer than 2 mm (deterministic, whatever the
        // thread split): every 10 mm first, every 2 mm where a coarse point comes near a
        // limit (a condition number over half the maximum, a leg gap within twice the spacing
        // of the minimum). Each point costs an eigensolve and 15 segment distances: at 2 mm
        // everywhere, a program of long moves spent most of its validation here.
        const double len = piece.u1 - piece.u0;
        const bool along = piece.kind == motion::PieceKind::Segment && len > 2.0;
        auto evaluate = [&](double spacing) {
            const int samples
                = along ? std::min(16, int(std::ceil(len / spacing))) + 1 : ((p % 32) == 0 ? 1 : 0);
            bool near = false;
            for (int k = 0; k < samples; ++k) {
                const double u
                    = samples == 1 ? piece.u1 : piece.u0 + len * double(k) / double(samples - 1);
                const motion::PoseJet j = jet(u);
                const Pose pose{j.p, j.th};
                const double cond = conditionNumber(g, pose, lengthScale);
                if (!(cond <= part.maxCondition)) {
                    part.maxCondition = cond;
                    part.maxConditionPiece = std::uint32_t(p);
                }
                if (!std::isfinite(cond) || cond > machine.planner.maxConditionNumber)
                    part.findings.push_back(
                        {std::uint32_t(p), Finding::Singular, 0, 0, cond, 0, cond});
                const LegClearance lc = legClearance(g, pose);
                const double gap = lc.distanceMm - machine.planner.legDiameterMm;
                if (gap < part.minClearance) {
                    part.minClearance = gap;
                    part.minClearancePiece = std::uint32_t(p);
                    part.minClearancePair = {lc.legA, lc.legB};
                }
                if (lc.distanceMm < legGap)
                    part.findings.push_back({std::uint32_t(p), Finding::Clearance,
                                             std::uint8_t(lc.legA), std::uint8_t(lc.legB), gap, 0,
                                             -gap});
                // Between two coarse points the legs' segments move by at most about twice
                // the spacing (the platform's arms swing with the tool): near within that.
                near = near || !(cond <= 0.5 * machine.planner.maxConditionNumber)
                       || lc.distanceMm < legGap + 2.0 * spacing;
            }
            return near;
        };
        if (evaluate(10.0) && along && len > 10.0)
            evaluate(2.0); // (the coarse points again among them: extremes and findings agree)
    };

    motion::PlanOptions plan;
    plan.paperMode = options.paperMode;
    plan.threads = threads;
    plan.progress = progress;
    plan.pieceVisitor = check;
    motion::PlanResult planned = motion::planTrajectory(program, machine, plan);
    if (planned.cancelled) {
        report.cancelled = true;
        return report;
    }
    report.trajectory = planned.trajectory;
    const motion::Trajectory &traj = *planned.trajectory;
    const auto &pieces = traj.pieces();

    // Stroke margin per piece; pieces that do not move keep the one before them.
    report.pieceStrokeMargin.assign(pieces.size(), std::numeric_limits<float>::quiet_NaN());
    for (Partial &part : partials) {
        for (const auto &[index, margin] : part.strokeMargins)
            report.pieceStrokeMargin[index] = margin;
        part.strokeMargins = {};
    }
    for (std::size_t p = 0; p < pieces.size(); ++p)
        if (!pieces[p].moves())
            report.pieceStrokeMargin[p] = p > 0 ? report.pieceStrokeMargin[p - 1] : 0.0f;

    // ---- Merge -------------------------------------------------------------------------
    Summary &s = report.summary;
    std::vector<Finding> findings;
    Partial total;
    for (const Partial &part : partials) {
        findings.insert(findings.end(), part.findings.begin(), part.findings.end());
        total.envMin = total.envMin.cwiseMin(part.envMin);
        total.envMax = total.envMax.cwiseMax(part.envMax);
        total.angMin = total.angMin.cwiseMin(part.angMin);
        total.angMax = total.angMax.cwiseMax(part.angMax);
        total.legMin = total.legMin.cwiseMin(part.legMin);
        total.legMax = total.legMax.cwiseMax(part.legMax);
        for (int i = 0; i < kLegCount; ++i)
            if (part.legMargin[i] < total.legMargin[i]
                || (part.legMargin[i] == total.legMargin[i]
                    && part.legMarginPiece[i] < total.legMarginPiece[i])) {
                total.legMargin[i] = part.legMargin[i];
                total.legMarginPiece[i] = part.legMarginPiece[i];
            }
        if (part.minCosBase < total.minCosBase
            || (part.minCosBase == total.minCosBase
                && part.minCosBasePiece < total.minCosBasePiece)) {
            total.minCosBase = part.minCosBase;
            total.minCosBasePiece = part.minCosBasePiece;
        }
        if (part.minCosPlatform < total.minCosPlatform
            || (part.minCosPlatform == total.minCosPlatform
                && part.minCosPlatformPiece < total.minCosPlatformPiece)) {
            total.minCosPlatform = part.minCosPlatform;
            total.minCosPlatformPiece = part.minCosPlatformPiece;
        }
        if (part.maxCondition > total.maxCondition) {
            total.maxCondition = part.maxCondition;
            total.maxConditionPiece = part.maxConditionPiece;
        }
        if (part.minClearance < total.minClearance) {
            total.minClearance = part.minClearance;
            total.minClearancePiece = part.minClearancePiece;
            total.minClearancePair = part.minClearancePair;
        }
    }
    // By command, then kind, then piece: the merge below joins the findings of one command and
    // kind into one diagnostic, so they must be next to each other even when the command has
    // several pieces (sorting by piece first interleaved the kinds and repeated diagnostics).
    std::sort(findings.begin(), findings.end(), [&](const Finding &a, const Finding &b) {
        const std::uint32_t ca = pieces[a.piece].command, cb = pieces[b.piece].command;
        if (ca != cb)
            return ca < cb;
        return a.kind != b.kind ? a.kind < b.kind : a.piece < b.piece;
    });
    auto lineOf = [&](std::uint32_t piece) { return prog.commands[pieces[piece].command].line; };
    auto columnOf
        = [&](std::uint32_t piece) { return prog.commands[pieces[piece].command].column; };

    // ---- Diagnostics ---------------------------------------------------------------------
    std::vector<Diagnostic> &diags = report.diagnostics;
    diags = prog.diagnostics;
    diags.insert(diags.end(), planned.diagnostics.begin(), planned.diagnostics.end());
    auto add
        = [&](std::uint32_t piece, Severity sev, const std::string &code, const std::string &msg) {
              diags.push_back({prog.fileName, lineOf(piece), columnOf(piece), sev, code, msg});
          };
    auto others = [](std::uint8_t mask, int worst) {
        std::string list;
        for (int i = 0; i < kLegCount; ++i)
            if ((mask >> i) & 1u && i != worst)
                list += (list.empty() ? "" : ", ") + std::to_string(i + 1);
        return list.empty() ? std::string() : " (actuators " + list + " too)";
    };
    // One diagnostic per command and kind: the worst piece of that command.
    for (std::size_t k = 0; k < findings.size();) {
        std::size_t e = k + 1;
        Finding worst = findings[k];
        std::uint8_t mask = findings[k].legsMask;
        const std::uint32_t command = pieces[findings[k].piece].command;
        while (e < findings.size() && pieces[findings[e].piece].command == command
               && findings[e].kind == findings[k].kind) {
            mask |= findings[e].legsMask;
            if (findings[e].severity > worst.severity)
                worst = findings[e];
            ++e;
        }
        const int leg = worst.leg;
        const ActuatorLimits &a = machine.actuators[leg];
        switch (worst.kind) {
        case Finding::StrokeMax:
            add(worst.piece, Severity::Error, "stroke.max",
                "out of reach: actuator " + std::to_string(leg + 1) + " would need "
                    + mm(worst.value) + " mm, " + mm(worst.value - a.strokeMaxMm)
                    + " mm beyond its stroke maximum " + mm(a.strokeMaxMm, 1) + " mm"
                    + others(mask, leg));
            break;
        case Finding::StrokeMin:
            add(worst.piece, Severity::Error, "stroke.min",
                "out of reach: actuator " + std::to_string(leg + 1) + " would need "
                    + mm(worst.value) + " mm, " + mm(a.strokeMinMm - worst.value)
                    + " mm below its stroke minimum " + mm(a.strokeMinMm, 1) + " mm"
                    + others(mask, leg));
            break;
        case Finding::BaseJoint:
            add(worst.piece, Severity::Error, "joint.base",
                "the base joint of actuator " + std::to_string(leg + 1) + " would tilt "
                    + mm(radToDeg(worst.value), 1) + "°, beyond its limit of "
                    + mm(degreesOf(machine.jointLimits.baseMaxRad), 1) + "°" + others(mask, leg));
            break;
        case Finding::PlatformJoint:
            add(worst.piece, Severity::Error, "joint.platform",
                "the platform joint of actuator " + std::to_string(leg + 1) + " would tilt "
                    + mm(radToDeg(worst.value), 1) + "°, beyond its limit of "
                    + mm(degreesOf(machine.jointLimits.platformMaxRad), 1) + "°"
                    + others(mask, leg));
            break;
        case Finding::Rate: {
            const gcode::Command &cmd = prog.commands[pieces[worst.piece].command];
            add(worst.piece, Severity::Error, "rate.strict",
                "the programmed feed asks actuator " + std::to_string(leg + 1) + " for "
                    + mm(worst.value, 2) + " mm/s; its limit is " + mm(a.maxVelocityMmPerS, 2)
                    + " mm/s (strict mode" + ((cmd.flags & gcode::kInverseTime) ? ", G93" : "")
                    + ")" + others(mask, leg));
            break;
        }
        case Finding::Singular:
            add(worst.piece, Severity::Error, "singularity",
                "too close to a singularity: Jacobian condition number "
                    + (std::isfinite(worst.value) ? mm(worst.value, 1) : std::string("infinite"))
                    + " exceeds " + mm(machine.planner.maxConditionNumber, 1)
                    + "; the platform would lose stiffness");
            break;
        case Finding::Clearance:
            add(worst.piece, Severity::Error, "clearance",
                "legs " + std::to_string(worst.leg + 1) + " and " + std::to_string(worst.other + 1)
                    + " come within " + mm(worst.value, 1)
                    + " mm of each other (surface to surface); the minimum is "
                    + mm(machine.planner.minLegClearanceMm, 1) + " mm");
            break;
        }
        k = e;
    }

    // Planner slow-downs: a warning per run of consecutive segment pieces that an actuator
    // limit held below the programmed feed (corner blends slow down by nature and rapids have
    // no programmed feed; in strict mode speed violations are errors above).
    std::map<std::string, LimitUse> &uses = s.bindingLimits;
    auto slowed = [&](const motion::Piece &piece) {
        const bool actuatorBound = piece.limit == motion::LimitKind::ActuatorSpeed
                                   || piece.limit == motion::LimitKind::ActuatorAcceleration
                                   || piece.limit == motion::LimitKind::ActuatorJerk;
        return actuatorBound && piece.kind == motion::PieceKind::Segment && piece.feedRatio < 0.98f
               && prog.commands[piece.command].motion != gcode::MotionKind::Rapid;
    };
    for (const motion::Piece &piece : pieces) {
        if (!piece.moves())
            continue;
        LimitUse &use = uses[motion::limitName(piece.limit, piece.actuator)];
        ++use.pieces;
        use.seconds += piece.duration();
    }
    for (std::size_t p = 0; p < pieces.size();) {
        if (!slowed(pieces[p])) {
            ++p;
            continue;
        }
        // A run: consecutive slowed pieces, joined while they share the limit or the line.
        std::size_t e = p + 1, tightest = p;
        double weighted = pieces[p].feedRatio * pieces[p].duration(),
               seconds = pieces[p].duration();
        while (e < pieces.size() && slowed(pieces[e])
               && ((pieces[e].limit == pieces[e - 1].limit
                    && pieces[e].actuator == pieces[e - 1].actuator)
                   || pieces[e].command == pieces[e - 1].command)) {
            if (pieces[e].feedRatio < pieces[tightest].feedRatio)
                tightest = e;
            weighted += pieces[e].feedRatio * pieces[e].duration();
            seconds += pieces[e].duration();
            ++e;
        }
        s.slowedSeconds += seconds;
        const motion::Piece &worst = pieces[tightest];
        if (!(options.strict && worst.limit == motion::LimitKind::ActuatorSpeed)) {
            const double minRatio = worst.feedRatio;
            const double mean = seconds > 0.0 ? weighted / seconds : minRatio;
            const std::uint32_t first = lineOf(std::uint32_t(p));
            const std::uint32_t last = lineOf(std::uint32_t(e - 1));
            const std::string where = last != first ? "lines " + std::to_string(first) + "-"
                                                          + std::to_string(last) + ": "
                                                    : std::string();
            add(std::uint32_t(p), Severity::Warning, "feed.limited",
                where + "feed reduced to " + mm(100.0 * mean, 0) + " % of the programmed feed"
                    + (minRatio < mean - 0.005 ? " (down to " + mm(100.0 * minRatio, 0) + " %)"
                                               : std::string())
                    + ", limited by " + motion::limitName(worst.limit, worst.actuator));
        }
        p = e;
    }

    // Sort by line (file-level diagnostics first), count, then cap each code for listing: a
    // capped class of errors still counts, truncation never hides invalidity.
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
        if (++perCode[d.code] <= options.maxDiagnosticsPerCode)
            kept.push_back(std::move(d));
    for (const auto &[code, count] : perCode)
        if (count > options.maxDiagnosticsPerCode)
            kept.push_back({prog.fileName, 0, 0, Severity::Note, "report.truncated",
                            std::to_string(count - options.maxDiagnosticsPerCode) + " more '" + code
                                + "' diagnostics not listed"});
    diags = std::move(kept);
    s.valid = s.errors == 0 && !prog.cancelled;

    // ---- Summary -----------------------------------------------------------------------
    s.cycleTimeS = traj.duration();
    s.pathLengthMm = traj.pathLengthMm();
    s.lines = prog.lineCount;
    s.motions = prog.motionCount();
    const bool any = std::isfinite(total.envMin.x());
    const Eigen::Vector3d start = traj.startPose().position;
    s.envelopeMin = any ? total.envMin : start;
    s.envelopeMax = any ? total.envMax : start;
    const Eigen::Vector3d startAngles = traj.startPose().angles;
    s.anglesMinDeg
        = (any ? total.angMin : startAngles).unaryExpr([](double x) { return radToDeg(x); });
    s.anglesMaxDeg
        = (any ? total.angMax : startAngles).unaryExpr([](double x) { return radToDeg(x); });
    const LegVector home = inverseKinematics(traj.geometry(0), traj.startPose());
    s.worstStrokeMarginMm = kInf;
    for (int i = 0; i < kLegCount; ++i) {
        LegSummary &leg = s.legs[i];
        leg.minMm = any ? total.legMin[i] : home[i];
        leg.maxMm = any ? total.legMax[i] : home[i];
        leg.marginMm = any ? total.legMargin[i]
                           : std::min(home[i] - machine.actuators[i].strokeMinMm,
                                      machine.actuators[i].strokeMaxMm - home[i]);
        leg.marginLine = any ? lineOf(total.legMarginPiece[i]) : 0;
        if (leg.marginMm < s.worstStrokeMarginMm) {
            s.worstStrokeMarginMm = leg.marginMm;
            s.worstStrokeLeg = i;
            s.worstStrokeLine = leg.marginLine;
        }
    }
    // The smaller of the two margins (base, platform joints), each at its largest angle.
    double jointMargin = kInf;
    std::uint32_t jointMarginPiece = 0;
    if (std::isfinite(total.minCosBase)) {
        jointMargin = limits.baseMaxRad - PieceCheck::cosineToAngle(total.minCosBase);
        jointMarginPiece = total.minCosBasePiece;
    }
    if (std::isfinite(total.minCosPlatform)) {
        const double m = limits.platformMaxRad - PieceCheck::cosineToAngle(total.minCosPlatform);
        if (m < jointMargin) {
            jointMargin = m;
            jointMarginPiece = total.minCosPlatformPiece;
        }
    }
    s.worstJointMarginDeg = std::isfinite(jointMargin) ? radToDeg(jointMargin) : 0.0;
    s.worstJointLine = std::isfinite(jointMargin) ? lineOf(jointMarginPiece) : 0;
    if (total.maxCondition > 0.0) {
        s.maxConditionNumber = total.maxCondition;
        s.maxConditionLine = lineOf(total.maxConditionPiece);
    } else {
        s.maxConditionNumber = conditionNumber(traj.geometry(0), traj.startPose(), lengthScale);
    }
    if (std::isfinite(total.minClearance)) {
        s.minLegClearanceMm = total.minClearance;
        s.minLegClearanceLine = lineOf(total.minClearancePiece);
        s.minLegClearancePair = total.minClearancePair;
    } else {
        const LegClearance lc = legClearance(traj.geometry(0), traj.startPose());
        s.minLegClearanceMm = lc.distanceMm - machine.planner.legDiameterMm;
        s.minLegClearancePair = {lc.legA, lc.legB};
    }
    return report;
}

Report validateFile(const std::string &path, const MachineModel &machine,
                    const gcode::ParseOptions &parseOptions, const ValidateOptions &options)
{
    gcode::ParseOptions po = parseOptions;
    if (po.fileName.empty())
        po.fileName = path;
    auto program = std::make_shared<gcode::Program>(gcode::parseFile(path, po));
    return validateProgram(std::move(program), machine, options);
}

} // namespace hexamill::validate
