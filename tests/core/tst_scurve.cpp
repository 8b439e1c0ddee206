// The 1-D jerk-limited profiles the planner is built on, checked against numeric integration
// and their own defining properties.

#include "hexamill/motion/scurve.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace hexamill::motion;

class TestScurve : public QObject
{
    Q_OBJECT

private slots:
    void changeTimeAndDistance_data();
    void changeTimeAndDistance();
    void reachableIsTheInverseOfDistance();
    void profileMeetsItsBounds_data();
    void profileMeetsItsBounds();
    void profileIsFastest();
    void infeasibleEndIsReported();
};

void TestScurve::changeTimeAndDistance_data()
{
    QTest::addColumn<double>("v0");
    QTest::addColumn<double>("v1");
    QTest::addColumn<double>("amax");
    QTest::addColumn<double>("jmax");
    QTest::newRow("saturating accel") << 0.0 << 20.0 << 800.0 << 16000.0;
    QTest::newRow("jerk only") << 5.0 << 6.0 << 800.0 << 16000.0;
    QTest::newRow("deceleration") << 23.0 << 2.0 << 800.0 << 16000.0;
    QTest::newRow("at the boundary") << 0.0 << 40.0 << 800.0 << 16000.0; // dv = a²/j
}

void TestScurve::changeTimeAndDistance()
{
    QFETCH(double, v0);
    QFETCH(double, v1);
    QFETCH(double, amax);
    QFETCH(double, jmax);
    const double t = velocityChangeTime(std::abs(v1 - v0), amax, jmax);
    // Integrate the state numerically and compare with the closed forms.
    const int n = 200000;
    double s = 0.0, v = v0, a = 0.0;
    for (int k = 0; k < n; ++k) {
        const ScalarState st = velocityChangeState(v0, v1, amax, jmax, (k + 0.5) * t / n);
        s += st.v * t / n;
        QVERIFY(std::abs(st.a) <= amax * (1 + 1e-12));
        QVERIFY(std::abs(st.j) <= jmax * (1 + 1e-12));
        v = st.v;
        a = st.a;
    }
    Q_UNUSED(v);
    Q_UNUSED(a);
    QVERIFY(std::abs(s - velocityChangeDistance(v0, v1, amax, jmax)) < 1e-6 * std::max(1.0, s));
    const ScalarState end = velocityChangeState(v0, v1, amax, jmax, t);
    QVERIFY(std::abs(end.v - v1) < 1e-12);
    QVERIFY(std::abs(end.a) < 1e-9);
    QVERIFY(std::abs(end.s - velocityChangeDistance(v0, v1, amax, jmax)) < 1e-12);
}

void TestScurve::reachableIsTheInverseOfDistance()
{
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> v(0.0, 30.0), d(1e-5, 50.0);
    for (int i = 0; i < 20000; ++i) {
        const double v0 = v(rng), dist = d(rng);
        const double r = reachableVelocity(v0, dist, 800.0, 16000.0, 1e9);
        QVERIFY(r >= v0);
        const double need = velocityChangeDistance(v0, r, 800.0, 16000.0);
        QVERIFY2(need <= dist * (1 + 1e-12), qPrintable(QString::number(need - dist)));
        QVERIFY2(need >= dist * (1 - 1e-6), qPrintable(QString::number(need - dist)));
        // Capped.
        QCOMPARE(reachableVelocity(v0, dist, 800.0, 16000.0, v0 + 1e-3) <= v0 + 1e-3, true);
    }
}

void TestScurve::profileMeetsItsBounds_data()
{
    QTest::addColumn<double>("length");
    QTest::addColumn<double>("v0");
    QTest::addColumn<double>("v1");
    QTest::addColumn<double>("vmax");
    QTest::newRow("long, cruise") << 200.0 << 0.0 << 0.0 << 23.0;
    QTest::newRow("short, no cruise") << 0.2 << 0.0 << 0.0 << 23.0;
    QTest::newRow("tiny") << 1e-4 << 0.0 << 0.0 << 23.0;
    QTest::newRow("entry and exit speeds") << 5.0 << 10.0 << 4.0 << 20.0;
    QTest::newRow("cruise at entry") << 5.0 << 20.0 << 20.0 << 20.0;
}

void TestScurve::profileMeetsItsBounds()
{
    QFETCH(double, length);
    QFETCH(double, v0);
    QFETCH(double, v1);
    QFETCH(double, vmax);
    const double amax = 800.0, jmax = 16000.0;
    bool feasible = false;
    const Profile p = planProfile(length, v0, v1, vmax, amax, jmax, &feasible);
    QVERIFY(feasible);
    QVERIFY(p.vp <= vmax);
    const double total = p.duration();
    QVERIFY(total > 0.0);
    ScalarState prev = profileState(p, length, 0.0);
    QCOMPARE(prev.v, v0);
    const int n = 100000;
    for (int k = 1; k <= n; ++k) {
        const double t = total * k / n;
        const ScalarState st = profileState(p, length, t);
        QVERIFY(st.v <= vmax * (1 + 1e-12) && st.v >= -1e-12);
        QVERIFY(std::abs(st.a) <= amax * (1 + 1e-9));
        QVERIFY(std::abs(st.j) <= jmax * (1 + 1e-9));
        QVERIFY(st.s >= prev.s - 1e-12); // never backwards
        // Continuity of position and velocity between samples.
        QVERIFY(std::abs(st.v - prev.v) <= amax * total / n * 1.01 + 1e-12);
        prev = st;
    }
    QVERIFY(std::abs(prev.s - length) < 1e-9 * std::max(1.0, length));
    QVERIFY(std::abs(prev.v - v1) < 1e-9);
}

void TestScurve::profileIsFastest()
{
    // Long move from rest to rest: T = L/v + (time of one change 0 -> v), exactly; with
    // v ≥ a²/j the acceleration saturates and that time is v/a + a/j, else 2√(v/j).
    const double l = 200.0, v = 23.0, a = 800.0, j = 16000.0;
    const Profile p = planProfile(l, 0, 0, v, a, j);
    QVERIFY(std::abs(p.duration() - (l / v + 2.0 * std::sqrt(v / j))) < 1e-12);
    const Profile fast = planProfile(l, 0, 0, 60.0, a, j);
    QVERIFY(std::abs(fast.duration() - (l / 60.0 + 60.0 / a + a / j)) < 1e-12);
    // Short move: no cruise, and the peak is the highest the length allows.
    const Profile q = planProfile(0.5, 0, 0, v, a, j);
    QCOMPARE(q.tCruise < 1e-9, true);
    QVERIFY(2.0 * velocityChangeDistance(0, q.vp, a, j) <= 0.5 * (1 + 1e-12));
    QVERIFY(2.0 * velocityChangeDistance(0, q.vp * (1 + 1e-6), a, j) > 0.5);
}

void TestScurve::infeasibleEndIsReported()
{
    bool feasible = true;
    const Profile p = planProfile(0.01, 0.0, 20.0, 23.0, 800.0, 16000.0, &feasible);
    QVERIFY(!feasible);
    QVERIFY(p.v1 < 20.0);
}

QTEST_GUILESS_MAIN(TestScurve)
#include "tst_scurve.moc"
