#pragma once

#include "hexamill/machine/machine_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace hexamill::control {

/// Standard normal deviates, deterministic per seed: xoshiro256** (Blackman and Vigna) and
/// Marsaglia's polar method, two deviates per accepted pair of uniforms.
class NormalNoise
{
public:
    explicit NormalNoise(std::uint64_t seed = 1) { reset(seed); }
    void reset(std::uint64_t seed);
    double next()
    {
        if (m_haveSpare) {
            m_haveSpare = false;
            return m_spare;
        }
        return pair();
    }

private:
    std::uint64_t bits();
    double pair();

    std::uint64_t m_s[4] = {};
    double m_spare = 0.0;
    bool m_haveSpare = false;
};

/// The six linear potentiometers as the controller reads them, once per control period:
///   (l + offset)(1 + gain) + white noise → first-order anti-alias filter → ADC (span, bits).
/// The rate the controller uses is the difference of two readings (cascade_pi.h), optionally
/// filtered with rateFilterAlpha(). Ideal by default: then read() returns the true lengths.
class LegSensor
{
public:
    LegSensor() = default;
    LegSensor(const SensorParameters &sensor, const std::array<ActuatorLimits, 6> &actuators,
              double periodS);

    /// Back to the start: noise stream from the seed, the filter at rest at `lengths` [mm].
    void reset(const LegVector &lengths);
    bool ideal() const { return m_ideal; }
    /// One ADC step [mm] (0 without quantisation).
    double lsbMm(int leg) const { return m_q[leg]; }
    /// White noise at the filter's input, standard deviation [mm].
    double noiseMm(int leg) const { return m_sigma[leg]; }
    /// Coefficient a of the rate filter r ← r + a (r_raw − r) (1 = no filter).
    double rateFilterAlpha() const { return m_rateAlpha; }

    /// The readings of this period for the true leg lengths [mm].
    LegVector read(const LegVector &lengths)
    {
        if (m_ideal)
            return lengths;
        LegVector out;
        for (int i = 0; i < kLegCount; ++i)
            out[i] = readOne(i, lengths[i]);
        return out;
    }

private:
    double readOne(int i, double length)
    {
        double m = (length + m_offset) * m_gain;
        if (m_sigma[i] > 0.0)
            m += m_sigma[i] * m_noise.next();
        if (m_filter) {
            m_state[i] += m_alpha * (m - m_state[i]);
            m = m_state[i];
        }
        if (m_q[i] > 0.0) {
            // The nearest step; the count is ≥ 0, so truncating x + ½ rounds (and is no call).
            const double steps = std::clamp(m - m_lo[i], 0.0, m_span[i]) * m_invQ[i];
            m = m_lo[i] + double(std::int64_t(steps + 0.5)) * m_q[i];
        }
        return m;
    }

    bool m_ideal = true;
    bool m_filter = false;
    double m_offset = 0.0, m_gain = 1.0;
    double m_alpha = 1.0, m_rateAlpha = 1.0;
    std::uint64_t m_seed = 1;
    std::array<double, 6> m_lo{}, m_span{}, m_q{}, m_invQ{}, m_sigma{}, m_state{};
    NormalNoise m_noise;
};

} // namespace hexamill::control
