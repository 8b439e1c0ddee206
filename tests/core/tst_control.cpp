// Control simulation: the plant against Equation 17's analytic solution, the tuned cascade,
// tracking on the paper's square, determinism, feed hold / single block / override / stop,
// the following-error trip and the metrics.

#include "hexamill/control/dc_motor.h"
#include "hexamill/control/metrics_json.h"
#include "hexamill/control/simulation.h"
#include "hexamill/control/tuning.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/validate/validator.h"
#include "testutil.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <cstring>
#include <random>

using namespace hexamill;
using namespace hexamill::control;

namespace {

std::shared_ptr<const motion::Trajectory> planFile(const std::string &name, bool paper = false,
                                                   const MachineModel &m = defaultMachine())
{
    const std::string text = test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/" + name);
    gcode::ParseOptions o = validate::parseOptionsFor(m);
    o.fileName = name;
    auto prog = std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
    motion::PlanOptions po;
    po.paperMode = paper;
    return motion::planTrajectory(prog, m, po).trajectory;
}

std::shared_ptr<const motion::Trajectory> planText(const std::string &text,
                                                   const MachineModel &m = defaultMachine())
{
    auto prog
        = std::make_shared<gcode::Program>(gcode::parseProgram(text, validate::parseOptionsFor(m)));
    return motion::planTrajectory(prog, m).trajectory;
}

bool sameSample(const ControlSample &a, const ControlSample &b)
{
    auto eq = [](const LegVector &x, const LegVector &y) {
        return std::memcmp(x.data(), y.data(), sizeof(double) * 6) == 0;
    };
    return a.time == b.time && a.plannedTime == b.plannedTime && a.feedScale == b.feedScale
           && a.line == b.line && a.state == b.state && eq(a.lengthDesired, b.lengthDesired)
           && eq(a.lengthActual, b.lengthActual) && eq(a.rateActual, b.rateActual)
           && eq(a.voltage, b.voltage) && eq(a.current, b.current) && a.tipErrorMm == b.tipErrorMm;
}

} // namespace

class TestControl : public QObject
{
    Q_OBJECT

private slots:
    void matrixExponentialOfDiagonal();
    void openLoopStepMatchesEquation17();
    void noLoadSpeedAt24V();
    void feedForwardInvertsTheModel();
    void shippedGainsMeetTheDesignRules();
    void tuningReproducesShippedGains();
    void tracksThePaperSquare();
    void paperModeLags();
    void voltageNeverExceedsSupply();
    void pausedRunEqualsUninterruptedRun();
    void feedHoldDeceleratesOnThePath();
    void singleBlockStopsAtBlockEnds();
    void feedOverride();
    void stopEndsTheProgram();
    void followingErrorTripsAndLatches();
    void endStopTrips();
    void programStopHolds();
    void sensorModelIsReproducible();
    void csvMatchesMetrics();
};

void TestControl::matrixExponentialOfDiagonal()
{
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3, 3);
    m.diagonal() << -3.0, 0.5, 20.0;
    const Eigen::MatrixXd e = matrixExponential(m);
    QVERIFY(std::abs(e(0, 0) - std::exp(-3.0)) < 1e-15);
    QVERIFY(std::abs(e(2, 2) / std::exp(20.0) - 1.0) < 1e-13);
    QVERIFY(std::abs(e(0, 1)) < 1e-300);
    // A rotation generator: exp gives cos/sin.
    Eigen::MatrixXd r(2, 2);
    r << 0.0, -1.3, 1.3, 0.0;
    const Eigen::MatrixXd er = matrixExponential(r);
    QVERIFY(std::abs(er(0, 0) - std::cos(1.3)) < 1e-15);
    QVERIFY(std::abs(er(1, 0) - std::sin(1.3)) < 1e-15);
}

void TestControl::openLoopStepMatchesEquation17()
{
    // ω(s)/V(s) = K_t / ((L s + R)(J s + B) + K_t K_v): second order, no zero. Its unit step
    // response from rest is ω_ss (1 − e^{−σt}(cos ω_d t + σ/ω_d sin ω_d t)) for the complex
    // poles −σ ± iω_d, computed here by hand from the parameters.
    const DriveParameters &d = defaultMachine().drive;
    const MotorParameters &m = d.motor;
    const double a2 = m.inductanceH * m.inertiaKgM2;
    const double a1 = m.inductanceH * m.viscousFrictionNmsPerRad + m.resistanceOhm * m.inertiaKgM2;
    const double a0 = m.resistanceOhm * m.viscousFrictionNmsPerRad
                      + m.torqueConstantNmPerA * m.backEmfConstantVsPerRad;
    const std::complex<double> root
        = (-a1 + std::sqrt(std::complex<double>(a1 * a1 - 4 * a2 * a0))) / (2 * a2);
    const double sigma = -root.real(), wd = root.imag();
    QVERIFY(wd > 0.0); // the paper's motor is underdamped
    const double v = 24.0;
    const double wss = m.torqueConstantNmPerA * v / a0;
    const DiscreteDrive dd = discretize(DriveSystem::fromDrive(d), 1e-4);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double worst = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        x = dd.phi * x + dd.gammaU * v;
        const double t = k * 1e-4;
        const double w
            = wss * (1 - std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t)));
        worst = std::max(worst, std::abs(x[1] - w) / wss);
    }
    QVERIFY2(worst < 1e-3, qPrintable(QString::number(worst))); // within 0.1 %
    QVERIFY(std::abs(x[1] / wss - 1.0) < 1e-3);
    // Time constants: the decay rate σ and the ringing ω_d show up where expected.
    QVERIFY(std::abs(sigma - a1 / (2 * a2)) < 1e-9 * sigma);
}

void TestControl::noLoadSpeedAt24V()
{
    const DriveParameters &d = defaultMachine().drive;
    const double legSpeed = steadySpeedRadPerS(d, 24.0) * d.screwLeadMmPerRad;
    QCOMPARE(QString::number(legSpeed, 'f', 1), QStringLiteral("29.1"));
    // And the discrete plant gets there.
    const DiscreteDrive dd = discretize(DriveSystem::fromDrive(d), 1e-4);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 20000; ++k)
        x = dd.phi * x + dd.gammaU * 24.0;
    QVERIFY(std::abs(x[1] * d.screwLeadMmPerRad - legSpeed) < 1e-9);
    QVERIFY(std::abs(x[2] - (legSpeed * 2.0 - 0.0)) < legSpeed * 0.02); // ~2 s of travel
}

void TestControl::feedForwardInvertsTheModel()
{
    const DriveParameters &d = defaultMachine().drive;
    // At constant speed the feed-forward voltage gives exactly that speed in steady state.
    const double v = feedForwardVoltage(d, 20.0, 0.0, 0.0);
    QVERIFY(std::abs(steadySpeedRadPerS(d, v) * d.screwLeadMmPerRad - 20.0) < 1e-12);
}

void TestControl::shippedGainsMeetTheDesignRules()
{
    const MachineModel &m = defaultMachine();
    const TuningRules rules;
    const LoopAnalysis rate = analyseRateLoop(m, m.control.rateKp, m.control.rateKi);
    const LoopAnalysis length = analyseLengthLoop(m, m.control.lengthKp, m.control.lengthKi);
    QVERIFY(meetsRules(rate, rules));
    QVERIFY(meetsRules(length, rules));
    QVERIFY(rate.gainMargin >= 2.0 && length.gainMargin >= 2.0);
    // A loop that is too aggressive is rejected by the same rules.
    QVERIFY(!meetsRules(analyseRateLoop(m, 20.0, 5000.0), rules));
}

void TestControl::tuningReproducesShippedGains()
{
    const ControllerParameters tuned = tuneCascade(defaultMachine());
    const ControllerParameters &shipped = defaultMachine().control;
    // The machine file holds the tuner's result to 3 significant digits.
    auto close = [](double a, double b) { return std::abs(a - b) <= 0.01 * std::abs(b) + 1e-12; };
    QVERIFY2(close(tuned.rateKp, shipped.rateKp), qPrintable(QString::number(tuned.rateKp)));
    QVERIFY2(close(tuned.rateKi, shipped.rateKi), qPrintable(QString::number(tuned.rateKi)));
    QVERIFY2(close(tuned.lengthKp, shipped.lengthKp), qPrintable(QString::number(tuned.lengthKp)));
    QVERIFY2(close(tuned.lengthKi, shipped.lengthKi), qPrintable(QString::number(tuned.lengthKi)));
}

void TestControl::tracksThePaperSquare()
{
    SimulationOptions o;
    o.holdAtProgramStops = false;
    MachineSimulation sim(defaultMachine(), planFile("paper-square-reachable.nc"), o);
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Finished);
    const Metrics m = sim.metrics();
    QVERIFY2(m.overall.maxAbsErrorMm <= 0.01, qPrintable(QString::number(m.overall.maxAbsErrorMm)));
    QVERIFY2(m.maxTipErrorMm <= 0.02, qPrintable(QString::number(m.maxTipErrorMm)));
    QVERIFY(m.cycleTimeS > 40.0 && m.cycleTimeS < 70.0);
    QVERIFY(m.samples > 40000);
}

void TestControl::paperModeLags()
{
    SimulationOptions o;
    o.paperMode = true;
    o.followingErrorLimitMm = 0.0;
    o.holdAtProgramStops = false;
    MachineSimulation paper(defaultMachine(), planFile("paper-square-reachable.nc", true), o);
    paper.runToEnd();
    const Metrics p = paper.metrics();
    // Without feed-forward a PI lags by the better part of a millimetre on this motor (the
    // paper's per-actuator figures are 0.3-0.9 mm).
    QVERIFY2(p.overall.maxAbsErrorMm > 0.3 && p.overall.maxAbsErrorMm < 3.0,
             qPrintable(QString::number(p.overall.maxAbsErrorMm)));
    QVERIFY(p.overall.meanAbsErrorMm > 0.05);
}

void TestControl::voltageNeverExceedsSupply()
{
    for (const char *f : {"paper-square-reachable.nc", "five-axis-tilt.nc", "rate-limit.nc"}) {
        for (bool paper : {false, true}) {
            SimulationOptions o;
            o.paperMode = paper;
            o.followingErrorLimitMm = 0.0;
            o.holdAtProgramStops = false;
            MachineSimulation sim(defaultMachine(), planFile(f, paper), o);
            sim.start();
            ControlSample s;
            while (sim.state() != MachineState::Finished && sim.state() != MachineState::Alarm) {
                sim.step(&s);
                QVERIFY(s.voltage.cwiseAbs().maxCoeff() <= defaultMachine().drive.supplyVoltageV);
            }
        }
    }
}

void TestControl::pausedRunEqualsUninterruptedRun()
{
    const auto traj = planFile("five-axis-tilt.nc");
    SimulationOptions o;
    MachineSimulation a(defaultMachine(), traj, o), b(defaultMachine(), traj, o);
    a.start();
    b.start();
    std::vector<ControlSample> ref;
    ControlSample s;
    while (a.state() != MachineState::Finished) {
        a.step(&s);
        ref.push_back(s);
    }
    // b is stepped in random bursts with "pauses" in between (nothing happens to it then:
    // the GUI freezing a run is exactly that), and its state queried all the time.
    std::mt19937_64 rng(17);
    std::uniform_int_distribution<int> burst(1, 500);
    std::size_t k = 0;
    while (b.state() != MachineState::Finished) {
        const int n = burst(rng);
        for (int i = 0; i < n && b.state() != MachineState::Finished; ++i) {
            b.step(&s);
            QVERIFY(k < ref.size());
            QVERIFY2(sameSample(s, ref[k]), qPrintable(QString::number(k)));
            ++k;
        }
        (void) b.metrics();
        (void) b.plannedTime();
    }
    QCOMPARE(k, ref.size());
    const Metrics ma = a.metrics(), mb = b.metrics();
    QCOMPARE(std::memcmp(&ma.overall, &mb.overall, sizeof(ActuatorMetrics)), 0);

    // Commands at the same steps give the same run, however they arrive.
    auto scripted = [&](int seed) {
        MachineSimulation c(defaultMachine(), traj, o);
        c.start();
        std::vector<ControlSample> out;
        ControlSample x;
        std::mt19937_64 r(seed);
        for (std::uint64_t n = 0; c.state() != MachineState::Finished && n < 400000; ++n) {
            if (n == 3000)
                c.feedHold();
            if (n == 4000)
                c.resume();
            if (n == 6000)
                c.setFeedOverride(0.5);
            if (n == 9000)
                c.setFeedOverride(1.5);
            c.step(&x);
            out.push_back(x);
            (void) r();
        }
        return out;
    };
    const auto r1 = scripted(1), r2 = scripted(2);
    QCOMPARE(r1.size(), r2.size());
    for (std::size_t i = 0; i < r1.size(); ++i)
        QVERIFY(sameSample(r1[i], r2[i]));
}

void TestControl::feedHoldDeceleratesOnThePath()
{
    const auto traj = planFile("paper-square-reachable.nc");
    MachineSimulation sim(defaultMachine(), traj, {});
    sim.start();
    ControlSample s;
    for (int i = 0; i < 20000; ++i)
        sim.step(&s); // well into the square
    QVERIFY(s.feedScale > 0.99);
    const double tauAtHold = sim.plannedTime();
    sim.feedHold();
    double previousScale = s.feedScale;
    int steps = 0;
    const ActuatorLimits &lim = defaultMachine().actuators[0];
    while (sim.state() != MachineState::Held && steps < 5000) {
        sim.step(&s);
        ++steps;
        // The scale only falls, the set points stay on the planned path, no leg speeds up
        // past its limit.
        QVERIFY(s.feedScale <= previousScale + 1e-15);
        previousScale = s.feedScale;
        motion::TrajectoryCursor c;
        motion::TrajectorySample planned;
        traj->sample(s.plannedTime, planned, c);
        QVERIFY((planned.length - s.lengthDesired).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY(s.rateDesired.cwiseAbs().maxCoeff() <= lim.maxVelocityMmPerS * (1 + 1e-9));
    }
    QCOMPARE(sim.state(), MachineState::Held);
    QVERIFY(steps > 10 && steps < 1000); // decelerates, not a jump
    QVERIFY(sim.plannedTime() > tauAtHold);
    // Held: the planned position stays put.
    const double heldTau = sim.plannedTime();
    for (int i = 0; i < 500; ++i)
        sim.step(&s);
    QCOMPARE(sim.plannedTime(), heldTau);
    QVERIFY(s.rateActual.cwiseAbs().maxCoeff() < 1e-3);
    sim.resume();
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Finished);
    QVERIFY(sim.metrics().overall.maxAbsErrorMm < 0.02);
}

void TestControl::singleBlockStopsAtBlockEnds()
{
    const auto traj = planFile("paper-square-reachable.nc");
    MachineSimulation sim(defaultMachine(), traj, {});
    sim.setSingleBlock(true);
    sim.start();
    QCOMPARE(sim.state(), MachineState::Stepping);
    ControlSample s;
    std::vector<std::uint32_t> heldLines;
    for (int guard = 0; guard < 200 && sim.state() != MachineState::Finished; ++guard) {
        while (sim.state() == MachineState::Stepping || sim.state() == MachineState::Running)
            sim.step(&s);
        if (sim.state() == MachineState::Held) {
            heldLines.push_back(s.line);
            // Held exactly at the end of a block.
            const auto &pieces = traj->pieces();
            bool atEnd = false;
            for (std::size_t p = 0; p < pieces.size(); ++p)
                atEnd = atEnd || std::abs(pieces[p].t1() - sim.plannedTime()) < 1e-9;
            QVERIFY(atEnd);
            sim.stepBlock();
        }
    }
    QCOMPARE(sim.state(), MachineState::Finished);
    QVERIFY2(heldLines.size() >= 6, qPrintable(QString::number(heldLines.size())));
}

void TestControl::feedOverride()
{
    const auto traj = planFile("paper-square-reachable.nc");
    auto run = [&](double k) {
        MachineSimulation sim(defaultMachine(), traj, {});
        sim.setFeedOverride(k);
        sim.start();
        ControlSample s;
        double maxRate = 0.0;
        while (sim.state() != MachineState::Finished && sim.state() != MachineState::Alarm) {
            sim.step(&s);
            maxRate = std::max(maxRate, s.rateDesired.cwiseAbs().maxCoeff());
        }
        return std::make_pair(sim.metrics().cycleTimeS, maxRate);
    };
    const auto normal = run(1.0), slow = run(0.5), fast = run(2.0);
    QVERIFY(slow.first > 1.5 * normal.first);
    QVERIFY(fast.first < normal.first); // the feed-bound square speeds up...
    // ...but no leg is ever asked for more than its speed limit.
    QVERIFY(fast.second <= defaultMachine().actuators[0].maxVelocityMmPerS * (1 + 1e-9));
}

void TestControl::stopEndsTheProgram()
{
    MachineSimulation sim(defaultMachine(), planFile("paper-square-reachable.nc"), {});
    sim.start();
    for (int i = 0; i < 15000; ++i)
        sim.step();
    sim.stop();
    QCOMPARE(sim.state(), MachineState::Stopping);
    for (int i = 0; i < 2000 && sim.state() != MachineState::Finished; ++i)
        sim.step();
    QCOMPARE(sim.state(), MachineState::Finished);
    QVERIFY(sim.aborted());
    QVERIFY(sim.plannedTime() < sim.trajectory().duration());
    sim.reset();
    QCOMPARE(sim.state(), MachineState::Idle);
    QCOMPARE(sim.plannedTime(), 0.0);
    QCOMPARE(sim.time(), 0.0);
}

void TestControl::followingErrorTripsAndLatches()
{
    // The paper's set-up cannot follow a feed beyond what the legs give: it trips.
    SimulationOptions o;
    o.paperMode = true;
    o.holdAtProgramStops = false;
    MachineSimulation sim(defaultMachine(), planFile("rate-limit.nc", true), o);
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Alarm);
    QVERIFY(sim.alarm().active);
    QCOMPARE(sim.alarm().code, std::string("following-error"));
    QVERIFY(sim.alarm().actuator >= 0);
    QVERIFY(sim.alarm().line > 0);
    QVERIFY(sim.alarm().message.find("following error") != std::string::npos);
    // Latched: commands do nothing until reset.
    sim.start();
    sim.resume();
    sim.step();
    QCOMPARE(sim.state(), MachineState::Alarm);
    sim.reset();
    QCOMPARE(sim.state(), MachineState::Idle);
    QVERIFY(!sim.alarm().active);
    // The default set-up follows the same program.
    SimulationOptions d;
    d.holdAtProgramStops = false;
    MachineSimulation ok(defaultMachine(), planFile("rate-limit.nc"), d);
    ok.runToEnd();
    QCOMPARE(ok.state(), MachineState::Finished);
}

void TestControl::endStopTrips()
{
    // A trajectory beyond the stroke (validation would refuse it; the plant stops anyway).
    const auto traj = planText("G0 X0 Y0 Z200\nM2\n");
    SimulationOptions o;
    o.followingErrorLimitMm = 0.0;
    MachineSimulation sim(defaultMachine(), traj, o);
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Alarm);
    QCOMPARE(sim.alarm().code, std::string("end-stop"));
}

void TestControl::programStopHolds()
{
    const auto traj = planText("G0 X0 Y0 Z450\nM0\nG0 Z400\nM2\n");
    MachineSimulation sim(defaultMachine(), traj, {});
    sim.start();
    while (sim.state() == MachineState::Running)
        sim.step();
    QCOMPARE(sim.state(), MachineState::Held);
    sim.resume();
    sim.runToEnd();
    QCOMPARE(sim.state(), MachineState::Finished);
}

void TestControl::sensorModelIsReproducible()
{
    MachineModel m = defaultMachine();
    m.sensor.noiseStdDevMm = 0.002;
    m.sensor.adcBits = 16;
    m.sensor.seed = 42;
    const auto traj = planFile("paper-square-reachable.nc", false, m);
    auto run = [&](std::uint64_t seed) {
        MachineModel mm = m;
        mm.sensor.seed = seed;
        MachineSimulation sim(mm, traj, {});
        sim.start();
        ControlSample s;
        std::vector<double> readings;
        for (int i = 0; i < 3000; ++i) {
            sim.step(&s);
            readings.push_back(s.lengthMeasured[0]);
        }
        return readings;
    };
    const auto a = run(42), b = run(42), c = run(43);
    QVERIFY(a == b);
    QVERIFY(a != c);
    // Readings sit on the ADC grid.
    const double q = (740.0 - 490.0) / 65535.0;
    for (double r : a)
        QVERIFY(std::abs(std::remainder(r - 490.0, q)) < 1e-9);
}

void TestControl::csvMatchesMetrics()
{
    MachineSimulation sim(defaultMachine(), planFile("five-axis-tilt.nc"), {});
    sim.start();
    ControlSample s;
    std::string csv = csvHeader();
    while (sim.state() != MachineState::Finished) {
        sim.step(&s);
        appendCsvRow(csv, s);
    }
    // Recompute actuator 1's mean signed error from the CSV's running rows.
    double sum = 0.0;
    std::size_t n = 0, rows = 0;
    std::size_t pos = csv.find('\n') + 1;
    while (pos < csv.size()) {
        const std::size_t end = csv.find('\n', pos);
        const std::string row = csv.substr(pos, end - pos);
        pos = end + 1;
        ++rows;
        std::vector<std::string> f;
        std::size_t a = 0, b;
        while ((b = row.find(',', a)) != std::string::npos) {
            f.push_back(row.substr(a, b - a));
            a = b + 1;
        }
        f.push_back(row.substr(a));
        QCOMPARE(f.size(), std::size_t(4 + 6 * 8 + 1));
        if (f[3] == "running") {
            sum += std::stod(f[6]);
            ++n;
        }
    }
    QCOMPARE(rows, std::size_t(sim.stepCount()));
    QVERIFY(std::abs(sum / n - sim.metrics().legs[0].meanErrorMm) < 1e-12);
    const std::string json = metricsToJson(sim.metrics(), sim.alarm(), false, "x.nc");
    QVERIFY(json.find("\"maxTipErrorMm\"") != std::string::npos);
}

QTEST_GUILESS_MAIN(TestControl)
#include "tst_control.moc"
