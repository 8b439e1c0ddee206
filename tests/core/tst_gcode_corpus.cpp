// Real programs from CAMotics and LinuxCNC (tests/data/corpus, GPL test data kept unchanged):
// every file parses; the 3-axis CAM output gives no errors and exactly the motions a naive
// independent count finds; programs of the language (parameters, O-words) run; cycles and
// cutter compensation give `gcode.unsupported` errors that name the construct, and no motion
// on the lines they are on. The counts below were checked against LinuxCNC's rs274.

#include "gcode/diagnostic_sink.h"
#include "hexamill/gcode/parser.h"
#include "testutil.h"

#include <QDir>
#include <QTest>

#include <algorithm>
#include <cctype>
#include <set>

using namespace hexamill;
using namespace hexamill::gcode;

namespace {

const std::string kCorpus = HEXAMILL_TEST_DATA_DIR "/corpus/";

struct Expectation
{
    const char *file;
    int errors;
    int warnings; ///< with an empty tool table (mostly "tool N is not in the tool table")
    std::vector<const char *> constructs; ///< named by the unsupported errors
    std::vector<const char *> codes = {}; ///< error codes besides gcode.unsupported
    bool language = false;                ///< uses parameters, expressions or O-words (runs loops)
};

// What LinuxCNC's rs274 does with each file is checked by tests/oracle/compare_rs274.py; the
// refusals below are LinuxCNC's too (stray '%', G1 without F, M-codes above M199), or what
// HexaMill does not run yet (gcode.unsupported).
// clang-format off
const std::vector<Expectation> kExpected = {
    {"camotics/bear_bear.nc", 0, 1, {}},
    {"camotics/botomata_bottom_botomata_bottom.nc", 0, 3, {}},
    {"camotics/buildbotics_buildbotics.gcode", 0, 1, {}},
    // "N1 G00 G17 G21 G40 G49 G80 G90": G80 beside G0 is ignored, as LinuxCNC does.
    {"camotics/cameo_cameo.nc", 0, 1, {}},
    {"camotics/cat_tiny_cat_outline.ngc", 0, 1, {}, {}, true},
    {"camotics/cds_cds.gcode", 0, 1, {}},
    // A closing '%' without an opening one (LinuxCNC: "Bad character '%' used").
    {"camotics/compass_bottom.ngc", 1, 0, {}, {"gcode.stray-percent"}},
    {"camotics/compass_compass.ngc", 1, 0, {}, {"gcode.stray-percent"}},
    // G1 before any F word, on every feed line (LinuxCNC: "Cannot feed with zero feed rate").
    {"camotics/compass_mt_kazbegi_2013.ngc", 319, 0, {}, {"gcode.missing-feed"}, true},
    {"camotics/compass_sworn_brothers_llc.ngc", 406, 0, {}, {"gcode.missing-feed"}, true},
    {"camotics/compass_text.ngc", 1, 0, {}, {"gcode.stray-percent"}},
    {"camotics/compass_top.ngc", 1, 0, {}, {"gcode.stray-percent"}},
    {"camotics/flower_mold_flower_mold.nc", 0, 0, {}},
    {"camotics/genes-encoder_genes-encoder.ngc", 0, 1, {}, {}, true},
    {"camotics/heart_cutout.ngc", 0, 0, {}, {}, true},
    {"camotics/heart_heart.ngc", 0, 0, {}, {}, true},
    {"camotics/locket_engrave.ngc", 0, 1, {}},
    {"camotics/locket_locket_inside.ngc", 1, 0, {}, {"gcode.stray-percent"}},
    {"camotics/locket_locket_outside.ngc", 1, 2, {}, {"gcode.stray-percent"}},
    {"camotics/scorpion_scorpion.nc", 0, 1, {}},
    {"camotics/slant_test_slant_test.nc", 0, 0, {}},
    {"camotics/tiger_tiger.nc", 0, 0, {}},
    {"camotics/vcarve_vcarve.ngc", 0, 0, {}},
    {"camotics/wave_wave.gcode", 0, 1, {}},
    {"linuxcnc/3D_Chips.ngc", 0, 1, {}, {}, true},
    {"linuxcnc/3dtest.ngc", 0, 0, {}},
    // The language runs to the first W word (a machine without U V W axes stops there).
    {"linuxcnc/5axisgui.ngc", 1, 1, {"U, V and W axes"}, {}, true},
    {"linuxcnc/arcspiral.ngc", 0, 0, {}},
    {"linuxcnc/b-index.ngc", 0, 0, {}},
    // M428/M429 switch a LinuxCNC machine's kinematics; rs274 refuses them too.
    {"linuxcnc/boat-xyzbc.ngc", 2, 1, {}, {"gcode.unknown-code"}},
    {"linuxcnc/cds.ngc", 0, 1, {}},
    {"linuxcnc/cone.ngc", 2, 0, {"U, V and W axes"}, {}, true},
    {"linuxcnc/daisy.ngc", 0, 0, {}, {}, true},
    {"linuxcnc/flowsnake.ngc", 0, 0, {}, {}, true},
    // G91 G81 ^60 L6: each repeat turns by 60 degrees, as in LinuxCNC.
    {"linuxcnc/hole-circle.ngc", 0, 0, {}, {}, true},
    // Its G83 peck cycles run; G33.1 does not. G41 D15: tool 15 is not in the (empty) tool
    // table, so its diameter is not known.
    {"linuxcnc/mmount.ngc", 11, 6, {"spindle-synchronized motion (G33.1)"}, {"gcode.cutter-comp"},
     true},
    {"linuxcnc/skeleton.ngc", 0, 1, {}, {}, true},
    {"linuxcnc/tort.ngc", 0, 0, {}},
};
// clang-format on

/// An independent count of the motion lines of a plain program: lines (comments removed) with
/// an axis word, or a G2/G3 with only centre words.
std::size_t naiveMotionLines(const std::string &text)
{
    std::size_t count = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        std::string line;
        bool comment = false;
        for (std::size_t i = start; i < end; ++i) {
            const char c = text[i];
            if (c == ';')
                break;
            if (c == '(')
                comment = true;
            else if (c == ')')
                comment = false;
            else if (!comment && c != ' ' && c != '\t' && c != '\r')
                line += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        start = end + 1;
        if (line.find("G10") != std::string::npos || line.find("G92") != std::string::npos)
            continue;
        bool axis = false;
        for (std::size_t i = 0; i + 1 < line.size(); ++i) {
            const char c = line[i], n = line[i + 1];
            if (std::string("XYZABC").find(c) != std::string::npos
                && (std::isdigit(static_cast<unsigned char>(n)) || n == '-' || n == '+'
                    || n == '.'))
                axis = true;
        }
        const bool arcCentre
            = (line.find("G2") != std::string::npos || line.find("G3") != std::string::npos
               || line.find("G02") != std::string::npos || line.find("G03") != std::string::npos)
              && line.find_first_of("IJK") != std::string::npos;
        count += axis || arcCentre;
    }
    return count;
}

std::uint32_t countLines(const std::string &text)
{
    const auto n = static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n'));
    return n + (!text.empty() && text.back() != '\n' ? 1 : 0);
}

} // namespace

class TestGcodeCorpus : public QObject
{
    Q_OBJECT

private slots:
    void everyFileIsListed();
    void corpus_data();
    void corpus();
    void toolTableSilencesToolWarnings();
};

void TestGcodeCorpus::everyFileIsListed()
{
    std::set<std::string> listed;
    for (const Expectation &e : kExpected)
        listed.insert(e.file);
    int files = 0;
    for (const char *folder : {"camotics", "linuxcnc"}) {
        const QDir dir(QString::fromStdString(kCorpus + folder));
        for (const QString &name : dir.entryList(QDir::Files)) {
            ++files;
            const std::string file = std::string(folder) + "/" + name.toStdString();
            QVERIFY2(listed.count(file), file.c_str());
        }
    }
    QCOMPARE(files, int(kExpected.size()));
    QVERIFY(QFile::exists(QString::fromStdString(kCorpus + "README.md")));
}

void TestGcodeCorpus::corpus_data()
{
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < kExpected.size(); ++i)
        QTest::newRow(kExpected[i].file) << int(i);
}

void TestGcodeCorpus::corpus()
{
    QFETCH(int, index);
    const Expectation &e = kExpected[static_cast<std::size_t>(index)];
    const std::string path = kCorpus + e.file;
    const std::string text = test::readFile(path);
    QVERIFY(!text.empty());

    const Program p = parseFile(path, ParseOptions{});
    const DiagnosticCounts counts = countDiagnostics(p.diagnostics);
    std::string all;
    for (const Diagnostic &d : p.diagnostics)
        if (d.severity != Severity::Note)
            all += formatDiagnostic(d) + "\n";
    QVERIFY2(int(counts.errors) == e.errors && int(counts.warnings) == e.warnings,
             (std::to_string(counts.errors) + " errors, " + std::to_string(counts.warnings)
              + " warnings:\n" + all.substr(0, 3000))
                 .c_str());
    QCOMPARE(p.lineCount, countLines(text));
    QCOMPARE(p.byteCount, std::uint64_t(text.size()));

    if (e.errors == 0 && e.language) {
        // Programs of the language run their loops: no line count to compare with.
        QVERIFY(p.motionCount() > 0);
        return;
    }
    if (e.errors == 0) {
        // Plain programs: every motion line became exactly one motion command.
        QCOMPARE(p.motionCount(), naiveMotionLines(text));
        QVERIFY(p.motionCount() > 0);
        return;
    }
    std::set<std::uint32_t> errorLines;
    for (const Diagnostic &d : p.diagnostics) {
        if (d.severity != Severity::Error)
            continue;
        errorLines.insert(d.line);
        QVERIFY(d.line >= 1 && d.column >= 1);
        const bool expected = std::any_of(e.codes.begin(), e.codes.end(),
                                          [&](const char *c) { return d.code == c; });
        if (!expected) {
            QCOMPARE(d.code, std::string(code::kUnsupported));
            QVERIFY2(d.message.rfind("unsupported: ", 0) == 0, d.message.c_str());
        }
    }
    for (const char *construct : e.constructs)
        QVERIFY2(all.find(std::string("unsupported: ") + construct) != std::string::npos,
                 construct);
    // Never a wrong path: no motion comes from a line with an error.
    for (const Command &c : p.commands)
        QVERIFY(!(c.isMotion() && errorLines.count(c.line)));
}

void TestGcodeCorpus::toolTableSilencesToolWarnings()
{
    ParseOptions options;
    for (int t = 0; t <= 100; ++t)
        options.tools[t].lengthMm = 10.0 * t;
    for (const Expectation &e : kExpected) {
        const Program p = parseFile(kCorpus + e.file, options);
        for (const Diagnostic &d : p.diagnostics)
            QVERIFY2(d.code != code::kUnknownTool, formatDiagnostic(d).c_str());
    }
    // And the tool length arrives: tiger has no tool change, bear changes to T1 (10 mm).
    const Program bear = parseFile(kCorpus + "camotics/bear_bear.nc", options);
    const auto it = std::find_if(bear.commands.begin(), bear.commands.end(), [](const Command &c) {
        return c.kind == CommandKind::ToolOffset;
    });
    QVERIFY(it != bear.commands.end());
    QCOMPARE(it->toolOffset(), Eigen::Vector3d(0, 0, 160));
}

QTEST_GUILESS_MAIN(TestGcodeCorpus)
#include "tst_gcode_corpus.moc"
