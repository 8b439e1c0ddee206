#include "hexamill/control/cascade_pi.h"

#include <algorithm>

namespace hexamill::control {

double cascadePiStep(const ControllerParameters &k, double supplyV, double dt,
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
