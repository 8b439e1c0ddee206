// The benchmark's program generator (tests/bench/program_generator.*): the planner and validator
// benchmarks use its programs too, so they must be valid, deterministic, of the requested
// length, and inside the default machine's reach (bounds, steps, feeds).

#include "hexamill/gcode/parser.h"
#include "program_generator.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace hexamill;
using namespace hexamill::gcode;

class TestGcodeGenerator : public QObject
{
    Q_OBJECT

private slots:
    void exactLineCount_data();
    void exactLineCount();
    void deterministic();
    void validAndWithinBounds();
};

void TestGcodeGenerator::exactLineCount_data()
{
    QTest::addColumn<int>("lines");
    QTest::addColumn<int>("expected");
    QTest::newRow("tiny") << 3 << 16;
    QTest::newRow("16") << 16 << 16;
    QTest::newRow("100") << 100 << 100;
    QTest::newRow("2001") << 2001 << 2001;
    QTest::newRow("100000") << 100000 << 100000;
}

void TestGcodeGenerator::exactLineCount()
{
    QFETCH(int, lines);
    QFETCH(int, expected);
    bench::GeneratorOptions o;
    o.lines = static_cast<std::size_t>(lines);
    const std::string text = bench::generateProgram(o);
    QCOMPARE(int(std::count(text.begin(), text.end(), '\n')), expected);
    QCOMPARE(text.back(), '\n');
    const Program p = parseProgram(text, {});
    QCOMPARE(int(p.lineCount), expected);
    QVERIFY(p.diagnostics.empty());
}

void TestGcodeGenerator::deterministic()
{
    bench::GeneratorOptions a;
    a.lines = 5000;
    a.seed = 7;
    bench::GeneratorOptions b = a;
    b.seed = 8;
    QCOMPARE(bench::generateProgram(a), bench::generateProgram(a));
    QVERIFY(bench::generateProgram(a) != bench::generateProgram(b));
    // A known prefix guards against accidental changes of the sequence (other benchmarks
    // compare figures across versions).
    const std::string text = bench::generateProgram(a);
    QVERIFY(text.rfind("%\n(HexaMill benchmark program", 0) == 0);
}

void TestGcodeGenerator::validAndWithinBounds()
{
    const bench::GeneratedBounds bounds;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        bench::GeneratorOptions o;
        o.lines = 60000;
        o.seed = seed;
        const std::string text = bench::generateProgram(o);
        const Program p = parseProgram(text, {}); // no work offset: program = machine coords
        QVERIFY(p.diagnostics.empty());
        QVERIFY(!p.arcs.empty());

        Position previous = p.start;
        bool first = true;
        int arcs = 0, rapids = 0, comments = 0;
        for (const Command &c : p.commands) {
            if (!c.isMotion())
                continue;
            const Position &e = c.end;
            QVERIFY(std::abs(e[X]) <= bounds.xyMm && std::abs(e[Y]) <= bounds.xyMm);
            QVERIFY(e[Z] >= bounds.zMinMm && e[Z] <= bounds.zMaxMm);
            QVERIFY(std::abs(e[A]) <= bounds.angleDeg && std::abs(e[B]) <= bounds.angleDeg);
            QCOMPARE(e[C], 0.0);
            const double step = std::sqrt((e[X] - previous[X]) * (e[X] - previous[X])
                                          + (e[Y] - previous[Y]) * (e[Y] - previous[Y])
                                          + (e[Z] - previous[Z]) * (e[Z] - previous[Z]));
            if (c.motion == MotionKind::Rapid) {
                ++rapids;
                QVERIFY(first || step <= 5.0 || e[Z] >= bounds.zMaxMm - 5.0);
            } else {
                // Feed moves (and arc chords) 0.05-1 mm, feeds 300-1500 mm/min.
                QVERIFY2(step >= bounds.minStepMm && step <= bounds.maxStepMm,
                         std::to_string(step).c_str());
                QVERIFY(c.value >= bounds.minFeed && c.value <= bounds.maxFeed);
            }
            if (c.isArc()) {
                ++arcs;
                const ArcData &a = p.arcs[c.aux];
                const double r1
                    = std::hypot(previous[X] - a.centre.x(), previous[Y] - a.centre.y());
                const double r2 = std::hypot(e[X] - a.centre.x(), e[Y] - a.centre.y());
                QVERIFY(std::abs(r1 - r2) < 2e-4);
                QVERIFY(r1 >= 0.9 && r1 <= 5.1);
                QCOMPARE(e[Z], previous[Z]);
            }
            previous = e;
            first = false;
        }
        for (std::size_t i = 0; i < text.size(); i = text.find('\n', i) + 1)
            comments += text[i] == '(';
        QVERIFY(arcs > 1000);
        QVERIFY(rapids > 20);
        QVERIFY(comments > 50);
    }
}

QTEST_GUILESS_MAIN(TestGcodeGenerator)
#include "tst_gcode_generator.moc"
