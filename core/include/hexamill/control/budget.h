#pragma once

#include "hexamill/control/simulation.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hexamill::control {

/// The effects of the drive-fidelity model, each a group of machine-file fields.
enum class Effect : std::uint8_t {
    Quantisation, ///< sensor.adcBits, spanMm
    Noise,        ///< sensor.noiseStdDevMm or noiseLsb
    Calibration,  ///< sensor.offsetMm, gainError
    Filters,      ///< sensor.antiAliasHz, rateFilterHz
    Friction,     ///< drive.coulombFrictionNm, staticFrictionNm, screwViscousNmsPerRad
    Backlash,     ///< drive.backlashMm (and control.backlashCompensationMm)
    CurrentLimit, ///< drive.currentLimitA
    LoadTorque,   ///< drive.loadTorqueNm
    Gravity,      ///< load.massKg
    Cutting,      ///< load.cuttingForceN or the specific cutting force
};
inline constexpr int kEffectCount = 10;
const char *effectName(Effect effect);

/// Whether the machine has the effect switched on.
bool hasEffect(const MachineModel &machine, Effect effect);
/// The machine with every effect of the ideal profile except `effect`, which keeps its values
/// from `machine` (noise in ADC steps becomes millimetres: the step of `machine`'s ADC).
/// Quantisation and noise keep the machine's filters too: on the machine they pass through
/// them (without, a rate differenced from a 10-bit reading is useless); the filters alone show
/// the lag they cost.
MachineModel withEffectAlone(const MachineModel &machine, Effect effect);

/// One run of the budget.
struct BudgetRow
{
    std::string effect; ///< "none (ideal)", "all", or effectName()
    double maxTipErrorMm = 0.0;
    double rmsTipErrorMm = 0.0;
    double maxLegErrorMm = 0.0;
    std::uint32_t worstLine = 0; ///< line of the largest tool-tip error
    bool tripped = false;
    std::string alarm;               ///< the alarm's message when tripped
    bool overFollowingLimit = false; ///< a leg left the machine's following-error limit
};

/// The accuracy budget (`hexamill simulate --budget`): the program run on the ideal machine,
/// with every effect of `machine` on, and once per effect alone (those `machine` has). The
/// runs trip as `options` say; with the trip off a row still tells whether a leg went beyond
/// the machine's following-error limit.
struct AccuracyBudget
{
    std::vector<BudgetRow> rows; ///< ideal, all, then the effects in enum order
};
/// `progress` (optional) gets 0..1 after each run and returns false to stop: then the budget
/// holds the rows run so far.
AccuracyBudget accuracyBudget(const MachineModel &machine,
                              const std::shared_ptr<const motion::Trajectory> &trajectory,
                              const SimulationOptions &options,
                              const std::function<bool(double)> &progress = {});

/// The budget as an aligned table and as JSON ({format: "hexamill-budget", version: 1, file,
/// profile, rows[]{effect, maxTipErrorMm, rmsTipErrorMm, maxLegErrorMm, worstLine, tripped,
/// overFollowingLimit, alarm?}}).
std::string budgetToText(const AccuracyBudget &budget, const std::string &file,
                         const std::string &profile);
std::string budgetToJson(const AccuracyBudget &budget, const std::string &file,
                         const std::string &profile);

} // namespace hexamill::control
