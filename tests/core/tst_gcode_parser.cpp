// parseProgram / parseFile: semantics of the modal state machine (units, offsets, arcs and
// LinuxCNC's tolerances, feeds), every diagnostic with its line and column, encodings, limits,
// progress and cancellation, and the memory the program takes.

#include "gcode/code_table.h"
#include "gcode/diagnostic_sink.h"
#include "gcode/dump.h"
#include "hexamill/common/units.h"
#include "hexamill/gcode/parser.h"
#include "testutil.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <random>

using namespace hexamill;
using namespace hexamill::gcode;

namespace {

Program parse(const std::string &text, ParseOptions options = {})
{
    if (options.fileName.empty())
        options.fileName = "test.nc";
    return parseProgram(text, options);
}

/// "severity code@line:col; ..." of all diagnostics.
QString describe(const Program &p)
{
    QString s;
    for (const Diagnostic &d : p.diagnostics) {
        if (!s.isEmpty())
            s += QStringLiteral("; ");
        s += QString::fromStdString(std::string(severityName(d.severity)) + " " + d.code + "@"
                                    + std::to_string(d.line) + ":" + std::to_string(d.column));
    }
    return s;
}

std::vector<Command> motions(const Program &p)
{
    std::vector<Command> out;
    for (const Command &c : p.commands)
        if (c.isMotion())
            out.push_back(c);
    return out;
}

const Command &lastMotion(const Program &p)
{
    for (auto it = p.commands.rbegin(); it != p.commands.rend(); ++it)
        if (it->isMotion())
            return *it;
    static const Command none;
    return none;
}

/// A start point for arc tests: the origin.
ParseOptions atOrigin()
{
    ParseOptions o;
    o.start = {0, 0, 0, 0, 0, 0};
    return o;
}

} // namespace

class TestGcodeParser : public QObject
{
    Q_OBJECT

private slots:
    void diagnostics_data();
    void diagnostics();
    void everyDiagnosticHasLocationAndSentence();
    void unsupportedNamesTheConstruct_data();
    void unsupportedNamesTheConstruct();
    void lineEndingsAndBomGiveTheSameProgram();
    void caseAndSpacingDoNotMatter();
    void leadingDotNumbers();
    void g1WithoutAxesIsANoOp();
    void machineCoordinates();
    void feedUnits();
    void arcCentreTolerance_data();
    void arcCentreTolerance();
    void arcRadiusTolerance_data();
    void arcRadiusTolerance();
    void nulByteMidLine();
    void utf16IsOneFileLevelError_data();
    void utf16IsOneFileLevelError();
    void longLines();
    void afterEndWarnsOnce();
    void maxDiagnostics();
    void progressAndCancel();
    void parseFileMatchesParseProgram();
    void parseFileErrors();
    void startState();
    void memoryPerMotionBlock();
    void randomInputNeverCrashes();
    void codeTable();
    void refusedCodesNameWhatTheyAre_data();
    void refusedCodesNameWhatTheyAre();
    void cycleDrillExpandsToRapidsAndFeeds();
    void cycleRetractModes();
    void cycleRepeatsIncremental();
    void cyclePeckCount();
    void cycleInOtherPlanesAndOffsets();
    void cycleTappingReversesTheSpindle();
    void cycleErrors_data();
    void cycleErrors();
    void cycleInTheLanguagePath();
    void toolTableFromTheProgram();
    void toolTableErrors_data();
    void toolTableErrors();
    void additionalToolLength();
    void probeRunsToItsTarget();
    void probeErrors_data();
    void probeErrors();
    void modalStateSaveAndRestore();
    void rotatedCoordinateSystem();
};

void TestGcodeParser::diagnostics_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");

    // Words and numbers.
    QTest::newRow("unknown character")
        << QByteArray("G1 X1 F100 =\n") << "error gcode.unknown-word@1:12";
    QTest::newRow("no number") << QByteArray("G1 X Y F100\n")
                               << "error gcode.bad-number@1:4; error gcode.bad-number@1:6";
    QTest::newRow("exponent") << QByteArray("G1 X1.5e-3 F100\n") << "error gcode.bad-number@1:4";
    QTest::newRow("decimal comma")
        << QByteArray("G1 Z0,8128 F100\n") << "error gcode.bad-number@1:4";
    QTest::newRow("1.2.3") << QByteArray("G1 X1.2.3 F100\n") << "error gcode.bad-number@1:4";
    QTest::newRow("huge") << QByteArray("G1 X12345678 F100\n") << "error gcode.number-range@1:4";
    QTest::newRow("huge in inches")
        << QByteArray("G20 G1 X50000 F100\n") << "error gcode.number-range@1:8";
    QTest::newRow("40 digits") << QByteArray("G0 X" + QByteArray(40, '9') + "\n")
                               << "error gcode.number-range@1:4";
    QTest::newRow("negative feed") << QByteArray("G1 X1 F-5\n") << "error gcode.number-range@1:7";
    QTest::newRow("feed too high")
        << QByteArray("G1 X1 F20000000\n") << "error gcode.number-range@1:7";
    QTest::newRow("fractional tool") << QByteArray("T1.5 M6\n") << "error gcode.number-range@1:1";
    QTest::newRow("negative spindle") << QByteArray("M3 S-100\n") << "error gcode.number-range@1:4";
    QTest::newRow("repeated word")
        << QByteArray("G1 X1 X2 F100\n") << "error gcode.repeated-word@1:7";
    QTest::newRow("unknown G") << QByteArray("G6 X1\n") << "error gcode.unknown-code@1:1";

    // Modal groups.
    QTest::newRow("G0 G1") << QByteArray("G0 G1 X1\n") << "error gcode.modal-conflict@1:4";
    QTest::newRow("G90 G91") << QByteArray("G90 G91\n") << "error gcode.modal-conflict@1:5";
    QTest::newRow("G20 G21") << QByteArray("G20 G21\n") << "error gcode.modal-conflict@1:5";
    QTest::newRow("G54 G55") << QByteArray("G54 G55\n") << "error gcode.modal-conflict@1:5";
    QTest::newRow("M3 M4") << QByteArray("M3 M4\n") << "error gcode.modal-conflict@1:4";
    QTest::newRow("G28 G1") << QByteArray("G28 G1 X0\n") << "error gcode.modal-conflict@1:5";
    QTest::newRow("G4 G28") << QByteArray("G4 G28 P1\n") << "error gcode.modal-conflict@1:4";
    QTest::newRow("M7 M8 together") << QByteArray("M7 M8\n") << "";
    QTest::newRow("G53 incremental")
        << QByteArray("G91 G53 G0 X1\n") << "error gcode.modal-conflict@1:5";
    QTest::newRow("G53 arc") << QByteArray("G53 G2 X1 I1 F100\n")
                             << "error gcode.modal-conflict@1:1";

    // Feeds.
    QTest::newRow("no feed") << QByteArray("G1 X1\n") << "error gcode.missing-feed@1:1";
    QTest::newRow("zero feed") << QByteArray("F0\nG1 X1\n") << "error gcode.missing-feed@2:1";
    QTest::newRow("no feed modal") << QByteArray("G1\nX1\n") << "error gcode.missing-feed@2:1";
    QTest::newRow("G93 without F")
        << QByteArray("G93 G1 X1 F2\nG1 X2\n") << "error gcode.missing-feed@2:1";
    QTest::newRow("G93 arc without F")
        << QByteArray("G93\nG2 X2 I1\n") << "error gcode.missing-feed@2:1";
    QTest::newRow("G94 after G93 clears F")
        << QByteArray("F100\nG93\nG94\nG1 X1\n") << "error gcode.missing-feed@4:1";
    QTest::newRow("rapids need no feed") << QByteArray("G0 X1\n") << "";
    QTest::newRow("rotary only") << QByteArray("G1 A90 F100\n") << "";

    // Axes and words.
    QTest::newRow("G92 without axes") << QByteArray("G92\n") << "error gcode.missing-axis@1:1";
    QTest::newRow("G52 without axes") << QByteArray("G52\n") << "error gcode.missing-axis@1:1";
    QTest::newRow("R arc without end")
        << QByteArray("G2 R5 F100\n") << "error gcode.missing-axis@1:1";
    QTest::newRow("G4 without P") << QByteArray("G4\n") << "error gcode.missing-word@1:1";
    QTest::newRow("negative dwell") << QByteArray("G4 P-1\n") << "error gcode.number-range@1:4";
    QTest::newRow("G10 without L") << QByteArray("G10 P1 X0\n") << "error gcode.missing-word@1:1";
    QTest::newRow("G10 without P") << QByteArray("G10 L2 X0\n") << "error gcode.missing-word@1:1";
    QTest::newRow("G10 P10") << QByteArray("G10 L2 P10 X0\n") << "error gcode.number-range@1:8";
    QTest::newRow("G43.1 without Z") << QByteArray("G43.1\n") << "error gcode.missing-word@1:1";
    QTest::newRow("M61 without Q") << QByteArray("M61\n") << "error gcode.missing-word@1:1";
    QTest::newRow("axes without motion mode")
        << QByteArray("X10\n") << "error gcode.no-motion-mode@1:1";
    QTest::newRow("axes with G80") << QByteArray("G80 X10\n") << "error gcode.no-motion-mode@1:1";
    QTest::newRow("unused I") << QByteArray("G1 X1 I1 F100\n") << "warning gcode.unused-word@1:7";
    QTest::newRow("unused P") << QByteArray("P5\n") << "warning gcode.unused-word@1:1";
    QTest::newRow("unused E") << QByteArray("G0 X1 E5\n") << "warning gcode.unused-word@1:7";
    QTest::newRow("unknown tool") << QByteArray("T7 M6\n") << "warning gcode.unknown-tool@1:4";
    // LinuxCNC refuses M-codes it does not know; a user M-code M100 ... M199 runs a program
    // of the machine there, here it is ignored with a warning.
    QTest::newRow("unknown M") << QByteArray("M428\nM100 P1\nM20\n")
                               << "error gcode.unknown-code@1:1; warning gcode.ignored@2:1; "
                                  "error gcode.unknown-code@3:1";

    // Arcs.
    QTest::newRow("arc without centre")
        << QByteArray("G2 X1 F100\n") << "error gcode.arc-missing-ijk-r@1:1";
    QTest::newRow("arc alone") << QByteArray("F100 G2\n") << "error gcode.arc-missing-ijk-r@1:6";
    QTest::newRow("R and IJK") << QByteArray("G2 X1 R1 I1 F100\n")
                               << "error gcode.arc-bad-format@1:7";
    QTest::newRow("K in G17") << QByteArray("G2 X1 K1 F100\n") << "error gcode.arc-bad-format@1:7";
    QTest::newRow("J in G18") << QByteArray("G18 G2 X1 J1 F100\n")
                              << "error gcode.arc-bad-format@1:11";
    QTest::newRow("I in G19") << QByteArray("G19 G2 Y1 I1 F100\n")
                              << "error gcode.arc-bad-format@1:11";
    QTest::newRow("absolute centre needs both")
        << QByteArray("G90.1 G2 X1 I0 F100\n") << "error gcode.arc-missing-ijk-r@1:7";
    QTest::newRow("radius mismatch")
        << QByteArray("G0 X0 Y0\nG2 X10 Y0 I3 J0 F100\n") << "error gcode.arc-radius-mismatch@2:1";
    QTest::newRow("impossible radius")
        << QByteArray("G0 X0 Y0\nG2 X10 R4 F100\n") << "error gcode.arc-impossible-radius@2:8";
    QTest::newRow("full circle with R")
        << QByteArray("G0 X5 Y0\nG2 X5 Y0 R5 F100\n") << "error gcode.arc-impossible-radius@2:1";
    QTest::newRow("zero radius IJK")
        << QByteArray("G0 X5 Y0\nG2 X6 I0 J0 F100\n") << "error gcode.arc-zero-radius@2:1";
    QTest::newRow("zero radius R")
        << QByteArray("G0 X5 Y0\nG2 X6 R0 F100\n") << "error gcode.arc-zero-radius@2:7";
    QTest::newRow("fractional turns")
        << QByteArray("G2 I5 P1.5 F100\n") << "error gcode.number-range@1:7";
    QTest::newRow("full circle IJK") << QByteArray("G0 X5 Y0\nG2 X5 Y0 I-5 F100\n") << "";
    QTest::newRow("arc in G17.1") << QByteArray("G17.1 G2 X1 I1 F100\n")
                                  << "error gcode.unsupported@1:7";

    // Comments, text, encodings, structure.
    QTest::newRow("unclosed comment")
        << QByteArray("G0 X1 (open\n") << "error gcode.unclosed-comment@1:7";
    QTest::newRow("nested comment")
        << QByteArray("(a (b) c)\n") << "error gcode.nested-comment@1:4";
    QTest::newRow("control character") << QByteArray("G0 X1\x01\n") << "error gcode.binary@1:6";
    QTest::newRow("invalid UTF-8") << QByteArray("G0 X1 \xff\n") << "error gcode.encoding@1:7";
    QTest::newRow("after M2") << QByteArray("M2\nG0 X1\n") << "warning gcode.after-end@2:1";
    QTest::newRow("after M30 and %") << QByteArray("%\nG0 X1\nM30\n%\n") << "";
    QTest::newRow("comment after M30") << QByteArray("M30\n(end of file)\n\n") << "";
    QTest::newRow("after closing %")
        << QByteArray("%\nG0 X1\n%\n(x)\n") << "warning gcode.after-end@4:1";
    QTest::newRow("unclosed %") << QByteArray("%\nG0 X1\n") << "warning gcode.missing-percent@1:1";
    // LinuxCNC: "Bad character '%' used" when the program does not start with one.
    QTest::newRow("trailing % only")
        << QByteArray("G0 X1\nM5\n%\n") << "error gcode.stray-percent@3:1";
    QTest::newRow("block delete skips errors") << QByteArray("/G1 X1 X2\n") << "";
}

void TestGcodeParser::diagnostics()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const Program p = parse(text.toStdString());
    QCOMPARE(describe(p), expected);
}

void TestGcodeParser::everyDiagnosticHasLocationAndSentence()
{
    const std::string text
        = test::readFile(HEXAMILL_TEST_DATA_DIR "/gcode/errors-recovery/input.nc");
    const Program p = parse(text);
    QVERIFY(p.diagnostics.size() >= 10);
    for (const Diagnostic &d : p.diagnostics) {
        QVERIFY(d.line >= 1);
        QVERIFY(d.column >= 1);
        QCOMPARE(d.file, std::string("test.nc"));
        QVERIFY(d.code.rfind("gcode.", 0) == 0);
        // A sentence: capital letter or "unsupported:", ends with a full stop or a bracket.
        QVERIFY2(!d.message.empty()
                     && (std::isupper(static_cast<unsigned char>(d.message[0]))
                         || d.message.rfind("unsupported: ", 0) == 0
                         || (d.message.size() > 1 && d.message[0] == 'o'
                             && (std::isdigit(static_cast<unsigned char>(d.message[1]))
                                 || d.message[1] == '<'))), // "o100 sub is never closed"
                 d.message.c_str());
        QVERIFY2(d.message.back() == '.' || d.message.back() == ')', d.message.c_str());
    }
    QVERIFY(p.hasErrors());
}

void TestGcodeParser::unsupportedNamesTheConstruct_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("message");
    QTest::addColumn<int>("column");
    QTest::newRow("G88") << QByteArray("G0 X0\nG88 Z-1 R1 P1 F100\n")
                         << "unsupported: canned cycle, boring with manual retract: the simulated "
                            "machine has no operator to retract the tool by hand (G88)"
                         << 1;
    QTest::newRow("G76") << QByteArray("G76 P1\n")
                         << "unsupported: lathe threading cycle, which needs a "
                            "spindle-synchronised lathe (G76)"
                         << 1;
    QTest::newRow("G41.1 L3 in G18") << QByteArray("G18 G41.1 D1 L3\n")
                                     << "unsupported: lathe tool orientation L3 (G41.1); "
                                        "HexaMill's tools are end mills (L0 or L9)"
                                     << 14;
    QTest::newRow("G16") << QByteArray("G16\n") << "unsupported: polar coordinates (G16)" << 1;
    QTest::newRow("G33") << QByteArray("G33 Z-1 K0.1\n")
                         << "unsupported: spindle-synchronized motion (G33)" << 1;
    QTest::newRow("G95") << QByteArray("G95\n") << "unsupported: feed per revolution (G95)" << 1;
    QTest::newRow("G96") << QByteArray("G96 S100\n") << "unsupported: constant surface speed (G96)"
                         << 1;
    QTest::newRow("G68") << QByteArray("G68 X0 Y0 R45\n")
                         << "unsupported: coordinate system rotation (G68)" << 1;
    QTest::newRow("G43.2 Z") << QByteArray("G43.2 Z1\n")
                             << "unsupported: G43.2 with axis words (LinuxCNC 2.9 refuses them "
                                "too); add a tool's length with G43.2 H, or set the whole length "
                                "with G43.1 Z"
                             << 7;
    QTest::newRow("G18 arc, rotated")
        << QByteArray("G10 L2 P1 R45\nG18 G2 X1 Z1 I1 K0 F100\n")
        << "unsupported: arcs in the ZX and YZ planes (G18, G19) in a coordinate system rotated "
           "with G10 L2 R (their plane would be tilted)"
        << 5;
    QTest::newRow("G43.1 X") << QByteArray("G43.1 X1 Z5\n")
                             << "unsupported: tool offsets other than the length along Z (G43.1 X)"
                             << 7;
    QTest::newRow("W axis") << QByteArray("G0 W5\n") << "unsupported: U, V and W axes (W5)" << 4;
    QTest::newRow("M98") << QByteArray("M98 P100\n") << "unsupported: subprogram calls (M98)" << 1;
}

void TestGcodeParser::unsupportedNamesTheConstruct()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, message);
    QFETCH(int, column);
    const Program p = parse(text.toStdString());
    QVERIFY(!p.diagnostics.empty());
    const Diagnostic &d = p.diagnostics.front();
    QCOMPARE(QString::fromStdString(d.code), QStringLiteral("gcode.unsupported"));
    QCOMPARE(QString::fromStdString(d.message), message);
    QCOMPARE(d.line, std::uint32_t(std::count(text.begin(), text.end(), '\n')));
    QCOMPARE(int(d.column), column);
    QCOMPARE(d.severity, Severity::Error);
    // Never a wrong path: the construct's line makes no motion.
    for (const Command &c : p.commands)
        QVERIFY(c.line != d.line || !c.isMotion());
}

void TestGcodeParser::lineEndingsAndBomGiveTheSameProgram()
{
    const std::string lf = "G21 G90\nG0 X1 Y2\n(comment)\nG1 X3 F100\nG2 X5 Y2 I1 J0\n\nM2\n";
    std::string crlf, cr;
    for (char c : lf) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        cr += c == '\n' ? '\r' : c;
    }
    const std::string reference = dumpProgram(parse(lf));
    QVERIFY(reference.find("error") == std::string::npos);
    QCOMPARE(dumpProgram(parse(crlf)), reference);
    QCOMPARE(dumpProgram(parse(cr)), reference);
    QCOMPARE(dumpProgram(parse("\xef\xbb\xbf" + lf)), reference);
    QCOMPARE(dumpProgram(parse("\xef\xbb\xbf" + crlf)), reference);
    QCOMPARE(parse(lf).lineCount, 7u);
    QCOMPARE(parse(cr).lineCount, 7u);
}

void TestGcodeParser::caseAndSpacingDoNotMatter()
{
    const Position expected{10, -2.5, 500, 0, 0, 0};
    for (const char *text : {"G1 X10 Y-2.5 F100\n", "G1X10Y-2.5F100\n", "g1x10y-2.5f100\n",
                             "G 1 X 1 0 Y - 2 . 5 F 100\n", "g01 x10.000 y-02.50 f100.\n",
                             "\tG1\tX10  Y-2.5   F100 \n", "N10G1X10Y-2.5F100\n"}) {
        const Program p = parse(text);
        QVERIFY2(p.diagnostics.empty(), text);
        QCOMPARE(p.commands.size(), std::size_t(1));
        QCOMPARE(p.commands[0].end, expected);
        QCOMPARE(p.commands[0].value, 100.0);
        QCOMPARE(p.commands[0].motion, MotionKind::Linear);
    }
    QCOMPARE(parse("N10G1X10Y-2.5F100\n").commands[0].column, 4u);
}

void TestGcodeParser::leadingDotNumbers()
{
    const Program p = parse("G0 X.5 Y-.5 Z5. A+1\n", atOrigin());
    QCOMPARE(describe(p), QString());
    const Command &c = lastMotion(p);
    QCOMPARE(c.end[X], 0.5);
    QCOMPARE(c.end[Y], -0.5);
    QCOMPARE(c.end[Z], 5.0);
    QCOMPARE(c.end[A], 1.0);
}

void TestGcodeParser::g1WithoutAxesIsANoOp()
{
    // LinuxCNC allows G0/G1 without axis words (only the mode changes) - no feed needed.
    const Program p = parse("G1\nG0\nG1 F100\n");
    QCOMPARE(describe(p), QString());
    QVERIFY(motions(p).empty());
}

void TestGcodeParser::machineCoordinates()
{
    // machine = program (mm) + G5x origin + G92 offset; G91 adds to where the machine is.
    ParseOptions o = atOrigin();
    o.workOffsets[0] = {1, 2, 3, 4, 5, 6};
    const Program p = parse("G20 G0 X1 Y1 Z1 A1 B1 C1\n"
                            "G92 X0\n"
                            "G0 X1\n"
                            "G91 G0 X-0.5 A10\n",
                            o);
    QCOMPARE(describe(p), QString());
    const auto m = motions(p);
    QCOMPARE(m.size(), std::size_t(3));
    QCOMPARE(m[0].end, (Position{26.4, 27.4, 28.4, 5, 6, 7}));
    // G92 X0 at machine X 26.4: offset 26.4 - 1 = 25.4; X1 -> 25.4 + 1 + 25.4.
    QCOMPARE(m[1].end[X], 51.8);
    QCOMPARE(m[2].end[X], 51.8 - 12.7);
    QCOMPARE(m[2].end[A], 15.0);
}

void TestGcodeParser::feedUnits()
{
    const Program p = parse("G20 G1 X1 F10\nG21 G1 X2\nG1 X3 F100\nG20 F1 G1 X4\n", atOrigin());
    QCOMPARE(describe(p), QString());
    const auto m = motions(p);
    QCOMPARE(m[0].value, 254.0);
    QCOMPARE(m[1].value, 254.0); // the feed is a speed: unchanged by G21
    QCOMPARE(m[2].value, 100.0);
    QCOMPARE(m[3].value, 25.4); // F on a G20 line is in inches
}

void TestGcodeParser::arcCentreTolerance_data()
{
    // LinuxCNC: centre-format arcs fail when the radii differ by more than 0.01*2*sqrt(2) mm
    // (0.001*2*sqrt(2) in) AND by more than 0.1 % - or by more than 100 times the absolute
    // tolerance whatever the radius.
    QTest::addColumn<bool>("inch");
    QTest::addColumn<double>("radius");     // program units
    QTest::addColumn<double>("difference"); // end radius - start radius, program units
    QTest::addColumn<bool>("accepted");
    const double absMm = 0.02 * std::sqrt(2.0), absIn = 0.002 * std::sqrt(2.0);
    QTest::newRow("mm r10 just inside abs") << false << 10.0 << absMm - 1e-6 << true;
    QTest::newRow("mm r10 just outside abs") << false << 10.0 << absMm + 1e-6 << false;
    QTest::newRow("mm r10 inside negative") << false << 10.0 << -(absMm - 1e-6) << true;
    QTest::newRow("mm r100 above abs, below 0.1%") << false << 100.0 << 0.09 << true;
    QTest::newRow("mm r100 just outside 0.1%") << false << 100.0 << 0.1002 << false;
    QTest::newRow("mm r100 just inside 0.1%") << false << 100.0 << 0.1000 << true;
    QTest::newRow("mm r5000 below 100x abs") << false << 5000.0 << 100 * absMm - 0.001 << true;
    QTest::newRow("mm r5000 beyond 100x abs") << false << 5000.0 << 100 * absMm + 0.001 << false;
    QTest::newRow("in r1 just inside abs") << true << 1.0 << absIn - 1e-7 << true;
    QTest::newRow("in r1 just outside abs") << true << 1.0 << absIn + 1e-7 << false;
    QTest::newRow("in r10 above abs, below 0.1%") << true << 10.0 << 0.009 << true;
    QTest::newRow("in r10 beyond 0.1%") << true << 10.0 << 0.0102 << false;
}

void TestGcodeParser::arcCentreTolerance()
{
    QFETCH(bool, inch);
    QFETCH(double, radius);
    QFETCH(double, difference);
    QFETCH(bool, accepted);
    // From (r, 0) around the origin to an end at radius r + difference on the y axis.
    char text[256];
    std::snprintf(text, sizeof text, "%s G90 G17 F10\nG0 X%.9f Y0\nG3 X0 Y%.9f I%.9f J0\n",
                  inch ? "G20" : "G21", radius, radius + difference, -radius);
    const Program p = parse(text, atOrigin());
    if (accepted) {
        QCOMPARE(describe(p), QString());
        QCOMPARE(p.arcs.size(), std::size_t(1));
        QVERIFY(std::abs(p.arcs[0].centre.x()) < 1e-9);
    } else {
        QCOMPARE(describe(p), QStringLiteral("error gcode.arc-radius-mismatch@3:1"));
        QVERIFY(p.arcs.empty());
    }
}

void TestGcodeParser::arcRadiusTolerance_data()
{
    // R format: half the chord may exceed R by LinuxCNC's minimum radius tolerance, 0.00005 in
    // (0.00127 mm), i.e. the chord 2R by twice that; the arc is then a half circle.
    QTest::addColumn<bool>("inch");
    QTest::addColumn<double>("excess"); // chord - 2R, program units
    QTest::addColumn<bool>("accepted");
    QTest::newRow("mm exact half circle") << false << 0.0 << true;
    QTest::newRow("mm just inside") << false << 0.00253 << true;
    QTest::newRow("mm just outside") << false << 0.00255 << false;
    QTest::newRow("in just inside") << true << 0.000099 << true;
    QTest::newRow("in just outside") << true << 0.000101 << false;
}

void TestGcodeParser::arcRadiusTolerance()
{
    QFETCH(bool, inch);
    QFETCH(double, excess);
    QFETCH(bool, accepted);
    char text[256];
    std::snprintf(text, sizeof text, "%s G90 F10\nG0 X0 Y0\nG2 X%.9f Y0 R5\n", inch ? "G20" : "G21",
                  10.0 + excess);
    const Program p = parse(text, atOrigin());
    if (accepted) {
        QCOMPARE(describe(p), QString());
        const double unit = inch ? 25.4 : 1.0;
        QVERIFY(std::abs(p.arcs[0].centre.x() - (10.0 + excess) / 2 * unit) < 1e-9);
        QVERIFY(std::abs(p.arcs[0].centre.y()) < 1e-9);
    } else {
        QCOMPARE(describe(p), QStringLiteral("error gcode.arc-impossible-radius@3:21"));
    }
}

void TestGcodeParser::nulByteMidLine()
{
    const std::string text("G21 G90 F100\nG1 X1 Y1\nG1 X2\0Y2\nG1 X3 Y3\n", 39);
    const Program p = parse(text, atOrigin());
    QCOMPARE(describe(p), QStringLiteral("error gcode.binary@3:6"));
    QVERIFY(p.diagnostics[0].message.find("byte offset 27") != std::string::npos);
    const auto m = motions(p);
    QCOMPARE(m.size(), std::size_t(2)); // line 3 is skipped, line 4 runs
    QCOMPARE(m[1].line, 4u);
    QCOMPARE(m[1].end[X], 3.0);
}

void TestGcodeParser::utf16IsOneFileLevelError_data()
{
    QTest::addColumn<QByteArray>("text");
    const auto utf16 = [](const char *ascii, bool bigEndian, bool bom) {
        QByteArray out;
        if (bom)
            out += bigEndian ? QByteArray("\xfe\xff", 2) : QByteArray("\xff\xfe", 2);
        for (const char *c = ascii; *c; ++c) {
            if (bigEndian)
                out += '\0';
            out += *c;
            if (!bigEndian)
                out += '\0';
        }
        return out;
    };
    const char *program = "G21 G90\nG0 X1 Y1\nG1 X2 F100\nM2\n";
    QTest::newRow("LE with BOM") << utf16(program, false, true);
    QTest::newRow("BE with BOM") << utf16(program, true, true);
    QTest::newRow("LE without BOM") << utf16(program, false, false);
    QTest::newRow("BE without BOM") << utf16(program, true, false);
}

void TestGcodeParser::utf16IsOneFileLevelError()
{
    QFETCH(QByteArray, text);
    const Program p = parse(text.toStdString());
    QCOMPARE(p.diagnostics.size(), std::size_t(1));
    QCOMPARE(p.diagnostics[0].code, std::string(code::kEncoding));
    QVERIFY(p.diagnostics[0].message.find("UTF-16") != std::string::npos);
    QCOMPARE(p.diagnostics[0].line, 1u);
    QVERIFY(p.commands.empty());
}

void TestGcodeParser::longLines()
{
    // A 100 KB single line: one diagnostic, the line skipped, the program goes on.
    std::string line = "G1";
    while (line.size() < 100 * 1024)
        line += " X1.5 Y2.5";
    const Program p = parse("G0 X0\n" + line + "\nG0 X2\n");
    QCOMPARE(describe(p), QStringLiteral("error gcode.line-too-long@2:4097"));
    QCOMPARE(motions(p).size(), std::size_t(2));
    // The same line as the whole file, without a newline.
    QCOMPARE(describe(parse(line)), QStringLiteral("error gcode.line-too-long@1:4097"));
    // Limits are options.
    ParseOptions o;
    o.maxLineLength = 20;
    QCOMPARE(describe(parse("G0 X1 (short)\nG0 X1 (a comment too long)\n", o)),
             QStringLiteral("error gcode.line-too-long@2:21"));
    // 300-character comments and messages are fine.
    const std::string text
        = "(MSG," + std::string(300, 'm') + ")\n(" + std::string(300, 'c') + ") G0 X1\n";
    const Program q = parse(text);
    QCOMPARE(describe(q), QString());
    QCOMPARE(q.texts.size(), std::size_t(1));
    QCOMPARE(q.texts[0], std::string(300, 'm'));
    QCOMPARE(lastMotion(q).column, 304u);
}

void TestGcodeParser::afterEndWarnsOnce()
{
    const Program p = parse("G0 X1\nM30\n\n(comment)\nG0 X2\nG0 X3\n");
    QCOMPARE(describe(p), QStringLiteral("warning gcode.after-end@5:1"));
    QCOMPARE(motions(p).size(), std::size_t(1));
    QCOMPARE(p.commands.back().kind, CommandKind::End);
    QCOMPARE(p.commands.back().aux, 30u);
    QCOMPARE(p.lineCount, 6u);
    QVERIFY(!p.hasErrors());
}

void TestGcodeParser::maxDiagnostics()
{
    std::string text;
    for (int i = 0; i < 50; ++i)
        text += "G1 X1 X2\n";
    ParseOptions o;
    o.maxDiagnostics = 10;
    const Program p = parse(text, o);
    QCOMPARE(p.diagnostics.size(), std::size_t(11));
    const Diagnostic &last = p.diagnostics.back();
    QCOMPARE(last.code, std::string(code::kTooManyDiagnostics));
    QCOMPARE(last.severity, Severity::Error);
    QCOMPARE(last.line, 11u);
    QVERIFY(last.message.find("40 more") != std::string::npos);
    QVERIFY(p.hasErrors());
}

void TestGcodeParser::progressAndCancel()
{
    std::string text;
    for (int i = 0; i < 300000; ++i)
        text += "G1 X" + std::to_string(i % 100) + " F100\n";
    std::vector<double> fractions;
    ParseOptions o;
    o.progress = [&](double f) {
        fractions.push_back(f);
        return true;
    };
    const Program p = parse(text, o);
    QVERIFY(!p.cancelled);
    QCOMPARE(fractions.size(), std::size_t(300000 / 65536 + 1));
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    QCOMPARE(fractions.back(), 1.0);
    QCOMPARE(p.motionCount(), std::size_t(300000));

    o.progress = [](double f) { return f < 0.3; };
    const Program cancelled = parse(text, o);
    QVERIFY(cancelled.cancelled);
    QVERIFY(cancelled.motionCount() < 150000);
    QVERIFY(cancelled.motionCount() >= 65536);
}

void TestGcodeParser::parseFileMatchesParseProgram()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("part.ngc")).toStdString();
    const std::string text = test::readFile(HEXAMILL_TEST_DATA_DIR "/gcode/arcs-xy/input.nc")
                             + "G1 X1.5e3\n"; // and a diagnostic
    std::ofstream(path, std::ios::binary) << text;
    ParseOptions o;
    const Program fromFile = parseFile(path, o);
    o.fileName = path;
    const Program fromText = parseProgram(text, o);
    QCOMPARE(dumpProgram(fromFile), dumpProgram(fromText));
    QCOMPARE(fromFile.fileName, path);
    QCOMPARE(fromFile.diagnostics.back().file, path);
    QCOMPARE(fromFile.byteCount, std::uint64_t(text.size()));

    // An empty file is an empty program.
    const std::string empty = dir.filePath(QStringLiteral("empty.nc")).toStdString();
    std::ofstream(empty, std::ios::binary).flush();
    const Program e = parseFile(empty, {});
    QVERIFY(e.commands.empty());
    QVERIFY(e.diagnostics.empty());
}

void TestGcodeParser::parseFileErrors()
{
    QTemporaryDir dir;
    const Program missing = parseFile(dir.filePath(QStringLiteral("nope.nc")).toStdString(), {});
    QCOMPARE(missing.diagnostics.size(), std::size_t(1));
    QCOMPARE(missing.diagnostics[0].code, std::string(code::kUnreadable));
    QCOMPARE(missing.diagnostics[0].line, 0u);
    QVERIFY(missing.hasErrors());
    const Program folder = parseFile(dir.path().toStdString(), {});
    QCOMPARE(folder.diagnostics.size(), std::size_t(1));
    QVERIFY(folder.diagnostics[0].message.find("folder") != std::string::npos);
}

void TestGcodeParser::startState()
{
    ParseOptions o;
    o.start = {1, 2, 3, 4, 5, 6};
    o.baseToolOffset = {0.5, 0, 140};
    const Program p = parse("G91 G0 X1\n", o);
    QCOMPARE(p.start, o.start);
    QCOMPARE(p.startToolOffset, o.baseToolOffset);
    QCOMPARE(lastMotion(p).end, (Position{2, 2, 3, 4, 5, 6}));
    QCOMPARE(lastMotion(p).line, 1u);
    QCOMPARE(lastMotion(p).column, 5u);
}

void TestGcodeParser::memoryPerMotionBlock()
{
    // The command vector is reserved from the line count, not doubled past it.
    std::string text = "G21 G90 G94 F600\n";
    for (int i = 0; i < 100000; ++i)
        text += (i % 20 == 0 ? "G2 I0.5 J0\n" : "G1 X" + std::to_string(i % 7) + " Y1\n");
    const auto bytesPerMotion = [](const Program &p) {
        return double(p.commands.capacity() * sizeof(Command) + p.arcs.capacity() * sizeof(ArcData))
               / double(p.motionCount());
    };
    const Program p = parse(text, atOrigin());
    QCOMPARE(describe(p), QString());
    QVERIFY2(bytesPerMotion(p) <= 120.0, std::to_string(bytesPerMotion(p)).c_str());

    // Arcs only (their vector cannot be reserved ahead), and half the lines comments.
    std::string arcs = "G21 G90 G94 F600\n", commented = arcs;
    for (int i = 0; i < 100000; ++i) {
        arcs += "G2 I0.5 J0\n";
        commented += "(pass " + std::to_string(i) + ")\nG1 X" + std::to_string(i % 7) + "\n";
    }
    const Program a = parse(arcs, atOrigin());
    QCOMPARE(a.arcs.size(), std::size_t(100000));
    QVERIFY2(bytesPerMotion(a) <= 120.0, std::to_string(bytesPerMotion(a)).c_str());
    const Program c = parse(commented, atOrigin());
    QVERIFY2(bytesPerMotion(c) <= 90.0, std::to_string(bytesPerMotion(c)).c_str());
}

void TestGcodeParser::randomInputNeverCrashes()
{
    // Seeded garbage: G-code-like fragments, digits, blanks, comments, control and high bytes,
    // all line ends; and mutations of a real program. Nothing may crash or hang, every
    // diagnostic keeps its contract, and nothing but motions get arc data.
    const std::string corpus = test::readFile(HEXAMILL_TEST_DATA_DIR "/corpus/linuxcnc/tort.ngc");
    using namespace std::string_view_literals;
    static const std::string_view pieces[]
        = {"G"sv,   "M"sv,     "X"sv,   "Y"sv,   "Z"sv,     "A"sv,        "I"sv,        "J"sv,
           "K"sv,   "R"sv,     "P"sv,   "F"sv,   "T"sv,     "S"sv,        "H"sv,        "L"sv,
           "Q"sv,   "N"sv,     "O"sv,   "E"sv,   "U"sv,     "1"sv,        "0"sv,        "9"sv,
           "."sv,   "-"sv,     "+"sv,   " "sv,   "\t"sv,    "("sv,        ")"sv,        ";"sv,
           "%"sv,   "/"sv,     "#"sv,   "["sv,   "]"sv,     "<"sv,        ">"sv,        "="sv,
           ","sv,   "e"sv,     "\n"sv,  "\r"sv,  "\r\n"sv,  "G2"sv,       "G3"sv,       "G17"sv,
           "G18"sv, "G19"sv,   "G20"sv, "G91"sv, "G92"sv,   "G93"sv,      "G10 L2 P"sv, "G28"sv,
           "G53"sv, "G43 H"sv, "M2"sv,  "M6"sv,  "(MSG,"sv, "\xc3\xa9"sv, "\xff"sv,     "\x00"sv};
    std::mt19937_64 rng(7);
    for (int round = 0; round < 3000; ++round) {
        std::string text;
        if (round % 3 == 0) {
            text = corpus;
            const int edits = std::uniform_int_distribution<int>(1, 40)(rng);
            for (int e = 0; e < edits; ++e) {
                const std::size_t at
                    = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
                text[at] = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
            }
        } else {
            const int n = std::uniform_int_distribution<int>(0, 400)(rng);
            for (int k = 0; k < n; ++k)
                text += pieces[std::uniform_int_distribution<std::size_t>(0, std::size(pieces)
                                                                                 - 1)(rng)];
        }
        ParseOptions o;
        o.maxLineLength = 64 + static_cast<std::size_t>(round % 200);
        o.maxDiagnostics = 50;
        o.tools[1].lengthMm = 5;
        const Program p = parse(text, o);
        QVERIFY(p.diagnostics.size() <= 51);
        for (const Diagnostic &d : p.diagnostics) {
            QVERIFY(!d.code.empty() && !d.message.empty());
            QVERIFY(d.line <= p.lineCount + 1);
        }
        for (const Command &c : p.commands) {
            QVERIFY(c.line >= 1 && c.line <= p.lineCount);
            if (c.isArc())
                QVERIFY(c.aux < p.arcs.size());
            if (c.isMotion())
                for (double v : c.end)
                    QVERIFY(std::isfinite(v));
        }
    }
}

void TestGcodeParser::codeTable()
{
    // The index finds exactly the listed codes, each under its own letter and number.
    int g = 0, m = 0;
    for (int t = -1; t <= 70000; ++t) {
        for (char letter : {'G', 'M'}) {
            const CodeInfo *c = findCode(letter, t);
            if (!c)
                continue;
            QCOMPARE(c->letter, letter);
            QCOMPARE(int(c->tenths), t);
            QVERIFY(c->group >= 0 || c->unsupported);
            ++(letter == 'G' ? g : m);
        }
    }
    QCOMPARE(g, 91);
    QCOMPARE(m, 24);
    QVERIFY(!findCode('G', 11));   // G1.1
    QVERIFY(!findCode('M', 65));   // M6.5
    QVERIFY(!findCode('M', 1000)); // M100: a user M-code, not in the table
    // The codes that take the axis words for themselves.
    for (int t : {100, 280, 300, 520, 920, 431})
        QVERIFY2(findCode('G', t)->ownsAxes(), qPrintable(QString::number(t)));
    for (int t : {0, 10, 20, 30, 530, 281, 921, 430, 490})
        QVERIFY2(!findCode('G', t)->ownsAxes(), qPrintable(QString::number(t)));
    QVERIFY(findCode('G', 591)->action == Action::CoordSystem);
    QCOMPARE(int(findCode('G', 591)->param), 6);
    QVERIFY(findCode('M', 300)->action == Action::End);
}

void TestGcodeParser::refusedCodesNameWhatTheyAre_data()
{
    QTest::addColumn<QString>("line");
    QTest::addColumn<QString>("message");
    QTest::newRow("G88") << "G88 X1 Y1 Z-1 R1 P1"
                         << "unsupported: canned cycle, boring with manual retract: the simulated "
                            "machine has no operator to retract the tool by hand (G88)";
    QTest::newRow("G84.2") << "G84.2 X1"
                           << "unsupported: canned cycle, tapping (G84.2)";
    QTest::newRow("G95") << "G95"
                         << "unsupported: feed per revolution (G95)";
    QTest::newRow("M98") << "M98 P100"
                         << "unsupported: subprogram calls (M98)";
    QTest::newRow("M99") << "M99"
                         << "unsupported: subprogram calls (M99)";
}

void TestGcodeParser::refusedCodesNameWhatTheyAre()
{
    QFETCH(QString, line);
    QFETCH(QString, message);
    const Program p = parse(line.toStdString() + "\n");
    QVERIFY(!p.diagnostics.empty());
    QCOMPARE(QString::fromStdString(p.diagnostics.front().code),
             QStringLiteral("gcode.unsupported"));
    QCOMPARE(QString::fromStdString(p.diagnostics.front().message), message);
}

namespace {

/// "R X Y Z" (rapid) or "F X Y Z" (feed) of every motion from command `from` on, in machine mm.
QStringList cycleMoves(const Program &p, std::size_t from = 0)
{
    QStringList out;
    for (std::size_t i = from; i < p.commands.size(); ++i) {
        const Command &c = p.commands[i];
        if (c.kind == CommandKind::Dwell)
            out << QStringLiteral("D%1").arg(c.value);
        if (!c.isMotion())
            continue;
        out << QStringLiteral("%1 %2 %3 %4")
                   .arg(c.motion == MotionKind::Rapid ? "R" : "F")
                   .arg(c.end[0])
                   .arg(c.end[1])
                   .arg(c.end[2]);
    }
    return out;
}

} // namespace

void TestGcodeParser::cycleDrillExpandsToRapidsAndFeeds()
{
    // From Z10 above R2, in the default retract mode (G99, as rs274 starts): over the hole,
    // down to R, feed to the bottom, back to R; every command has the cycle's line and column.
    const Program p
        = parse("G21 G90 F100\nG0 X0 Y0 Z10\nG81 X10 Y5 Z-3 R2\nX20\nG80\n", atOrigin());
    QCOMPARE(describe(p), QString());
    QCOMPARE(cycleMoves(p, 1), (QStringList{"R 10 5 10", "R 10 5 2", "F 10 5 -3", "R 10 5 2",
                                            "R 20 5 2", "F 20 5 -3", "R 20 5 2"}));
    for (std::size_t i = 1; i < 5; ++i) {
        QCOMPARE(p.commands[i].line, 3u);
        QCOMPARE(p.commands[i].column, 1u);
    }
    QCOMPARE(p.commands[5].line, 4u);
    QCOMPARE(p.commands[5].column, 1u); // the X word: the modal cycle repeats
    QCOMPARE(p.commands[3].value, 100.0);
    QCOMPARE(p.commands[4].value, 0.0);
}

void TestGcodeParser::cycleRetractModes()
{
    // G98: back to the level the series started from (Z10), even on the next hole; G99: to R.
    const Program old = parse("F100\nG0 Z10\nG98 G81 X1 Z-3 R2\nX2\n", atOrigin());
    QCOMPARE(cycleMoves(old, 1), (QStringList{"R 1 0 10", "R 1 0 2", "F 1 0 -3", "R 1 0 10",
                                              "R 2 0 10", "R 2 0 2", "F 2 0 -3", "R 2 0 10"}));
    // Starting below R: straight up to R first, which is then the level to return to.
    const Program below = parse("F100\nG0 Z-5\nG98 G81 X1 Z-3 R2\nG81 Z-4 R1\n", atOrigin());
    QCOMPARE(cycleMoves(below, 1), (QStringList{"R 0 0 2", "R 1 0 2", "F 1 0 -3", "R 1 0 2",
                                                "R 1 0 1", "R 1 0 1", "F 1 0 -4", "R 1 0 1"}));
}

void TestGcodeParser::cycleRepeatsIncremental()
{
    // G91 L4: four holes 10 mm apart; R and Z relative to the level the series started from.
    const Program p = parse("F100\nG0 Z5\nG91 G81 X10 Z-4 R-3 L4\n", atOrigin());
    const QStringList m = cycleMoves(p, 1);
    QCOMPARE(m.size(), 1 + 4 * 3);
    QCOMPARE(m.front(), QStringLiteral("R 10 0 5"));
    QCOMPARE(m[1], QStringLiteral("R 10 0 2"));
    QCOMPARE(m[2], QStringLiteral("F 10 0 -2"));
    QCOMPARE(m.back(), QStringLiteral("R 40 0 2"));
    // Absolute L2 drills the same hole twice.
    const Program same = parse("F100\nG0 Z5\nG81 X3 Y4 Z-1 R1 L2\n", atOrigin());
    QCOMPARE(cycleMoves(same, 1).count(QStringLiteral("F 3 4 -1")), 2);
    // LinuxCNC takes any int L (rs274: L5000 drills 5000 holes); HexaMill up to 10^5 a line.
    const Program many = parse("F100\nG0 Z5\nG91 G81 X0.01 Z-4 R-3 L5000\n", atOrigin());
    QCOMPARE(describe(many), QString());
    const QStringList manyMoves = cycleMoves(many, 1);
    QCOMPARE(manyMoves.size(), 1 + 5000 * 3);
    QCOMPARE(manyMoves.back(), QStringLiteral("R 50 0 2"));
}

void TestGcodeParser::cyclePeckCount()
{
    // G83 R1 Q3 to Z-10: pecks at -2, -5, -8, the last to -10; back to R and down to 0.254 mm
    // above the last peck (rapids) between them. G73 only backs off 0.254 mm.
    const Program g83 = parse("F100\nG0 Z10\nG83 Z-10 R1 Q3\n", atOrigin());
    const QStringList m = cycleMoves(g83, 1);
    QCOMPARE(m.filter(QStringLiteral("F ")),
             (QStringList{"F 0 0 -2", "F 0 0 -5", "F 0 0 -8", "F 0 0 -10"}));
    QVERIFY(m.contains(QStringLiteral("R 0 0 -1.746")));
    QCOMPARE(m.count(QStringLiteral("R 0 0 1")), 1 + 3 + 1);
    const Program g73 = parse("F100\nG0 Z10\nG73 Z-10 R1 Q3\n", atOrigin());
    QCOMPARE(cycleMoves(g73, 1).count(QStringLiteral("R 0 0 1")), 1 + 1);
    QCOMPARE(cycleMoves(g73, 1).filter(QStringLiteral("F ")).size(), 4);
}

void TestGcodeParser::cycleInOtherPlanesAndOffsets()
{
    // G18 drills along Y, G19 along X; G55 moves the whole cycle.
    const Program zx = parse("F100\nG0 Y10\nG18 G81 X5 Z5 Y-3 R2\n", atOrigin());
    QCOMPARE(cycleMoves(zx, 1), (QStringList{"R 5 10 5", "R 5 2 5", "F 5 -3 5", "R 5 2 5"}));
    const Program yz = parse("F100\nG0 X20\nG19 G81 Y5 Z5 X12 R15\n", atOrigin());
    QCOMPARE(cycleMoves(yz, 1), (QStringList{"R 20 5 5", "R 15 5 5", "F 12 5 5", "R 15 5 5"}));
    const Program g55 = parse("F100\nG10 L2 P2 X100 Z-20\nG55 G0 Z10\nG81 X1 Z-3 R2\n", atOrigin());
    QCOMPARE(cycleMoves(g55, 1),
             (QStringList{"R 101 0 -10", "R 101 0 -18", "F 101 0 -23", "R 101 0 -18"}));
}

void TestGcodeParser::cycleTappingReversesTheSpindle()
{
    const Program p = parse("F100 S300 M3\nG0 Z10\nG84 X1 Z-3 R2 P0.5\n", atOrigin());
    QCOMPARE(describe(p), QString());
    QStringList seen;
    for (const Command &c : p.commands)
        if (c.line == 3)
            seen << (c.kind == CommandKind::Spindle ? QStringLiteral("M%1").arg(c.aux)
                     : c.kind == CommandKind::Dwell
                         ? QStringLiteral("D%1").arg(c.value)
                         : QStringLiteral("%1 %2")
                               .arg(c.motion == MotionKind::Rapid ? "R" : "F")
                               .arg(c.end[2]));
    QCOMPARE(seen, (QStringList{"R 10", "R 2", "F -3", "M5", "M4", "D0.5", "F 2", "M5", "M3"}));
}

void TestGcodeParser::cycleErrors_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");
    const QByteArray head("F100 S500 M3\nG0 Z10\n");
    QTest::newRow("R below bottom") << head + "G81 X1 Z-3 R-4\n"
                                    << "error gcode.number-range@3:12";
    QTest::newRow("no R") << head + "G81 X1 Z-3\n"
                          << "error gcode.missing-word@3:1";
    QTest::newRow("no Z") << head + "G81 X1 R2\n"
                          << "error gcode.missing-axis@3:1";
    QTest::newRow("no Y in G18") << head + "G18 G81 X1 Z1 R2\n"
                                 << "error gcode.missing-axis@3:5";
    QTest::newRow("new cycle needs R") << head + "G81 X1 Z-3 R2\nG82 X2 P1\n"
                                       << "error gcode.missing-word@4:1";
    QTest::newRow("G83 no Q") << head + "G83 X1 Z-3 R2\n"
                              << "error gcode.missing-word@3:1";
    QTest::newRow("Q0") << head + "G73 X1 Z-3 R2 Q0\n"
                        << "error gcode.number-range@3:15";
    QTest::newRow("tiny Q") << head + "G83 X1 Z-300 R2 Q0.001\n"
                            << "error gcode.number-range@3:17";
    QTest::newRow("tiny Q, many L") << head + "G91 G83 X1 Z-10 R-2 Q0.01 L1000\n"
                                    << "error gcode.number-range@3:21";
    QTest::newRow("G82 no P") << head + "G82 X1 Z-3 R2\n"
                              << "error gcode.missing-word@3:1";
    QTest::newRow("G87 no K") << head + "G87 X1 Z-3 R2 I1 J1\n"
                              << "error gcode.missing-word@3:1";
    QTest::newRow("A word") << head + "G81 X1 Z-3 R2 A5\n"
                            << "error gcode.modal-conflict@3:15";
    QTest::newRow("L0") << head + "G81 X1 Z-3 R2 L0\n"
                        << "error gcode.number-range@3:15";
    QTest::newRow("L over the bound") << head + "G91 G81 X1 Z-3 R2 L100001\n"
                                      << "error gcode.number-range@3:19";
    QTest::newRow("L over an int") << head + "G91 G81 X1 Z-3 R2 L2147483648\n"
                                   << "error gcode.number-range@3:19";
    QTest::newRow("L2.5") << head + "G81 X1 Z-3 R2 L2.5\n"
                          << "error gcode.number-range@3:15";
    QTest::newRow("G53") << head + "G53 G81 X1 Z-3 R2\n"
                         << "error gcode.modal-conflict@3:1";
    QTest::newRow("G93") << head + "G93 G81 X1 Z-3 R2 F1\n"
                         << "error gcode.modal-conflict@3:5";
    QTest::newRow("no feed") << QByteArray("G81 X1 Z-3 R2\n") << "error gcode.missing-feed@1:1";
    QTest::newRow("G84 with M4") << head + "M4\nG84 X1 Z-3 R2\n"
                                 << "error gcode.modal-conflict@4:1";
    QTest::newRow("G74 with M3") << head + "G74 X1 Z-3 R2\n"
                                 << "error gcode.modal-conflict@3:1";
    QTest::newRow("G86 stopped") << head + "M5\nG86 X1 Z-3 R2 P1\n"
                                 << "error gcode.modal-conflict@4:1";
    // After a failed cycle, its modal repeats do nothing and report nothing (no cascade).
    QTest::newRow("no cascade") << head + "G81 X1 Z-3\nX2\nX3\n"
                                << "error gcode.missing-word@3:1";
}

void TestGcodeParser::cycleErrors()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const Program p = parse(text.toStdString(), atOrigin());
    QCOMPARE(describe(p), expected);
    // The refused line emits nothing.
    const std::uint32_t line = p.diagnostics.empty() ? 0 : p.diagnostics.front().line;
    for (const Command &c : p.commands)
        QVERIFY(c.line < line);
}

void TestGcodeParser::cycleInTheLanguagePath()
{
    // Parameters and a loop: the language path runs the same cycles (one hole per pass).
    const Program p = parse("#<depth> = -4\n#1 = 0\nF100\nG0 Z5\nG99 G81 X0 Z#<depth> R1\n"
                            "o100 repeat [3]\n  #1 = [#1 + 10]\n  X#1\no100 endrepeat\nG80\n",
                            atOrigin());
    QCOMPARE(describe(p), QString());
    const QStringList m = cycleMoves(p, 1);
    QCOMPARE(m.filter(QStringLiteral("F ")),
             (QStringList{"F 0 0 -4", "F 10 0 -4", "F 20 0 -4", "F 30 0 -4"}));
    QCOMPARE(m.back(), QStringLiteral("R 30 0 1"));
}

namespace {

/// The tool lengths [mm] of the ToolOffset commands, in order.
std::vector<double> toolLengths(const Program &p)
{
    std::vector<double> out;
    for (const Command &c : p.commands)
        if (c.kind == CommandKind::ToolOffset)
            out.push_back(c.value);
    return out;
}

ParseOptions withTools()
{
    ParseOptions o = atOrigin();
    o.tools[1].lengthMm = 10.0;
    o.tools[2].lengthMm = 3.0;
    return o;
}

} // namespace

void TestGcodeParser::toolTableFromTheProgram()
{
    // G10 L1 sets the entry, the next G43 reads it; L10/L11 compute it from where the tool
    // tip is (LinuxCNC: the length that makes the current point read Z; measured with rs274).
    const ParseOptions o = withTools();
    const Program p = parse("G21 G90\n"
                            "T1 M6\n"           // M6 applies 10
                            "G10 L1 P1 Z5 R2\n" // table only
                            "G43\n"             // 5
                            "G0 X0 Y0 Z20\n"    // tip at Z20, length 5 in effect
                            "G10 L10 P1 Z4\n"   // 20 + 5 - 0 - 4 = 21
                            "G43\n"             // 21
                            "G10 L2 P9 Z1\n"    // G59.3 origin Z1
                            "G92 Z10\n"         // G92 offset 10
                            "G10 L10 P2 Z4\n"   // 20 + 21 - 10 - 4 = 27
                            "G10 L11 P1 Z2\n"   // 20 + 21 - 1 - 2 = 38 (no G92)
                            "G43 H2\nG43\n"
                            "G20\nG10 L1 P2 Z0.5\nG43 H2\n" // 12.7
                            "M2\n",
                            o);
    QCOMPARE(describe(p), QString());
    const std::vector<double> expected{10.0, 5.0, 21.0, 27.0, 38.0, 12.7};
    const std::vector<double> got = toolLengths(p);
    QCOMPARE(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        QVERIFY2(std::abs(got[i] - expected[i]) < 1e-9, qPrintable(QString::number(got[i])));
    // The caller's table is not changed.
    QCOMPARE(o.tools.at(1).lengthMm, 10.0);
}

void TestGcodeParser::toolTableErrors_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("no P") << QByteArray("G10 L1 Z1\n") << "error gcode.missing-word@1:1";
    QTest::newRow("P0") << QByteArray("G10 L1 P0 Z1\n") << "error gcode.number-range@1:8";
    QTest::newRow("not in the table")
        << QByteArray("G0 X1\nG10 L10 P7 Z1\n") << "error gcode.tool-table@2:9";
    QTest::newRow("X of L10") << QByteArray("G10 L10 P1 X0\n") << "error gcode.unsupported@1:12";
    QTest::newRow("X of L1") << QByteArray("G10 L1 P1 X2 Z5\n") << "error gcode.unsupported@1:11";
    QTest::newRow("zero X of L1 is fine") << QByteArray("G10 L1 P1 X0 Z1\n") << "";
    QTest::newRow("lathe words warn")
        << QByteArray("G10 L1 P1 Z1 Q3\n") << "warning gcode.ignored@1:14";
    QTest::newRow("unknown L") << QByteArray("G10 L3 P1\n") << "error gcode.unsupported@1:5";
    QTest::newRow("G10 L0") << QByteArray("G10 L0\n") << "";
    QTest::newRow("G10 L0, tool loaded")
        << QByteArray("T1 M6\nG10 L0\n") << "error gcode.tool-table@2:1";
}

void TestGcodeParser::toolTableErrors()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const Program p = parse(text.toStdString(), withTools());
    QCOMPARE(describe(p), expected);
}

void TestGcodeParser::additionalToolLength()
{
    const Program p
        = parse("T1 M6\nG43\nG43.2 H2\nG43.2 H2\nG43.1 Z1\nG43.2 H1\nG49\nM2\n", withTools());
    QCOMPARE(describe(p), QString());
    QCOMPARE(toolLengths(p), (std::vector<double>{10.0, 10.0, 13.0, 16.0, 1.0, 11.0, 0.0}));
    // H0 is the tool in the spindle (rs274 -g), for G43 and G43.2; T2 alone changes nothing.
    const Program h0 = parse("T1 M6\nG43 H0\nG43.2 H0\nT2\nG43.2 H0\nM2\n", withTools());
    QCOMPARE(describe(h0), QString());
    QCOMPARE(toolLengths(h0), (std::vector<double>{10.0, 10.0, 20.0, 30.0}));
    QCOMPARE(describe(parse("G43.2 H1 Z1\n", withTools())),
             QStringLiteral("error gcode.modal-conflict@1:7"));
    QCOMPARE(describe(parse("G43.2\n", withTools())),
             QStringLiteral("error gcode.missing-word@1:1"));
    QCOMPARE(describe(parse("G1 F10\nG43.2 H1 X1\n", withTools())),
             QStringLiteral("error gcode.modal-conflict@2:7"));
}

void TestGcodeParser::probeRunsToItsTarget()
{
    ParseOptions o = atOrigin();
    o.workOffsets[0] = {1, 2, 0, 0, 0, 0};
    const Program p = parse("G21 G90 F100\n"
                            "G38.2 Z-5 F50\n"
                            "X3\n"                     // modal: another probe
                            "F200\nG93\nG38.3 Z2 F1\n" // G93: the G94 feed
                            "M2\n",
                            o);
    const std::vector<Command> m = motions(p);
    QCOMPARE(m.size(), 3u);
    QCOMPARE(m[0].end, (Position{0, 0, -5, 0, 0, 0})); // X and Y stay where they are
    QCOMPARE(m[0].value, 50.0);
    QCOMPARE(m[0].motion, MotionKind::Linear);
    QVERIFY(m[0].flags & kProbe);
    QCOMPARE(m[1].end, (Position{4, 0, -5, 0, 0, 0}));
    QVERIFY(m[1].flags & kProbe);
    QCOMPARE(m[2].value, 200.0);
    QVERIFY(!(m[2].flags & kInverseTime));
    // One warning at each probe line: the probe never trips here.
    QCOMPARE(describe(p), QStringLiteral("warning gcode.probe@2:1; warning gcode.probe@3:1; "
                                         "warning gcode.probe@6:1"));
    QVERIFY(p.diagnostics[0].message.find("never trips") != std::string::npos);
    QVERIFY(p.diagnostics[0].message.find("G38.2 would then stop") != std::string::npos);
    QVERIFY(p.diagnostics[2].message.find("would then stop") == std::string::npos);
}

void TestGcodeParser::probeErrors_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected");
    QTest::newRow("zero feed") << QByteArray("G38.2 Z-5\n") << "error gcode.missing-feed@1:1";
    QTest::newRow("G93 without a G94 feed")
        << QByteArray("G93\nG38.2 Z-5 F10\n") << "error gcode.missing-feed@2:1";
    QTest::newRow("no axis") << QByteArray("G38.3 F10\n") << "error gcode.missing-axis@1:1";
    QTest::newRow("already there")
        << QByteArray("G0 X1\nG38.4 X1 F10\n") << "error gcode.probe@2:1";
    QTest::newRow("G53") << QByteArray("G53 G38.2 Z-1 F10\n") << "error gcode.modal-conflict@1:1";
    QTest::newRow("G38.5 already there: nothing moves")
        << QByteArray("G0 X1\nG38.5 X1 F10\n") << "";
}

void TestGcodeParser::probeErrors()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const Program p = parse(text.toStdString(), atOrigin());
    QCOMPARE(describe(p), expected);
    for (const Command &c : p.commands)
        QVERIFY(!(c.flags & kProbe));
}

void TestGcodeParser::modalStateSaveAndRestore()
{
    // M70 saves units, distance mode, feed ... (not the motion mode); M72 brings them back. On
    // one line M70 saves the state before the line's G-codes, and M72 runs before them.
    const Program p = parse("G21 G90 G1 F100\n"
                            "M70\n"
                            "G20 G91 F5\n"
                            "M72\n"
                            "X10\n"          // G1 (not saved), mm, absolute, F100
                            "G20 M70\n"      // saves mm
                            "G21\nM72 G91\n" // mm, then G91
                            "X1\n"
                            "M71\nM72\n" // nothing to restore
                            "M2\n",
                            atOrigin());
    QCOMPARE(describe(p), QStringLiteral("error gcode.modal-state@11:1"));
    const std::vector<Command> m = motions(p);
    QCOMPARE(m.size(), 2u);
    QCOMPARE(m[0].end[0], 10.0);
    QCOMPARE(m[0].value, 100.0);
    QCOMPARE(m[1].end[0], 11.0);
}

void TestGcodeParser::rotatedCoordinateSystem()
{
    // machine = origin + R(30°) (program + G92) in X and Y (measured with rs274 -g).
    const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
    const Program p = parse("G21 G90\n"
                            "G10 L2 P1 X10 Y5 R30\n"
                            "G0 X2 Y0\n"             // 10 + 2c, 5 + 2s
                            "G91 G1 X0 Y1 F100\n"    // one step along the turned Y
                            "G90 G3 X-2 Y1 I-2 J0\n" // centre: program (0, 1)
                            "G92 X0 Y0\n"            // the offset is (-2, 1), unrotated
                            "G0 X1 Y0\n"             // program (1, 0) + G92 before turning
                            "G10 L2 P1 R0\n"
                            "G0 X0 Y0\n"
                            "G10 L20 P1 X0 R1\n"
                            "M2\n",
                            atOrigin());
    QCOMPARE(describe(p), QStringLiteral("error gcode.modal-conflict@10:15"));
    const std::vector<Command> m = motions(p);
    QCOMPARE(m.size(), 5u);
    const auto near = [](const Position &a, double x, double y) {
        return std::abs(a[0] - x) < 1e-9 && std::abs(a[1] - y) < 1e-9;
    };
    QVERIFY(near(m[0].end, 10 + 2 * c, 5 + 2 * s));
    QVERIFY(near(m[1].end, 10 + 2 * c - s, 5 + 2 * s + c));
    QVERIFY(near(m[2].end, 10 - 2 * c - s, 5 - 2 * s + c));
    const ArcData &arc = p.arcs[m[2].aux];
    QVERIFY(std::abs(arc.centre.x() - (10 - s)) < 1e-9
            && std::abs(arc.centre.y() - (5 + c)) < 1e-9);
    QVERIFY(near(m[3].end, 10 - c - s, 5 - s + c));
    QVERIFY(near(m[4].end, 8, 6)); // no rotation: origin + G92 (-2, 1)
}

QTEST_GUILESS_MAIN(TestGcodeParser)
#include "tst_gcode_parser.moc"
