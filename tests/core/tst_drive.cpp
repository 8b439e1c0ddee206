// The drive-fidelity models against theory: the static leg forces balance the weight, the PI
// loop removes a constant load's error, quantisation alone leaves about one ADC step, backlash
// shows at a reversal as its width (less with compensation), sensor noise reaches the rate as
// the difference formula says; and the ideal profile is today's simulation.

#include "hexamill/control/budget.h"
#include "hexamill/control/leg_sensor.h"
#include "hexamill/control/simulation.h"
#include "hexamill/control/static_load.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_io.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "testutil.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <vector>

Q_DECLARE_METATYPE(hexamill::Pose)

using namespace hexamill;
using namespace hexamill::control;

namespace {

std::shared_ptr<const motion::Trajectory> planText(const std::string &text, const MachineModel &m)
{
    auto prog
        = std::make_shared<gcode::Program>(gcode::parseProgram(text, validate::parseOptionsFor(m)));
    return motion::planTrajectory(prog, m).trajectory;
}

std::shared_ptr<const motion::Trajectory> planExample(const std::string &name,
                                                      const MachineModel &m)
{
    return planText(test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/" + name), m);
}

/// Runs to the end, recording every sample (with the reference plant steps if asked).
std::vector<ControlSample> run(const MachineModel &m,
                               const std::shared_ptr<const motion::Trajectory> &traj,
                               bool referencePlant = false)
{
    SimulationOptions o;
    o.holdAtProgramStops = false;
    o.followingErrorLimitMm = 0.0;
    o.referencePlant = referencePlant;
    MachineSimulation sim(m, traj, o);
    sim.start();
    std::vector<ControlSample> out;
    ControlSample s;
    while (sim.state() != MachineState::Finished && sim.state() != MachineState::Alarm) {
        sim.step(&s);
        out.push_back(s);
    }
    return out;
}

double legError(const ControlSample &s, int leg)
{
    return s.lengthDesired[leg] - s.lengthActual[leg];
}

/// Largest |error| of any leg over the samples with time in [t0, t1].
/// Lost motion at a reversal at time t0: the largest change of a leg's error from its value at
/// t0 over [t0, t1].
double reversalError(const std::vector<ControlSample> &run, double t0, double t1)
{
    LegVector before = LegVector::Zero();
    double worst = 0.0;
    bool started = false;
    for (const ControlSample &s : run) {
        if (s.time < t0 || s.time > t1)
            continue;
        for (int i = 0; i < kLegCount; ++i) {
            if (!started)
                before[i] = legError(s, i);
            worst = std::max(worst, std::abs(legError(s, i) - before[i]));
        }
        started = true;
    }
    return worst;
}

double maxLegError(const std::vector<ControlSample> &run, double t0, double t1)
{
    double worst = 0.0;
    for (const ControlSample &s : run)
        if (s.time >= t0 && s.time <= t1)
            for (int i = 0; i < kLegCount; ++i)
                worst = std::max(worst, std::abs(legError(s, i)));
    return worst;
}

MachineModel idealMachine()
{
    MachineModel m = defaultMachine();
    applyFidelityProfile(m, FidelityProfile::Ideal);
    return m;
}

} // namespace

class TestDrive : public QObject
{
    Q_OBJECT

private slots:
    void idealProfileIsTheDefaultMachine();
    void idealProfileRunsBitIdentical();
    void gravityLegForcesBalanceTheWeight_data();
    void gravityLegForcesBalanceTheWeight();
    void cuttingForceFromSpecificForce();
    void piRemovesConstantLoadError();
    void quantisationAloneStaysWithinOneLsb();
    void backlashReversalErrorIsItsWidth();
    void noiseReachesTheRateAsTheDifferenceFormulaSays();
    void antiAliasFilterReducesNoiseAsFirstOrder();
    void noiseStreamIsSeededAndNormal();
    void frictionStribeckCurveIsFelt();
    void currentLimitHoldsTheCurrent();
    void realisticProfileStillTracks();
    void budgetRunsEachEffectAlone();
    void plantStepsMatchTheReference_data();
    void plantStepsMatchTheReference();
    void plantStepsStopAtTheSameEndStop();
};

void TestDrive::idealProfileIsTheDefaultMachine()
{
    QCOMPARE(defaultMachine().profile, std::string("ideal"));
    QCOMPARE(machineToJson(idealMachine()), machineToJson(defaultMachine()));
    MachineModel r = defaultMachine();
    applyFidelityProfile(r, FidelityProfile::Realistic);
    QCOMPARE(r.profile, std::string("realistic"));
    QCOMPARE(r.sensor.adcBits, 10);
    applyFidelityProfile(r, FidelityProfile::Ideal); // and back, exactly
    QCOMPARE(machineToJson(r), machineToJson(defaultMachine()));
}

void TestDrive::idealProfileRunsBitIdentical()
{
    // Effects that are off take no other path: a zero backlash, friction and load give the
    // very samples of the plain machine, also with the sensor's filters set to "off".
    MachineModel m = defaultMachine();
    m.drive.stribeckSpeedRadPerS = 3.0; // irrelevant without friction
    m.load.toolDiameterMm = 12.0;       // irrelevant without a specific cutting force
    const auto traj = planExample("five-axis-tilt.nc", m);
    const auto a = run(defaultMachine(), traj), b = run(m, traj);
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        QVERIFY(std::memcmp(a[k].lengthActual.data(), b[k].lengthActual.data(), 48) == 0);
        QVERIFY(std::memcmp(a[k].voltage.data(), b[k].voltage.data(), 48) == 0);
    }
}

void TestDrive::gravityLegForcesBalanceTheWeight_data()
{
    QTest::addColumn<Pose>("pose");
    QTest::newRow("home") << defaultMachine().home;
    QTest::newRow("off centre") << Pose{{40.0, -25.0, 450.0}, {0.0, 0.0, 0.0}};
    QTest::newRow("tilted") << Pose{{-20.0, 30.0, 470.0}, {0.12, -0.08, 0.3}};
}

void TestDrive::gravityLegForcesBalanceTheWeight()
{
    QFETCH(Pose, pose);
    MachineModel m = defaultMachine();
    m.load.massKg = 6.0;
    m.load.centreOfMassMm = {12.0, -7.0, -60.0};
    const StaticLoad load(m);
    const LegGeometry g = legGeometry(m);
    const LegVector f = load.legForces(g, pose, m.toolOffset, Eigen::Vector3d::UnitX(), false);
    // Sum the leg forces and their moments directly from the leg vectors of the IK (not the
    // Jacobian that computed them): they must cancel the weight and its moment.
    LegFrame frame;
    inverseKinematics(g, pose, &frame);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int i = 0; i < kLegCount; ++i) {
        const Eigen::Vector3d onPlatform = f[i] * frame.leg[i].normalized();
        force += onPlatform;
        moment += frame.arm[i].cross(onPlatform);
    }
    const double weight = 6.0 * 9.81;
    const Eigen::Vector3d com = frame.rotation * (m.toolOffset + m.load.centreOfMassMm);
    const Eigen::Vector3d gravity(0.0, 0.0, -weight);
    QVERIFY2((force + gravity).norm() < 1e-9 * weight, qPrintable(QString::number(force.z())));
    QVERIFY((moment + com.cross(gravity)).norm() < 1e-9 * weight * 1e3);
    // The platform hangs from the legs: every leg is in tension.
    QVERIFY(f.maxCoeff() < 0.0);
}

void TestDrive::cuttingForceFromSpecificForce()
{
    // F_t = k_c a_p f_z z a_e / (π D): 700 N/mm² · 2 mm · 0.05 mm · 2 · 3 mm / (π · 6 mm).
    MachineModel m = defaultMachine();
    m.load.specificCuttingForceNPerMm2 = 700.0;
    m.load.depthOfCutMm = 2.0;
    m.load.feedPerToothMm = 0.05;
    m.load.teeth = 2;
    m.load.widthOfCutMm = 3.0;
    m.load.toolDiameterMm = 6.0;
    const StaticLoad load(m);
    const double expected = 700.0 * 2.0 * 0.05 * 2.0 * 3.0 / (M_PI * 6.0);
    QVERIFY(std::abs(load.specificCuttingForceN() - expected) < 1e-12);
    const Eigen::Vector3d feed(0.6, 0.8, 0.0);
    QVERIFY((load.cuttingForce(feed) + expected * feed).norm() < 1e-12); // against the feed
    // Through the legs: the forces balance the cutting force on the tip.
    const LegGeometry g = legGeometry(m);
    const LegVector f = load.legForces(g, m.home, m.toolOffset, feed, true);
    LegFrame frame;
    inverseKinematics(g, m.home, &frame);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < kLegCount; ++i)
        sum += f[i] * frame.leg[i].normalized();
    QVERIFY((sum + load.cuttingForce(feed)).norm() < 1e-9);
}

void TestDrive::piRemovesConstantLoadError()
{
    // A constant load torque the controller does not feed forward (voltage feed-forward off)
    // steps on at the start: the integrators take the error to zero.
    MachineModel m = idealMachine();
    m.drive.loadTorqueNm = 0.3; // ≈ 250 N of thrust on every leg
    m.control.voltageFeedForward = false;
    const auto samples = run(m, planText("G4 P40\nM2\n", m));
    const double early = maxLegError(samples, 0.0, 0.5);
    QVERIFY2(early > 1e-3, qPrintable(QString::number(early))); // the load is felt
    // What is left decays with the PI's slow mode, the zero at −K_i/K_p of the length loop:
    // by e^{−5 K_i / K_p} every 5 s, on to zero.
    const double perWindow = std::exp(-5.0 * m.control.lengthKi / m.control.lengthKp);
    double previous = maxLegError(samples, 5.0, 10.0);
    for (double t = 10.0; t < 40.0; t += 5.0) {
        const double e = maxLegError(samples, t, t + 5.0);
        QVERIFY2(std::abs(e / previous / perWindow - 1.0) < 0.02,
                 qPrintable(QString::number(e / previous / perWindow)));
        previous = e;
    }
    QVERIFY2(previous < 3e-3 * early, qPrintable(QString::number(previous)));
}

void TestDrive::quantisationAloneStaysWithinOneLsb()
{
    // Only a 10-bit ADC over the 250 mm stroke (0.244 mm per step). Once the limit cycle has
    // settled in the dwell, the true leg stays within one step of its set point.
    MachineModel m = idealMachine();
    m.sensor.adcBits = 10;
    const double lsb = 250.0 / 1023.0;
    const auto samples = run(m, planText("G1 X12.3 Y-4.1 Z470 F300\nG4 P4\nM2\n", m));
    double moveEnd = 0.0;
    for (const ControlSample &s : samples)
        if (s.feedScale > 0.0 && s.rateDesired.cwiseAbs().maxCoeff() > 0.0)
            moveEnd = s.time;
    const double settled = maxLegError(samples, moveEnd + 1.5, moveEnd + 4.0);
    QVERIFY2(settled <= 1.0 * lsb, qPrintable(QString::number(settled / lsb)));
    QVERIFY2(settled > 0.05 * lsb, qPrintable(QString::number(settled / lsb))); // it is felt
}

void TestDrive::backlashReversalErrorIsItsWidth()
{
    // Down and straight back up: every leg reverses at the bottom. The leg stands in the gap
    // while the motor crosses it. With feed-forward alone (no feedback) the motor follows the
    // plan and the leg ends up the gap's width behind; the feedback recovers part of it while
    // the motor crosses; compensation drives the motor across the gap by feed-forward.
    const double b = 0.1;
    const std::string program = "G1 Z460 F300\nG1 Z500\nM2\n";
    const auto traj = planText(program, idealMachine());
    double reversal = 0.0;
    for (const ControlSample &s : run(idealMachine(), traj))
        if (s.line == 2 && reversal == 0.0)
            reversal = s.time;
    QVERIFY(reversal > 1.0);
    auto lostMotion = [&](bool feedback, double compensation) {
        MachineModel m = idealMachine();
        m.drive.backlashMm = b;
        m.control.backlashCompensationMm = compensation;
        if (!feedback)
            m.control.lengthKp = m.control.lengthKi = m.control.rateKp = m.control.rateKi = 0.0;
        return reversalError(run(m, traj), reversal, reversal + 2.0);
    };
    MachineModel open = idealMachine();
    open.control.lengthKp = open.control.lengthKi = open.control.rateKp = open.control.rateKi = 0;
    const double base = reversalError(run(open, traj), reversal, reversal + 2.0);
    QVERIFY2(base < 0.01 * b, qPrintable(QString::number(base)));

    const double feedForwardOnly = lostMotion(false, 0.0);
    QVERIFY2(std::abs(feedForwardOnly - b) < 0.02 * b,
             qPrintable(QString::number(feedForwardOnly)));
    const double closedLoop = lostMotion(true, 0.0);
    QVERIFY2(closedLoop > 0.5 * b && closedLoop < b, qPrintable(QString::number(closedLoop / b)));
    const double compensated = lostMotion(true, b);
    QVERIFY2(compensated < 0.3 * closedLoop, qPrintable(QString::number(compensated / b)));
    const double compensatedOpen = lostMotion(false, b);
    QVERIFY2(compensatedOpen < 0.25 * b, qPrintable(QString::number(compensatedOpen / b)));
}

void TestDrive::noiseReachesTheRateAsTheDifferenceFormulaSays()
{
    // White reading noise σ: the rate (r_k − r_{k−1}) / T has σ_rate = √2 σ / T.
    SensorParameters p;
    p.noiseStdDevMm = 0.01;
    p.seed = 7;
    const double T = 1e-3;
    LegSensor sensor(p, defaultMachine().actuators, T);
    QVERIFY(!sensor.ideal());
    const LegVector l = LegVector::Constant(600.0);
    sensor.reset(l);
    const int n = 200000;
    double previous = sensor.read(l)[2], sum = 0.0, sumSq = 0.0;
    for (int k = 0; k < n; ++k) {
        const double r = sensor.read(l)[2];
        const double rate = (r - previous) / T;
        previous = r;
        sum += rate;
        sumSq += rate * rate;
    }
    const double sigmaRate = std::sqrt(sumSq / n - (sum / n) * (sum / n));
    const double predicted = std::sqrt(2.0) * 0.01 / T; // 14.1 mm/s
    QVERIFY2(std::abs(sigmaRate / predicted - 1.0) < 0.01,
             qPrintable(QString::number(sigmaRate / predicted)));
}

void TestDrive::antiAliasFilterReducesNoiseAsFirstOrder()
{
    // y ← y + α (x − y) on white noise of σ leaves σ √(α / (2 − α)); σ given in ADC steps of a
    // fine (24-bit) converter.
    SensorParameters p;
    p.adcBits = 24;
    p.noiseLsb = 2000.0;
    p.antiAliasHz = 100.0;
    const double T = 1e-3;
    LegSensor sensor(p, defaultMachine().actuators, T);
    const double sigma = 2000.0 * 250.0 / (std::ldexp(1.0, 24) - 1.0);
    QVERIFY(std::abs(sensor.noiseMm(0) - sigma) < 1e-15);
    const LegVector l = LegVector::Constant(600.0);
    sensor.reset(l);
    const int n = 200000;
    double sum = 0.0, sumSq = 0.0;
    for (int k = 0; k < n; ++k) {
        const double e = sensor.read(l)[0] - 600.0;
        sum += e;
        sumSq += e * e;
    }
    const double alpha = 1.0 - std::exp(-2.0 * M_PI * 100.0 * T);
    const double predicted = sigma * std::sqrt(alpha / (2.0 - alpha));
    const double measured = std::sqrt(sumSq / n - (sum / n) * (sum / n));
    QVERIFY2(std::abs(measured / predicted - 1.0) < 0.02,
             qPrintable(QString::number(measured / predicted)));
}

void TestDrive::noiseStreamIsSeededAndNormal()
{
    NormalNoise a(5), b(5), c(6);
    double sum = 0.0, sumSq = 0.0, beyond3 = 0.0;
    bool differs = false;
    const int n = 400000;
    for (int k = 0; k < n; ++k) {
        const double x = a.next();
        QCOMPARE(x, b.next());
        differs = differs || x != c.next();
        sum += x;
        sumSq += x * x;
        beyond3 += std::abs(x) > 3.0;
    }
    QVERIFY(differs);
    QVERIFY(std::abs(sum / n) < 0.01);
    QVERIFY(std::abs(sumSq / n - 1.0) < 0.01);
    QVERIFY(std::abs(beyond3 / n - 0.0027) < 0.0005); // the normal's tails

    // The ziggurat's shape: the counts in half-σ bins from −4σ to 4σ (and the two tails) against
    // the normal's, each within 4.5 standard deviations of its binomial count (a wedge test
    // that always accepts, or a tail drawn from the wrong side, fails it).
    NormalNoise z(11);
    const int m = 2000000;
    std::vector<int> bins(18, 0);
    for (int k = 0; k < m; ++k) {
        const double x = z.next();
        bins[std::size_t(std::clamp(int(std::floor(2.0 * x)) + 9, 0, 17))] += 1;
    }
    const auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    for (int b = 0; b < 18; ++b) {
        const double lo = b == 0 ? -INFINITY : 0.5 * (b - 9), hi = b == 17 ? INFINITY : lo + 0.5;
        const double p = cdf(b == 0 ? -4.0 : hi) - cdf(b == 0 ? -INFINITY : lo);
        const double expected = p * m, sd = std::sqrt(m * p * (1.0 - p));
        QVERIFY2(std::abs(bins[std::size_t(b)] - expected) < 4.5 * sd,
                 qPrintable(QString("bin %1: %2, expected %3").arg(b).arg(bins[b]).arg(expected)));
    }
}

void TestDrive::frictionStribeckCurveIsFelt()
{
    // Dry friction the feed-forward does not know costs accuracy (most at the reversal, where
    // the breakaway torque is felt); the integrators hold it to a few micrometres.
    MachineModel m = idealMachine();
    m.drive.coulombFrictionNm = 0.02;
    m.drive.staticFrictionNm = 0.03;
    m.drive.stribeckSpeedRadPerS = 0.5;
    const auto traj = planText("G1 Z460 F300\nG1 Z500\nM2\n", m);
    const double plain = maxLegError(run(idealMachine(), traj), 0.0, 1e9);
    const double rough = maxLegError(run(m, traj), 0.0, 1e9);
    QVERIFY2(rough > 3.0 * plain && rough < 0.05, qPrintable(QString::number(rough / plain)));
}

void TestDrive::currentLimitHoldsTheCurrent()
{
    MachineModel m = idealMachine();
    m.drive.currentLimitA = 0.5;
    const auto samples = run(m, planText("G0 Z450\nM2\n", m));
    double worst = 0.0;
    for (const ControlSample &s : samples)
        worst = std::max(worst, s.current.cwiseAbs().maxCoeff());
    QVERIFY2(worst <= 0.5 + 1e-9, qPrintable(QString::number(worst)));
    double unlimited = 0.0;
    for (const ControlSample &s : run(idealMachine(), planText("G0 Z450\nM2\n", m)))
        unlimited = std::max(unlimited, s.current.cwiseAbs().maxCoeff());
    QVERIFY(unlimited > 0.6); // the limit bound
}

void TestDrive::realisticProfileStillTracks()
{
    MachineModel m = defaultMachine();
    applyFidelityProfile(m, FidelityProfile::Realistic);
    const auto traj = planExample("paper-square-reachable.nc", m);
    SimulationOptions o;
    o.holdAtProgramStops = false;
    MachineSimulation sim(m, traj, o);
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Finished); // no trip at the 1 mm following error limit
    const Metrics r = sim.metrics();
    QVERIFY2(r.maxTipErrorMm > 0.05 && r.maxTipErrorMm < 1.0,
             qPrintable(QString::number(r.maxTipErrorMm)));
    QVERIFY(r.rmsTipErrorMm > 0.0 && r.rmsTipErrorMm <= r.maxTipErrorMm);
    QVERIFY(r.maxTipErrorLine > 0);
}

void TestDrive::budgetRunsEachEffectAlone()
{
    // A machine with backlash alone: its row is the "all" row, bit for bit; the ideal row is the
    // plain simulation.
    MachineModel m = idealMachine();
    m.drive.backlashMm = 0.05;
    const auto traj = planExample("paper-square-reachable.nc", m);
    SimulationOptions o;
    o.holdAtProgramStops = false;
    const AccuracyBudget b = accuracyBudget(m, traj, o);
    QCOMPARE(b.rows.size(), std::size_t(3));
    QCOMPARE(b.rows[2].effect, std::string("backlash"));
    QCOMPARE(b.rows[2].maxTipErrorMm, b.rows[1].maxTipErrorMm);
    QCOMPARE(b.rows[2].rmsTipErrorMm, b.rows[1].rmsTipErrorMm);
    MachineSimulation plain(idealMachine(), traj, o);
    plain.runToEnd();
    QCOMPARE(b.rows[0].maxTipErrorMm, plain.metrics().maxTipErrorMm);
    QVERIFY(b.rows[2].maxTipErrorMm > 10.0 * b.rows[0].maxTipErrorMm);
    QVERIFY(b.rows[2].worstLine > 0);

    // Noise alone, given in ADC steps, becomes millimetres of that ADC; the filters stay on.
    MachineModel r = defaultMachine();
    applyFidelityProfile(r, FidelityProfile::Realistic);
    const MachineModel noise = withEffectAlone(r, Effect::Noise);
    QCOMPARE(noise.sensor.adcBits, 0);
    QCOMPARE(noise.sensor.noiseStdDevMm, 0.5 * 250.0 / 1023.0);
    QCOMPARE(noise.sensor.rateFilterHz, r.sensor.rateFilterHz);
    QCOMPARE(noise.drive.backlashMm, 0.0);
    QCOMPARE(noise.load.massKg, 0.0);
    for (int e = 0; e < kEffectCount; ++e)
        QVERIFY2(hasEffect(r, Effect(e))
                     == (Effect(e) != Effect::Calibration && Effect(e) != Effect::LoadTorque),
                 effectName(Effect(e)));
}

void TestDrive::plantStepsMatchTheReference_data()
{
    // ARCHITECTURE.md §5, "Plant steps": the linear drive's one exact step per period is the
    // reference's ten to rounding (measured: 7e-12 mm); the non-linear drive's fewer steps (six
    // for the realistic friction) hold friction, the current limit and the dead band over longer
    // steps, which moves the legs by 2e-5 mm at most. The bounds are the tolerance argued there;
    // they fail for a period 1e-9 too long (2e-10 mm) and for two steps instead of six (8e-5 mm).
    QTest::addColumn<QString>("program");
    QTest::addColumn<bool>("realistic");
    QTest::addColumn<bool>("sensor");
    QTest::addColumn<int>("steps");
    QTest::addColumn<double>("legBoundMm");
    QTest::addColumn<double>("tipBoundMm");
    // The tip's bound is the FK's tolerance (1e-9 mm per leg) through the Jacobian, not the
    // plant's. With the sensor the loop is chaotic at the ADC's step: the samples part like
    // another noise seed's, so only the RMS tip error is compared (within 3 %).
    QTest::newRow("ideal square") << "paper-square-reachable.nc" << false << false << 10 << 1e-10
                                  << 1e-8;
    QTest::newRow("ideal five-axis")
        << "five-axis-tilt.nc" << false << false << 10 << 1e-10 << 1e-8;
    QTest::newRow("drive train square")
        << "paper-square-reachable.nc" << true << false << 6 << 5e-5 << 5e-5;
    QTest::newRow("drive train five-axis")
        << "five-axis-tilt.nc" << true << false << 6 << 5e-5 << 5e-5;
    QTest::newRow("realistic square")
        << "paper-square-reachable.nc" << true << true << 6 << 0.0 << 0.0;
}

void TestDrive::plantStepsMatchTheReference()
{
    QFETCH(QString, program);
    QFETCH(bool, realistic);
    QFETCH(bool, sensor);
    QFETCH(int, steps);
    QFETCH(double, legBoundMm);
    QFETCH(double, tipBoundMm);
    MachineModel m = defaultMachine();
    if (realistic)
        applyFidelityProfile(m, FidelityProfile::Realistic);
    if (!sensor) // the drive train and the load alone: the sensor's ADC would amplify any change
        m.sensor = SensorParameters{};
    const auto traj = planExample(program.toStdString(), m);
    {
        SimulationOptions o, r;
        r.referencePlant = true;
        QCOMPARE(MachineSimulation(m, traj, o).plantSteps(), steps);
        QCOMPARE(MachineSimulation(m, traj, r).plantSteps(), 10);
    }
    const auto fast = run(m, traj), reference = run(m, traj, true);
    QCOMPARE(fast.size(), reference.size());
    if (sensor) {
        const auto rms = [](const std::vector<ControlSample> &samples) {
            double sum = 0.0;
            for (const ControlSample &s : samples)
                sum += s.tipErrorMm * s.tipErrorMm;
            return std::sqrt(sum / double(samples.size()));
        };
        const double a = rms(fast), b = rms(reference);
        qInfo("RMS tip error %.5f mm, reference %.5f mm", a, b);
        QVERIFY2(std::abs(a - b) <= 0.03 * b, qPrintable(QString::number(a / b)));
        return;
    }
    double leg = 0.0, tip = 0.0;
    for (std::size_t k = 0; k < fast.size(); ++k) {
        leg = std::max(leg,
                       (fast[k].lengthActual - reference[k].lengthActual).cwiseAbs().maxCoeff());
        tip = std::max(tip, std::abs(fast[k].tipErrorMm - reference[k].tipErrorMm));
    }
    qInfo("%s: legs differ by at most %.3g mm, the tool tip's error by %.3g mm",
          qPrintable(program), leg, tip);
    QVERIFY2(leg <= legBoundMm, qPrintable(QString::number(leg)));
    QVERIFY2(tip <= tipBoundMm, qPrintable(QString::number(tip)));
    QVERIFY(leg > 0.0); // it is another scheme (else this test would test nothing)
}

void TestDrive::plantStepsStopAtTheSameEndStop()
{
    // Near an end stop the linear drive's one step gives way to the reference steps: the same
    // alarm at the same step as the reference.
    MachineModel m = defaultMachine();
    const auto traj = planText("G0 X0 Y0 Z200\nM2\n", m);
    SimulationOptions o, r;
    o.followingErrorLimitMm = r.followingErrorLimitMm = 0.0;
    r.referencePlant = true;
    MachineSimulation fast(m, traj, o), reference(m, traj, r);
    fast.runToEnd();
    reference.runToEnd();
    QCOMPARE(fast.state(), MachineState::Alarm);
    QCOMPARE(fast.alarm().code, std::string("end-stop"));
    QCOMPARE(fast.stepCount(), reference.stepCount());
    QCOMPARE(fast.alarm().actuator, reference.alarm().actuator);
}

QTEST_GUILESS_MAIN(TestDrive)
#include "tst_drive.moc"
