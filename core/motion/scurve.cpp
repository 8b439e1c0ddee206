#include "hexamill/motion/scurve.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hexamill::motion {

double velocityChangeTime(double dv, double amax, double jmax)
{
    if (!(dv > 0.0))
        return 0.0;
    if (dv * jmax >= amax * amax)
        return dv / amax + amax / jmax;
    return 2.0 * std::sqrt(dv / jmax);
}

double velocityChangeDistance(double v0, double v1, double amax, double jmax)
{
    return 0.5 * (v0 + v1) * velocityChangeTime(std::abs(v1 - v0), amax, jmax);
}

double reachableVelocity(double v0, double distance, double amax, double jmax, double vcap)
{
    if (!(distance > 0.0) || vcap <= v0)
        return std::min(v0, vcap);
    if (velocityChangeDistance(v0, vcap, amax, jmax) <= distance)
        return vcap;

    // Jerk-only change (no constant-acceleration phase): with x = √dv,
    //   distance = (2 v0 + x²) x / √j   ->   x³ + 2 v0 x − distance·√j = 0,
    // a depressed cubic with one real root (Cardano), polished by Newton.
    const double sj = std::sqrt(jmax);
    const double p = 2.0 * v0, q = -distance * sj;
    const double disc = std::sqrt(q * q / 4.0 + p * p * p / 27.0);
    double x = std::cbrt(-q / 2.0 + disc) + std::cbrt(-q / 2.0 - disc);
    for (int i = 0; i < 3; ++i) {
        const double f = x * x * x + p * x + q;
        const double df = 3.0 * x * x + p;
        if (df <= 0.0)
            break;
        x -= f / df;
    }
    double dv = std::max(0.0, x * x);
    if (dv * jmax > amax * amax) {
        // The acceleration saturates: distance = (2 v0 + dv)/2 · (dv/a + a/j), a quadratic in
        // dv: dv²/a + dv (a/j + 2 v0/a) + 2 v0 a/j − 2 distance = 0.
        const double qa = 1.0 / amax;
        const double qb = amax / jmax + 2.0 * v0 / amax;
        const double qc = 2.0 * v0 * amax / jmax - 2.0 * distance;
        const double d = std::max(0.0, qb * qb - 4.0 * qa * qc);
        // Stable root of the two (qc < 0 here, so the roots have opposite signs).
        dv = (-2.0 * qc) / (qb + std::sqrt(d));
    }
    double v = std::min(vcap, v0 + dv);
    // Never return a velocity that needs more than `distance` (rounding in the formulas).
    for (int i = 0; i < 60 && velocityChangeDistance(v0, v, amax, jmax) > distance; ++i)
        v = v0 + (v - v0) * (1.0 - 1e-12 * double(std::uint64_t{1} << std::min(i, 40)));
    return std::max(v0, v);
}

ScalarState velocityChangeState(double v0, double v1, double amax, double jmax, double t)
{
    ScalarState st;
    const double dv = std::abs(v1 - v0);
    const double sign = v1 >= v0 ? 1.0 : -1.0;
    const double total = velocityChangeTime(dv, amax, jmax);
    if (!(total > 0.0)) {
        st.v = v0;
        st.s = v0 * std::max(0.0, t);
        return st;
    }
    t = std::clamp(t, 0.0, total);
    double tj, ta, ap;
    if (dv * jmax >= amax * amax) {
        tj = amax / jmax;
        ta = std::max(0.0, dv / amax - tj);
        ap = amax;
    } else {
        tj = std::sqrt(dv / jmax);
        ta = 0.0;
        ap = jmax * tj;
    }
    const double distance = 0.5 * (v0 + v1) * total;
    if (t <= tj) {
        st.j = sign * jmax;
        st.a = sign * jmax * t;
        st.v = v0 + sign * 0.5 * jmax * t * t;
        st.s = v0 * t + sign * jmax * t * t * t / 6.0;
    } else if (t <= tj + ta) {
        const double vj = v0 + sign * 0.5 * jmax * tj * tj;
        const double sj = v0 * tj + sign * jmax * tj * tj * tj / 6.0;
        const double dt = t - tj;
        st.j = 0.0;
        st.a = sign * ap;
        st.v = vj + sign * ap * dt;
        st.s = sj + vj * dt + sign * 0.5 * ap * dt * dt;
    } else {
        // Mirror of the first phase, measured from the end so the end state is exact.
        const double r = total - t;
        st.j = -sign * jmax;
        st.a = sign * jmax * r;
        st.v = v1 - sign * 0.5 * jmax * r * r;
        st.s = distance - (v1 * r - sign * jmax * r * r * r / 6.0);
    }
    return st;
}

float floatBelow(double x)
{
    float f = static_cast<float>(x);
    if (double(f) > x)
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

namespace {

/// Distance of a change v -> w and its derivative with respect to w (w ≥ v).
void changeDistance(double v, double w, double a, double j, double &d, double &dd)
{
    const double dv = w - v;
    if (!(dv > 0.0)) {
        d = 0.0;
        dd = 0.0;
        return;
    }
    if (dv * j >= a * a) {
        const double t = dv / a + a / j;
        d = 0.5 * (v + w) * t;
        dd = 0.5 * t + 0.5 * (v + w) / a;
    } else {
        const double r = std::sqrt(dv / j);
        d = (v + w) * r;
        dd = r + (v + w) / (2.0 * j * r);
    }
}

} // namespace

Profile planProfile(double length, double v0, double v1, double vmax, double amax, double jmax,
                    bool *feasible)
{
    Profile p;
    p.amax = floatBelow(amax);
    p.jmax = floatBelow(jmax);
    const double a = p.amax, j = p.jmax; // work with exactly what is stored
    bool ok = true;
    vmax = std::max(vmax, 0.0);
    v0 = std::clamp(v0, 0.0, vmax);
    v1 = std::clamp(v1, 0.0, vmax);
    if (!(length > 0.0)) {
        p.v0 = p.vp = p.v1 = v0;
        if (feasible)
            *feasible = v0 == v1;
        return p;
    }
    // The end velocity must be reachable from the start within the length.
    if (v1 > v0) {
        const double reach = reachableVelocity(v0, length, a, j, v1);
        if (reach < v1 * (1.0 - 1e-9))
            ok = false;
        v1 = std::min(v1, reach);
    } else if (v0 > v1) {
        const double reach = reachableVelocity(v1, length, a, j, v0);
        if (reach < v0 * (1.0 - 1e-9))
            ok = false;
        v0 = std::min(v0, reach);
    }
    p.v0 = v0;
    p.v1 = v1;
    const auto both = [&](double vp) {
        return velocityChangeDistance(v0, vp, a, j) + velocityChangeDistance(vp, v1, a, j);
    };
    double vp = vmax;
    if (both(vmax) > length) {
        // Peak below vmax: the largest vp in [max(v0, v1), vmax] with both(vp) ≤ length. both()
        // is increasing and convex in vp; safeguarded Newton from above on the bracket, which
        // converges in a few steps (the symmetric case v0 = v1 is solved exactly).
        double lo = std::max(v0, v1), hi = vmax;
        if (both(lo) >= length) {
            vp = lo;
        } else if (v0 == v1) {
            vp = std::max(lo, reachableVelocity(v0, 0.5 * length, a, j, vmax));
        } else {
            double x = hi;
            for (int i = 0; i < 60; ++i) {
                double d0, dd0, d1, dd1;
                changeDistance(v0, x, a, j, d0, dd0);
                changeDistance(v1, x, a, j, d1, dd1);
                const double f = d0 + d1 - length;
                if (f > 0.0)
                    hi = x;
                else
                    lo = x;
                if (std::abs(f) <= 1e-13 * length || hi - lo <= 1e-15 * hi)
                    break;
                double next = x - f / (dd0 + dd1);
                if (!(next > lo && next < hi))
                    next = 0.5 * (lo + hi);
                x = next;
            }
            // x is within rounding of the root; the answer must not need more than the length
            // (lo never does).
            vp = lo;
            if (both(x) <= length)
                vp = std::max(vp, x);
            else if (both(x * (1.0 - 1e-12)) <= length)
                vp = std::max(vp, x * (1.0 - 1e-12));
        }
    }
    p.vp = vp;
    const double rest = length - both(vp);
    p.tCruise = vp > 0.0 ? std::max(0.0, rest) / vp : 0.0;
    if (feasible)
        *feasible = ok;
    return p;
}

ScalarState profileState(const Profile &p, double length, double t)
{
    if (t <= 0.0) {
        ScalarState st;
        st.v = p.v0;
        return st;
    }
    const double tAcc = p.tAcc(), tDec = p.tDec();
    if (t < tAcc)
        return velocityChangeState(p.v0, p.vp, p.amax, p.jmax, t);
    const double sAcc = 0.5 * (p.v0 + p.vp) * tAcc;
    if (t < tAcc + p.tCruise) {
        ScalarState st;
        st.s = sAcc + p.vp * (t - tAcc);
        st.v = p.vp;
        return st;
    }
    const double tEnd = tAcc + p.tCruise + tDec;
    if (t >= tEnd) {
        ScalarState st;
        st.s = length;
        st.v = p.v1;
        return st;
    }
    ScalarState st = velocityChangeState(p.vp, p.v1, p.amax, p.jmax, t - tAcc - p.tCruise);
    // Distance of the deceleration measured back from the end keeps s(tEnd) = length.
    const double sDec = 0.5 * (p.vp + p.v1) * tDec;
    st.s = length - sDec + st.s;
    return st;
}

} // namespace hexamill::motion
