// Cutter radius compensation (G40 G41 G42 G41.1 G42.1): the plane geometry of offsets, corners
// and crossings, and whole programs whose compensated moves, source lines and errors were
// measured with LinuxCNC 2.9's `rs274 -g` (the differential CTest oracle_rs274_corpus compares
// the programs of tests/data/ngc/comp; these tests pin single rules).
#include "gcode/cutter_comp.h"
#include "gcode/diagnostic_codes.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/tool_table.h"
#include "hexamill/motion/run_from_line.h"

#include <QDir>
#include <QRegularExpression>
#include <QTest>

#include <cmath>
#include <fstream>

using namespace hexamill;
using namespace hexamill::gcode;
using comp::Element;
using comp::Vec2;

namespace {

constexpr double kIn = 25.4;

bool near(Vec2 a, Vec2 b, double tolerance = 1e-4)
{
    return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance;
}

Element line(Vec2 a, Vec2 b)
{
    Element e;
    e.start = a;
    e.end = b;
    return e;
}

Element arc(Vec2 a, Vec2 b, Vec2 centre, bool ccw)
{
    Element e = line(a, b);
    e.arc = true;
    e.centre = centre;
    e.radius = comp::norm(a - centre);
    e.ccw = ccw;
    return e;
}

/// Tools 1 (D 0.5 in), 2 (D 1 in) and 3 (D 0.125 in), as in LinuxCNC's inch tool table.
ParseOptions inchTools()
{
    ParseOptions o;
    o.fileName = "comp.ngc";
    o.start = {0, 0, 0, 0, 0, 0};
    o.tools[1].diameterMm = 0.5 * kIn;
    o.tools[2].diameterMm = 1.0 * kIn;
    o.tools[3].diameterMm = 0.125 * kIn;
    return o;
}

Program run(const std::string &body)
{
    return parseProgram("G20 G17 G90 F100\nG0 X0 Y0\n" + body, inchTools());
}

/// The motions as "kind x y" in inches (kind L line, R rapid, W clockwise, C counterclockwise;
/// an arc adds its centre), and the line of each.
QString describeMotions(const Program &p, bool withLines = false)
{
    QString s;
    for (const Command &c : p.commands) {
        if (!c.isMotion())
            continue;
        const char kind = c.motion == MotionKind::Rapid    ? 'R'
                          : c.motion == MotionKind::Linear ? 'L'
                          : c.motion == MotionKind::ArcCW  ? 'W'
                                                           : 'C';
        s += QStringLiteral("%1 %2 %3")
                 .arg(kind)
                 .arg(c.end[0] / kIn, 0, 'f', 4)
                 .arg(c.end[1] / kIn, 0, 'f', 4);
        if (c.isArc()) {
            const ArcData &a = p.arcs[c.aux];
            s += QStringLiteral(" @%1 %2")
                     .arg(a.centre.x() / kIn, 0, 'f', 4)
                     .arg(a.centre.y() / kIn, 0, 'f', 4);
        }
        if (withLines)
            s += QStringLiteral(" :%1").arg(c.line);
        s += QStringLiteral("; ");
    }
    s.replace(QStringLiteral("-0.0000"), QStringLiteral("0.0000"));
    return s;
}

QString errors(const Program &p)
{
    QString s;
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity == Severity::Error)
            s += QStringLiteral("%1@%2:%3; ")
                     .arg(QString::fromStdString(d.code))
                     .arg(d.line)
                     .arg(d.column);
    return s;
}

} // namespace

class TestGcodeCutterComp : public QObject
{
    Q_OBJECT

private slots:
    void offsetsLinesAndArcs();
    void classifiesCorners();
    void intersectsCarriers();
    void picksTheInsideCorner();
    void entryArcCentre();
    void detectsReversedMoves();

    void outsideCornersGetArcs();
    void insideCornersAreCutBack();
    void entryIsSquareToItsDirection();
    void heldMoveKeepsItsLine();
    void zMovesAndMessagesWhileHeld();
    void rapidCornerIsStraight();
    void smallOutsideTurnsGetNoArc();
    void arcEntryMovesTheCentre();
    void toolFromTableOrSpindle();
    void dynamicDiameter();
    void languagePathCompensates();
    void m72RestoresCompensation();
    void runFromLineInsideCompensation();
    void xzPlaneCompensates();
    void errors_data();
    void errors();
    void errorProgramsFailAtRs274sLine();
};

void TestGcodeCutterComp::offsetsLinesAndArcs()
{
    Element out;
    QVERIFY(comp::offsetElement(line({0, 0}, {10, 0}), comp::kLeft, 1.0, out));
    QVERIFY(near(out.start, {0, 1}) && near(out.end, {10, 1}));
    QVERIFY(comp::offsetElement(line({0, 0}, {0, 10}), comp::kRight, 2.0, out));
    QVERIFY(near(out.start, {2, 0}) && near(out.end, {2, 10}));
    // Left of a counterclockwise arc is its centre's side: the radius shrinks.
    QVERIFY(comp::offsetElement(arc({10, 0}, {0, 10}, {0, 0}, true), comp::kLeft, 1.0, out));
    QCOMPARE(out.radius, 9.0);
    QVERIFY(near(out.start, {9, 0}) && near(out.end, {0, 9}));
    QVERIFY(comp::offsetElement(arc({10, 0}, {0, -10}, {0, 0}, false), comp::kLeft, 1.0, out));
    QCOMPARE(out.radius, 11.0);
    // A tool as big as the arc has no offset arc.
    QVERIFY(!comp::offsetElement(arc({1, 0}, {0, 1}, {0, 0}, true), comp::kLeft, 1.0, out));
    QVERIFY(comp::offsetElement(arc({1, 0}, {0, 1}, {0, 0}, true), comp::kRight, 1.0, out));
}

void TestGcodeCutterComp::classifiesCorners()
{
    const Vec2 east{1, 0}, north{0, 1}, south{0, -1}, west{-1, 0};
    QVERIFY(comp::classifyCorner(east, north, comp::kLeft) == comp::Corner::Inside);
    QVERIFY(comp::classifyCorner(east, north, comp::kRight) == comp::Corner::Outside);
    QVERIFY(comp::classifyCorner(east, south, comp::kLeft) == comp::Corner::Outside);
    QVERIFY(comp::classifyCorner(east, east, comp::kLeft) == comp::Corner::Tangent);
    // A reversal is an outside corner on either side.
    QVERIFY(comp::classifyCorner(east, west, comp::kLeft) == comp::Corner::Outside);
    QVERIFY(comp::classifyCorner(east, west, comp::kRight) == comp::Corner::Outside);
    // Outside turns below 0.05 rad get no arc; inside ones are cut however small.
    const double a = 0.049, b = 0.051;
    QVERIFY(comp::classifyCorner(east, {std::cos(a), -std::sin(a)}, comp::kLeft)
            == comp::Corner::Tangent);
    QVERIFY(comp::classifyCorner(east, {std::cos(b), -std::sin(b)}, comp::kLeft)
            == comp::Corner::Outside);
    QVERIFY(comp::classifyCorner(east, {std::cos(1e-4), std::sin(1e-4)}, comp::kLeft)
            == comp::Corner::Inside);
}

void TestGcodeCutterComp::intersectsCarriers()
{
    Vec2 p[2];
    QCOMPARE(comp::intersect(line({0, 1}, {10, 1}), line({3, -5}, {3, 5}), p), 1);
    QVERIFY(near(p[0], {3, 1}));
    QCOMPARE(comp::intersect(line({0, 1}, {10, 1}), line({0, 2}, {10, 2}), p), 0);
    // A line through a circle of radius 5 at the origin, at y = 3: x = -4 and 4.
    QCOMPARE(comp::intersect(line({-10, 3}, {10, 3}), arc({5, 0}, {0, 5}, {0, 0}, true), p), 2);
    QVERIFY((near(p[0], {-4, 3}) && near(p[1], {4, 3}))
            || (near(p[0], {4, 3}) && near(p[1], {-4, 3})));
    QCOMPARE(comp::intersect(line({-10, 6}, {10, 6}), arc({5, 0}, {0, 5}, {0, 0}, true), p), 0);
    // Two circles of radius 5, centres 6 apart: at x = 3, y = ±4.
    QCOMPARE(
        comp::intersect(arc({5, 0}, {0, 5}, {0, 0}, true), arc({11, 0}, {6, 5}, {6, 0}, true), p),
        2);
    QVERIFY(near(p[0], {3, 4}) || near(p[0], {3, -4}));
    QCOMPARE(comp::intersect(arc({0.5, 0}, {0, 0.5}, {0, 0}, true),
                             arc({11, 0}, {6, 5}, {6, 0}, true), p),
             0);
}

void TestGcodeCutterComp::picksTheInsideCorner()
{
    // rs274: G42 D1 (r 0.5) around two CCW half circles of radius 1 centred at (3,0) and
    // (5,0): the offset circles (radius 1.5) meet at (4, ±1.118); the tool below the path
    // takes (4, -1.118), the crossing reached going back least along the first arc.
    Element first = arc({1.5, 0}, {4.5, 0}, {3, 0}, true);
    first.radius = 1.5;
    Element second = arc({3.5, 0}, {6.5, 0}, {5, 0}, true);
    second.radius = 1.5;
    Vec2 p;
    QVERIFY(comp::insideCornerPoint(first, second, p));
    QVERIFY(near(p, {4, -1.1180}));
    // A line then a circle: of x = 3 ± 1.4142 on y = -0.5 the one behind the line's end.
    Element circle = arc({1.5, 0}, {4.5, 0}, {3, 0}, true);
    circle.radius = 1.5;
    QVERIFY(comp::insideCornerPoint(line({0, -0.5}, {2, -0.5}), circle, p));
    QVERIFY(near(p, {1.5858, -0.5}));
}

void TestGcodeCutterComp::entryArcCentre()
{
    // rs274: G41 D1 (r 0.5) entering with G2 X3 Y1 R2 from the origin: the offset end
    // (3.2782, 1.4155) is reached by an arc of radius 2.125 around (2.0959, -0.3503).
    Vec2 centre;
    double radius = 0;
    QVERIFY(comp::entryArcCentre({0, 0}, {3.27816, 1.41548}, {1.88730, -0.66190}, centre, radius));
    QVERIFY(near(centre, {2.0959, -0.3503}));
    QVERIFY(std::abs(radius - 2.125) < 1e-3);
}

void TestGcodeCutterComp::detectsReversedMoves()
{
    QVERIFY(!comp::reversed(line({0, 0}, {1, 0}), {1, 0}, 0));
    QVERIFY(comp::reversed(line({1, 0}, {0.5, 0}), {1, 0}, 0));
    const Element quarter = arc({1, 0}, {0, 1}, {0, 0}, true);
    QVERIFY(!comp::reversed(quarter, {0, 0}, 1.5707963267948966));
    // Its end cut back past its start: it would sweep nearly a full turn.
    QVERIFY(comp::reversed(arc({0, 1}, {1, 0}, {0, 0}, true), {0, 0}, 1.5707963267948966));
}

void TestGcodeCutterComp::outsideCornersGetArcs()
{
    // rs274 -g: G42 around a counterclockwise square: every corner an arc around it.
    const Program p
        = run("G42 D2\nG1 X10 Y0\nG1 X10 Y10\nG1 X0 Y10\nG1 X0 Y0\nG40\nG1 X-5 Y-5\nM2\n");
    QCOMPARE(::errors(p), QString());
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 10.0000 -0.5000; C 10.5000 0.0000 @10.0000 0.0000; "
                            "L 10.5000 10.0000; C 10.0000 10.5000 @10.0000 10.0000; "
                            "L 0.0000 10.5000; C -0.5000 10.0000 @0.0000 10.0000; "
                            "L -0.5000 0.0000; L -5.0000 -5.0000; "));
}

void TestGcodeCutterComp::insideCornersAreCutBack()
{
    // rs274 -g: G41 inside the same square; and G42 along an angled path (the entry is cut
    // back where the offset lines cross).
    Program p = run("G41 D2\nG1 X10 Y0\nG1 X10 Y10\nG1 X0 Y10\nG1 X0 Y0\nG40\nG1 X-5 Y-5\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 9.5000 0.5000; L 9.5000 9.5000; L 0.5000 9.5000; "
                            "L 0.5000 0.0000; L -5.0000 -5.0000; "));
    p = run("G42 D2\nG1 X2 Y1\nG1 X4 Y0\nG1 X4 Y-3\nG40\nG0 X0 Y0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 0.4410; L 3.5000 -0.3090; "
                            "L 3.5000 -3.0000; R 0.0000 0.0000; "));
}

void TestGcodeCutterComp::entryIsSquareToItsDirection()
{
    const Program p = run("G42 D2\nG0 X1 Y-5\nG40\nG0 X0 Y0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; R 0.5097 -5.0981; R 0.0000 0.0000; "));
}

void TestGcodeCutterComp::heldMoveKeepsItsLine()
{
    // The corner arc belongs to the line that made it; each move keeps its own line although
    // it is only known once the next line has run.
    const Program p = run("G42 D2\nG1 X2 Y0\nG1 X2 Y2\nG40\nG1 X0\nM2\n");
    QCOMPARE(describeMotions(p, true),
             QStringLiteral("R 0.0000 0.0000 :2; L 2.0000 -0.5000 :4; "
                            "C 2.5000 0.0000 @2.0000 0.0000 :5; L 2.5000 2.0000 :5; "
                            "L 0.0000 2.0000 :7; "));
    // The programmed path of the compensated moves, for the 3D view's overlay.
    QCOMPARE(p.programmedPath.size(), std::size_t(2));
    QCOMPARE(p.programmedPath[0].line, 4u);
    QCOMPARE(p.programmedPath[0].end[0] / kIn, 2.0);
    QCOMPARE(p.programmedPath[1].start[0] / kIn, 2.0);
    QCOMPARE(p.programmedPath[1].end[1] / kIn, 2.0);
    QCOMPARE(p.programmedPath[1].line, 5u);
}

void TestGcodeCutterComp::zMovesAndMessagesWhileHeld()
{
    // rs274 -g: the Z move and the dwell stay after the held move and move with its inside
    // corner; a message comes out at once, before the held move.
    const Program p = run("G41 D2\nG1 X2 Y0\nG4 P1\nG1 Z-1\n(MSG, hi)\nG1 X2 Y2\nG40\nG1 X0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 1.5000 0.5000; L 1.5000 0.5000; L 1.5000 2.0000; "
                            "L 0.0000 2.0000; "));
    std::vector<CommandKind> kinds;
    for (const Command &c : p.commands)
        if (c.kind != CommandKind::End)
            kinds.push_back(c.kind);
    const std::vector<CommandKind> expected{
        CommandKind::Motion, CommandKind::Message, CommandKind::Motion, CommandKind::Dwell,
        CommandKind::Motion, CommandKind::Motion,  CommandKind::Motion};
    QVERIFY(kinds == expected);
    QCOMPARE(p.commands[4].end[2] / kIn, -1.0);
}

void TestGcodeCutterComp::rapidCornerIsStraight()
{
    const Program p = run("G42 D2\nG1 X2 Y0\nG0 X2 Y2\nG1 X0 Y2\nG40\nG1 X0 Y0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 -0.5000; R 2.5000 0.0000; R 2.5000 2.0000; "
                            "C 2.0000 2.5000 @2.0000 2.0000; L 0.0000 2.5000; L 0.0000 0.0000; "));
}

void TestGcodeCutterComp::smallOutsideTurnsGetNoArc()
{
    // rs274 -g: a 1 degree outside turn; the next move starts where the tool is.
    const Program p = run("G41 D2\nG1 X2 Y0\nG1 X4 Y-0.0349\nG40\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 0.5000; L 4.0087 0.4650; "));
}

void TestGcodeCutterComp::arcEntryMovesTheCentre()
{
    // rs274 -g: the entry arc runs from the tool to the offset arc, and its end is then cut
    // back by the inside corner with the next line.
    const Program p = run("G41 D2\nG2 X3 Y1 R2\nG1 X5\nG40\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; W 3.1409 1.5000 @2.0959 -0.3503; L 5.0000 1.5000; "));
}

void TestGcodeCutterComp::toolFromTableOrSpindle()
{
    // No D: the tool in the spindle (tool 1, r 0.25 in); no tool at all: radius 0.
    Program p = run("T1 M6\nG42\nG1 X2 Y0\nG40\nG1 X0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 -0.2500; L 0.0000 0.0000; "));
    p = run("G42\nG1 X2 Y0\nG1 X2 Y2\nG40\nG1 X0\nM2\n");
    QCOMPARE(
        describeMotions(p),
        QStringLiteral("R 0.0000 0.0000; L 2.0000 0.0000; L 2.0000 2.0000; L 0.0000 2.0000; "));
}

void TestGcodeCutterComp::dynamicDiameter()
{
    // G41.1/G42.1 D is the diameter in program units; a negative one puts the tool on the
    // other side (rs274 -g).
    Program p = run("G41.1 D1\nG1 X2 Y0\nG40\nG1 X0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 0.5000; L 0.0000 0.0000; "));
    p = run("G41.1 D-1\nG1 X2 Y0\nG40\nG1 X0\nM2\n");
    QCOMPARE(describeMotions(p),
             QStringLiteral("R 0.0000 0.0000; L 2.0000 -0.5000; L 0.0000 0.0000; "));
}

void TestGcodeCutterComp::languagePathCompensates()
{
    // The same square through a subroutine with parameters: the same moves as the plain path.
    const std::string plain
        = "G20 G17 G90 F100\nG0 X0 Y0\nG42 D2\nG1 X2 Y0\nG1 X2 Y2\nG40\nG1 X0\nM2\n";
    const std::string language = "o<side> sub\n  G1 X#1 Y#2\no<side> endsub\n"
                                 "G20 G17 G90 F100\nG0 X0 Y0\nG42 D2\no<side> call [2] [0]\n"
                                 "o<side> call [2] [2]\n(DEBUG, #<_ccomp>)\nG40\nG1 X0\nM2\n";
    const Program a = parseProgram(plain, inchTools());
    const Program b = parseProgram(language, inchTools());
    QCOMPARE(::errors(b), QString());
    QCOMPARE(describeMotions(b), describeMotions(a));
    bool found = false;
    for (const Command &c : b.commands)
        if (c.kind == CommandKind::Message)
            found = b.texts[c.aux].find("420") != std::string::npos;
    QVERIFY(found);
}

void TestGcodeCutterComp::m72RestoresCompensation()
{
    // rs274 -g: M72 restores the side of compensation as part of the modal state. Saved off and
    // restored while G41 is on, it is a G40: the next move goes to the programmed point.
    const Program off = run("T1 M6\nM70\nG41\nG1 X1 Y0\nG1 X1 Y1\nM72\nG1 X0 Y1\nG1 X0 Y0\nM2\n");
    QCOMPARE(::errors(off), QString());
    QCOMPARE(describeMotions(off),
             QStringLiteral("R 0.0000 0.0000; L 0.7500 0.2500; L 0.7500 1.0000; L 0.0000 1.0000; "
                            "L 0.0000 0.0000; "));
    // Saved as G42.1 D0.4 and restored after G40: a bare G42, with the radius of the tool in
    // the spindle now (T3, 0.0625 in), not the saved D; the next move is an entry move.
    const Program on = run("T1 M6\nG42.1 D0.4\nG1 X1 Y0\nM70\nG40\nG1 X1 Y1\nT3 M6\nM72\n"
                           "G1 X0 Y1\nG1 X0 Y0\nM2\n");
    QCOMPARE(::errors(on), QString());
    QCOMPARE(describeMotions(on),
             QStringLiteral("R 0.0000 0.0000; L 1.0000 -0.2000; L 1.0000 1.0000; "
                            "L 0.0000 1.0625; C -0.0625 1.0000 @0.0000 1.0000; "
                            "L -0.0625 0.0000; "));
    // From one side to the other it is refused, at the M72 ("Cannot turn cutter radius comp on
    // when on").
    const Program side
        = run("T1 M6\nG41\nG1 X1 Y0\nM70\nG40\nG1 X1 Y1\nG42\nG1 X2 Y1\nM72\nG1 X2 Y2\nM2\n");
    QCOMPARE(::errors(side), QStringLiteral("gcode.cutter-comp@11:1; "));
    // Nor restore another plane while it is on (rs274: "Cannot change planes with cutter
    // radius compensation on", even though the same restore turns it off).
    const Program plane = run("T1 M6\nM70\nG18\nG41\nG1 Z1 X0\nG1 Z1 X1\nM72\nG1 X0 Y1\nM2\n");
    QCOMPARE(::errors(plane), QStringLiteral("gcode.cutter-comp@9:1; "));
}

void TestGcodeCutterComp::runFromLineInsideCompensation()
{
    // The commands are already compensated: resumed at a line inside G41 ... G40, the approach
    // ends where the offset path is before that line, and the rest is the same offset path
    // (LinuxCNC's GUIs refuse such a start: their interpreter cannot rebuild the held move).
    const Program p = run("T1 M6\nG41\nG1 X1 Y0\nG1 X1 Y1\nG1 X0 Y1\nG1 X0 Y0\nG40\nG1 X-1\nM2\n");
    QCOMPARE(::errors(p), QString());
    const motion::RunFromLine r = motion::programFromLine(p, 7);
    QVERIFY2(r.program, r.error.c_str());
    std::size_t first = 0; // the first command of line 7 in the original
    while (!(p.commands[first].isMotion() && p.commands[first].line >= 7))
        ++first;
    const Position before = p.commands[first - 1].end; // the inside corner (0.75, 0.75)
    QVERIFY(std::abs(before[0] / kIn - 0.75) < 1e-9 && std::abs(before[1] / kIn - 0.75) < 1e-9);
    const auto &c = r.program->commands;
    std::size_t k = 0;
    while (k < c.size() && !(c[k].isMotion() && c[k].end == p.commands[first].end))
        ++k;
    QVERIFY(k < c.size());
    QCOMPARE(c[k - 1].end, before); // the approach's last move
    QCOMPARE(c.size() - k, p.commands.size() - first);
    // The programmed-path overlay keeps the compensated moves from that line on.
    QVERIFY(!r.program->programmedPath.empty());
    for (const ProgrammedMove &m : r.program->programmedPath)
        QVERIFY(m.line >= 7);
}

void TestGcodeCutterComp::xzPlaneCompensates()
{
    // G18: the plane's coordinates are (Z, X) as in LinuxCNC's canon, G41 left of the
    // direction seen from +Y (rs274 -g with tool 1, D0.5 in: the entry ends at X0.25 Z0.75,
    // the inside corner is cut back there, the G2 arc grows to R0.75 around Z1.5 X1).
    const Program p = parseProgram("G20 G18 G90 F10\nT1 M6\nG41\nG1 Z1 X0\nG1 Z1 X1\n"
                                   "G2 Z2 X1 R0.5\nG40\nG1 Z3 X0\nM2\n",
                                   inchTools());
    QCOMPARE(::errors(p), QString());
    QStringList got;
    for (const Command &c : p.commands) {
        if (!c.isMotion())
            continue;
        QString s = QStringLiteral("%1 %2 %3")
                        .arg(c.isArc() ? (c.motion == MotionKind::ArcCW ? "W" : "C") : "L")
                        .arg(c.end[0] / kIn, 0, 'f', 4)
                        .arg(c.end[2] / kIn, 0, 'f', 4);
        if (c.isArc())
            s += QStringLiteral(" @%1 %2")
                     .arg(p.arcs[c.aux].centre.x() / kIn, 0, 'f', 4)
                     .arg(p.arcs[c.aux].centre.z() / kIn, 0, 'f', 4);
        got << s.replace(QStringLiteral("-0.0000"), QStringLiteral("0.0000"));
    }
    QCOMPARE(got, (QStringList{"L 0.2500 0.7500", "L 1.0000 0.7500",
                               "W 1.0000 2.2500 @1.0000 1.5000", "L 0.0000 3.0000"}));
    // Lathe tool orientations move the controlled point: refused at the L word.
    QCOMPARE(::errors(parseProgram("G18 F10\nG41.1 D0.5 L3\nG1 Z1\nM2\n", inchTools())),
             QStringLiteral("gcode.unsupported@2:12; "));
    // The XZ plane in a rotated system would be tilted against the machine's.
    QCOMPARE(::errors(parseProgram("G18 F10\nG10 L2 P1 R30\nT1 M6\nG41\nG1 Z1\nM2\n", inchTools())),
             QStringLiteral("gcode.unsupported@4:1; "));
}

void TestGcodeCutterComp::errors_data()
{
    QTest::addColumn<QByteArray>("body");
    QTest::addColumn<QString>("expected");
    // Lines count from the two header lines of run(); every case refused by rs274 at the
    // same line.
    QTest::newRow("entry too short")
        << QByteArray("G41 D1\nG1 X0.2 Y0\nG40\nM2\n") << "gcode.cutter-comp@4:1; ";
    QTest::newRow("Z-only entry") << QByteArray("G41 D1\nG1 Z-1\nG1 X2 Y0\nG40\nM2\n")
                                  << "gcode.cutter-comp@4:1; ";
    QTest::newRow("arc after G40 and a Z move is fine")
        << QByteArray("G41 D2\nG1 X2 Y0\nG40\nG1 Z1\nG2 X3 Y1 R1\nM2\n") << "";
    QTest::newRow("gouge") << QByteArray("G41 D2\nG1 X2 Y0\nG1 X2 Y0.3\nG1 X0 Y0.3\nG40\nM2\n")
                           << "gcode.cutter-comp@6:1; ";
    QTest::newRow("tool bigger than arc")
        << QByteArray("G41 D2\nG1 X2 Y0\nG3 X2.4 Y0.4 R0.4\nG40\nM2\n")
        << "gcode.cutter-comp@5:1; ";
    QTest::newRow("arc after G40")
        << QByteArray("G41 D2\nG1 X2 Y0\nG40\nG2 X3 Y1 R1\nM2\n") << "gcode.cutter-comp@6:1; ";
    QTest::newRow("on twice") << QByteArray("G41 D2\nG1 X2 Y0\nG42 D2\nG1 X4\nM2\n")
                              << "gcode.cutter-comp@5:1; ";
    QTest::newRow("YZ plane") << QByteArray("G19\nG41 D2\nG1 Y2\nM2\n")
                              << "gcode.cutter-comp@4:1; ";
    QTest::newRow("XZ entry along Y")
        << QByteArray("G18\nG41 D2\nG1 Y2\nM2\n") << "gcode.cutter-comp@5:1; ";
    QTest::newRow("tool change") << QByteArray("G41 D2\nG1 X2 Y0\nT1 M6\nG1 X4\nM2\n")
                                 << "gcode.cutter-comp@5:4; ";
    QTest::newRow("plane change") << QByteArray("G41 D2\nG1 X2 Y0\nG18\nG1 X4\nM2\n")
                                  << "gcode.cutter-comp@5:1; ";
    QTest::newRow("G28") << QByteArray("G41 D2\nG1 X2 Y0\nG28\nM2\n") << "gcode.cutter-comp@5:1; ";
    QTest::newRow("G53") << QByteArray("G41 D2\nG1 X2 Y0\nG53 G1 X4\nM2\n")
                         << "gcode.cutter-comp@5:1; ";
    QTest::newRow("G92") << QByteArray("G41 D2\nG1 X2 Y0\nG92 X0\nM2\n")
                         << "gcode.cutter-comp@5:1; ";
    QTest::newRow("G55") << QByteArray("G41 D2\nG1 X2 Y0\nG55\nM2\n") << "gcode.cutter-comp@5:1; ";
    QTest::newRow("G43") << QByteArray("G41 D2\nG1 X2 Y0\nG43 H1\nM2\n")
                         << "gcode.cutter-comp@5:1; ";
    QTest::newRow("tool not in table")
        << QByteArray("G41 D7\nG1 X2 Y0\nM2\n") << "gcode.cutter-comp@3:5; ";
    QTest::newRow("fractional D") << QByteArray("G41 D1.5\nG1 X2 Y0\nM2\n")
                                  << "gcode.number-range@3:5; ";
    QTest::newRow("G41.1 without D")
        << QByteArray("G41.1\nG1 X2 Y0\nM2\n") << "gcode.missing-word@3:1; ";
    QTest::newRow("G41.1 L in XY")
        << QByteArray("G41.1 D1 L2\nG1 X2 Y0\nM2\n") << "gcode.cutter-comp@3:10; ";
}

void TestGcodeCutterComp::errors()
{
    QFETCH(QByteArray, body);
    QFETCH(QString, expected);
    const Program p = run(body.toStdString());
    QCOMPARE(::errors(p), expected);
    for (const Diagnostic &d : p.diagnostics)
        QVERIFY2(d.message.size() > 20 && d.message.back() != ' ', d.message.c_str());
}

void TestGcodeCutterComp::errorProgramsFailAtRs274sLine()
{
    // Each error program of the oracle corpus names, in its first line, the line rs274 -g
    // refuses (the oracle CTest checks that both refuse and agree up to there, not the line).
    const std::string folder = HEXAMILL_SOURCE_DIR "/tests/data/ngc/comp";
    const ToolTableFile table = readToolTable(folder + "/tooltable.tbl", kIn);
    QVERIFY(!table.hasErrors());
    ParseOptions options;
    options.start = {0, 0, 0, 0, 0, 0};
    options.tools = table.tools;
    const QStringList files
        = QDir(QString::fromStdString(folder)).entryList({QStringLiteral("comp_err_*.ngc")});
    QVERIFY(files.size() >= 15);
    for (const QString &name : files) {
        const std::string path = folder + "/" + name.toStdString();
        options.fileName = path;
        const Program p = parseFile(path, options);
        // (QRegularExpression: GCC 12's std::regex trips -Wmaybe-uninitialized at -O1.)
        std::ifstream in(path);
        std::string first;
        std::getline(in, first);
        const QRegularExpressionMatch m
            = QRegularExpression(QStringLiteral("rs274 refuses line ([0-9]+)"))
                  .match(QString::fromStdString(first));
        QVERIFY2(m.hasMatch(), qPrintable(name));
        const auto expected = static_cast<std::uint32_t>(m.captured(1).toUInt());
        const Diagnostic *error = nullptr;
        for (const Diagnostic &d : p.diagnostics)
            if (d.severity == Severity::Error && !error)
                error = &d;
        QVERIFY2(error, qPrintable(name));
        QVERIFY2(error->line == expected,
                 qPrintable(QStringLiteral("%1: error at line %2, rs274 at %3: %4")
                                .arg(name)
                                .arg(error->line)
                                .arg(expected)
                                .arg(QString::fromStdString(error->message))));
    }
}

QTEST_GUILESS_MAIN(TestGcodeCutterComp)
#include "tst_gcode_cutter_comp.moc"
