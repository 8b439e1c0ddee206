// Rotation, inverse and forward kinematics and the Jacobians, against values computed
// independently here from the geometry of ARCHITECTURE.md §3.

#include "common/fastmath.h"
#include "hexamill/kinematics/forward_kinematics.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/kinematics/rotation.h"
#include "hexamill/machine/machine_model.h"
#include "kinematics/ik_batch.h"
#include "kinematics/jacobian.h"
#include "testutil.h"

#include <QTest>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>

using namespace hexamill;

namespace {

/// The paper machine from ARCHITECTURE.md §3 written out by hand (not through MachineModel), and
/// R from Eigen's angle-axis products: an independent path to the leg lengths.
LegVector independentIk(const Eigen::Vector3d &p, const Eigen::Vector3d &anglesRad)
{
    const double baseDeg[6] = {80, 100, 200, 220, 320, 340};
    const double platDeg[6] = {45, 135, 165, 255, 285, 15};
    const Eigen::Vector3d m(0, 0, 1093), c(0, 0, 150);
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(anglesRad.z(), Eigen::Vector3d::UnitZ())
                               * Eigen::AngleAxisd(anglesRad.y(), Eigen::Vector3d::UnitY())
                               * Eigen::AngleAxisd(anglesRad.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    LegVector l;
    for (int i = 0; i < 6; ++i) {
        const double bi = baseDeg[i] * M_PI / 180.0, ti = platDeg[i] * M_PI / 180.0;
        const Eigen::Vector3d b(350 * std::cos(bi), 350 * std::sin(bi), 0);
        const Eigen::Vector3d t(170 * std::cos(ti), 170 * std::sin(ti), 0);
        l[i] = (r * t + p + r * c - b - m).norm();
    }
    return l;
}

/// The rotation matrix as printed in the paper (Equations 5-13), typos included: r12, r22
/// and r33 are wrong there.
Eigen::Matrix3d printedRotation(double a, double b, double c)
{
    const double sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b),
                 sc = std::sin(c), cc = std::cos(c);
    Eigen::Matrix3d r;
    r << cc * cb, cc * sb * sa - sc * sa, cc * sb * ca + sc * sa, //
        sc * cb, sc * sb * sa + cc * cb, sc * sb * ca - cc * sa,  //
        -sb, cb * sa, cb * cb;
    return r;
}

/// Rotates by the small rotation vector w (left-multiplied, machine frame) and returns the
/// angles of the result.
Eigen::Vector3d rotateBy(const Eigen::Vector3d &angles, const Eigen::Vector3d &w)
{
    const double n = w.norm();
    const Eigen::Matrix3d dr
        = n > 0 ? Eigen::AngleAxisd(n, w / n).toRotationMatrix() : Eigen::Matrix3d::Identity();
    return anglesFromRotation(dr * rotationMatrix(angles));
}

} // namespace

class TestKinematics : public QObject
{
    Q_OBJECT

private slots:
    void rotationIsOrthonormal_data();
    void rotationIsOrthonormal();
    void printedRotationIsNotOrthonormal();
    void rotationMatchesAxisProducts();
    void anglesFromRotationRoundTrip();
    void homeLegLengths();
    void ikMatchesIndependentComputation();
    void ikTracksToolOffset();
    void fkInvertsIkOverWorkspace();
    void fkWarmStartIsFast();
    void fkReportsFailure();
    void twistJacobianMatchesFiniteDifferences();
    void parameterJacobianMatchesFiniteDifferences();
    void conditionNumberAtHome();
    void fastSinCosIsAccurate();
    void batchedIkEqualsScalar();
    void smallAngleSinCosIsTheKernelBitForBit();
    void ikIsRotationMatrixFormulaBitForBit();
};

void TestKinematics::rotationIsOrthonormal_data()
{
    QTest::addColumn<double>("a");
    QTest::addColumn<double>("b");
    QTest::addColumn<double>("c");
    QTest::newRow("zero") << 0.0 << 0.0 << 0.0;
    QTest::newRow("gimbal lock") << 10.0 << 90.0 << -30.0;
    QTest::newRow("negative") << -170.0 << -45.0 << -179.0;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> d(-180.0, 180.0);
    for (int i = 0; i < 200; ++i)
        QTest::newRow(qPrintable(QStringLiteral("random %1").arg(i))) << d(rng) << d(rng) << d(rng);
}

void TestKinematics::rotationIsOrthonormal()
{
    QFETCH(double, a);
    QFETCH(double, b);
    QFETCH(double, c);
    const Eigen::Matrix3d r = rotationMatrix({degToRad(a), degToRad(b), degToRad(c)});
    QVERIFY((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-14);
    QVERIFY(std::abs(r.determinant() - 1.0) < 1e-14);
}

void TestKinematics::printedRotationIsNotOrthonormal()
{
    // Why ARCHITECTURE.md corrects the paper: its printed matrix is not a rotation.
    const Eigen::Matrix3d r = printedRotation(0.3, 0.2, 0.1);
    QVERIFY((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3);
    const Eigen::Matrix3d good = rotationMatrix({0.3, 0.2, 0.1});
    QVERIFY(std::abs(good(0, 1) - r(0, 1)) > 1e-3);  // r12
    QVERIFY(std::abs(good(1, 1) - r(1, 1)) > 1e-3);  // r22
    QVERIFY(std::abs(good(2, 2) - r(2, 2)) > 1e-3);  // r33
    QVERIFY(std::abs(good(1, 0) - r(1, 0)) < 1e-15); // r21 was right
}

void TestKinematics::rotationMatchesAxisProducts()
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> d(-M_PI, M_PI);
    for (int i = 0; i < 1000; ++i) {
        const Eigen::Vector3d angles(d(rng), d(rng), d(rng));
        const Eigen::Matrix3d expected = (Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ())
                                          * Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY())
                                          * Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()))
                                             .toRotationMatrix();
        QVERIFY((rotationMatrix(angles) - expected).cwiseAbs().maxCoeff() < 1e-14);
    }
}

void TestKinematics::anglesFromRotationRoundTrip()
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> d(-M_PI, M_PI), half(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
    for (int i = 0; i < 1000; ++i) {
        const Eigen::Vector3d angles(d(rng), half(rng), d(rng));
        const Eigen::Vector3d back = anglesFromRotation(rotationMatrix(angles));
        QVERIFY2(
            (back - angles).cwiseAbs().maxCoeff() < 1e-9,
            qPrintable(QStringLiteral("%1 %2 %3").arg(angles.x()).arg(angles.y()).arg(angles.z())));
    }
    // Gimbal lock: the angles differ, the rotation does not.
    const Eigen::Vector3d lock(0.4, M_PI / 2, 0.1);
    const Eigen::Vector3d back = anglesFromRotation(rotationMatrix(lock));
    QVERIFY((rotationMatrix(back) - rotationMatrix(lock)).cwiseAbs().maxCoeff() < 1e-12);
}

void TestKinematics::homeLegLengths()
{
    const MachineModel &m = defaultMachine();
    const LegVector l = inverseKinematics(m, m.home);
    // By hand: vertical 1093 − 650 = 443; horizontal |B1 − T1| with B1 at 80°·350, T1 at
    // 45°·170 (all six legs are alike by symmetry).
    const double bx = 350 * std::cos(80 * M_PI / 180), by = 350 * std::sin(80 * M_PI / 180);
    const double tx = 170 * std::cos(45 * M_PI / 180), ty = 170 * std::sin(45 * M_PI / 180);
    const double expected
        = std::sqrt(443.0 * 443.0 + (bx - tx) * (bx - tx) + (by - ty) * (by - ty));
    for (int i = 0; i < 6; ++i) {
        QVERIFY(std::abs(l[i] - expected) < 1e-9);
        QCOMPARE(QString::number(l[i], 'f', 6), QStringLiteral("500.169878"));
    }
}

void TestKinematics::ikMatchesIndependentComputation()
{
    const MachineModel &m = defaultMachine();
    std::mt19937_64 rng(1);
    for (int i = 0; i < 2000; ++i) {
        const Pose p = test::randomPose(rng, m.home, 300.0, 60.0);
        const LegVector got = inverseKinematics(m, p);
        const LegVector want = independentIk(p.position, p.angles);
        QVERIFY((got - want).cwiseAbs().maxCoeff() < 1e-10);
    }
}

void TestKinematics::ikTracksToolOffset()
{
    // A longer tool (larger C) at the same tool tip lifts the platform: legs get shorter.
    const MachineModel &m = defaultMachine();
    const LegVector base = inverseKinematics(m, m.home);
    const LegVector longer
        = inverseKinematics(legGeometry(m, m.toolOffset + Eigen::Vector3d(0, 0, 20)), m.home);
    for (int i = 0; i < 6; ++i)
        QVERIFY(longer[i] < base[i] - 1.0);
    // Moving the tool tip down by 20 mm with the longer tool gives the original platform.
    Pose lowered = m.home;
    lowered.position.z() -= 20.0;
    const LegVector same
        = inverseKinematics(legGeometry(m, m.toolOffset + Eigen::Vector3d(0, 0, 20)), lowered);
    QVERIFY((same - base).cwiseAbs().maxCoeff() < 1e-12);
}

void TestKinematics::fkInvertsIkOverWorkspace()
{
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    std::mt19937_64 rng(2024);
    int maxIterations = 0;
    double worstPosition = 0.0, worstAngle = 0.0;
    for (int i = 0; i < 5000; ++i) {
        const Pose p = test::randomReachablePose(rng, m, 20.0);
        const LegVector l = inverseKinematics(g, p);
        const FkResult fk = forwardKinematics(g, l, m.home);
        QVERIFY2(fk.ok(), qPrintable(QStringLiteral("pose %1: %2")
                                         .arg(i)
                                         .arg(QString::fromUtf8(fkStatusName(fk.status).data()))));
        // The defining property: the solution reproduces the lengths to 1e-9 mm...
        QVERIFY(fk.residualMm <= 1e-9);
        // ...and, within the workspace, it is the pose we started from.
        worstPosition = std::max(worstPosition, (fk.pose.position - p.position).norm());
        worstAngle = std::max(worstAngle, (fk.pose.angles - p.angles).cwiseAbs().maxCoeff());
        maxIterations = std::max(maxIterations, fk.iterations);
    }
    QVERIFY2(worstPosition < 1e-9, qPrintable(QString::number(worstPosition)));
    QVERIFY(worstAngle < 1e-11);
    QVERIFY2(maxIterations <= 10, qPrintable(QString::number(maxIterations)));
}

void TestKinematics::fkWarmStartIsFast()
{
    // Tracking: seeded with the previous pose 1 ms ago, FK converges in at most 3 steps.
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    std::mt19937_64 rng(5);
    for (int i = 0; i < 1000; ++i) {
        const Pose p = test::randomReachablePose(rng, m, 15.0);
        Pose previous = p;
        previous.position += Eigen::Vector3d(0.02, -0.01, 0.015); // ~25 mm/s for 1 ms
        previous.angles += Eigen::Vector3d(1e-4, -2e-4, 1e-4);
        const FkResult fk = forwardKinematics(g, inverseKinematics(g, p), previous);
        QVERIFY(fk.ok());
        QVERIFY2(fk.iterations <= 3, qPrintable(QString::number(fk.iterations)));
        QVERIFY((fk.pose.position - p.position).norm() < 1e-9);
    }
}

void TestKinematics::fkReportsFailure()
{
    const MachineModel &m = defaultMachine();
    LegVector l = LegVector::Constant(500.0);
    // Legs far too short to connect base and platform in any pose near home.
    l.setConstant(50.0);
    FkResult fk = forwardKinematics(m, l, m.home);
    QVERIFY(!fk.ok());
    QVERIFY(fk.residualMm > 1e-3);

    l.setConstant(500.0);
    l[2] = std::nan("");
    fk = forwardKinematics(m, l, m.home);
    QCOMPARE(fk.status, FkStatus::InvalidInput);

    l.setConstant(-1.0);
    QCOMPARE(forwardKinematics(m, l, m.home).status, FkStatus::InvalidInput);

    // Iteration limit honoured and reported.
    Pose far = m.home;
    far.position += Eigen::Vector3d(60, -40, -150);
    FkOptions once;
    once.maxIterations = 1;
    fk = forwardKinematics(m, inverseKinematics(m, far), m.home, once);
    QCOMPARE(fk.status, FkStatus::NotConverged);
    QCOMPARE(fk.iterations, 1);
}

void TestKinematics::twistJacobianMatchesFiniteDifferences()
{
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    std::mt19937_64 rng(3);
    const double h = 1e-6;
    for (int n = 0; n < 300; ++n) {
        const Pose p = test::randomReachablePose(rng, m, 25.0);
        const Matrix6d j = twistJacobian(g, p);
        Matrix6d fd;
        for (int k = 0; k < 3; ++k) {
            Pose plus = p, minus = p;
            plus.position[k] += h;
            minus.position[k] -= h;
            fd.col(k) = (inverseKinematics(g, plus) - inverseKinematics(g, minus)) / (2 * h);
            Eigen::Vector3d w = Eigen::Vector3d::Zero();
            w[k] = h;
            plus = p;
            minus = p;
            plus.angles = rotateBy(p.angles, w);
            minus.angles = rotateBy(p.angles, -w);
            fd.col(3 + k) = (inverseKinematics(g, plus) - inverseKinematics(g, minus)) / (2 * h);
        }
        QVERIFY2((j - fd).cwiseAbs().maxCoeff() < 1e-5,
                 qPrintable(QString::number((j - fd).cwiseAbs().maxCoeff())));
    }
}

void TestKinematics::parameterJacobianMatchesFiniteDifferences()
{
    const MachineModel &m = defaultMachine();
    const LegGeometry g = legGeometry(m);
    std::mt19937_64 rng(4);
    const double h = 1e-6;
    for (int n = 0; n < 300; ++n) {
        const Pose p = test::randomReachablePose(rng, m, 25.0);
        const Matrix6d j = parameterJacobian(g, p);
        Matrix6d fd;
        for (int k = 0; k < 6; ++k) {
            Vector6d qp = p.toVector(), qm = p.toVector();
            qp[k] += h;
            qm[k] -= h;
            fd.col(k) = (inverseKinematics(g, Pose::fromVector(qp))
                         - inverseKinematics(g, Pose::fromVector(qm)))
                        / (2 * h);
        }
        QVERIFY((j - fd).cwiseAbs().maxCoeff() < 1e-5);
    }
}

void TestKinematics::conditionNumberAtHome()
{
    const MachineModel &m = defaultMachine();
    const double home = conditionNumber(m, m.home);
    QVERIFY(std::isfinite(home));
    QVERIFY(home > 1.0);
    QVERIFY(home < m.planner.maxConditionNumber);
    // Rotating the platform about Z towards the legs' plane approaches the well-known
    // singularity of the 6-UPS (≈ ±90° for this layout): the condition number grows.
    Pose twisted = m.home;
    twisted.angles.z() = degToRad(80.0);
    QVERIFY(conditionNumber(m, twisted) > 2.0 * home);
}

void TestKinematics::fastSinCosIsAccurate()
{
    std::mt19937_64 rng(99);
    double worst = 0.0;
    auto check = [&](double x) {
        double s, c;
        fastmath::sincos(x, s, c);
        worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    };
    std::uniform_real_distribution<double> small(-4 * M_PI, 4 * M_PI), large(-1e5, 1e5);
    for (int i = 0; i < 200000; ++i) {
        check(small(rng));
        check(large(rng));
    }
    for (double x : {0.0, -0.0, M_PI / 4, M_PI / 2, M_PI, 3 * M_PI / 2, 1e-300, 1e5, 2e5, -7e5})
        check(x);
    // Within a few ulps of the C library everywhere (|sin|, |cos| ≤ 1).
    QVERIFY2(worst < 5e-16, qPrintable(QString::number(worst)));
    double s, c;
    fastmath::sincos(0.0, s, c);
    QCOMPARE(s, 0.0);
    QCOMPARE(c, 1.0);
}

void TestKinematics::batchedIkEqualsScalar()
{
    const LegGeometry g = legGeometry(defaultMachine());
    std::mt19937_64 rng(12);
    const std::size_t n = 1027; // not a multiple of any vector width
    PoseBatch batch(n);
    std::vector<Pose> poses;
    for (std::size_t k = 0; k < n; ++k) {
        poses.push_back(test::randomPose(rng, defaultMachine().home, 250.0, 45.0));
        batch.set(k, poses.back());
    }
    // Every kernel this CPU can run (baseline, AVX2, AVX-512), not only the one chosen.
    QVERIFY(ikBatchIsaLevel() >= 0 && ikBatchIsaLevel() <= 2);
    for (int level = 0; level <= ikBatchIsaLevel(); ++level) {
        LegBatch out(n);
        inverseKinematicsBatch(g, batch, out, level);
        double worst = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const LegVector l = inverseKinematics(g, poses[k]);
            for (int i = 0; i < 6; ++i)
                worst = std::max(worst, std::abs(out.length[i][k] - l[i]));
        }
        QVERIFY2(worst < 1e-11,
                 qPrintable(QStringLiteral("ISA level %1: %2").arg(level).arg(worst)));
    }
    LegBatch chosen(n);
    inverseKinematicsBatch(g, batch, chosen);
    LegBatch best(n);
    inverseKinematicsBatch(g, batch, best, ikBatchIsaLevel());
    QVERIFY(chosen.length == best.length);
}

void TestKinematics::smallAngleSinCosIsTheKernelBitForBit()
{
    // The short path skips the range reduction: it must give the kernel's bits, up to the
    // bound and for signed zeros, or the simulation's results would depend on the angle.
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(-fastmath::kSinCosSmall, fastmath::kSinCosSmall);
    std::vector<double> xs = {0.0,
                              -0.0,
                              fastmath::kSinCosSmall,
                              -fastmath::kSinCosSmall,
                              std::nextafter(fastmath::kSinCosSmall, 0.0),
                              1e-300,
                              -1e-17};
    for (int k = 0; k < 100000; ++k)
        xs.push_back(u(rng));
    for (double x : xs) {
        double s1, c1, s2, c2;
        fastmath::sincosKernel(x, s1, c1);
        fastmath::sincosSmallKernel(x, s2, c2);
        QVERIFY2(std::memcmp(&s1, &s2, sizeof s1) == 0 && std::memcmp(&c1, &c2, sizeof c1) == 0,
                 qPrintable(QString::number(x, 'g', 17)));
    }
}

void TestKinematics::ikIsRotationMatrixFormulaBitForBit()
{
    // inverseKinematics() inlines its rotation and sines: the lengths must stay those of
    // ‖R t + P − b‖ with R = rotationMatrix() (small angles, large angles, outside the fast
    // sincos range), as FK, validation and simulation results depend on them.
    const LegGeometry g = legGeometry(defaultMachine());
    std::mt19937_64 rng(22);
    for (double spreadDeg : {10.0, 44.0, 170.0}) {
        for (int k = 0; k < 2000; ++k) {
            Pose p = test::randomPose(rng, defaultMachine().home, 200.0, spreadDeg);
            if (k == 0)
                p.angles.x() = 2e5; // the library's sine
            LegFrame frame;
            const LegVector l = inverseKinematics(g, p, &frame);
            const Eigen::Matrix3d r = rotationMatrix(p.angles);
            QVERIFY(frame.rotation == r);
            for (int i = 0; i < kLegCount; ++i) {
                const Eigen::Vector3d &t = g.platform[i];
                const Eigen::Vector3d &b = g.base[i];
                const double ax = r(0, 0) * t.x() + r(0, 1) * t.y() + r(0, 2) * t.z();
                const double ay = r(1, 0) * t.x() + r(1, 1) * t.y() + r(1, 2) * t.z();
                const double az = r(2, 0) * t.x() + r(2, 1) * t.y() + r(2, 2) * t.z();
                const double lx = ax + p.position.x() - b.x();
                const double ly = ay + p.position.y() - b.y();
                const double lz = az + p.position.z() - b.z();
                QVERIFY(l[i] == std::sqrt(lx * lx + ly * ly + lz * lz));
            }
        }
    }
}

QTEST_GUILESS_MAIN(TestKinematics)
#include "tst_kinematics.moc"
