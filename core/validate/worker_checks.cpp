#include "validate/worker_checks.h"

#include "kinematics/jacobian.h"
#include "validate/clearance.h"

#include <algorithm>
#include <cmath>

namespace hexamill::validate {

void Partial::merge(const Partial &part)
{
    findings.insert(findings.end(), part.findings.begin(), part.findings.end());
    envMin = envMin.cwiseMin(part.envMin);
    envMax = envMax.cwiseMax(part.envMax);
    angMin = angMin.cwiseMin(part.angMin);
    angMax = angMax.cwiseMax(part.angMax);
    legMin = legMin.cwiseMin(part.legMin);
    legMax = legMax.cwiseMax(part.legMax);
    for (int i = 0; i < kLegCount; ++i)
        if (part.legMargin[i] < legMargin[i]
            || (part.legMargin[i] == legMargin[i] && part.legMarginPiece[i] < legMarginPiece[i])) {
            legMargin[i] = part.legMargin[i];
            legMarginPiece[i] = part.legMarginPiece[i];
        }
    if (part.minCosBase < minCosBase
        || (part.minCosBase == minCosBase && part.minCosBasePiece < minCosBasePiece)) {
        minCosBase = part.minCosBase;
        minCosBasePiece = part.minCosBasePiece;
    }
    if (part.minCosPlatform < minCosPlatform
        || (part.minCosPlatform == minCosPlatform
            && part.minCosPlatformPiece < minCosPlatformPiece)) {
        minCosPlatform = part.minCosPlatform;
        minCosPlatformPiece = part.minCosPlatformPiece;
    }
    if (part.maxCondition > maxCondition) {
        maxCondition = part.maxCondition;
        maxConditionPiece = part.maxConditionPiece;
    }
    if (part.minClearance < minClearance) {
        minClearance = part.minClearance;
        minClearancePiece = part.minClearancePiece;
        minClearancePair = part.minClearancePair;
    }
}

CheckLimits WorkerChecks::limitsFor(const motion::PieceVisit &visit) const
{
    CheckLimits lim = m_context.limits;
    const gcode::Command &cmd = m_context.program->commands[visit.piece->command];
    // Strict mode: the programmed feed of feed moves (rapids run as fast as the machine can:
    // they are never "asked" for more).
    if (m_context.strict && visit.piece->kind == motion::PieceKind::Segment
        && cmd.motion != gcode::MotionKind::Rapid) {
        if (cmd.flags & gcode::kInverseTime)
            lim.feed = cmd.value > 0.0 ? visit.curveLength * cmd.value / 60.0 : 0.0;
        else
            lim.feed = cmd.value / 60.0;
    }
    return lim;
}

void WorkerChecks::beginChunk(std::size_t begin, std::size_t end)
{
    m_partial.marginsBegin = begin;
    m_partial.strokeMargins.reserve(end - begin);
}

void WorkerChecks::checkPiece(const motion::PieceVisit &visit)
{
    const CheckLimits lim = limitsFor(visit);
    const PieceCheck c = validate::checkPiece(*visit.geometry, m_context.axes, *visit.jet,
                                              *visit.bounds, visit.samples, visit.sampleCount, lim,
                                              visit.rotationBounds, visit.curvature);
    record(std::uint32_t(visit.index), c, lim.feed);

    // Singularity margin and leg clearance: smooth margins, evaluated at the end of every 32nd
    // piece and along every piece longer than 2 mm (deterministic, whatever the thread split):
    // every 10 mm first, every 2 mm where a coarse point comes near a limit (a condition number
    // over half the maximum, a leg gap within twice the spacing of the minimum). Each point
    // costs an eigensolve and 15 segment distances: at 2 mm everywhere, a program of long
    // moves spent most of its validation here.
    const motion::Piece &piece = *visit.piece;
    const double len = piece.u1 - piece.u0;
    const bool along = piece.kind == motion::PieceKind::Segment && len > 2.0;
    if (smoothMargins(visit, 10.0) && along && len > 10.0)
        smoothMargins(visit, 2.0); // (the coarse points again among them: extremes agree)
}

void WorkerChecks::record(std::uint32_t p, const PieceCheck &c, double feed)
{
    Partial &part = m_partial;
    const CheckLimits &limits = m_context.limits;
    // Pieces of the chunk before p that do not move have no margin of their own.
    part.strokeMargins.resize(std::max(part.strokeMargins.size(), p - part.marginsBegin),
                              std::numeric_limits<float>::quiet_NaN());
    part.strokeMargins.push_back(float(c.minMargin));
    part.envMin = part.envMin.cwiseMin(c.envelopeMin);
    part.envMax = part.envMax.cwiseMax(c.envelopeMax);
    part.angMin = part.angMin.cwiseMin(c.anglesMin);
    part.angMax = part.angMax.cwiseMax(c.anglesMax);
    part.legMin = part.legMin.cwiseMin(c.minLength);
    part.legMax = part.legMax.cwiseMax(c.maxLength);
    // One finding per kind on this piece: the worst leg by `severity`, reported with `values`
    // of that leg.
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
            part.findings.push_back(
                {p, kind, std::uint8_t(worst), 0, valueOf(worst), mask, severity[worst]});
    };
    // Stroke: the worst leg is the one furthest beyond its limit.
    LegVector over, under;
    for (int i = 0; i < kLegCount; ++i) {
        over[i] = c.maxLength[i] - limits.strokeMax[i];
        under[i] = limits.strokeMin[i] - c.minLength[i];
        const double margin = std::min(-over[i], -under[i]);
        if (margin < part.legMargin[i]) {
            part.legMargin[i] = margin;
            part.legMarginPiece[i] = p;
        }
    }
    using Kind = Finding::Kind;
    addFinding(Kind::StrokeMax, c.overStroke, over, [&](int i) { return c.maxLength[i]; });
    addFinding(Kind::StrokeMin, c.underStroke, under, [&](int i) { return c.minLength[i]; });
    // Joints: the largest angle is the smallest cosine.
    addFinding(Kind::BaseJoint, c.baseJointOver, -c.minCosBase,
               [&](int i) { return c.maxBaseAngle(i); });
    addFinding(Kind::PlatformJoint, c.platformJointOver, -c.minCosPlatform,
               [&](int i) { return c.maxPlatformAngle(i); });
    if (feed > 0.0) {
        const LegVector rates = c.maxRate * feed;
        addFinding(Kind::Rate, c.rateOver, rates, [&](int i) { return rates[i]; });
    }
    if (const double cosBase = c.minCosBase.minCoeff(); cosBase < part.minCosBase) {
        part.minCosBase = cosBase;
        part.minCosBasePiece = p;
    }
    if (const double cosPlatform = c.minCosPlatform.minCoeff(); cosPlatform < part.minCosPlatform) {
        part.minCosPlatform = cosPlatform;
        part.minCosPlatformPiece = p;
    }
}

bool WorkerChecks::smoothMargins(const motion::PieceVisit &visit, double spacing)
{
    Partial &part = m_partial;
    const PlannerParameters &pp = m_context.machine->planner;
    const LegGeometry &g = *visit.geometry;
    const motion::Piece &piece = *visit.piece;
    const std::uint32_t p = std::uint32_t(visit.index);
    const double len = piece.u1 - piece.u0;
    const bool along = piece.kind == motion::PieceKind::Segment && len > 2.0;
    const int samples
        = along ? std::min(16, int(std::ceil(len / spacing))) + 1 : ((p % 32) == 0 ? 1 : 0);
    bool near = false;
    for (int k = 0; k < samples; ++k) {
        const double u = samples == 1 ? piece.u1 : piece.u0 + len * double(k) / double(samples - 1);
        const motion::PoseJet j = (*visit.jet)(u);
        const Pose pose{j.p, j.th};
        const double cond = conditionNumber(g, pose, m_context.lengthScale);
        if (!(cond <= part.maxCondition)) {
            part.maxCondition = cond;
            part.maxConditionPiece = p;
        }
        if (!std::isfinite(cond) || cond > pp.maxConditionNumber)
            part.findings.push_back({p, Finding::Kind::Singular, 0, 0, cond, 0, cond});
        const LegClearance lc = legClearance(g, pose);
        const double gap = lc.distanceMm - pp.legDiameterMm;
        if (gap < part.minClearance) {
            part.minClearance = gap;
            part.minClearancePiece = p;
            part.minClearancePair = {lc.legA, lc.legB};
        }
        if (lc.distanceMm < m_context.legGap)
            part.findings.push_back({p, Finding::Kind::Clearance, std::uint8_t(lc.legA),
                                     std::uint8_t(lc.legB), gap, 0, -gap});
        // Between two coarse points the legs' segments move by at most about twice the
        // spacing (the platform's arms swing with the tool): near within that.
        near = near || !(cond <= 0.5 * pp.maxConditionNumber)
               || lc.distanceMm < m_context.legGap + 2.0 * spacing;
    }
    return near;
}

} // namespace hexamill::validate
