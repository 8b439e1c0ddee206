// The stock (hexamill/validate/stock.h): the (STOCK ...) comment's forms and its warnings at
// line and column, the box from the program's cutting moves (top at Z0 or at the highest
// level cut, arcs by their extremes, moves in the air left out, the tool's radius), the work
// frame both ways and the checks of where the stock sits.

#include "hexamill/gcode/parser.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/stock.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "validate/codes.h"

#include <QTest>

#include <cmath>

using namespace hexamill;
using validate::StockBox;

namespace {

gcode::Program parseAt(const std::string &text, const gcode::Position &g54 = {})
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine(), g54);
    o.fileName = "test.nc";
    o.recordModal = true;
    return gcode::parseProgram(text, o);
}

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol = 1e-9)
{
    return (a - b).cwiseAbs().maxCoeff() <= tol;
}

QString str(const Eigen::Vector3d &v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z());
}

} // namespace

class TestStock : public QObject
{
    Q_OBJECT

private slots:
    void commentForms_data();
    void commentForms();
    void badCommentsWarnAtTheirColumn_data();
    void badCommentsWarnAtTheirColumn();
    void laterCommentsAreIgnored();
    void commentUnits();
    void otherCommentsAreNotStock();

    void extentsTopAtZeroForCutsBelowIt();
    void extentsTopAtHighestLevelCutAboveZero();
    void extentsArcsByTheirExtremes();
    void extentsGrowByTheToolRadius();
    void extentsNoneWithoutFeeds();
    void extentsInTheWorkFrame();

    void frameRoundTrip();
    void checksBelowTableAndReach();
};

void TestStock::commentForms_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("x0");
    QTest::addColumn<double>("y0");
    QTest::addColumn<double>("z0");
    QTest::addColumn<double>("x1");
    QTest::addColumn<double>("y1");
    QTest::addColumn<double>("z1");
    QTest::newRow("corner+size") << "(STOCK X0 Y0 Z-20 W100 L80 H20)" << 0. << 0. << -20. << 100.
                                 << 80. << 0.;
    QTest::newRow("two corners") << "(STOCK X0 Y0 Z-20 X100 Y80 Z0)" << 0. << 0. << -20. << 100.
                                 << 80. << 0.;
    QTest::newRow("corners any order")
        << "(stock x100 y80 z0 x0 y0 z-20)" << 0. << 0. << -20. << 100. << 80. << 0.;
    QTest::newRow("sizes only: top at Z0")
        << "(STOCK W50 L40 H10)" << 0. << 0. << -10. << 50. << 40. << 0.;
    QTest::newRow("separators") << "G0 X0 ( Stock: X=-50, Y=-40.5, Z=-12, W=100, L=81, H=12.5 )"
                                << -50. << -40.5 << -12. << 50. << 40.5 << 0.5;
    QTest::newRow("glued words") << "(STOCKX-5Y-5Z-3W10L10H3)" << -5. << -5. << -3. << 5. << 5.
                                 << 0.;
    QTest::newRow("after a header") << "%\n(made by CAM)\n\n(STOCK X.5 Y+1 Z-2. W3 L4 H2)\nG0 X0\n"
                                    << 0.5 << 1. << -2. << 3.5 << 5. << 0.;
}

void TestStock::commentForms()
{
    QFETCH(QString, text);
    const validate::StockComment c = validate::findStockComment(text.toStdString(), "a.nc");
    QVERIFY2(c.diagnostics.empty(),
             c.diagnostics.empty() ? "" : c.diagnostics.front().message.c_str());
    QVERIFY(c.box);
    QFETCH(double, x0);
    QFETCH(double, y0);
    QFETCH(double, z0);
    QFETCH(double, x1);
    QFETCH(double, y1);
    QFETCH(double, z1);
    QVERIFY2(near(c.box->min, {x0, y0, z0}), qPrintable(str(c.box->min)));
    QVERIFY2(near(c.box->max, {x1, y1, z1}), qPrintable(str(c.box->max)));
    QVERIFY(c.line >= 1);
}

void TestStock::badCommentsWarnAtTheirColumn_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("words"); // a part of the message
    // Columns are 1-based bytes of the line: the word or number at fault.
    QTest::newRow("bad number") << "G21\n(STOCK X0 Y0 Z-2O W10 L10 H2)" << 2 << 15 << "stock.syntax"
                                << "bad number after Z";
    QTest::newRow("missing number") << "(STOCK X Y0 W1 L1 H1)" << 1 << 9 << "stock.syntax"
                                    << "bad number after X";
    QTest::newRow("double point") << "(STOCK X1.2.3 W1 L1 H1)" << 1 << 9 << "stock.syntax"
                                  << "bad number";
    QTest::newRow("unknown word") << "G0 X0\n\n   (STOCK X0 D5 W1 L1 H1)" << 3 << 14
                                  << "stock.syntax"
                                  << "unknown word 'D'";
    QTest::newRow("third X") << "(STOCK X0 X1 X2 W1 L1 H1)" << 1 << 14 << "stock.syntax"
                             << "X given too often";
    QTest::newRow("no size") << "(STOCK X0 Y0 Z0 W1 L1)" << 1 << 1 << "stock.size"
                             << "size along Z is missing";
    QTest::newRow("negative size") << "(STOCK W-1 L1 H1)" << 1 << 1 << "stock.size"
                                   << "not positive";
    QTest::newRow("corner and size") << "(STOCK X0 X5 W5 L1 H1)" << 1 << 1 << "stock.size"
                                     << "both a second X and W";
    QTest::newRow("unclosed, huge") << "(STOCK W1 L1 H99999999999999999999999999999999999999999999"
                                       "99999999999999999999999999999999999999999999999999999999"
                                       "99999999999999999999999999999999999999999999999999999999"
                                       "99999999999999999999999999999999999999999999999999999999"
                                       "99999999999999999999999999999999999999999999999999999999"
                                       "999999999999999999999999999999999999999999999999999999"
                                    << 1 << 15 << "stock.syntax"
                                    << "bad number after H";
}

void TestStock::badCommentsWarnAtTheirColumn()
{
    QFETCH(QString, text);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, code);
    QFETCH(QString, words);
    const validate::StockComment c = validate::findStockComment(text.toStdString(), "a.nc");
    QVERIFY(!c.box);
    QCOMPARE(c.diagnostics.size(), std::size_t(1));
    const Diagnostic &d = c.diagnostics.front();
    QCOMPARE(d.severity, Severity::Warning);
    QCOMPARE(QString::fromStdString(d.code), code);
    QCOMPARE(d.file, std::string("a.nc"));
    QCOMPARE(int(d.line), line);
    QCOMPARE(int(d.column), column);
    QVERIFY2(QString::fromStdString(d.message).contains(words), d.message.c_str());
}

void TestStock::laterCommentsAreIgnored()
{
    // A bad first comment does not stop a good later one; after a good one, others warn.
    const validate::StockComment c = validate::findStockComment(
        "(STOCK W0 L1 H1)\n(STOCK W10 L20 H3)\n(stock w1 l1 h1)\n", "a.nc");
    QVERIFY(c.box);
    QCOMPARE(c.line, 2u);
    QCOMPARE(c.column, 1u);
    QVERIFY(near(c.box->size(), {10, 20, 3}));
    QCOMPARE(c.diagnostics.size(), std::size_t(2));
    QCOMPARE(c.diagnostics[0].line, 1u);
    QCOMPARE(c.diagnostics[1].line, 3u);
    QCOMPARE(c.diagnostics[1].code, std::string(validate::codes::kStockRepeated));
}

void TestStock::commentUnits()
{
    // The program's unit unless the comment names one.
    const StockBox inch
        = validate::findStockComment("(STOCK W4 L4 H2)", "a.nc", 25.4).box.value_or(StockBox{});
    QVERIFY(near(inch.min, {0, 0, -50.8}));
    QVERIFY(near(inch.max, {101.6, 101.6, 0}));
    const StockBox mm
        = validate::findStockComment("(STOCK W4 L4 H2 MM)", "a.nc", 25.4).box.value_or(StockBox{});
    QVERIFY(near(mm.size(), {4, 4, 2}));
    const StockBox in = validate::findStockComment("(STOCK IN X-1 W2 L2 H1)", "a.nc", 1.0)
                            .box.value_or(StockBox{});
    QVERIFY(near(in.min, {-25.4, 0, -25.4}));
    QVERIFY(near(in.max, {25.4, 50.8, 0}));
}

void TestStock::otherCommentsAreNotStock()
{
    // Real comments from /work/shared/corpus that mention stock are prose, not definitions.
    const validate::StockComment c = validate::findStockComment(
        "(Assumes 4\"x4\"x2\" finished stock)\n(Top of stock at Z=2\")\n"
        "( Cut from arborite stock with 0.049\" endmill. )\n(STOCKPILE W1)\n(MSG, STOCK W1)\n",
        "cds.ngc");
    QVERIFY(!c.box);
    QVERIFY(c.diagnostics.empty());
}

void TestStock::extentsTopAtZeroForCutsBelowIt()
{
    // A pocket 2 mm deep from a safe height: plunge by feed from Z5, retract by feed to Z5 and
    // a feed move at the safe height (in the air) that must not widen the box.
    const gcode::Program p = parseAt("G21 G90\nG0 X10 Y20 Z5\nG1 Z-2 F100\nG1 X60\nG1 Y50\n"
                                     "G1 X10\nG1 Z5\nG1 X200 Y200\nM30\n");
    const auto box = validate::stockFromExtents(p, validate::firstMoveFrame(p));
    QVERIFY(box);
    QVERIFY2(near(box->min, {10, 20, -2}), qPrintable(str(box->min)));
    QVERIFY2(near(box->max, {60, 50, 0}), qPrintable(str(box->max)));
}

void TestStock::extentsTopAtHighestLevelCutAboveZero()
{
    // Zero at the stock's bottom (cds.ngc's convention: "Top of stock at Z=2"): cuts at
    // Z15 and Z12, a ramp entry from Z30 that crosses the top at X5.
    const gcode::Program p = parseAt("G21 G90\nG0 X0 Y0 Z30\nG1 X10 Z10 F100\nG1 X40 Z15\n"
                                     "G1 X40 Y30\nG1 X20 Z12\nG1 X20 Y10\nG1 Z30\nM30\n");
    const auto box = validate::stockFromExtents(p, validate::firstMoveFrame(p));
    QVERIFY(box);
    // Top: the highest level cut (X40 → Y30 at Z15); bottom: the ramp's end at Z10.
    QVERIFY2(near(box->max, {40, 30, 15}), qPrintable(str(box->max)));
    QVERIFY2(near(box->min, {7.5, 0, 10}, 1e-9), qPrintable(str(box->min)));
}

void TestStock::extentsArcsByTheirExtremes()
{
    // A full circle of radius 25 about (50, 50) at Z-1: its extremes, not its ends.
    const gcode::Program p
        = parseAt("G21 G90\nG0 X75 Y50 Z2\nG1 Z-1 F100\nG3 X75 Y50 I-25 J0\nG0 Z2\nM30\n");
    const auto box = validate::stockFromExtents(p, validate::firstMoveFrame(p));
    QVERIFY(box);
    QVERIFY2(near(box->min, {25, 25, -1}, 1e-9), qPrintable(str(box->min)));
    QVERIFY2(near(box->max, {75, 75, 0}, 1e-9), qPrintable(str(box->max)));
    // A clockwise quarter from (10, 0) to (0, -10) about the origin passes no quadrant
    // point but its ends; counter-clockwise it passes three.
    const gcode::Program cw = parseAt("G0 X10 Y0 Z1\nG1 Z-1 F100\nG2 X0 Y-10 I-10 J0\nM30\n");
    auto b = validate::stockFromExtents(cw, validate::firstMoveFrame(cw));
    QVERIFY(b && near(b->min, {0, -10, -1}, 1e-9) && near(b->max, {10, 0, 0}, 1e-9));
    const gcode::Program ccw = parseAt("G0 X10 Y0 Z1\nG1 Z-1 F100\nG3 X0 Y-10 I-10 J0\nM30\n");
    b = validate::stockFromExtents(ccw, validate::firstMoveFrame(ccw));
    QVERIFY2(b && near(b->min, {-10, -10, -1}, 1e-9) && near(b->max, {10, 10, 0}, 1e-9),
             b ? qPrintable(str(b->min) + str(b->max)) : "none");
}

void TestStock::extentsGrowByTheToolRadius()
{
    gcode::ToolTable tools;
    tools[3].diameterMm = 6.0;
    const gcode::Program p
        = parseAt("G21 G90\nT3 M6\nG0 X0 Y0 Z2\nG1 Z-3 F100\nG1 X100\nG1 Y50\nM30\n");
    const auto box = validate::stockFromExtents(p, validate::firstMoveFrame(p), tools);
    QVERIFY(box);
    QVERIFY2(near(box->min, {-3, -3, -3}), qPrintable(str(box->min)));
    QVERIFY2(near(box->max, {103, 53, 0}), qPrintable(str(box->max)));
}

void TestStock::extentsNoneWithoutFeeds()
{
    const gcode::Program p = parseAt("G21 G90\nG0 X10 Y10 Z5\nG0 X20\nM30\n");
    QVERIFY(!validate::stockFromExtents(p, validate::firstMoveFrame(p)));
}

void TestStock::extentsInTheWorkFrame()
{
    // The program is parsed with G54 at (-40, 30, 380) and G92 on top: the box is in the
    // program's own coordinates, and placed by the frame it covers the machine-coordinate cut.
    const gcode::Position g54{-40, 30, 380, 0, 0, 0};
    const gcode::Program p
        = parseAt("G21 G90\nG0 X0 Y0 Z5\nG1 Z-4 F100\nG1 X30 Y20\nG0 Z5\nM30\n", g54);
    const validate::StockFrame frame = validate::firstMoveFrame(p);
    QVERIFY(near(frame.origin, {-40, 30, 380}));
    const auto box = validate::stockFromExtents(p, frame);
    QVERIFY(box);
    QVERIFY2(near(box->min, {0, 0, -4}, 1e-9), qPrintable(str(box->min)));
    QVERIFY2(near(box->max, {30, 20, 0}, 1e-9), qPrintable(str(box->max)));
    const StockBox placed = validate::machineBounds(*box, frame);
    QVERIFY(near(placed.min, {-40, 30, 376}, 1e-9));
    QVERIFY(near(placed.max, {-10, 50, 380}, 1e-9));

    // In a rotated system (G10 L2 R90) the box is in the rotated frame.
    const gcode::Program r = parseAt(
        "G21 G90\nG10 L2 P1 X100 Y0 Z300 R90\nG0 X0 Y0 Z5\nG1 Z-1 F100\nG1 X20\nG1 Y10\nM30\n");
    const validate::StockFrame rf = validate::firstMoveFrame(r);
    QCOMPARE(rf.rotationDeg, 90.0);
    const auto rb = validate::stockFromExtents(r, rf);
    QVERIFY(rb);
    QVERIFY2(near(rb->min, {0, 0, -1}, 1e-9) && near(rb->max, {20, 10, 0}, 1e-9),
             qPrintable(str(rb->min) + str(rb->max)));
    const StockBox rp = validate::machineBounds(*rb, rf);
    QVERIFY2(near(rp.min, {90, 0, 299}, 1e-9) && near(rp.max, {100, 20, 300}, 1e-9),
             qPrintable(str(rp.min) + str(rp.max)));
}

void TestStock::frameRoundTrip()
{
    validate::StockFrame f;
    f.origin = {10, -20, 350};
    f.local = {1, 2, 3};
    f.rotationDeg = 30;
    const Eigen::Vector3d w(12.5, -7, -4);
    QVERIFY(near(f.toWork(f.toMachine(w)), w, 1e-12));
    // Without rotation, machine = origin + local + work (the interpreter's rule).
    f.rotationDeg = 0;
    QVERIFY(near(f.toMachine(w), f.origin + f.local + w, 1e-12));
}

void TestStock::checksBelowTableAndReach()
{
    const MachineModel m = defaultMachine();
    validate::WorkspaceOptions wo;
    wo.stepMm = 20.0;
    wo.threads = 2;
    const validate::Workspace ws = validate::computeWorkspace(m, wo);
    const StockBox stock{{-50, -40, -20}, {50, 40, 0}};
    // At the table: below it, and out of reach (the default machine reaches down to ~250 mm).
    validate::StockFrame low;
    low.origin = {0, 0, 10};
    auto d = validate::checkStock(stock, low, ws, "a.nc", 4, 1);
    QCOMPARE(d.size(), std::size_t(2));
    QCOMPARE(d[0].code, std::string(validate::codes::kStockBelowTable));
    QVERIFY2(QString::fromStdString(d[0].message).contains(QLatin1String("10.0 mm below")),
             d[0].message.c_str());
    QCOMPARE(d[0].line, 4u);
    QCOMPARE(d[1].code, std::string(validate::codes::kStockOutOfReach));
    // Raised into the workspace: nothing to say.
    validate::StockFrame up;
    up.origin = {0, 0, 350};
    d = validate::checkStock(stock, up, ws, "a.nc");
    QVERIFY2(d.empty(), d.empty() ? "" : d.front().message.c_str());
}

QTEST_APPLESS_MAIN(TestStock)
#include "tst_stock.moc"
