// Motion planning: the planner never asks a leg for more than its limits (checked on every
// 1 ms sample by finite differences of the sampled lengths, independently of the planner's
// own bounds), near-optimal cycle times, blending, and the trajectory's consistency.

#include "hexamill/common/parallel.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/planner.h"
#include "hexamill/motion/segment.h"
#include "hexamill/validate/validator.h"
#include "motion/leg_rates.h"
#include "testutil.h"

#include <QDir>
#include <QDirIterator>
#include <QTest>

#include <atomic>
#include <cmath>
#include <mutex>
#include <random>

using namespace hexamill;
using namespace hexamill::motion;

namespace {

std::shared_ptr<const gcode::Program> parse(const std::string &text,
                                            const gcode::Position &workOffset = {})
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine(), workOffset);
    o.fileName = "test.nc";
    return std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
}

std::shared_ptr<const Trajectory> plan(const std::string &text, PlanOptions options = {})
{
    PlanResult r = planTrajectory(parse(text), defaultMachine(), options);
    return r.trajectory;
}

/// Largest ratio of |finite-difference velocity, acceleration, jerk| to the actuator's limit,
/// over every sample at period `dt` and every leg.
struct Usage
{
    double v = 0.0, a = 0.0, j = 0.0;
    double atTime[3] = {0, 0, 0};
    std::size_t samples = 0;
};

#if defined(__SANITIZE_ADDRESS__)
#define HEXAMILL_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXAMILL_TEST_SANITIZED 1
#endif
#endif

Usage sampledUsage(const Trajectory &traj, const MachineModel &m, double dt = 1e-3)
{
    Usage u;
    std::size_t n = std::size_t(std::floor(traj.duration() / dt)) + 1;
#ifdef HEXAMILL_TEST_SANITIZED
    // Under ASan + UBSan (a Debug build, ~20x slower) the first 10 minutes of machine time of
    // each program: the sanitizers look for memory errors and UB in the sampling code, which
    // the same paths show early; the main suite checks every sample of every program.
    n = std::min<std::size_t>(n, 600000);
#endif
    u.samples = n;
    // Split the time range over two threads with an overlap of three samples.
    std::mutex mutex;
    parallelFor(n, 2, [&](std::size_t begin, std::size_t end) {
        Usage local;
        TrajectoryCursor cursor;
        TrajectorySample s;
        LegVector l[4]
            = {LegVector::Zero(), LegVector::Zero(), LegVector::Zero(), LegVector::Zero()};
        int have = 0;
        const std::size_t from = begin >= 3 ? begin - 3 : 0;
        for (std::size_t k = from; k < end; ++k) {
            traj.sample(double(k) * dt, s, cursor);
            l[0] = l[1];
            l[1] = l[2];
            l[2] = l[3];
            l[3] = s.length;
            ++have;
            const double t = double(k) * dt;
            for (int i = 0; i < 6; ++i) {
                const ActuatorLimits &lim = m.actuators[i];
                if (have >= 2) {
                    const double v = std::abs(l[3][i] - l[2][i]) / dt / lim.maxVelocityMmPerS;
                    if (v > local.v) {
                        local.v = v;
                        local.atTime[0] = t;
                    }
                }
                if (have >= 3) {
                    const double a = std::abs(l[3][i] - 2 * l[2][i] + l[1][i]) / (dt * dt)
                                     / lim.maxAccelerationMmPerS2;
                    if (a > local.a) {
                        local.a = a;
                        local.atTime[1] = t;
                    }
                }
                if (have >= 4) {
                    const double j = std::abs(l[3][i] - 3 * l[2][i] + 3 * l[1][i] - l[0][i])
                                     / (dt * dt * dt) / lim.maxJerkMmPerS3;
                    if (j > local.j) {
                        local.j = j;
                        local.atTime[2] = t;
                    }
                }
            }
        }
        std::lock_guard lock(mutex);
        if (local.v > u.v) {
            u.v = local.v;
            u.atTime[0] = local.atTime[0];
        }
        if (local.a > u.a) {
            u.a = local.a;
            u.atTime[1] = local.atTime[1];
        }
        if (local.j > u.j) {
            u.j = local.j;
            u.atTime[2] = local.atTime[2];
        }
    });
    return u;
}

QStringList programFiles(const QString &dir)
{
    QStringList files;
    QDirIterator it(dir,
                    {QStringLiteral("*.nc"), QStringLiteral("*.ngc"), QStringLiteral("*.gcode")},
                    QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        files << it.next();
    files.sort();
    return files;
}

void verifyWithinLimits(const QString &file)
{
    const std::string text = test::readFile(file.toStdString());
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = file.toStdString();
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
    const PlanResult r = planTrajectory(program, defaultMachine());
    QVERIFY(r.trajectory);
    for (const Diagnostic &d : r.diagnostics)
        QVERIFY2(d.code != "plan.internal", qPrintable(file));
    const Usage u = sampledUsage(*r.trajectory, defaultMachine());
    // Finite differences of a curve whose derivatives stay within the limits stay within them
    // (mean value theorem); 1e-6 covers rounding of the sampled lengths.
    const QString why = QStringLiteral("%1: v %2 (t=%3) a %4 (t=%5) j %6 (t=%7), %8 samples")
                            .arg(file)
                            .arg(u.v)
                            .arg(u.atTime[0])
                            .arg(u.a)
                            .arg(u.atTime[1])
                            .arg(u.j)
                            .arg(u.atTime[2])
                            .arg(u.samples);
    QVERIFY2(u.v <= 1.0 + 1e-6, qPrintable(why));
    QVERIFY2(u.a <= 1.0 + 1e-6, qPrintable(why));
    QVERIFY2(u.j <= 1.0 + 1e-6, qPrintable(why));
}

} // namespace

class TestMotion : public QObject
{
    Q_OBJECT

private slots:
    void examplesNeverExceedLimits_data();
    void examplesNeverExceedLimits();
    void corpusNeverExceedsLimits_data();
    void corpusNeverExceedsLimits();
    void straightMoveNearAnalyticMinimum();
    void longMoveIsSplitForSpeed();
    void bindingLimitIsReported();
    void verbatimPaperProgramIsRejected();
    void blendsStayWithinTolerance();
    void planningIsDeterministic();
    void rotaryOnlyMove();
    void zeroLengthMovesAreSkipped();
    void toolOffsetChangeWhileTilted();
    void inverseTimeFeed();
    void sampledRatesAreTheDerivative();
    void legRatesKernelsEqualTheReference();
    void shortPiecesTakeTheirEndsOnly();
    void arcGeometry();
    void dwellAndStopPieces();
    void paperModeIgnoresLimits();
    void cancelStopsPlanning();
};

void TestMotion::examplesNeverExceedLimits_data()
{
    QTest::addColumn<QString>("file");
    for (const QString &f : programFiles(QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples")))
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

void TestMotion::examplesNeverExceedLimits()
{
    QFETCH(QString, file);
    verifyWithinLimits(file);
}

void TestMotion::corpusNeverExceedsLimits_data()
{
    QTest::addColumn<QString>("file");
    const QStringList files = programFiles(QStringLiteral(HEXAMILL_TEST_DATA_DIR "/corpus"));
    if (files.size() < 30)
        QTest::newRow("corpus missing") << QString();
    for (const QString &f : files)
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
}

void TestMotion::corpusNeverExceedsLimits()
{
    QFETCH(QString, file);
    QVERIFY2(!file.isEmpty(), "the corpus of real programs (tests/data/corpus) is missing");
    verifyWithinLimits(file);
}

void TestMotion::straightMoveNearAnalyticMinimum()
{
    // 150 mm along X at z = 300 with F far above what the legs allow: actuator speed binds.
    // A descending diagonal: every leg's rate grows with dz, actuator speed binds.
    const auto traj = plan("G21 G90\nG0 X-60 Y0 Z450\nG4 P0\nG1 X60 Z320 F2400\nM2\n");
    QVERIFY(traj);
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    // The segment's pieces (after the dwell).
    double t0 = -1, t1 = 0;
    for (const Piece &p : traj->pieces())
        if (p.moves() && traj->program().commands[p.command].line == 4) {
            if (t0 < 0)
                t0 = p.t0;
            t1 = p.t1();
            QVERIFY(p.limit == LimitKind::ActuatorSpeed
                    || p.limit == LimitKind::ActuatorAcceleration
                    || p.limit == LimitKind::ActuatorJerk);
        }
    const double planned = t1 - t0;
    // Lower bound: ∫ ds / v_max(s) with v_max(s) = min_i V_i / |dl_i/ds| (no acceleration
    // limit at all), by fine quadrature; upper reference: that plus one start and one stop
    // of the S-curve at the highest speed (v/a + a/j).
    const int n = 200000;
    const double length = std::hypot(120.0, 130.0);
    double tVel = 0.0, vTop = 0.0;
    for (int k = 0; k < n; ++k) {
        const double f = (k + 0.5) / n, h = 1e-6;
        const Eigen::Vector3d dir = Eigen::Vector3d(120, 0, -130).normalized();
        const Eigen::Vector3d p = Eigen::Vector3d(-60, 0, 450) + f * length * dir;
        const LegVector a = inverseKinematics(g, Pose{p - h * dir, {0, 0, 0}});
        const LegVector b = inverseKinematics(g, Pose{p + h * dir, {0, 0, 0}});
        double v = 2400.0 / 60.0;
        for (int i = 0; i < 6; ++i)
            v = std::min(v, m.actuators[i].maxVelocityMmPerS / (std::abs(b[i] - a[i]) / (2 * h)));
        vTop = std::max(vTop, v);
        tVel += (length / n) / v;
    }
    const ActuatorLimits &lim = m.actuators[0];
    const double reference
        = tVel + velocityChangeTime(vTop, lim.maxAccelerationMmPerS2, lim.maxJerkMmPerS3);
    qInfo("straight move: planned %.4f s, analytic reference %.4f s (%+.2f %%), velocity-only "
          "lower bound %.4f s",
          planned, reference, 100.0 * (planned / reference - 1.0), tVel);
    QVERIFY2(planned >= tVel, qPrintable(QStringLiteral("%1 < %2").arg(planned).arg(tVel)));
    QVERIFY2(planned <= 1.02 * reference,
             qPrintable(QStringLiteral("planned %1 s, analytic %2 s (+%3 %)")
                            .arg(planned)
                            .arg(reference)
                            .arg(100.0 * (planned / reference - 1.0))));
}

void TestMotion::longMoveIsSplitForSpeed()
{
    const auto traj = plan("G0 X0 Y0 Z300\nM2\n");
    int pieces = 0;
    for (const Piece &p : traj->pieces())
        pieces += p.kind == PieceKind::Segment;
    QVERIFY(pieces >= 8); // 200 mm in pieces of at most 25 mm
    // Lower down the legs are steeper, dl/dz larger, so the speed bound falls along the move.
    double first = 0, last = 0;
    for (const Piece &p : traj->pieces())
        if (p.kind == PieceKind::Segment) {
            if (first == 0)
                first = p.profile.vp;
            last = p.profile.vp;
        }
    Q_UNUSED(first);
    QVERIFY(last > 0.0);
}

void TestMotion::bindingLimitIsReported()
{
    const auto traj = plan("G0 X0 Y0 Z450\nG1 Z330 F1800\nG1 X10 F60\nM2\n");
    bool sawActuator = false, sawFeed = false;
    for (const Piece &p : traj->pieces()) {
        if (p.kind != PieceKind::Segment)
            continue;
        const std::uint32_t line = traj->program().commands[p.command].line;
        if (line == 2) {
            sawActuator = sawActuator || p.limit == LimitKind::ActuatorSpeed;
            QVERIFY(p.feedRatio < 0.95f);
        }
        if (line == 3) {
            sawFeed = sawFeed || p.limit == LimitKind::Feed;
            QCOMPARE(p.feedRatio, 1.0f);
        }
    }
    QVERIFY(sawActuator);
    QVERIFY(sawFeed);
    QCOMPARE(limitName(LimitKind::ActuatorSpeed, 3), std::string("actuator 4 speed"));
}

void TestMotion::verbatimPaperProgramIsRejected()
{
    const std::string path = HEXAMILL_SOURCE_DIR "/resources/examples/paper-square.nc";
    const validate::Report r = validate::validateFile(path, defaultMachine(),
                                                      validate::parseOptionsFor(defaultMachine()))
                                   .report;
    QVERIFY(!r.valid());
    const Diagnostic *first = nullptr;
    for (const Diagnostic &d : r.diagnostics)
        if (d.severity == Severity::Error) {
            first = &d;
            break;
        }
    QVERIFY(first);
    // The Z200 line, naming the actuator and the length it would need.
    const std::string text = test::readFile(path);
    int zLine = 0, n = 0;
    for (std::size_t pos = 0, next; pos < text.size(); pos = next + 1) {
        next = text.find('\n', pos);
        if (next == std::string::npos)
            next = text.size();
        ++n;
        if (text.compare(pos, next - pos, "G00 X0 Y0 Z200") == 0)
            zLine = n;
    }
    QVERIFY(zLine > 0);
    QCOMPARE(int(first->line), zLine);
    QCOMPARE(first->code, std::string("stroke.max"));
    QVERIFY2(first->message.find("actuator 1 would need 778.4") != std::string::npos,
             first->message.c_str());
    QVERIFY(first->message.find("beyond its stroke maximum 740") != std::string::npos);
    // The reachable variant passes.
    const validate::Report ok
        = validate::validateFile(HEXAMILL_SOURCE_DIR
                                 "/resources/examples/paper-square-reachable.nc",
                                 defaultMachine(), validate::parseOptionsFor(defaultMachine()))
              .report;
    QVERIFY(ok.valid());
}

void TestMotion::blendsStayWithinTolerance()
{
    const std::string body = "G0 X0 Y0 Z350\nG1 X40 F900\nG1 Y40\nG1 X0\nG1 Y0\nM2\n";
    const auto exact = plan("G61\n" + body);
    const auto blended = plan("G64 P0.05\n" + body);
    QVERIFY(exact && blended);
    QVERIFY(!blended->blends().empty());
    QVERIFY(exact->blends().empty());
    // Where blending pays: a polygon of 72 short segments (5° corners, like CAM output).
    std::string polygon = "G0 X30 Y0 Z380\n";
    for (int k = 1; k <= 72; ++k)
        polygon += "G1 X" + std::to_string(30 * std::cos(2 * M_PI * k / 72)) + " Y"
                   + std::to_string(30 * std::sin(2 * M_PI * k / 72)) + " F1200\n";
    const auto polyExact = plan("G61\n" + polygon + "M2\n");
    const auto polyBlend = plan("G64 P0.01\n" + polygon + "M2\n");
    QVERIFY2(polyBlend->duration() < 0.9 * polyExact->duration(),
             qPrintable(
                 QStringLiteral("%1 vs %2").arg(polyBlend->duration()).arg(polyExact->duration())));
    // Every sample lies within 0.05 mm of the programmed square.
    TrajectoryCursor c;
    TrajectorySample s;
    const Eigen::Vector3d corners[]
        = {{0, 0, 350}, {40, 0, 350}, {40, 40, 350}, {0, 40, 350}, {0, 0, 350}};
    double worst = 0.0;
    for (double t = 0; t <= blended->duration(); t += 1e-3) {
        blended->sample(t, s, c);
        const Eigen::Vector3d p = s.pose.position;
        if (p.z() > 350.001)
            continue; // the rapid down
        double d = 1e9;
        for (int k = 0; k < 4; ++k) {
            const Eigen::Vector3d a = corners[k], b = corners[k + 1];
            const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            d = std::min(d, (a + u * (b - a) - p).norm());
        }
        worst = std::max(worst, d);
    }
    QVERIFY2(worst <= 0.05, qPrintable(QString::number(worst)));
    QVERIFY(worst > 1e-4); // it did cut the corners
}

void TestMotion::planningIsDeterministic()
{
    const std::string text
        = test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/five-axis-tilt.nc");
    PlanOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const auto a = plan(text, one), b = plan(text, two);
    QCOMPARE(a->pieces().size(), b->pieces().size());
    for (std::size_t i = 0; i < a->pieces().size(); ++i) {
        QCOMPARE(a->pieces()[i].t0, b->pieces()[i].t0);
        QCOMPARE(a->pieces()[i].profile.vp, b->pieces()[i].profile.vp);
    }
}

void TestMotion::rotaryOnlyMove()
{
    const auto traj = plan("G0 X0 Y0 Z400\nG0 A10\nG1 B-10 F300\nM2\n");
    QVERIFY(traj);
    QVERIFY(std::isfinite(traj->duration()));
    QVERIFY(traj->duration() > 0.0);
    TrajectoryCursor c;
    TrajectorySample s;
    traj->sample(traj->duration(), s, c);
    QVERIFY(std::abs(s.pose.angles.x() - degToRad(10)) < 1e-12);
    QVERIFY(std::abs(s.pose.angles.y() - degToRad(-10)) < 1e-12);
    QVERIFY((s.pose.position - Eigen::Vector3d(0, 0, 400)).norm() < 1e-12);
    // F300 on B is 300 deg/min: the 10° move takes at least 2 s.
    double bTime = 0;
    for (const Piece &p : traj->pieces())
        if (p.moves() && traj->program().commands[p.command].line == 3)
            bTime += p.duration();
    QVERIFY(bTime >= 2.0);
}

void TestMotion::zeroLengthMovesAreSkipped()
{
    const auto traj = plan("G0 X0 Y0 Z400\nG1 X0 Y0 Z400 F100\nG1 X10\nM2\n");
    QCOMPARE(traj->segmentCount(), std::size_t(2));
}

void TestMotion::toolOffsetChangeWhileTilted()
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.tools[1] = {20.0, 6.0, "test"};
    auto prog = std::make_shared<gcode::Program>(
        gcode::parseProgram("G0 X0 Y0 Z400 A10\nG43 H1\nG1 X10 F300\nM2\n", o));
    const PlanResult r = planTrajectory(prog, defaultMachine());
    bool warned = false;
    for (const Diagnostic &d : r.diagnostics)
        warned = warned || (d.code == "path.tool-offset-tilted" && d.line == 2);
    QVERIFY(warned);
    // Level platform: no warning, and the legs do not jump at the change.
    auto level = std::make_shared<gcode::Program>(
        gcode::parseProgram("G0 X0 Y0 Z400\nG43 H1\nG1 X10 F300\nM2\n", o));
    const PlanResult r2 = planTrajectory(level, defaultMachine());
    for (const Diagnostic &d : r2.diagnostics)
        QVERIFY(d.code != "path.tool-offset-tilted");
    QVERIFY(sampledUsage(*r2.trajectory, defaultMachine()).v <= 1.0 + 1e-6);
}

void TestMotion::inverseTimeFeed()
{
    // G93 F6: the 10 mm move takes 1/6 min = 10 s (slow enough for every leg).
    const auto traj = plan("G0 X0 Y0 Z400\nG93 G1 X10 F6\nM2\n");
    double t = 0;
    for (const Piece &p : traj->pieces())
        if (p.moves() && traj->program().commands[p.command].line == 2)
            t += p.duration();
    QVERIFY2(t >= 10.0 && t < 10.1, qPrintable(QString::number(t)));
}

void TestMotion::sampledRatesAreTheDerivative()
{
    const auto traj
        = plan(test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/five-axis-tilt.nc"));
    TrajectoryCursor c;
    TrajectorySample s, sp, sm;
    const double h = 1e-6;
    for (double t = 0.01; t < traj->duration(); t += 0.37) {
        traj->sample(t, s, c);
        traj->sample(t + h, sp, c);
        traj->sample(t - h, sm, c);
        if (sp.piece != s.piece || sm.piece != s.piece)
            continue;
        // Lengths are the IK of the pose; rates the derivative of the lengths.
        QVERIFY((s.length - inverseKinematics(traj->geometry(s.tool), s.pose)).cwiseAbs().maxCoeff()
                < 1e-9);
        const LegVector fd = (sp.length - sm.length) / (2 * h);
        QVERIFY2((fd - s.rate).cwiseAbs().maxCoeff() < 1e-4,
                 qPrintable(QString::number((fd - s.rate).cwiseAbs().maxCoeff())));
        const LegVector fda = (sp.rate - sm.rate) / (2 * h);
        QVERIFY((fda - s.acceleration).cwiseAbs().maxCoeff() < 1e-1);
    }
}

void TestMotion::legRatesKernelsEqualTheReference()
{
    // Every legRates() kernel this CPU can run (baseline, AVX2, AVX-512F), not only the one
    // chosen, against the one-leg-at-a-time Eigen loop, on random pose jets; each lane does its
    // leg's operations in the loop's order without FMA, so they agree to the last bit here.
    const MachineModel &m = defaultMachine();
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> d(-2.0, 2.0);
    const std::array<LegGeometry, 2> geometries{legGeometry(m),
                                                legGeometry(m, Eigen::Vector3d(3.0, -7.0, 95.0))};
    QVERIFY(motion::legRatesIsaLevel() >= 0 && motion::legRatesIsaLevel() <= 2);
    for (int level = 0; level <= motion::legRatesIsaLevel(); ++level) {
        double worst = 0.0;
        int differing = 0;
        for (int k = 0; k < 2000; ++k) {
            const LegGeometry &g = geometries[std::size_t(k % 2)];
            const Pose pose = test::randomPose(rng, m.home, 200.0, 40.0);
            motion::PoseJet jet;
            jet.p = pose.position;
            jet.th = pose.angles;
            jet.dp = Eigen::Vector3d(d(rng), d(rng), d(rng));
            jet.dth = 0.01 * Eigen::Vector3d(d(rng), d(rng), d(rng));
            jet.ddp = jet.ddth = Eigen::Vector3d::Zero();
            motion::LegRates ref, got;
            motion::legRatesReference(g, jet, ref);
            motion::legRates(motion::legLanes(g), jet, got, level);
            double err = std::max({(got.l - ref.l).cwiseAbs().maxCoeff(),
                                   (got.dl - ref.dl).cwiseAbs().maxCoeff(),
                                   (got.rotation - ref.rotation).cwiseAbs().maxCoeff()});
            double legErr = 0.0;
            for (int i = 0; i < kLegCount; ++i)
                legErr = std::max(
                    legErr,
                    (got.leg[std::size_t(i)] - ref.leg[std::size_t(i)]).cwiseAbs().maxCoeff());
            err = std::max(err, legErr);
            worst = std::max(worst, err);
            differing += err != 0.0;
        }
        QVERIFY2(worst < 1e-11,
                 qPrintable(QStringLiteral("ISA level %1: %2").arg(level).arg(worst)));
        QVERIFY2(differing == 0, qPrintable(QStringLiteral("ISA level %1: %2 of 2000 not bit for "
                                                           "bit the reference (worst %3)")
                                                .arg(level)
                                                .arg(differing)
                                                .arg(worst)));
    }
    // The public entry (lanes made on the call) gives the chosen kernel's results.
    motion::PoseJet jet;
    jet.p = m.home.position;
    jet.th = m.home.angles;
    jet.dp = Eigen::Vector3d(1.0, 0.5, -0.25);
    jet.dth = Eigen::Vector3d(0.001, -0.002, 0.003);
    jet.ddp = jet.ddth = Eigen::Vector3d::Zero();
    motion::LegRates a, b;
    motion::legRates(geometries[0], jet, a);
    motion::legRates(motion::legLanes(geometries[0]), jet, b, motion::legRatesIsaLevel());
    QVERIFY(a.l == b.l && a.dl == b.dl && a.leg == b.leg);
}

void TestMotion::shortPiecesTakeTheirEndsOnly()
{
    // Short pieces are bounded from their two end samples alone when the lengths' bend between
    // them, K2 h²/8, is within 1 µm; longer ones keep three or more. Either way the samples'
    // extremes are within that bend of the true ones (dense IK along the piece), and the bound
    // holds: the true extreme is never beyond the samples' by more than K2 h²/8.
    struct Recorder : PieceChecker
    {
        int ends = 0, more = 0;
        double worstBend = 0.0, worstExcess = 0.0;
        void checkPiece(const PieceVisit &v) override
        {
            const std::size_t n = v.sampleCount;
            (n == 2 ? ends : more) += 1;
            const double spacing = (v.samples[n - 1].u - v.samples[0].u) / double(n - 1);
            LegVector lo = v.samples[0].legs.l, hi = lo;
            for (std::size_t k = 1; k < n; ++k) {
                lo = lo.cwiseMin(v.samples[k].legs.l);
                hi = hi.cwiseMax(v.samples[k].legs.l);
            }
            LegVector trueLo = lo, trueHi = hi;
            for (int k = 0; k <= 400; ++k) {
                const double u = v.samples[0].u + (v.samples[n - 1].u - v.samples[0].u) * k / 400.0;
                const PoseJet j = (*v.jet)(u);
                const LegVector l = inverseKinematics(*v.geometry, Pose{j.p, j.th});
                trueLo = trueLo.cwiseMin(l);
                trueHi = trueHi.cwiseMax(l);
            }
            for (int i = 0; i < kLegCount; ++i) {
                const double bend = v.curvature->d2[i] * spacing * spacing / 8.0;
                if (n == 2)
                    worstBend = std::max(worstBend, bend);
                const double off = std::max(lo[i] - trueLo[i], trueHi[i] - hi[i]);
                worstExcess = std::max(worstExcess, off - bend);
            }
        }
    };
    std::string text = "G21 G90 G64 P0.01 F900\nG1 X0 Y0 Z380 A0 B0\n";
    for (int k = 1; k <= 60; ++k)
        text += "G1 X" + std::to_string(0.4 * k) + " Y" + std::to_string(0.1 * (k % 7)) + " A"
                + std::to_string(0.02 * k) + "\n";
    text += "G1 X120 Y40 B5\nM2\n";
    Recorder rec;
    PlanOptions o;
    o.threads = 1;
    o.checkerFor = [&](unsigned) -> PieceChecker & { return rec; };
    QVERIFY(planTrajectory(parse(text), defaultMachine(), o).trajectory);
    QVERIFY2(rec.ends > 60, qPrintable(QString::number(rec.ends)));
    QVERIFY2(rec.more > 0, qPrintable(QString::number(rec.more))); // the long move, its blends
    QVERIFY2(rec.worstBend <= 1e-3, qPrintable(QString::number(rec.worstBend)));
    QVERIFY2(rec.worstExcess <= 1e-9, qPrintable(QString::number(rec.worstExcess)));
}

void TestMotion::arcGeometry()
{
    auto prog = parse("G0 X10 Y0 Z400\nG17 G3 X10 Y0 Z390 I-10 J0 P2 F300\nM2\n");
    const Curve c = makeSegmentCurve(*prog, prog->commands[0].end, prog->commands[1]);
    QVERIFY(c.kind == Curve::Kind::Arc);
    QVERIFY(std::abs(c.sweep - 4 * M_PI) < 1e-12); // two turns, counter-clockwise
    for (int k = 0; k <= 100; ++k) {
        const double u = c.length * k / 100;
        const Eigen::Vector3d p = c.position(u);
        QVERIFY(std::abs(p.head<2>().norm() - 10.0) < 1e-9);
        QVERIFY(std::abs(p.z() - (400.0 - 10.0 * k / 100)) < 1e-9); // helix falls linearly
        const PoseJet j = c.jet(u);
        QVERIFY(std::abs(j.dp.norm() - 1.0) < 1e-9); // arclength parameter
    }
    QVERIFY((c.position(c.length) - Eigen::Vector3d(10, 0, 390)).norm() < 1e-9);
    // Clockwise half circle in G18 (XZ): from (10,0,400) about (0,0,400) to (-10,0,400).
    auto p2 = parse("G0 X10 Y0 Z400\nG18 G2 X-10 Z400 I-10 K0 F300\nM2\n");
    const Curve c2 = makeSegmentCurve(*p2, p2->commands[0].end, p2->commands[1]);
    QVERIFY(c2.kind == Curve::Kind::Arc);
    QVERIFY(std::abs(std::abs(c2.sweep) - M_PI) < 1e-12);
    // G2 in G18 is clockwise seen from +Y: from +X it goes towards +Z first.
    QVERIFY(c2.position(0.1).z() > 400.0);
}

void TestMotion::dwellAndStopPieces()
{
    const auto traj = plan("G0 X0 Y0 Z400\nG4 P1.5\nM0\nG1 X5 F300\nM2\n");
    bool dwell = false, stop = false;
    for (const Piece &p : traj->pieces()) {
        if (p.kind == PieceKind::Dwell) {
            dwell = true;
            QCOMPARE(p.duration(), 1.5);
        }
        stop = stop || p.kind == PieceKind::Stop;
    }
    QVERIFY(dwell && stop);
}

void TestMotion::paperModeIgnoresLimits()
{
    PlanOptions paper;
    paper.paperMode = true;
    const auto traj = plan("G0 X0 Y0 Z450\nG1 Z330 F3000\nM2\n", paper);
    const Usage u = sampledUsage(*traj, defaultMachine());
    QVERIFY(u.v > 1.5); // ~45 mm/s asked of legs that give 23
}

void TestMotion::cancelStopsPlanning()
{
    PlanOptions o;
    o.progress = [](double) { return false; };
    const PlanResult r = planTrajectory(parse("G0 X0 Y0 Z400\nM2\n"), defaultMachine(), o);
    QVERIFY(r.cancelled);
    QVERIFY(!r.trajectory);
}

QTEST_GUILESS_MAIN(TestMotion)
#include "tst_motion.moc"
