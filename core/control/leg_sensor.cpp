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
}

namespace {
// Marsaglia and Tsang (2000), 128 layers: r is where the base layer's tail starts and v the area
// of every layer under f(x) = e^{−x²/2} (the normal density without its 1/√(2π)).
constexpr double kZigR = 3.442619855899;
constexpr double kZigV = 9.91256303526217e-3;
} // namespace

NormalNoise::Ziggurat NormalNoise::makeZiggurat()
{
    // Layer i ≥ 1 is the rectangle [0, x[i]] × [f(x[i]), f(x[i+1])] of area v: x[i+1] follows
    // from x[i] (f(x[i+1]) − f(x[i])) = v. Below |x| < x[i+1] it lies under the curve. The base
    // layer, [0, r] × [0, f(r)] and the tail beyond r, also of area v, is drawn as a rectangle of
    // width x[0] = v / f(r): beyond r means the tail. With these r and v, x[128] = 0.
    Ziggurat z{};
    double f = std::exp(-0.5 * kZigR * kZigR);
    z.x[0] = kZigV / f;
    z.x[1] = kZigR;
    for (int i = 2; i < 128; ++i) {
        z.x[i] = std::sqrt(-2.0 * std::log(kZigV / z.x[i - 1] + f));
        f = std::exp(-0.5 * z.x[i] * z.x[i]);
    }
    z.x[128] = 0.0;
    for (int i = 0; i < 128; ++i)
        z.ratio[i] = z.x[i + 1] / z.x[i];
    return z;
}

double NormalNoise::edge(int layer, double u)
{
    const Ziggurat &z = ziggurat();
    for (;;) {
        if (layer == 0) {
            // The tail beyond r: x = r − ln(U₁)/r, accepted when −2 ln U₂ ≥ (x − r)².
            double a, b;
            do {
                a = -std::log(uniform()) / kZigR;
                b = -std::log(uniform());
            } while (2.0 * b < a * a);
            return u < 0.0 ? -(kZigR + a) : kZigR + a;
        }
        // The wedge between the rectangle and the curve: accept x with probability
        // (f(x) − f(x[i])) / (f(x[i+1]) − f(x[i])), written relative to f(x).
        const double x = u * z.x[layer];
        const double f0 = std::exp(-0.5 * (z.x[layer] * z.x[layer] - x * x));
        const double f1 = std::exp(-0.5 * (z.x[layer + 1] * z.x[layer + 1] - x * x));
        if (f1 + uniform() * (f0 - f1) < 1.0)
            return x;
        // Rejected: a new draw, the fast path first.
        const std::uint64_t b = bits();
        layer = int(b & 127u);
        u = double(b >> 11) * 0x1.0p-52 - 1.0;
        if (std::abs(u) < z.ratio[layer])
            return u * z.x[layer];
    }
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
    m_uniform = p.adcBits > 0 && p.adcBits <= 30;
    for (int i = 0; i < kLegCount; ++i)
        m_uniform = m_uniform && m_sigma[i] > 0.0 && m_q[i] > 0.0;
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
