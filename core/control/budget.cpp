#include "hexamill/control/budget.h"

#include "hexamill/control/leg_sensor.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace hexamill::control {

const char *effectName(Effect effect)
{
    switch (effect) {
    case Effect::Quantisation:
        return "quantisation";
    case Effect::Noise:
        return "noise";
    case Effect::Calibration:
        return "calibration";
    case Effect::Filters:
        return "filters";
    case Effect::Friction:
        return "friction";
    case Effect::Backlash:
        return "backlash";
    case Effect::CurrentLimit:
        return "current limit";
    case Effect::LoadTorque:
        return "load torque";
    case Effect::Gravity:
        return "gravity";
    case Effect::Cutting:
        return "cutting";
    }
    return "?";
}

bool hasEffect(const MachineModel &m, Effect effect)
{
    const SensorParameters &s = m.sensor;
    const DriveParameters &d = m.drive;
    switch (effect) {
    case Effect::Quantisation:
        return s.adcBits > 0;
    case Effect::Noise:
        return s.noiseStdDevMm > 0.0 || s.noiseLsb > 0.0;
    case Effect::Calibration:
        return s.offsetMm != 0.0 || s.gainError != 0.0;
    case Effect::Filters:
        return s.antiAliasHz > 0.0 || s.rateFilterHz > 0.0;
    case Effect::Friction:
        return d.coulombFrictionNm > 0.0 || d.staticFrictionNm > 0.0
               || d.screwViscousNmsPerRad > 0.0;
    case Effect::Backlash:
        return d.backlashMm > 0.0 || m.control.backlashCompensationMm > 0.0;
    case Effect::CurrentLimit:
        return d.currentLimitA > 0.0;
    case Effect::LoadTorque:
        return d.loadTorqueNm != 0.0;
    case Effect::Gravity:
        return m.load.massKg > 0.0 && m.load.gravityMPerS2 > 0.0;
    case Effect::Cutting:
        return m.load.specificCuttingForceNPerMm2 > 0.0
               || m.load.cuttingForceN != Eigen::Vector3d::Zero();
    }
    return false;
}

namespace {

void copyEffect(const MachineModel &from, Effect effect, MachineModel &to)
{
    const SensorParameters &s = from.sensor;
    const DriveParameters &d = from.drive;
    switch (effect) {
    case Effect::Quantisation:
        to.sensor.adcBits = s.adcBits;
        to.sensor.spanMm = s.spanMm;
        break;
    case Effect::Noise:
        to.sensor.noiseStdDevMm
            = LegSensor(s, from.actuators, from.control.controlPeriodS).noiseMm(0);
        break;
    case Effect::Calibration:
        to.sensor.offsetMm = s.offsetMm;
        to.sensor.gainError = s.gainError;
        break;
    case Effect::Filters:
        to.sensor.antiAliasHz = s.antiAliasHz;
        to.sensor.rateFilterHz = s.rateFilterHz;
        break;
    case Effect::Friction:
        to.drive.coulombFrictionNm = d.coulombFrictionNm;
        to.drive.staticFrictionNm = d.staticFrictionNm;
        to.drive.stribeckSpeedRadPerS = d.stribeckSpeedRadPerS;
        to.drive.screwViscousNmsPerRad = d.screwViscousNmsPerRad;
        break;
    case Effect::Backlash:
        to.drive.backlashMm = d.backlashMm;
        to.control.backlashCompensationMm = from.control.backlashCompensationMm;
        break;
    case Effect::CurrentLimit:
        to.drive.currentLimitA = d.currentLimitA;
        break;
    case Effect::LoadTorque:
        to.drive.loadTorqueNm = d.loadTorqueNm;
        break;
    case Effect::Gravity:
        to.load.massKg = from.load.massKg;
        to.load.centreOfMassMm = from.load.centreOfMassMm;
        to.load.gravityMPerS2 = from.load.gravityMPerS2;
        break;
    case Effect::Cutting: {
        const LoadParameters keep = to.load;
        to.load = from.load;
        to.load.massKg = keep.massKg;
        to.load.centreOfMassMm = keep.centreOfMassMm;
        to.load.gravityMPerS2 = keep.gravityMPerS2;
        break;
    }
    }
}

BudgetRow runRow(const std::string &name, const MachineModel &m,
                 const std::shared_ptr<const motion::Trajectory> &trajectory,
                 const SimulationOptions &options)
{
    MachineSimulation sim(m, trajectory, options);
    sim.runToEnd();
    const Metrics metrics = sim.metrics();
    BudgetRow row;
    row.effect = name;
    row.maxTipErrorMm = metrics.maxTipErrorMm;
    row.rmsTipErrorMm = metrics.rmsTipErrorMm;
    row.maxLegErrorMm = metrics.overall.maxAbsErrorMm;
    row.worstLine = metrics.maxTipErrorLine;
    row.tripped = sim.alarm().active;
    row.alarm = sim.alarm().message;
    row.overFollowingLimit = row.maxLegErrorMm > m.control.followingErrorLimitMm;
    return row;
}

} // namespace

MachineModel withEffectAlone(const MachineModel &machine, Effect effect)
{
    MachineModel m = machine;
    applyFidelityProfile(m, FidelityProfile::Ideal);
    copyEffect(machine, effect, m);
    // The filters are the controller's answer to noise and steps: those go through them.
    if (effect == Effect::Quantisation || effect == Effect::Noise)
        copyEffect(machine, Effect::Filters, m);
    m.profile = machine.profile;
    return m;
}

AccuracyBudget accuracyBudget(const MachineModel &machine,
                              const std::shared_ptr<const motion::Trajectory> &trajectory,
                              const SimulationOptions &options,
                              const std::function<bool(double)> &progress)
{
    std::vector<std::pair<std::string, MachineModel>> runs;
    MachineModel ideal = machine;
    applyFidelityProfile(ideal, FidelityProfile::Ideal);
    runs.emplace_back("none (ideal)", ideal);
    runs.emplace_back("all", machine);
    for (int e = 0; e < kEffectCount; ++e)
        if (hasEffect(machine, Effect(e)))
            runs.emplace_back(effectName(Effect(e)), withEffectAlone(machine, Effect(e)));
    AccuracyBudget b;
    for (const auto &[name, m] : runs) {
        b.rows.push_back(runRow(name, m, trajectory, options));
        if (progress && !progress(double(b.rows.size()) / double(runs.size())))
            break;
    }
    return b;
}

std::string budgetToText(const AccuracyBudget &b, const std::string &file,
                         const std::string &profile)
{
    std::string out = "accuracy budget: " + file + " (profile " + profile + ")\n";
    out += "effect          max tip [mm]  rms tip [mm]  max leg [mm]  worst line\n";
    char buf[256];
    for (const BudgetRow &r : b.rows) {
        std::snprintf(buf, sizeof buf, "%-15s %12.4f %13.4f %13.4f %11u%s\n", r.effect.c_str(),
                      r.maxTipErrorMm, r.rmsTipErrorMm, r.maxLegErrorMm, unsigned(r.worstLine),
                      r.tripped              ? "  TRIPPED"
                      : r.overFollowingLimit ? "  over the following-error limit"
                                             : "");
        out += buf;
    }
    for (const BudgetRow &r : b.rows)
        if (r.effect == effectName(Effect::Filters))
            out += "(quantisation and noise pass through the sensor's filters, as on the "
                   "machine)\n";
    if (b.rows.size() == 2)
        out += "(no effect is on: the machine has the ideal profile; try --profile realistic)\n";
    for (const BudgetRow &r : b.rows)
        if (r.tripped)
            out += r.effect + ": " + r.alarm + "\n";
    return out;
}

std::string budgetToJson(const AccuracyBudget &b, const std::string &file,
                         const std::string &profile)
{
    nlohmann::json rows = nlohmann::json::array();
    for (const BudgetRow &r : b.rows) {
        nlohmann::json row = {{"effect", r.effect},
                              {"maxTipErrorMm", r.maxTipErrorMm},
                              {"rmsTipErrorMm", r.rmsTipErrorMm},
                              {"maxLegErrorMm", r.maxLegErrorMm},
                              {"worstLine", r.worstLine},
                              {"tripped", r.tripped},
                              {"overFollowingLimit", r.overFollowingLimit}};
        if (r.tripped)
            row["alarm"] = r.alarm;
        rows.push_back(row);
    }
    const nlohmann::json root = {{"format", "hexamill-budget"},
                                 {"version", 1},
                                 {"file", file},
                                 {"profile", profile},
                                 {"rows", rows}};
    return root.dump(2) + "\n";
}

} // namespace hexamill::control
