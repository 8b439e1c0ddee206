#pragma once

#include "hexamill/machine/machine_model.h"

#include <algorithm>

namespace hexamill::control {

/// State of one leg's cascade controller.
struct CascadePiState
{
    double lengthIntegral = 0.0;   ///< [mm/s]
    double rateIntegral = 0.0;     ///< [V]
    double previousMeasured = 0.0; ///< [mm]
    double rateFiltered = 0.0;     ///< the filtered rate [mm/s] (with a rate filter)
    bool havePrevious = false;
};

/// Inputs of one control period.
struct CascadePiInput
{
    double lengthSet = 0.0;          ///< desired length [mm]
    double rateFeedForward = 0.0;    ///< planned rate added to the rate set point [mm/s]
    double voltageFeedForward = 0.0; ///< model voltage added to the output [V]
    double measured = 0.0;           ///< sensor reading [mm]
    double rateFilterAlpha = 1.0; ///< first-order filter on the rate, r += a (raw − r); 1 = off
};

/// One period of the cascade PI (ARCHITECTURE.md §5): length PI -> rate set point (+ feed-forward)
/// -> rate PI (the rate is the difference of two readings, optionally filtered) -> voltage
/// saturated at ±supply. Anti-windup by conditional integration: the integrators hold while the
/// output is saturated and the error would push it further. Returns the voltage [V].
/// Inline: called six times per control period, the call cost ~3 % of the simulation.
inline double cascadePiStep(const ControllerParameters &k, double supplyV, double dt,
                            const CascadePiInput &in, CascadePiState &s)
{
    const double eL = in.lengthSet - in.measured;
    double rateMeasured = s.havePrevious ? (in.measured - s.previousMeasured) / dt : 0.0;
    if (in.rateFilterAlpha < 1.0) {
        s.rateFiltered += in.rateFilterAlpha * (rateMeasured - s.rateFiltered);
        rateMeasured = s.rateFiltered;
    }
    const double lengthIntegral = s.lengthIntegral + k.lengthKi * eL * dt;
    const double rateSet = in.rateFeedForward + k.lengthKp * eL + lengthIntegral;
    const double eV = rateSet - rateMeasured;
    const double rateIntegral = s.rateIntegral + k.rateKi * eV * dt;
    const double v = in.voltageFeedForward + k.rateKp * eV + rateIntegral;
    const double out = std::clamp(v, -supplyV, supplyV);
    if (v == out || (v > 0.0) != (eV > 0.0)) {
        s.lengthIntegral = lengthIntegral;
        s.rateIntegral = rateIntegral;
    }
    s.previousMeasured = in.measured;
    s.havePrevious = true;
    return out;
}

} // namespace hexamill::control
