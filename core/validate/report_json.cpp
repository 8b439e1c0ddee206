#include "hexamill/common/units.h"
#include "hexamill/validate/validator.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace hexamill::validate {

using nlohmann::json;

namespace {

json number(double v)
{
    // JSON has no inf/NaN: null says "not defined here".
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json vec3(const Eigen::Vector3d &v)
{
    return json::array({number(v.x()), number(v.y()), number(v.z())});
}

/// Angles [rad] as JSON degrees (the report's unit).
json degrees3(const Eigen::Vector3d &rad)
{
    return vec3(rad.unaryExpr([](double x) { return radToDeg(x); }));
}

} // namespace

std::string reportToJson(const Report &r)
{
    const Summary &s = r.summary;
    json diags = json::array();
    for (const Diagnostic &d : r.diagnostics) {
        diags.push_back({{"file", d.file},
                         {"line", d.line},
                         {"column", d.column},
                         {"severity", std::string(severityName(d.severity))},
                         {"code", d.code},
                         {"message", d.message}});
    }
    json legs = json::array();
    for (int i = 0; i < 6; ++i) {
        const LegSummary &l = s.legs[i];
        legs.push_back({{"actuator", i + 1},
                        {"minMm", number(l.minMm)},
                        {"maxMm", number(l.maxMm)},
                        {"marginMm", number(l.marginMm)},
                        {"marginLine", l.marginLine}});
    }
    json limits = json::object();
    for (const auto &[key, use] : bindingLimitsInReportOrder(s))
        limits[motion::limitName(key)] = {{"pieces", use.pieces}, {"seconds", number(use.seconds)}};
    json summary = {
        {"valid", s.valid},
        {"errors", s.errors},
        {"warnings", s.warnings},
        {"lines", s.lines},
        {"motions", s.motions},
        {"cycleTimeS", number(s.cycleTimeS)},
        {"pathLengthMm", number(s.pathLengthMm)},
        {"envelopeMm", {{"min", vec3(s.envelopeMin)}, {"max", vec3(s.envelopeMax)}}},
        {"anglesDeg", {{"min", degrees3(s.anglesMinRad)}, {"max", degrees3(s.anglesMaxRad)}}},
        {"legs", legs},
        {"worstStrokeMargin",
         {{"mm", number(s.worstStrokeMarginMm)},
          {"actuator", s.worstStrokeLeg + 1},
          {"line", s.worstStrokeLine}}},
        {"worstJointMargin",
         {{"deg", number(radToDeg(s.worstJointMarginRad))}, {"line", s.worstJointLine}}},
        {"maxConditionNumber",
         {{"value", number(s.maxConditionNumber)}, {"line", s.maxConditionLine}}},
        {"minLegClearance",
         {{"mm", number(s.minLegClearanceMm)},
          {"line", s.minLegClearanceLine},
          {"actuators", {s.minLegClearancePair[0] + 1, s.minLegClearancePair[1] + 1}}}},
        {"bindingLimits", limits},
        {"slowedSeconds", number(s.slowedSeconds)},
    };
    json root = {{"format", "hexamill-validation"},
                 {"version", 1},
                 {"file", r.program ? r.program->fileName : std::string()},
                 {"valid", s.valid},
                 {"summary", summary},
                 {"diagnostics", diags}};
    return root.dump(2) + "\n";
}

} // namespace hexamill::validate
