#pragma once

#include "hexamill/machine/machine_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace hexamill::control {

/// Standard normal deviates, deterministic per seed: xoshiro256** (Blackman and Vigna) and
/// Marsaglia and Tsang's ziggurat with 128 layers (as improved by Doornik, 2005: the layer and
/// the uniform come from separate bits of one draw). Nearly 99 % of the deviates cost one draw,
/// a table look-up, a multiply and a compare; the rest take the wedge test (two exponentials)
/// or the tail beyond r = 3.4426 (Marsaglia's tail method, two logarithms per try).
class NormalNoise
{
public:
    explicit NormalNoise(std::uint64_t seed = 1) { reset(seed); }
    void reset(std::uint64_t seed);
    double next()
    {
        const std::uint64_t b = bits();
        const int layer = int(b & 127u);
        const double u = double(b >> 11) * 0x1.0p-52 - 1.0; // [−1, 1), 2⁻⁵² apart
        const Ziggurat &z = ziggurat();
        if (std::abs(u) < z.ratio[layer])
            return u * z.x[layer]; // inside the layer's rectangle
        return edge(layer, u);
    }

    /// Layer edges x[0..128] (x[0] = v / f(r): the base layer's rectangle of area v, x[1] = r,
    /// x[128] = 0) and ratio[i] = x[i+1] / x[i], computed once.
    struct Ziggurat
    {
        double x[129];
        double ratio[128];
    };
    static const Ziggurat &ziggurat()
    {
        static const Ziggurat z = makeZiggurat();
        return z;
    }

private:
    static Ziggurat makeZiggurat();
    std::uint64_t bits()
    {
        const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
        const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
        const std::uint64_t t = m_s[1] << 17;
        m_s[2] ^= m_s[0];
        m_s[3] ^= m_s[1];
        m_s[1] ^= m_s[2];
        m_s[0] ^= m_s[3];
        m_s[2] ^= t;
        m_s[3] = rotl(m_s[3], 45);
        return result;
    }
    /// A uniform deviate in (0, 1).
    double uniform() { return (double(bits() >> 11) + 0.5) * 0x1.0p-53; }
    /// The draw fell outside its layer's rectangle: the wedge or the tail, else a new draw.
    double edge(int layer, double u);

    std::uint64_t m_s[4] = {};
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
        if (m_uniform) {
            // Every leg noisy and quantised: the six deviates first (the same stream in the
            // same order), then readOne's arithmetic in loops without branches, which
            // vectorise; the ADC count in 32 bits (it is below 2³⁰), so that it does too.
            double m[kLegCount];
            for (int i = 0; i < kLegCount; ++i)
                m[i] = m_noise.next();
            for (int i = 0; i < kLegCount; ++i)
                m[i] = (lengths[i] + m_offset) * m_gain + m_sigma[i] * m[i];
            if (m_filter) {
                for (int i = 0; i < kLegCount; ++i) {
                    m_state[i] += m_alpha * (m[i] - m_state[i]);
                    m[i] = m_state[i];
                }
            }
            for (int i = 0; i < kLegCount; ++i) {
                const double steps = std::clamp(m[i] - m_lo[i], 0.0, m_span[i]) * m_invQ[i];
                out[i] = m_lo[i] + double(std::int32_t(steps + 0.5)) * m_q[i];
            }
            return out;
        }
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
    bool m_uniform = false; ///< every leg with noise and an ADC of at most 30 bits

    double m_offset = 0.0, m_gain = 1.0;
    double m_alpha = 1.0, m_rateAlpha = 1.0;
    std::uint64_t m_seed = 1;
    std::array<double, 6> m_lo{}, m_span{}, m_q{}, m_invQ{}, m_sigma{}, m_state{};
    NormalNoise m_noise;
};

} // namespace hexamill::control
