#pragma once

#include "hexamill/machine/machine_model.h"

namespace hexamill::control {

/// Linear analysis of one leg's closed loop in discrete time (the exact ZOH plant at the
/// control period, the difference-quotient rate measurement, the PI laws), ideal sensor, no
/// saturation, no feed-forward.
struct LoopAnalysis
{
    bool stable = false;
    double spectralRadius = 0.0; ///< largest |pole| (< 1 stable)
    double minDamping = 0.0;     ///< smallest damping ratio of the poles (s = ln z / T)
    double gainMargin = 0.0;     ///< factor on the loop's gains up to instability (≤ 100)
    double overshoot = 0.0;      ///< unit step response overshoot (0.1 = 10 %)
    double settlingTimeS = 0.0;  ///< to within 2 % of the step
    double riseTimeS = 0.0;      ///< 10 % -> 90 %
};

/// Inner loop: rate set point -> leg rate, with rate gains kp [V·s/mm], ki [V/mm].
LoopAnalysis analyseRateLoop(const MachineModel &machine, double kp, double ki);

/// Outer loop: length set point -> leg length, with the machine's rate gains and length gains
/// kp [1/s], ki [1/s²].
LoopAnalysis analyseLengthLoop(const MachineModel &machine, double kp, double ki);

/// Design rules the shipped gains are chosen by (and tested against).
struct TuningRules
{
    double minGainMargin = 2.0; ///< 6 dB on each loop
    double minDamping = 0.5;    ///< every closed-loop pole
    double maxOvershoot = 0.10; ///< step response
};

/// Cascade design: the rate loop first (fastest 2 % settling within the rules), then the
/// length loop on top of it (likewise), by search over log-spaced gain grids.
ControllerParameters tuneCascade(const MachineModel &machine, const TuningRules &rules = {});

/// Whether an analysis meets the rules.
bool meetsRules(const LoopAnalysis &analysis, const TuningRules &rules);

} // namespace hexamill::control
