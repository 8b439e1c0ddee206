#include "hexamill/control/tuning.h"

#include "hexamill/control/dc_motor.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace hexamill::control {

namespace {

/// Closed loop z⁺ = A z + B r with output y = C z, for the rate loop (inner) or the whole
/// cascade (outer). State: plant (i, ω, l), [length integral], rate integral, previous l.
struct Loop
{
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::RowVectorXd c;
};

/// Builds the closed loop. With `outer`, r is the length set point and y the length
/// (state: i, ω, l, length integral, rate integral, previous l). Without, r is the rate set
/// point and y the measured rate; the state then uses the last length increment Δ = l − l_prev
/// instead of l and l_prev (the length itself does not matter to the rate loop, and would
/// add an uncontrolled integrator pole at z = 1).
Loop buildLoop(const MachineModel &m, bool outer, double kpL, double kiL, double kpV, double kiV)
{
    const double dt = m.control.controlPeriodS;
    const DiscreteDrive d = discretize(DriveSystem::fromDrive(m.drive), dt);
    Loop loop;
    if (!outer) {
        // z = (i, ω, Δ, I_v); rate = Δ/dt; e_v = r − Δ/dt; V = (kp + ki dt) e_v + I_v.
        const int n = 4;
        loop.a = Eigen::MatrixXd::Zero(n, n);
        loop.b = Eigen::VectorXd::Zero(n);
        loop.c = Eigen::RowVectorXd::Zero(n);
        Eigen::RowVectorXd ev = Eigen::RowVectorXd::Zero(n);
        ev(2) = -1.0 / dt;
        const double g = kpV + kiV * dt;
        Eigen::RowVectorXd v = g * ev;
        v(3) = 1.0;
        const double vR = g;
        for (int r = 0; r < 2; ++r) {
            loop.a(r, 0) = d.phi(r, 0);
            loop.a(r, 1) = d.phi(r, 1);
            loop.a.row(r) += d.gammaU[r] * v;
            loop.b(r) = d.gammaU[r] * vR;
        }
        // Δ⁺ = l⁺ − l = Φ20 i + Φ21 ω + Γ2 V (the length row of Φ has Φ22 = 1).
        loop.a(2, 0) = d.phi(2, 0);
        loop.a(2, 1) = d.phi(2, 1);
        loop.a.row(2) += d.gammaU[2] * v;
        loop.b(2) = d.gammaU[2] * vR;
        loop.a.row(3) = kiV * dt * ev;
        loop.a(3, 3) += 1.0;
        loop.b(3) = kiV * dt;
        loop.c(2) = 1.0 / dt;
        return loop;
    }
    const int iL = 2, iLint = 3, iVint = 4, iPrev = 5, n = 6;
    loop.a = Eigen::MatrixXd::Zero(n, n);
    loop.b = Eigen::VectorXd::Zero(n);
    loop.c = Eigen::RowVectorXd::Zero(n);
    // rateSet = g (r − l) + I_l, with the integral updated before it is used.
    const double gL = kpL + kiL * dt;
    Eigen::RowVectorXd rateSet = Eigen::RowVectorXd::Zero(n);
    rateSet(iL) = -gL;
    rateSet(iLint) = 1.0;
    const double rateSetR = gL;
    // e_v = rateSet − (l − l_prev)/dt
    Eigen::RowVectorXd ev = rateSet;
    ev(iL) -= 1.0 / dt;
    ev(iPrev) += 1.0 / dt;
    const double evR = rateSetR;
    const double gV = kpV + kiV * dt;
    Eigen::RowVectorXd v = gV * ev;
    v(iVint) += 1.0;
    const double vR = gV * evR;
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k)
            loop.a(r, k) = d.phi(r, k);
        loop.a.row(r) += d.gammaU[r] * v;
        loop.b(r) = d.gammaU[r] * vR;
    }
    loop.a(iLint, iLint) = 1.0;
    loop.a(iLint, iL) = -kiL * dt;
    loop.b(iLint) = kiL * dt;
    loop.a.row(iVint) = kiV * dt * ev;
    loop.a(iVint, iVint) += 1.0;
    loop.b(iVint) = kiV * dt * evR;
    loop.a(iPrev, iL) = 1.0;
    loop.c(iL) = 1.0;
    return loop;
}

void poles(const Loop &loop, double dt, double &radius, double &damping)
{
    const Eigen::EigenSolver<Eigen::MatrixXd> es(loop.a, false);
    radius = 0.0;
    damping = std::numeric_limits<double>::infinity();
    for (int k = 0; k < es.eigenvalues().size(); ++k) {
        const std::complex<double> z = es.eigenvalues()[k];
        radius = std::max(radius, std::abs(z));
        // The previous-sample state adds a pole at z = 0 (a pure delay): no dynamics.
        if (std::abs(z) < 1e-9)
            continue;
        const std::complex<double> s = std::log(z) / dt;
        const double zeta = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 1.0;
        damping = std::min(damping, zeta);
    }
}

LoopAnalysis analyse(const MachineModel &m, bool outer, double kpL, double kiL, double kpV,
                     double kiV)
{
    const double dt = m.control.controlPeriodS;
    LoopAnalysis out;
    const Loop loop = buildLoop(m, outer, kpL, kiL, kpV, kiV);
    poles(loop, dt, out.spectralRadius, out.minDamping);
    out.stable = out.spectralRadius < 1.0 - 1e-12;
    // Gain margin: scale this loop's gains until the spectral radius reaches 1.
    auto stableAt = [&](double g) {
        const Loop l = outer ? buildLoop(m, true, g * kpL, g * kiL, kpV, kiV)
                             : buildLoop(m, false, 0, 0, g * kpV, g * kiV);
        double r, z;
        poles(l, dt, r, z);
        return r < 1.0 - 1e-12;
    };
    if (out.stable) {
        double lo = 1.0, hi = 100.0;
        if (stableAt(hi)) {
            out.gainMargin = hi;
        } else {
            for (int i = 0; i < 40; ++i) {
                const double mid = std::sqrt(lo * hi);
                (stableAt(mid) ? lo : hi) = mid;
            }
            out.gainMargin = lo;
        }
        // Unit step response over 2 s.
        Eigen::VectorXd z = Eigen::VectorXd::Zero(loop.a.rows());
        const int steps = int(std::ceil(2.0 / dt));
        double peak = 0.0, t10 = -1, t90 = -1, lastOutside = 0.0;
        for (int k = 1; k <= steps; ++k) {
            z = loop.a * z + loop.b;
            const double y = loop.c * z;
            peak = std::max(peak, y);
            if (t10 < 0 && y >= 0.1)
                t10 = k * dt;
            if (t90 < 0 && y >= 0.9)
                t90 = k * dt;
            if (std::abs(y - 1.0) > 0.02)
                lastOutside = k * dt;
        }
        out.overshoot = std::max(0.0, peak - 1.0);
        out.settlingTimeS = lastOutside;
        out.riseTimeS = t10 >= 0 && t90 >= 0 ? t90 - t10 : 2.0;
    }
    return out;
}

} // namespace

LoopAnalysis analyseRateLoop(const MachineModel &m, double kp, double ki)
{
    return analyse(m, false, 0.0, 0.0, kp, ki);
}

LoopAnalysis analyseLengthLoop(const MachineModel &m, double kp, double ki)
{
    return analyse(m, true, kp, ki, m.control.rateKp, m.control.rateKi);
}

bool meetsRules(const LoopAnalysis &a, const TuningRules &rules)
{
    return a.stable && a.gainMargin >= rules.minGainMargin && a.minDamping >= rules.minDamping
           && a.overshoot <= rules.maxOvershoot;
}

ControllerParameters tuneCascade(const MachineModel &machine, const TuningRules &rules)
{
    MachineModel m = machine;
    auto grid = [](double lo, double hi, int n) {
        std::vector<double> v;
        for (int i = 0; i < n; ++i)
            v.push_back(lo * std::pow(hi / lo, double(i) / (n - 1)));
        return v;
    };
    // Inner loop: fastest settling within the rules; ties broken by the larger margin.
    double bestT = std::numeric_limits<double>::infinity(), bestKp = 0, bestKi = 0;
    for (double kp : grid(0.01, 20.0, 45))
        for (double ki : grid(0.5, 5000.0, 40)) {
            const LoopAnalysis a = analyseRateLoop(m, kp, ki);
            if (!meetsRules(a, rules))
                continue;
            if (a.settlingTimeS < bestT - 1e-9) {
                bestT = a.settlingTimeS;
                bestKp = kp;
                bestKi = ki;
            }
        }
    m.control.rateKp = bestKp;
    m.control.rateKi = bestKi;
    // Outer loop on top.
    bestT = std::numeric_limits<double>::infinity();
    double bestKpL = 0, bestKiL = 0;
    for (double kp : grid(1.0, 1000.0, 40))
        for (double ki : grid(1.0, 1e5, 40)) {
            const LoopAnalysis a = analyseLengthLoop(m, kp, ki);
            if (!meetsRules(a, rules))
                continue;
            if (a.settlingTimeS < bestT - 1e-9) {
                bestT = a.settlingTimeS;
                bestKpL = kp;
                bestKiL = ki;
            }
        }
    m.control.lengthKp = bestKpL;
    m.control.lengthKi = bestKiL;
    return m.control;
}

} // namespace hexamill::control
