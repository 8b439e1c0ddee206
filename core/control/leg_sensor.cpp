#include "hexamill/control/leg_sensor.h"

#include <numbers>

namespace hexamill::control {

namespace {

std::uint64_t splitMix64(std::uint64_t &x)
{
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

/// 1 − e^{−2π f T}: the step response of a first-order lag sampled every T (1 when f = 0).
double firstOrderAlpha(double cutoffHz, double periodS)
{
    return cutoffHz > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * cutoffHz * periodS) : 1.0;
}

} // namespace

void NormalNoise::reset(std::uint64_t seed)
{
    for (std::uint64_t &s : m_s)
        s = splitMix64(seed);
    m_haveSpare = false;
}

std::uint64_t NormalNoise::bits()
{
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

double NormalNoise::pair()
{
    // Marsaglia's polar method: a point uniform in the unit disc gives two deviates for one
    // logarithm and one square root (no sine or cosine).
    double u, v, s;
    do {
        u = double(bits() >> 11) * 0x1.0p-52 - 1.0;
        v = double(bits() >> 11) * 0x1.0p-52 - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    m_spare = v * f;
    m_haveSpare = true;
    return u * f;
}

LegSensor::LegSensor(const SensorParameters &p, const std::array<ActuatorLimits, 6> &actuators,
                     double periodS)
    : m_offset(p.offsetMm)
    , m_gain(1.0 + p.gainError)
    , m_alpha(firstOrderAlpha(p.antiAliasHz, periodS))
    , m_rateAlpha(firstOrderAlpha(p.rateFilterHz, periodS))
    , m_seed(p.seed)
{
    m_filter = p.antiAliasHz > 0.0;
    for (int i = 0; i < kLegCount; ++i) {
        const double stroke = actuators[i].strokeMaxMm - actuators[i].strokeMinMm;
        m_span[i] = p.spanMm > 0.0 ? p.spanMm : stroke;
        m_lo[i] = actuators[i].strokeMinMm - 0.5 * (m_span[i] - stroke);
        m_q[i] = p.adcBits > 0 ? m_span[i] / (std::ldexp(1.0, p.adcBits) - 1.0) : 0.0;
        m_invQ[i] = p.adcBits > 0 ? 1.0 / m_q[i] : 0.0;
        m_sigma[i] = p.noiseStdDevMm > 0.0 ? p.noiseStdDevMm : p.noiseLsb * m_q[i];
    }
    m_ideal = p.offsetMm == 0.0 && p.gainError == 0.0 && !(m_sigma[0] > 0.0) && p.adcBits <= 0
              && !m_filter;
}

void LegSensor::reset(const LegVector &lengths)
{
    m_noise.reset(m_seed);
    for (int i = 0; i < kLegCount; ++i)
        m_state[i] = (lengths[i] + m_offset) * m_gain;
}

} // namespace hexamill::control
