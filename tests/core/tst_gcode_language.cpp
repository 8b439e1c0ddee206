// The RS274/NGC language path (ARCHITECTURE.md §4.2): expressions, parameters, O-word control
// flow, subroutines and subroutine files, messages, and the runaway limits. Every expected value
// here was measured with LinuxCNC 2.9's rs274 (the differential CTest oracle_rs274_* compares
// whole programs; these tests pin single rules so that a regression names the rule it broke).
#include "gcode/diagnostic_codes.h"
#include "hexamill/gcode/parser.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>

using namespace hexamill;
using namespace hexamill::gcode;

namespace {

Program parse(const std::string &text, ParseOptions options = {})
{
    options.fileName = "test.ngc";
    return parseProgram(text, options);
}

/// The X of every motion, in program order (mm; no work offset in ParseOptions{}).
std::vector<double> xs(const Program &p)
{
    std::vector<double> out;
    for (const Command &c : p.commands)
        if (c.isMotion())
            out.push_back(c.end[0]);
    return out;
}

std::string errors(const Program &p)
{
    std::string s;
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity == Severity::Error)
            s += (s.empty() ? "" : "; ") + d.code + "@" + std::to_string(d.line) + ":"
                 + std::to_string(d.column);
    return s;
}

std::vector<std::string> messages(const Program &p)
{
    std::vector<std::string> out;
    for (const Command &c : p.commands)
        if (c.kind == CommandKind::Message)
            out.push_back(p.texts[c.aux]);
    return out;
}

} // namespace

class TestGcodeLanguage : public QObject
{
    Q_OBJECT

private slots:
    void expressions_data();
    void expressions();
    void evaluationErrors_data();
    void evaluationErrors();
    void readsBeforeWrites();
    void namedParameters();
    void callArguments();
    void returnValues();
    void loops();
    void subroutineAfterMainProgram();
    void subroutineFiles();
    void selfCallingFileStopsAtDepth();
    void runawayLoopIsAnErrorAtItsLine();
    void messagesAndDebugSwitch();
    void g80BesideMotion();
    void plainProgramsStayOnTheFastPath();
    void toolParametersAfterG10L1();
    void probeParameters();
    void m73RestoresWhenTheSubroutineReturns();
    void savedStateBelongsToItsCallLevel();
    void polarCoordinates();
    void polarStepOnRepeatedCycles();
};

void TestGcodeLanguage::expressions_data()
{
    QTest::addColumn<QString>("expr");
    QTest::addColumn<double>("value");
    QTest::newRow("power binds tighter") << "2 * 3 ** 2" << 18.0;
    QTest::newRow("left to right") << "8 / 2 / 2" << 2.0;
    QTest::newRow("minus is left assoc") << "10 - 2 - 3" << 5.0;
    QTest::newRow("mod of negative") << "-7 MOD 3" << 2.0;
    QTest::newRow("comparison after sum") << "1 + 1 EQ 2" << 1.0;
    QTest::newRow("EQ tolerance") << "1 EQ 1.00000001" << 1.0;
    QTest::newRow("logical lowest") << "0 OR 2 GT 1" << 1.0;
    QTest::newRow("xor") << "1 XOR 1" << 0.0;
    QTest::newRow("atan two args") << "ATAN[1]/[1]" << 45.0;
    QTest::newRow("sin exact") << "SIN[30]" << 0.5;
    QTest::newRow("asin exact") << "ASIN[0.5]" << 30.0;
    QTest::newRow("fix and fup") << "FIX[-1.5] + FUP[1.2]" << 0.0;
    QTest::newRow("round half away") << "ROUND[2.5]" << 3.0;
    QTest::newRow("unary minus on function") << "-ABS[-3]" << -3.0;
    QTest::newRow("sqrt ln exp") << "SQRT[16] + LN[EXP[2]]" << 6.0;
}

void TestGcodeLanguage::expressions()
{
    QFETCH(QString, expr);
    QFETCH(double, value);
    const Program p = parse("G1 X[" + expr.toStdString() + "] F100\nM2\n");
    QCOMPARE(errors(p), std::string());
    const auto x = xs(p);
    QCOMPARE(x.size(), 1u);
    QVERIFY2(std::abs(x[0] - value) < 1e-9, qPrintable(QString::number(x[0], 'g', 17)));
}

void TestGcodeLanguage::evaluationErrors_data()
{
    QTest::addColumn<QString>("line");
    QTest::addColumn<QString>("code");
    QTest::newRow("division by zero") << "G1 X[1/0] F1"
                                      << "gcode.evaluation";
    QTest::newRow("sqrt of negative") << "#1 = SQRT[-1]"
                                      << "gcode.evaluation";
    QTest::newRow("ln of zero") << "#1 = LN[0]"
                                << "gcode.evaluation";
    QTest::newRow("acos out of range") << "#1 = ACOS[2]"
                                       << "gcode.evaluation";
    QTest::newRow("undefined named") << "G1 X#<nothing> F1"
                                     << "gcode.parameter";
    QTest::newRow("parameter out of range") << "#5602 = 1"
                                            << "gcode.expression";
    QTest::newRow("computed out of range") << "#[5600 + 2] = 1"
                                           << "gcode.parameter";
    QTest::newRow("read-only parameter") << "#5420 = 1"
                                         << "gcode.parameter";
    QTest::newRow("unclosed bracket") << "G1 X[1 + 2 F1"
                                      << "gcode.expression";
    QTest::newRow("endsub without sub") << "o100 endsub"
                                        << "gcode.o-word";
    QTest::newRow("abort") << "(ABORT, stop here)"
                           << "gcode.abort";
}

void TestGcodeLanguage::evaluationErrors()
{
    QFETCH(QString, line);
    QFETCH(QString, code);
    // The error stops the program at its line: the move after it is not made.
    const Program p = parse("G0 X1\n" + line.toStdString() + "\nG0 X2\nM2\n");
    const std::string e = errors(p);
    QVERIFY2(e.rfind(code.toStdString() + "@2:", 0) == 0, e.c_str());
    QCOMPARE(xs(p), std::vector<double>{1.0});
    for (const Diagnostic &d : p.diagnostics)
        QVERIFY(!d.message.empty() && d.message.back() != ' ');
}

void TestGcodeLanguage::readsBeforeWrites()
{
    const Program p = parse("#1 = 1\n#1 = 2 #2 = #1\nG0 X#2\n#3 = 15\n#3 = 6 G0 X#3\nG0 X#3\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{1.0, 15.0, 6.0}));
}

void TestGcodeLanguage::namedParameters()
{
    // Locals belong to their subroutine; globals (#<_name>) are shared; EXISTS tells which.
    const Program p = parse("#<a> = 1\n#<_g> = 2\n"
                            "o<s> sub\n  G0 X[EXISTS[#<a>] * 10 + #<_g>]\n  #<a> = 7\no<s> endsub\n"
                            "o<s> call\nG0 X#<a>\nG0 X#<_x>\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{2.0, 1.0, 1.0}));
}

void TestGcodeLanguage::callArguments()
{
    // #1 ... #n are the arguments, the rest of #1 ... #30 read 0, and the caller's come back.
    const Program p = parse("#3 = 4\n#31 = 9\no<s> sub\n  G0 X[#1 + #2 + #3 + #31]\n"
                            "  #1 = 100\no<s> endsub\no<s> call [1] [2]\nG0 X[#3 + #1]\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{12.0, 4.0}));
}

void TestGcodeLanguage::returnValues()
{
    const Program p = parse("o1 sub\n  o2 if [#1 GT 0]\n    o1 return [#1 * 2]\n  o2 endif\n"
                            "o1 endsub [7]\n"
                            "o1 call [3]\nG0 X#<_value>\no1 call [0]\nG0 X#<_value>\n"
                            "G0 X#<_value_returned>\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{6.0, 7.0, 1.0}));
}

void TestGcodeLanguage::loops()
{
    const Program p = parse("#1 = 0\no1 while [#1 LT 5]\n  #1 = [#1 + 1]\n"
                            "  o2 if [#1 EQ 2]\n    o1 continue\n  o2 endif\n"
                            "  o3 if [#1 EQ 4]\n    o1 break\n  o3 endif\n  G0 X#1\no1 endwhile\n"
                            "o4 repeat [2.4]\n  G0 X-1\no4 endrepeat\n"
                            "#2 = 10\no5 do\n  G0 X#2\n  #2 = [#2 + 1]\no5 while [#2 LT 10]\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{1.0, 3.0, -1.0, -1.0, 10.0}));
}

void TestGcodeLanguage::subroutineAfterMainProgram()
{
    // Defined after M2: found by the call. Reached by the flow after being called: an error.
    const Program after = parse("o<late> call [5]\nM2\no<late> sub\n  G0 X#1\no<late> endsub\n");
    QCOMPARE(errors(after), std::string());
    QCOMPARE(xs(after), std::vector<double>{5.0});
    const Program inFlow = parse("o<late> call [5]\no<late> sub\n  G0 X#1\no<late> endsub\nM2\n");
    QVERIFY(errors(inFlow).rfind("gcode.o-word@2:", 0) == 0);
}

void TestGcodeLanguage::subroutineFiles()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string lib = dir.filePath("lib").toStdString();
    QVERIFY(QDir().mkpath(QString::fromStdString(lib)));
    std::ofstream(lib + "/square.ngc") << "o<square> sub\n  G1 X#1 F100\n  G1 X[#1 / 0]\n"
                                          "o<square> endsub\n";
    const std::string main = dir.filePath("main.ngc").toStdString();
    std::ofstream(main) << "G0 X1\no<square> call [4]\nM2\n";
    ParseOptions options;
    options.subroutinePath = {lib};
    const Program p = parseFile(main, options);
    // The error is in the subroutine file, at its line, with the call chain.
    QCOMPARE(p.files.size(), 2u);
    const Diagnostic *e = nullptr;
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity == Severity::Error)
            e = &d;
    QVERIFY(e);
    QCOMPARE(e->file, lib + "/square.ngc");
    QCOMPARE(e->line, 3u);
    QVERIFY2(e->message.find("main.ngc:2") != std::string::npos, e->message.c_str());
    // The move made in the file is attributed to it; the one before to the program.
    QCOMPARE(xs(p), (std::vector<double>{1.0, 4.0}));
    std::size_t fromFile = 0;
    for (std::size_t i = 0; i < p.commands.size(); ++i)
        if (p.commands[i].isMotion() && p.runOf(i).file == 1)
            ++fromFile;
    QCOMPARE(fromFile, 1u);
    // Without the search path the call fails at the call line, naming where it looked.
    const Program missing = parseFile(main, ParseOptions{});
    QVERIFY(errors(missing).rfind("gcode.o-word@2:", 0) == 0);
}

void TestGcodeLanguage::selfCallingFileStopsAtDepth()
{
    QTemporaryDir dir;
    const std::string sub = dir.filePath("again.ngc").toStdString();
    std::ofstream(sub) << "o<again> sub\n  G0 X#1\n  o<again> call [#1 + 1]\no<again> endsub\n";
    const std::string main = dir.filePath("main.ngc").toStdString();
    std::ofstream(main) << "o<again> call [1]\nM2\n";
    const Program p = parseFile(main, ParseOptions{});
    const std::string e = errors(p);
    QVERIFY2(e.find(std::string(code::kCallDepth)) != std::string::npos, e.c_str());
    // LinuxCNC's depth: the tenth nested call fails, nine levels run.
    QCOMPARE(xs(p).size(), 9u);
}

void TestGcodeLanguage::runawayLoopIsAnErrorAtItsLine()
{
    ParseOptions options;
    options.maxBlocks = 10000;
    const Program p = parse("o1 while [1]\n  G0 X1\no1 endwhile\nM2\n", options);
    const std::string e = errors(p);
    QVERIFY2(e.rfind(std::string(code::kRunaway) + "@", 0) == 0, e.c_str());
    QVERIFY(p.commands.size() < 10000);
}

void TestGcodeLanguage::messagesAndDebugSwitch()
{
    const Program p = parse("#1 = 2.5\n(MSG, plain #1)\n(DEBUG, value #1)\n#5599 = 0\n"
                            "(DEBUG, hidden)\n(PRINT, p #1 #<_nothing>)\n#2 = 0.00005\n"
                            "(DEBUG, small #2)\n#5599 = 1\n(DEBUG, small #2)\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(messages(p), (std::vector<std::string>{"plain #1", "value 2.500000",
                                                    "p 2.500000 ######", "small 0.000000"}));
}

void TestGcodeLanguage::g80BesideMotion()
{
    const Program p = parse("G00 G17 G21 G40 G49 G80 G90 X3\nG80 G1 X4 F10\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(xs(p), (std::vector<double>{3.0, 4.0}));
}

void TestGcodeLanguage::plainProgramsStayOnTheFastPath()
{
    // A plain program records no language state: one file, one run.
    const Program p = parse("G0 X1\nG1 X2 F10 (#1 in a comment)\nM2\n");
    QCOMPARE(errors(p), std::string());
    QCOMPARE(p.files.size(), 1u);
    QVERIFY(p.runs.size() <= 1);
}

void TestGcodeLanguage::toolParametersAfterG10L1()
{
    // #5401 ... #5410 show the current tool's table entry [mm] as G10 L1 left it, at once
    // (rs274: before any G43); #5400 the tool number.
    ParseOptions o;
    o.tools[1].lengthMm = 2.0;
    o.tools[2].lengthMm = 0.0;
    const Program p = parse("T1 M6\n(DEBUG, #5400 #5403 #5410)\nG10 L1 P1 Z5 R3\n"
                            "(DEBUG, #5403 #5410)\nG10 L1 P2 Z7\n(DEBUG, #5403)\n"
                            "T2 M6\n(DEBUG, #5400 #5403)\nM2\n",
                            o);
    QCOMPARE(errors(p), std::string());
    QCOMPARE(messages(p),
             (std::vector<std::string>{"1.000000 2.000000 0.000000", "5.000000 6.000000",
                                       "5.000000", "2.000000 7.000000"}));
}

void TestGcodeLanguage::probeParameters()
{
    // No probe trips here: #5061 ... #5069 hold the target in program coordinates, #5070 is 0
    // after every probe, also when the program set it (smartprobe.ngc loops on #5070).
    ParseOptions o;
    o.start = {0, 0, 0, 0, 0, 0};
    o.workOffsets[0] = {10, 0, 0, 0, 0, 0};
    const Program p
        = parse("F100\n#5070 = 1\n#1 = 0\n"
                "o1 while [#5070 NE 0]\n  G38.3 X2 Y3 Z-4\n  #1 = [#1 + 1]\no1 endwhile\n"
                "(DEBUG, #1 #5061 #5062 #5063 #5064 #5070)\n"
                "G20\nG38.5 Z1\n(DEBUG, #5063)\nM2\n",
                o);
    QCOMPARE(errors(p), std::string());
    QCOMPARE(messages(p),
             (std::vector<std::string>{"1.000000 2.000000 3.000000 -4.000000 0.000000 0.000000",
                                       "1.000000"}));
    QCOMPARE(xs(p), (std::vector<double>{12.0, 12.0}));
}

void TestGcodeLanguage::m73RestoresWhenTheSubroutineReturns()
{
    // M73 saves the caller's state; endsub and return bring it back (measured with rs274).
    const Program p = parse("o<s> sub\n  M73\n  G20 G91 F5\n  G1 X1\n"
                            "  o2 if [#1 GT 0]\n    o<s> return\n  o2 endif\no<s> endsub\n"
                            "G21 G90 F300\no<s> call [0]\nG1 X10\no<s> call [1]\nG1 X20\n"
                            "(DEBUG, #<_imperial> #<_absolute> #<_feed>)\nM2\n");
    QCOMPARE(errors(p), std::string());
    const std::vector<double> x = xs(p);
    QCOMPARE(x.size(), 4u);
    QVERIFY(std::abs(x[0] - 25.4) < 1e-9);
    QCOMPARE(x[1], 10.0);
    QVERIFY(std::abs(x[2] - 35.4) < 1e-9);
    QCOMPARE(x[3], 20.0);
    QCOMPARE(messages(p), (std::vector<std::string>{"0.000000 1.000000 300.000000"}));
}

void TestGcodeLanguage::savedStateBelongsToItsCallLevel()
{
    // An M70 of the caller cannot be restored inside a call (rs274: "invalid stack frame").
    const Program p = parse("o<s> sub\n  G0 X1\n  M72\no<s> endsub\nM70\no<s> call\nM2\n");
    QCOMPARE(errors(p), std::string("gcode.modal-state@3:3"));
}

void TestGcodeLanguage::polarCoordinates()
{
    // "@r ^a" from the program's XY zero; in G91 both add to the current distance and angle
    // (measured with rs274: from (1, 1), "G91 @1 ^90" ends at (-1.7071, 1.7071)).
    ParseOptions o;
    o.start = {0, 0, 0, 0, 0, 0};
    o.workOffsets[0] = {5, 0, 0, 0, 0, 0};
    const Program p = parse("G0 @10 ^30\nG0 X1 Y1\nG91 G0 @1 ^90\n@[0.5 * 2]\nG90 ^0\nM2\n", o);
    QCOMPARE(errors(p), std::string());
    std::vector<Position> ends;
    for (const Command &c : p.commands)
        if (c.isMotion())
            ends.push_back(c.end);
    QCOMPARE(ends.size(), 5u);
    const auto near = [](const Position &e, double x, double y) {
        return std::abs(e[0] - x) < 1e-9 && std::abs(e[1] - y) < 1e-9;
    };
    QVERIFY(near(ends[0], 5 + 10 * std::sqrt(0.75), 5));
    const double r2 = std::sqrt(2.0) + 1, r3 = r2 + 1;
    QVERIFY(near(ends[2], 5 - r2 / std::sqrt(2.0), r2 / std::sqrt(2.0)));
    QVERIFY(near(ends[3], 5 - r3 / std::sqrt(2.0), r3 / std::sqrt(2.0)));
    QVERIFY(near(ends[4], 5 + r3, 0));
    // LinuxCNC's errors, at the polar word (at the XY zero: no angle to keep or add to).
    o.workOffsets[0] = {};
    QCOMPARE(errors(parse("G0 @10\nM2\n", o)), std::string("gcode.modal-conflict@1:4"));
    QCOMPARE(errors(parse("G91 G0 @1 ^0\nM2\n", o)), std::string("gcode.modal-conflict@1:8"));
    QCOMPARE(errors(parse("G0 X1 ^45\nM2\n", o)), std::string("gcode.modal-conflict@1:7"));
}

namespace {

/// The (x, y) of every feed move (the bottom of each hole of a cycle) [mm].
std::vector<std::pair<double, double>> holes(const Program &p)
{
    std::vector<std::pair<double, double>> out;
    for (const Command &c : p.commands)
        if (c.isMotion() && c.motion == MotionKind::Linear)
            out.emplace_back(c.end[0], c.end[1]);
    return out;
}

bool nearHole(const std::pair<double, double> &h, double x, double y)
{
    return std::abs(h.first - x) < 1e-4 && std::abs(h.second - y) < 1e-4;
}

} // namespace

void TestGcodeLanguage::polarStepOnRepeatedCycles()
{
    // LinuxCNC's hole-circle.ngc: G91 "^60 L6" turns every repeat by 60 degrees around the
    // program's XY zero (rs274 -g: six holes on the circle, the last back at the start).
    ParseOptions o;
    o.start = {0, 0, 0, 0, 0, 0};
    const Program circle = parse("G21 F100\nG0 X30 Y0 Z5\nG91 G81 R-3 Z-4 ^60 L6\nM2\n", o);
    QCOMPARE(errors(circle), std::string());
    const auto c = holes(circle);
    QCOMPARE(c.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k) {
        const double a = double(k + 1) * std::acos(-1.0) / 3.0;
        QVERIFY2(nearHole(c[k], 30 * std::cos(a), 30 * std::sin(a)), std::to_string(k).c_str());
    }
    // The step is applied again from where each repeat starts (not accumulated): past the
    // zero the radius is negative, and the next repeat measures from the point it reached
    // (rs274 -g from (1, 0), "@-2 ^10 L3": (-0.9848, -0.1736) (0.9397, 0.3420) (-0.8660, -0.5)).
    const Program back = parse("G21 F100\nG0 X1 Y0 Z5\nG91 G81 R-1 Z-3 @-2 ^10 L3\nM2\n", o);
    QCOMPARE(errors(back), std::string());
    const auto b = holes(back);
    QCOMPARE(b.size(), 3u);
    QVERIFY(nearHole(b[0], -0.984808, -0.173648));
    QVERIFY(nearHole(b[1], 0.939693, 0.342020));
    QVERIFY(nearHole(b[2], -0.866025, -0.5));
    // A modal cycle line with only polar words and L, in a work offset: from the program zero.
    o.workOffsets[0] = {100, 50, 0, 0, 0, 0};
    const Program row = parse("G21 F100\nG0 X10 Y0 Z5\nG99 G91 G81 R-1 Z-3 @0\n@5 ^90 L2\nM2\n", o);
    QCOMPARE(errors(row), std::string());
    const auto r = holes(row);
    QCOMPARE(r.size(), 3u);
    QVERIFY(nearHole(r[1], 100, 50 + 15));
    QVERIFY(nearHole(r[2], 100 - 20, 50));
    // A repeat that starts at the XY zero: the holes before it are drilled, then the error at
    // the polar word (rs274: "indeterminate when at the origin").
    o.workOffsets[0] = {};
    const Program zero = parse("G21 F100\nG0 X10 Y0 Z5\nG91 G81 R-3 Z-4 @-5 L3\nM2\n", o);
    QCOMPARE(errors(zero), std::string("gcode.modal-conflict@3:17"));
    QCOMPARE(holes(zero).size(), 2u);
    QVERIFY(nearHole(holes(zero)[1], 0, 0));
    // Polar words only in the XY plane selected before the line (rs274 refuses both).
    QCOMPARE(errors(parse("G21 G18 F100\nG91 G81 R-1 Y-3 @2 ^30 L3\nM2\n", o)),
             std::string("gcode.modal-conflict@2:17"));
    QCOMPARE(errors(parse("G18\nG17 G0 @1 ^90\nM2\n", o)), std::string("gcode.modal-conflict@2:8"));
}

QTEST_GUILESS_MAIN(TestGcodeLanguage)
#include "tst_gcode_language.moc"
