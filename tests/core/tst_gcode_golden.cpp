// Golden tests of the G-code front end: every folder tests/data/gcode/<case>/ holds input.nc,
// optionally options.txt (ParseOptions, one "key values..." per line) and expected.txt, the
// dumpProgram() text of the parsed program. Set HEXAMILL_UPDATE_GOLDEN=1 to rewrite the
// expected files after a deliberate change (then read the diff).

#include "gcode/dump.h"
#include "hexamill/gcode/parser.h"
#include "testutil.h"

#include <QDir>
#include <QTest>

#include <fstream>
#include <sstream>

using namespace hexamill;
using namespace hexamill::gcode;

namespace {

const QString kGoldenDir = QStringLiteral(HEXAMILL_TEST_DATA_DIR "/gcode");

bool readNumbers(std::istringstream &in, double *values, int count)
{
    for (int i = 0; i < count; ++i)
        if (!(in >> values[i]))
            return false;
    return true;
}

/// Reads options.txt: start/home X Y Z A B C, work-offset N X Y Z A B C (N = 1 for G54 ...
/// 9 for G59.3), base-tool-offset X Y Z, tool N LENGTH, and the flags tool-length-on-m6,
/// block-delete, optional-stop (0/1), max-line-length N, max-diagnostics N.
bool readOptions(const std::string &path, ParseOptions &options, std::string *error)
{
    std::ifstream file(path);
    if (!file)
        return true; // no options: the defaults
    std::string line;
    while (std::getline(file, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream in(line);
        std::string key;
        in >> key;
        double v[7];
        bool ok = true;
        if (key == "start" || key == "home") {
            ok = readNumbers(in, v, 6);
            Position &p = key == "start" ? options.start : options.home;
            for (int i = 0; i < 6; ++i)
                p[static_cast<std::size_t>(i)] = v[i];
        } else if (key == "work-offset") {
            ok = readNumbers(in, v, 7) && v[0] >= 1 && v[0] <= 9;
            for (int i = 0; ok && i < 6; ++i)
                options.workOffsets[static_cast<std::size_t>(v[0]) - 1][static_cast<std::size_t>(i)]
                    = v[i + 1];
        } else if (key == "base-tool-offset") {
            ok = readNumbers(in, v, 3);
            options.baseToolOffset = Eigen::Vector3d(v[0], v[1], v[2]);
        } else if (key == "tool") {
            ok = readNumbers(in, v, 2);
            options.tools[static_cast<int>(v[0])].lengthMm = v[1];
        } else if (key == "tool-length-on-m6" || key == "block-delete" || key == "optional-stop") {
            ok = readNumbers(in, v, 1);
            bool &flag = key == "tool-length-on-m6" ? options.toolLengthOnM6
                         : key == "block-delete"    ? options.blockDelete
                                                    : options.optionalStop;
            flag = v[0] != 0;
        } else if (key == "max-line-length" || key == "max-diagnostics") {
            ok = readNumbers(in, v, 1);
            (key == "max-line-length" ? options.maxLineLength : options.maxDiagnostics)
                = static_cast<std::size_t>(v[0]);
        } else {
            ok = false;
        }
        if (!ok) {
            *error = "bad line in " + path + ": " + line;
            return false;
        }
    }
    return true;
}

} // namespace

class TestGcodeGolden : public QObject
{
    Q_OBJECT

private slots:
    void golden_data();
    void golden();
    void everyCaseHasExpectedOutput();
};

void TestGcodeGolden::golden_data()
{
    QTest::addColumn<QString>("dir");
    const QDir root(kGoldenDir);
    const QStringList cases = root.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
    QVERIFY2(cases.size() >= 20, "the golden cases are missing");
    for (const QString &c : cases)
        QTest::newRow(qPrintable(c)) << root.filePath(c);
}

void TestGcodeGolden::golden()
{
    QFETCH(QString, dir);
    const std::string base = dir.toStdString();
    ParseOptions options;
    options.fileName = "input.nc";
    std::string error;
    QVERIFY2(readOptions(base + "/options.txt", options, &error), error.c_str());

    const std::string text = test::readFile(base + "/input.nc");
    const Program program = parseProgram(text, options);
    const std::string dump = dumpProgram(program);

    // The memory-mapped path must give exactly the same program.
    QCOMPARE(dumpProgram(parseFile(base + "/input.nc", options)), dump);

    const std::string expectedPath = base + "/expected.txt";
    if (qEnvironmentVariableIntValue("HEXAMILL_UPDATE_GOLDEN") == 1) {
        std::ofstream(expectedPath, std::ios::binary) << dump;
        QSKIP("expected.txt rewritten");
    }
    const std::string expected = test::readFile(expectedPath);
    if (dump != expected) {
        // Show the first differing line: far easier to read than two whole dumps.
        std::istringstream a(dump), b(expected);
        std::string la, lb;
        int n = 1;
        while (true) {
            const bool ha = static_cast<bool>(std::getline(a, la));
            const bool hb = static_cast<bool>(std::getline(b, lb));
            if (!ha && !hb)
                break;
            if (!ha || !hb || la != lb) {
                const std::string message = "line " + std::to_string(n)
                                            + "\n  actual:   " + (ha ? la : "<end>")
                                            + "\n  expected: " + (hb ? lb : "<end>");
                QFAIL(message.c_str());
            }
            ++n;
        }
    }
}

void TestGcodeGolden::everyCaseHasExpectedOutput()
{
    const QDir root(kGoldenDir);
    for (const QString &c : root.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QVERIFY2(QFile::exists(root.filePath(c + QStringLiteral("/input.nc"))), qPrintable(c));
        QVERIFY2(QFile::exists(root.filePath(c + QStringLiteral("/expected.txt"))), qPrintable(c));
    }
}

QTEST_GUILESS_MAIN(TestGcodeGolden)
#include "tst_gcode_golden.moc"
