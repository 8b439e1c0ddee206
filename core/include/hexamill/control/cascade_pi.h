#pragma once

#include "hexamill/machine/machine_model.h"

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
double cascadePiStep(const ControllerParameters &gains, double supplyV, double periodS,
                     const CascadePiInput &in, CascadePiState &state);

} // namespace hexamill::control
