#pragma once

#include <cmath>

namespace hexamill::fastmath {

/// sin and cos together, branch-free for |x| ≤ kSinCosRange (Cody–Waite reduction by π/2 in
/// three parts, then the Taylor series of sin and cos to degree 17/18 on [−π/4, π/4], whose
/// truncation error there is below 1e-19). Accurate to about one ulp, like the C library's,
/// and written so that loops of it vectorise. Callers outside the range use std::sin/cos.
inline constexpr double kSinCosRange = 1e5;

/// sin r · (1/r) and cos r for |r| ≤ π/4: the Taylor series of both to degree 17/18 (see
/// sincosKernel), for a double or a GCC vector of doubles. sin r = r · sp.
template<class T>
[[gnu::always_inline]] inline void sincosPolynomial(const T &r, T &sp, T &cp)
{
    const T r2 = r * r;
    // sin r = r (1 − r²/3! + r⁴/5! − …), cos r = 1 − r²/2! + r⁴/4! − …, in Estrin's form
    // (shorter dependency chains than Horner's).
    const T r4 = r2 * r2, r8 = r4 * r4;
    const T s01 = 1.0 + r2 * (-1.0 / 6.0), s23 = 1.0 / 120.0 + r2 * (-1.0 / 5040.0);
    const T s45 = 1.0 / 362880.0 + r2 * (-1.0 / 39916800.0);
    const T s67 = 1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0);
    const T s8 = T{} + 1.0 / 355687428096000.0;
    sp = (s01 + r4 * s23) + r8 * ((s45 + r4 * s67) + r8 * s8);
    const T c01 = 1.0 + r2 * (-1.0 / 2.0), c23 = 1.0 / 24.0 + r2 * (-1.0 / 720.0);
    const T c45 = 1.0 / 40320.0 + r2 * (-1.0 / 3628800.0);
    const T c67 = 1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0);
    const T c89 = 1.0 / 20922789888000.0 + r2 * (-1.0 / 6402373705728000.0);
    cp = (c01 + r4 * c23) + r8 * ((c45 + r4 * c67) + r8 * c89);
}

/// The kernel for a double or a GCC vector of doubles (the same operations lane by lane):
/// only +, −, ×, comparisons and selects, so that it vectorises.
template<class T>
[[gnu::always_inline]] inline void sincosKernel(const T &x, T &s, T &c)
{
    constexpr double kTwoOverPi = 0.63661977236758134308;
    // π/2 = p1 + p2 + p3, each with 33 significant bits, so that k·p1 and k·p2 are exact.
    constexpr double p1 = 1.5707963267341256e+00;
    constexpr double p2 = 6.077100506303966e-11;
    constexpr double p3 = 2.0222662487959506e-21;
    constexpr double kRound = 6755399441055744.0; // 1.5·2^52: adding it rounds to an integer
    const T k = (x * kTwoOverPi + kRound) - kRound;
    const T r = ((x - k * p1) - k * p2) - k * p3;
    T sp, cp;
    sincosPolynomial(r, sp, cp);
    const T sr = r * sp;
    // Quadrant q = k mod 4 as a double in {0, 1, 2, 3}, by the same rounding trick (no floor:
    // without SSE4.1 that is a library call), with selects only.
    const T m4 = (k * 0.25 + kRound) - kRound; // k/4 rounded: q ∈ {−2, −1, 0, 1, 2}
    T q = k - 4.0 * m4;
    q = q < 0.0 ? q + 4.0 : q;
    const T m2 = (q * 0.5 + kRound) - kRound; // ties to even: {0, 0, 1, 2}
    const T oddTest = q - 2.0 * m2;
    const T sOdd = oddTest != 0.0 ? cp : sr;
    const T cOdd = oddTest != 0.0 ? sr : cp;
    s = q >= 2.0 ? -sOdd : sOdd;
    const T qc = q - 1.5;
    c = (qc < 1.0) == (qc > -1.0) ? -cOdd : cOdd;
}

/// Below this |x| sincosKernel's k is 0: no reduction (r = x exactly) and quadrant 0, so
/// sincosSmallKernel gives its results bit for bit with a third of the work (|x|·2/π < ½).
inline constexpr double kSinCosSmall = 0.78;

/// sincosKernel for |x| ≤ kSinCosSmall.
template<class T>
[[gnu::always_inline]] inline void sincosSmallKernel(const T &x, T &s, T &c)
{
    T sp;
    sincosPolynomial(x, sp, c);
    s = x * sp;
}

inline void sincosReduced(double x, double &s, double &c)
{
    sincosKernel(x, s, c);
}

/// sincos for any finite x (the library functions outside the fast range).
inline void sincos(double x, double &s, double &c)
{
    if (std::abs(x) <= kSinCosRange) {
        sincosReduced(x, s, c);
    } else {
        s = std::sin(x);
        c = std::cos(x);
    }
}

} // namespace hexamill::fastmath
