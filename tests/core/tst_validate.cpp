// Validation: the validator on small programs (valid, out of reach at a known line, strict-mode
// rates, cancel), the work-offset placement, the reachable workspace and run-from-line.

#include "hexamill/common/units.h"
#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/run_from_line.h"
#include "hexamill/validate/placement.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "testutil.h"
#include "validate/codes.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <fstream>

using namespace hexamill;

namespace {

std::shared_ptr<const gcode::Program> parse(const std::string &text,
                                            const gcode::Position &workOffset = {})
{
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine(), workOffset);
    o.fileName = "test.nc";
    return std::make_shared<gcode::Program>(gcode::parseProgram(text, o));
}

validate::Validation check(const std::string &text, validate::ValidateOptions options = {},
                           const gcode::Position &workOffset = {})
{
    options.threads = options.threads ? options.threads : 2;
    return validate::validateProgram(parse(text, workOffset), defaultMachine(), options);
}

/// The diagnostics with `code`.
std::vector<Diagnostic> withCode(const validate::Report &r, const std::string &code)
{
    std::vector<Diagnostic> out;
    for (const Diagnostic &d : r.diagnostics)
        if (d.code == code)
            out.push_back(d);
    return out;
}

void writeFile(const std::string &path, const std::string &text)
{
    std::ofstream(path, std::ios::binary) << text;
}

} // namespace

class TestValidate : public QObject
{
    Q_OBJECT

private slots:
    void validProgram();
    void anglesInRadians();
    void strokeViolationAtItsLine();
    void strictModeRateError();
    void cancelThroughProgress();
    void placementFindsOffset();
    void placementImpossible();
    void workspaceContainsHome();
    void runFromLineRebuildsModalState();
    void runFromLineErrors();
    void runFromLineRefusesInsideBlocks();
    void subroutineFileDiagnosticsNameTheirFile();
    void strokeMarginsWhateverTheSplit();
};

void TestValidate::validProgram()
{
    const auto [trajectory, r] = check("G0 X0 Y0 Z400\nG1 X10 F300\nG1 Y10\nM2\n");
    QVERIFY(trajectory);
    QVERIFY(r.planned);
    QVERIFY(!r.cancelled);
    QVERIFY(r.valid());
    QCOMPARE(r.summary.errors, std::size_t(0));
    QCOMPARE(r.summary.motions, std::size_t(3));
    QCOMPARE(r.pieceStrokeMargin.size(), trajectory->pieces().size());
    // The tool tip goes from home (Z500) down to Z400, then 10 mm in X and in Y.
    QVERIFY(std::abs(r.summary.envelopeMin.z() - 400.0) < 1e-6);
    QVERIFY(std::abs(r.summary.envelopeMax.z() - 500.0) < 1e-6);
    QVERIFY(std::abs(r.summary.envelopeMax.x() - 10.0) < 1e-6);
    QVERIFY(std::abs(r.summary.envelopeMax.y() - 10.0) < 1e-6);
    QVERIFY(std::abs(r.summary.pathLengthMm - 120.0) < 1e-6);
    QVERIFY(r.summary.worstStrokeMarginMm > 0.0);
    QVERIFY(r.summary.worstJointMarginRad > 0.0);
    QVERIFY(r.summary.cycleTimeS > 0.0);
    for (const validate::LegSummary &leg : r.summary.legs)
        QVERIFY(leg.minMm <= leg.maxMm && leg.marginMm > 0.0);
    // The feed moves run at F: the programmed feed bound them, keyed without an actuator.
    const auto feed = r.summary.bindingLimits.find(motion::LimitKey(motion::LimitKind::Feed, 3));
    QVERIFY(feed != r.summary.bindingLimits.end());
    QCOMPARE(int(feed->first.actuator), 0);
    QVERIFY(feed->second.pieces >= 2 && feed->second.seconds > 0.0);
    // The report order is the names' order, whatever the keys' order.
    const auto ordered = validate::bindingLimitsInReportOrder(r.summary);
    QCOMPARE(ordered.size(), r.summary.bindingLimits.size());
    for (std::size_t k = 1; k < ordered.size(); ++k)
        QVERIFY(motion::limitName(ordered[k - 1].first) < motion::limitName(ordered[k].first));
}

void TestValidate::anglesInRadians()
{
    const auto [trajectory, r] = check("G0 X0 Y0 Z420\nG1 A10 F300\nG1 B-5\nM2\n");
    QVERIFY(trajectory);
    QVERIFY2(r.valid(), r.diagnostics.empty() ? "" : r.diagnostics.front().message.c_str());
    QVERIFY(std::abs(r.summary.anglesMaxRad.x() - degToRad(10.0)) < 1e-9);
    QVERIFY(std::abs(r.summary.anglesMinRad.y() - degToRad(-5.0)) < 1e-9);
    QVERIFY(std::abs(r.summary.anglesMinRad.x()) < 1e-9);
    // The JSON report keeps degrees.
    const std::string json = validate::reportToJson(r);
    QVERIFY(json.find("\"anglesDeg\"") != std::string::npos);
    QVERIFY(json.find("10.0") != std::string::npos);
}

void TestValidate::strokeViolationAtItsLine()
{
    // Z200 is 300 mm below home: beyond the 740 mm stroke maximum (line 3 only).
    const auto [trajectory, r] = check("G0 X0 Y0 Z400\nG1 X10 F300\nG1 Z200 F300\nM2\n");
    QVERIFY(trajectory);
    QVERIFY(!r.valid());
    const std::vector<Diagnostic> over = withCode(r, validate::codes::kStrokeMax);
    QCOMPARE(over.size(), std::size_t(1));
    QCOMPARE(over.front().line, std::uint32_t(3));
    QCOMPARE(over.front().severity, Severity::Error);
    QCOMPARE(over.front().file, std::string("test.nc"));
    QVERIFY(over.front().message.find("beyond its stroke maximum 740.0 mm") != std::string::npos);
    QVERIFY(withCode(r, validate::codes::kStrokeMin).empty());
    QCOMPARE(r.summary.errors, std::size_t(1));
    QVERIFY(r.summary.worstStrokeMarginMm < 0.0);
    QCOMPARE(r.summary.worstStrokeLine, std::uint32_t(3));
    // The path colours: some piece violates.
    QVERIFY(std::any_of(r.pieceStrokeMargin.begin(), r.pieceStrokeMargin.end(),
                        [](float m) { return m < 0.0f; }));
}

void TestValidate::strictModeRateError()
{
    const std::string text = "G0 X0 Y0 Z400\nG1 X10 F300\nG1 X150 F30000\nM2\n";
    validate::ValidateOptions strict;
    strict.strict = true;
    const validate::Report s = check(text, strict).report;
    QVERIFY(!s.valid());
    const std::vector<Diagnostic> rates = withCode(s, validate::codes::kRateStrict);
    QCOMPARE(rates.size(), std::size_t(1));
    QCOMPARE(rates.front().line, std::uint32_t(3));
    QVERIFY(rates.front().message.find("(strict mode)") != std::string::npos);
    // Without strict mode the planner slows the move down: valid, no rate error.
    const validate::Report relaxed = check(text).report;
    QVERIFY(relaxed.valid());
    QVERIFY(withCode(relaxed, validate::codes::kRateStrict).empty());
}

void TestValidate::cancelThroughProgress()
{
    int calls = 0;
    validate::ValidateOptions options;
    options.progress = [&](double) { return ++calls < 2; };
    const auto [trajectory, r] = check("G0 X0 Y0 Z400\nG1 X10 F300\nM2\n", options);
    QVERIFY(r.cancelled);
    QVERIFY(!r.planned);
    QVERIFY(!trajectory);
    QCOMPARE(calls, 2);
}

void TestValidate::placementFindsOffset()
{
    // Written around Z0: out of reach at a zero work offset.
    const std::string text = "G0 X0 Y0 Z10\nG1 X30 F600\nG1 Y30\nG1 X0\nG1 Y0\nM2\n";
    QVERIFY(!check(text).report.valid());
    const validate::Placement p = validate::placeProgram(*parse(text), defaultMachine());
    QVERIFY(p.found);
    QVERIFY(p.samples > 0);
    QVERIFY(p.marginMm >= 0.0);
    QVERIFY(p.offset[2] > 200.0); // up into the machine's reach
    QCOMPARE(p.offset[5], 0.0);   // no rotation asked
    // At that offset the program validates.
    const validate::Report placed = check(text, {}, p.offset).report;
    QVERIFY2(placed.valid(),
             placed.diagnostics.empty() ? "" : placed.diagnostics.front().message.c_str());
    QVERIFY(validate::placementGcode(p.offset).rfind("G10 L2 P1 X", 0) == 0);
}

void TestValidate::placementImpossible()
{
    // 3 m long: no offset puts both ends within reach.
    const validate::Placement p
        = validate::placeProgram(*parse("G0 X0 Y0 Z0\nG1 X3000 F600\nM2\n"), defaultMachine());
    QVERIFY(!p.found);
    QVERIFY(p.marginMm < 0.0);
    QVERIFY(p.obstacle.find("no work offset in the searched range") != std::string::npos);
    QVERIFY(!p.obstacleLines.empty());
    QVERIFY(std::all_of(p.obstacleLines.begin(), p.obstacleLines.end(),
                        [](std::uint32_t line) { return line == 1 || line == 2; }));
}

void TestValidate::workspaceContainsHome()
{
    const MachineModel &m = defaultMachine();
    validate::WorkspaceOptions o;
    o.stepMm = 20.0;
    o.threads = 2;
    const validate::Workspace w = validate::computeWorkspace(m, o);
    QVERIFY(!w.tooLarge);
    QVERIFY(w.reachableCount > 0);
    QVERIFY(w.volumeMm3 > 0.0);
    QVERIFY(std::abs(w.volumeMm3 - double(w.reachableCount) * 20.0 * 20.0 * 20.0) < 1e-6);
    const Eigen::Vector3d home = m.home.position;
    for (int k = 0; k < 3; ++k)
        QVERIFY(w.min[k] <= home[k] && home[k] <= w.max[k]);
    // The grid point nearest to home is reachable; 300 mm below home is not (stroke).
    auto nearest = [&](const Eigen::Vector3d &p) {
        const Eigen::Vector3d g = (p - w.origin) / w.stepMm;
        return w.index(int(std::lround(g.x())), int(std::lround(g.y())), int(std::lround(g.z())));
    };
    QVERIFY(w.reachable(nearest(home)));
    const Eigen::Vector3d below = home - Eigen::Vector3d(0, 0, 300.0);
    if (below.z() >= w.origin.z())
        QVERIFY(!w.reachable(nearest(below)));
}

void TestValidate::runFromLineRebuildsModalState()
{
    const auto program = parse("G0 X0 Y0 Z400\n"
                               "M3 S1000\n"
                               "G64 P0.5\n"
                               "G1 X20 F600\n"
                               "G1 Y20\n"
                               "G1 X0\n"
                               "M2\n");
    const motion::RunFromLine r = motion::programFromLine(*program, 5);
    QVERIFY2(r.program, r.error.c_str());
    QCOMPARE(r.firstLine, std::uint32_t(5));
    const std::vector<gcode::Command> &c = r.program->commands;
    QVERIFY(c.size() >= 7);
    // The path mode and the spindle re-issued at the resumed line...
    QCOMPARE(c[0].kind, gcode::CommandKind::PathMode);
    QCOMPARE(c[0].line, std::uint32_t(5));
    QCOMPARE(c[1].kind, gcode::CommandKind::Spindle);
    QCOMPARE(c[1].line, std::uint32_t(5));
    // ...then the approach: a rapid at the start's height (Z500) over X20 Y0, down at 300 mm/min.
    QCOMPARE(c[2].motion, gcode::MotionKind::Rapid);
    QCOMPARE(c[2].end[0], 20.0);
    QCOMPARE(c[2].end[1], 0.0);
    QCOMPARE(c[2].end[2], 500.0);
    QCOMPARE(c[3].motion, gcode::MotionKind::Linear);
    QCOMPARE(c[3].end[2], 400.0);
    QCOMPARE(c[3].value, 300.0);
    QCOMPARE(c[3].line, std::uint32_t(5));
    // ...then the program from line 5 on.
    QCOMPARE(c[4].line, std::uint32_t(5));
    QCOMPARE(c[4].end[1], 20.0);
    QCOMPARE(c.back().kind, gcode::CommandKind::End);
    // It plans and validates.
    const validate::Validation v = validate::validateProgram(
        std::make_shared<gcode::Program>(*r.program), defaultMachine(), {});
    QVERIFY(v.trajectory);
    QVERIFY(v.report.valid());
}

void TestValidate::runFromLineErrors()
{
    const auto program = parse("G0 X0 Y0 Z400\nG1 X20 F600\nM2\n");
    const motion::RunFromLine past = motion::programFromLine(*program, 99);
    QVERIFY(!past.program);
    QCOMPARE(past.error, std::string("there is no move at or after line 99"));
    // A move after the end (the parser stops at M2: added by hand).
    gcode::Program afterEnd = *program;
    QCOMPARE(afterEnd.commands.back().kind, gcode::CommandKind::End);
    gcode::Command move = afterEnd.commands[1];
    move.line = 4;
    afterEnd.commands.push_back(move);
    const motion::RunFromLine ended = motion::programFromLine(afterEnd, 4);
    QVERIFY(!ended.program);
    QCOMPARE(ended.error, std::string("the program ends (line 3) before line 4"));
}

void TestValidate::runFromLineRefusesInsideBlocks()
{
    const auto program = parse("G0 X0 Y0 Z400\n"        // 1
                               "F600\n"                 // 2
                               "#1 = 0\n"               // 3
                               "o100 while [#1 LT 2]\n" // 4
                               "  G1 X[#1 * 10]\n"      // 5
                               "  #1 = [#1 + 1]\n"      // 6
                               "o100 endwhile\n"        // 7
                               "o110 if [#1 EQ 2]\n"    // 8
                               "  G1 Y10\n"             // 9
                               "o110 endif\n"           // 10
                               "o<side> call [5]\n"     // 11
                               "G1 X0 Y0\n"             // 12
                               "M2\n"                   // 13
                               "o<side> sub\n"          // 14
                               "  G1 X#1\n"             // 15
                               "o<side> endsub\n");     // 16
    QVERIFY(!program->hasErrors());
    // The parser records the blocks of the program's own file.
    QCOMPARE(program->blocks.size(), std::size_t(3));
    QCOMPARE(program->blocks[0].kind, gcode::OBlock::Kind::Loop);
    QCOMPARE(program->blocks[0].firstLine, std::uint32_t(4));
    QCOMPARE(program->blocks[0].lastLine, std::uint32_t(7));
    QCOMPARE(program->blocks[0].label, std::string("o100"));
    QCOMPARE(program->blocks[1].kind, gcode::OBlock::Kind::If);
    QCOMPARE(program->blocks[2].kind, gcode::OBlock::Kind::Sub);
    QCOMPARE(program->blocks[2].label, std::string("o<side>"));
    QCOMPARE(program->blocks[2].lastLine, std::uint32_t(16));

    auto refused = [&](std::uint32_t line, const std::string &says) {
        const motion::RunFromLine r = motion::programFromLine(*program, line);
        if (r.program || r.error.find(says) == std::string::npos)
            qWarning("line %u: %s", line, r.error.c_str());
        return !r.program && r.error.find(says) != std::string::npos;
    };
    QVERIFY(refused(5, "line 5 is inside the loop o100 (lines 4-7)"));
    QVERIFY(refused(5, "start at line 4 instead"));
    QVERIFY(refused(7, "inside the loop o100"));
    QVERIFY(refused(9, "line 9 is inside o110 if (lines 8-10)"));
    QVERIFY(refused(9, "start at line 8 instead"));
    QVERIFY(refused(14, "line 14 is inside the subroutine o<side> (lines 14-16)"));
    QVERIFY(refused(15, "inside the subroutine o<side>"));
    QVERIFY(refused(15, "first called from line 11"));

    // On an opening line the whole block runs; on a call line the whole call.
    const motion::RunFromLine loop = motion::programFromLine(*program, 4);
    QVERIFY2(loop.program, loop.error.c_str());
    QCOMPARE(loop.firstLine, std::uint32_t(5));
    QVERIFY(motion::programFromLine(*program, 8).program);
    const motion::RunFromLine call = motion::programFromLine(*program, 11);
    QVERIFY2(call.program, call.error.c_str());
    QCOMPARE(call.firstLine, std::uint32_t(11));
    const gcode::Program &p = *call.program;
    bool sawSide = false;
    for (std::size_t i = 0; i < p.commands.size(); ++i)
        if (p.commands[i].line == 15) {
            sawSide = true;
            QCOMPARE(p.runOf(i).callLine, std::uint32_t(11));
        }
    QVERIFY(sawSide);
    // After the call, nothing of it is left.
    const motion::RunFromLine after = motion::programFromLine(*program, 12);
    QVERIFY2(after.program, after.error.c_str());
    for (const gcode::Command &c : after.program->commands)
        QVERIFY(c.line == 12 || c.line == 13);
    QVERIFY(validate::validateProgram(std::make_shared<gcode::Program>(*call.program),
                                      defaultMachine(), {})
                .report.valid());
}

void TestValidate::subroutineFileDiagnosticsNameTheirFile()
{
    // A stroke violation inside a subroutine file: the diagnostic names that file and its
    // line there, not the main program's line of the same number.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string folder = dir.path().toStdString();
    writeFile(folder + "/main.ngc", "G0 X0 Y0 Z400\nF300\n(deep)\no<deep> call\nM2\n");
    writeFile(folder + "/deep.ngc", "o<deep> sub\n  G1 X10\n  G1 Z200\no<deep> endsub\n");
    gcode::ParseOptions o = validate::parseOptionsFor(defaultMachine());
    o.fileName = folder + "/main.ngc";
    auto program = std::make_shared<gcode::Program>(gcode::parseFile(o.fileName, o));
    QVERIFY(!program->hasErrors());
    QCOMPARE(program->files.size(), std::size_t(2));
    std::size_t inSub = 0;
    for (std::size_t i = 0; i < program->commands.size(); ++i)
        if (program->runOf(i).file == 1) {
            ++inSub;
            QCOMPARE(program->fileOf(i), folder + "/deep.ngc");
        } else {
            QCOMPARE(program->fileOf(i), o.fileName);
        }
    QVERIFY(inSub >= 2);
    const validate::Validation v = validate::validateProgram(program, defaultMachine(), {});
    const std::vector<Diagnostic> over = withCode(v.report, validate::codes::kStrokeMax);
    QVERIFY(!over.empty());
    for (const Diagnostic &d : over) {
        QCOMPARE(d.file, folder + "/deep.ngc");
        QCOMPARE(d.line, std::uint32_t(3));
    }
    // The summary names no file: its lines are the program's, the call's line here.
    QCOMPARE(v.report.summary.worstStrokeLine, std::uint32_t(4));
}

void TestValidate::strokeMarginsWhateverTheSplit()
{
    // 1200 blended moves with a dwell every 100 (pieces that do not move, in every worker's
    // chunk): each worker keeps the margins of its own chunk, which the report joins. One
    // thread and two give the same margin on every piece, and the dwells keep the margin of
    // the piece before them.
    std::string text = "G21 G90 G64 P0.05 F900\nG0 X0 Y0 Z400\n";
    for (int i = 0; i < 1200; ++i) {
        text += "G1 X" + std::to_string(20.0 * std::sin(0.05 * i)) + " Y"
                + std::to_string(0.1 * (i % 300)) + " Z" + std::to_string(400 + (i % 7)) + "\n";
        if (i % 100 == 99)
            text += "G4 P0.01\n";
    }
    text += "M2\n";
    validate::ValidateOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const auto [ta, a] = check(text, one);
    const auto [tb, b] = check(text, two);
    QVERIFY(ta && tb);
    QVERIFY(ta->pieces().size() > 1024); // so that two workers take part
    QCOMPARE(a.pieceStrokeMargin.size(), ta->pieces().size());
    QCOMPARE(b.pieceStrokeMargin.size(), tb->pieces().size());
    std::size_t dwells = 0;
    for (std::size_t p = 0; p < ta->pieces().size(); ++p) {
        QVERIFY(std::isfinite(a.pieceStrokeMargin[p]));
        QCOMPARE(a.pieceStrokeMargin[p], b.pieceStrokeMargin[p]);
        if (ta->pieces()[p].kind == motion::PieceKind::Dwell) {
            ++dwells;
            QCOMPARE(a.pieceStrokeMargin[p], a.pieceStrokeMargin[p - 1]);
        }
    }
    QCOMPARE(dwells, std::size_t(12));
    // The smallest margin of the summary is one of the pieces'.
    const float smallest
        = *std::min_element(a.pieceStrokeMargin.begin(), a.pieceStrokeMargin.end());
    QVERIFY(std::abs(double(smallest) - a.summary.worstStrokeMarginMm) < 1e-3);
    QCOMPARE(a.summary.cycleTimeS, b.summary.cycleTimeS);
}

QTEST_GUILESS_MAIN(TestValidate)
#include "tst_validate.moc"
