// Hostile input: every file in tests/data/bad/ (G-code, and machine files in machines/) comes
// with a sidecar `<name>.expect` that lists the diagnostics it must give, one per line:
//
//     error gcode.bad-number 3:5 "text the message contains"
//     warning gcode.after-end 7:1
//     error machine.field file "base.radiusMm: expected a number"
//
// (`file`: a file-level diagnostic, line 0; `valid`: a program that must be accepted, with
// the listed warnings if any). Each listed diagnostic must appear at that
// line:column; any other error fails the test, and so does any other warning unless the
// sidecar says `allow-warnings`. A G-code file goes through parse + validate on the default
// machine (`tool N LENGTH` adds a tool table entry, `max-blocks N` lowers the runaway limit); a
// machine file through the loader
// (`loads`: it must load, with the listed warnings). `cli`: the file also goes through the real
// binary (`hexamill validate`, text and --json; `hexamill ik --machine` for machine files).
// Huge inputs (a 100 MB line, ten million lines) are generated at run time in a temporary
// folder; their peak memory growth is checked (not under sanitizers, whose shadow memory
// makes RSS meaningless).

#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/machine_check.h"
#include "hexamill/validate/validator.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

using namespace hexamill;

namespace {

const QString kBadDir = QStringLiteral(HEXAMILL_TEST_DATA_DIR "/bad");

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

struct Expected
{
    Severity severity = Severity::Error;
    std::string code;
    std::uint32_t line = 0, column = 0;
    std::string text; ///< a part of the message
};

struct Sidecar
{
    std::vector<Expected> diagnostics;
    bool allowWarnings = false;
    bool cli = false;
    bool loads = false;
    bool valid = false;
    gcode::ToolTable tools;
    std::uint64_t maxBlocks = 0; ///< the runaway limit, when the test lowers it

    bool expectsErrors() const
    {
        for (const Expected &e : diagnostics)
            if (e.severity == Severity::Error)
                return true;
        return false;
    }
};

std::string describe(const Diagnostic &d)
{
    return formatDiagnostic(d);
}

/// Reads a sidecar; false (and `error`) when a line cannot be read.
bool readSidecar(const std::string &path, Sidecar &out, std::string &error)
{
    std::ifstream file(path);
    if (!file) {
        error = "missing sidecar " + path;
        return false;
    }
    std::string line;
    int number = 0;
    while (std::getline(file, line)) {
        ++number;
        const auto bad = [&](const std::string &why) {
            error = path + ":" + std::to_string(number) + ": " + why + ": " + line;
            return false;
        };
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream in(line);
        std::string word;
        in >> word;
        if (word == "allow-warnings") {
            out.allowWarnings = true;
        } else if (word == "cli") {
            out.cli = true;
        } else if (word == "loads") {
            out.loads = true;
        } else if (word == "valid") {
            out.valid = true;
        } else if (word == "max-blocks") {
            if (!(in >> out.maxBlocks) || out.maxBlocks == 0)
                return bad("expected: max-blocks N");
        } else if (word == "tool") {
            int tool = 0;
            double length = 0.0;
            if (!(in >> tool >> length))
                return bad("expected: tool N LENGTH");
            out.tools[tool].lengthMm = length;
        } else if (word == "error" || word == "warning" || word == "note") {
            Expected e;
            e.severity = word == "error"     ? Severity::Error
                         : word == "warning" ? Severity::Warning
                                             : Severity::Note;
            std::string where;
            if (!(in >> e.code >> where))
                return bad("expected: SEVERITY CODE LINE:COLUMN|file [\"TEXT\"]");
            if (where != "file") {
                unsigned l = 0, c = 0;
                char colon = 0;
                std::istringstream at(where);
                if (!(at >> l >> colon >> c) || colon != ':' || l == 0 || c == 0)
                    return bad("bad LINE:COLUMN");
                e.line = l;
                e.column = c;
            }
            std::string rest;
            std::getline(in, rest);
            const auto open = rest.find('"');
            if (open != std::string::npos) {
                const auto close = rest.rfind('"');
                if (close == open)
                    return bad("unterminated text");
                e.text = rest.substr(open + 1, close - open - 1);
            } else if (rest.find_first_not_of(" \t") != std::string::npos) {
                return bad("text must be quoted");
            }
            out.diagnostics.push_back(std::move(e));
        } else {
            return bad("unknown directive");
        }
    }
    // Every file states what it must give: diagnostics, or that it is accepted as it is.
    if (out.diagnostics.empty() && !out.valid && !out.loads) {
        error = path + ": no expectation (list the diagnostics, or say `valid` / `loads`)";
        return false;
    }
    if ((out.valid || out.loads) && out.expectsErrors()) {
        error = path + ": `valid` / `loads` with expected errors";
        return false;
    }
    return true;
}

/// Compares diagnostics with a sidecar; an empty string when they agree.
std::string compare(const std::vector<Diagnostic> &actual, const Sidecar &sidecar)
{
    std::vector<bool> used(actual.size(), false);
    std::string problems;
    for (const Expected &e : sidecar.diagnostics) {
        bool found = false;
        for (std::size_t i = 0; i < actual.size() && !found; ++i) {
            const Diagnostic &d = actual[i];
            if (!used[i] && d.severity == e.severity && d.code == e.code && d.line == e.line
                && (e.line == 0 || d.column == e.column)
                && d.message.find(e.text) != std::string::npos) {
                used[i] = true;
                found = true;
            }
        }
        if (!found)
            problems += "\n  missing: " + std::string(severityName(e.severity)) + " " + e.code + " "
                        + std::to_string(e.line) + ":" + std::to_string(e.column) + " \"" + e.text
                        + "\"";
    }
    for (std::size_t i = 0; i < actual.size(); ++i) {
        const Diagnostic &d = actual[i];
        if (used[i] || d.severity == Severity::Note)
            continue;
        if (d.severity == Severity::Warning && sidecar.allowWarnings)
            continue;
        problems += "\n  unexpected: " + describe(d);
    }
    if (!problems.empty()) {
        problems += "\n  (all diagnostics:";
        for (const Diagnostic &d : actual)
            problems += "\n    " + describe(d);
        problems += ")";
    }
    return problems;
}

/// A message is shown to the operator and written into JSON: valid UTF-8, no control bytes.
bool printable(const std::string &s)
{
    return printableText(s) == s;
}

QStringList filesIn(const QString &dir, const QString &pattern)
{
    return QDir(dir).entryList({pattern}, QDir::Files, QDir::Name);
}

struct ProcessResult
{
    int exitCode = -1;
    QByteArray out, err;
};

ProcessResult runBinary(const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(HEXAMILL_BINARY), args);
    ProcessResult r;
    if (!p.waitForFinished(120000))
        return r;
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// Peak resident memory [kB] since the last reset, and the current one.
struct Memory
{
    long peakKb = -1, currentKb = -1;
};

Memory memoryNow()
{
    Memory m;
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        std::istringstream in(line);
        std::string key;
        long value = 0;
        if (!(in >> key >> value))
            continue; // "Name: tst_hostile" and the like
        if (key == "VmHWM:")
            m.peakKb = value;
        else if (key == "VmRSS:")
            m.currentKb = value;
    }
    return m;
}

/// Resets the peak to the current resident size (Linux: clear_refs "5"). False if it cannot.
bool resetPeakMemory()
{
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.flush();
    return static_cast<bool>(clear);
}

validate::Report validateText(const gcode::Program &program)
{
    validate::ValidateOptions vo;
    vo.threads = 2;
    return validate::validateProgram(std::make_shared<gcode::Program>(program), defaultMachine(),
                                     vo)
        .report;
}

} // namespace

class TestHostile : public QObject
{
    Q_OBJECT

private slots:
    void enoughFiles();
    void programs_data();
    void programs();
    void machines_data();
    void machines();
    void cli_data();
    void cli();
    void hundredMegabyteLine();
    void tenMillionLines();
    void manyErrors();
};

void TestHostile::enoughFiles()
{
    const QStringList programs = filesIn(kBadDir, QStringLiteral("*.nc"));
    const QStringList machines
        = filesIn(kBadDir + QStringLiteral("/machines"), QStringLiteral("*.json"));
    QVERIFY2(programs.size() + machines.size() >= 60, "tests/data/bad is missing files");
    QVERIFY(machines.size() >= 6);
    // Every file has its sidecar (a file added without one fails here, and in programs() or
    // machines()) and every sidecar its file.
    for (const QString &f : programs)
        QVERIFY2(
            QFile::exists(kBadDir + QLatin1Char('/') + f.chopped(3) + QStringLiteral(".expect")),
            qPrintable(QStringLiteral("no sidecar .expect for ") + f));
    for (const QString &f : machines)
        QVERIFY2(QFile::exists(kBadDir + QStringLiteral("/machines/") + f.chopped(5)
                               + QStringLiteral(".expect")),
                 qPrintable(QStringLiteral("no sidecar .expect for machines/") + f));
    // Nothing else lives there: a file of another kind would be tested by nobody.
    for (const QString &dir : {kBadDir, kBadDir + QStringLiteral("/machines")})
        for (const QString &f : QDir(dir).entryList(QDir::Files, QDir::Name))
            QVERIFY2(f.endsWith(QStringLiteral(".nc")) || f.endsWith(QStringLiteral(".json"))
                         || f.endsWith(QStringLiteral(".expect")),
                     qPrintable(QStringLiteral("unexpected file ") + dir + QLatin1Char('/') + f));
    for (const QString &dir : {kBadDir, kBadDir + QStringLiteral("/machines")}) {
        for (const QString &sidecar : filesIn(dir, QStringLiteral("*.expect"))) {
            const QString base = sidecar.chopped(7);
            QVERIFY2(QFile::exists(dir + QLatin1Char('/') + base + QStringLiteral(".nc"))
                         || QFile::exists(dir + QLatin1Char('/') + base + QStringLiteral(".json")),
                     qPrintable(sidecar));
        }
    }
}

void TestHostile::programs_data()
{
    QTest::addColumn<QString>("name");
    for (const QString &f : filesIn(kBadDir, QStringLiteral("*.nc")))
        QTest::newRow(qPrintable(f)) << f.chopped(3);
}

void TestHostile::programs()
{
    QFETCH(QString, name);
    const std::string base = (kBadDir + QLatin1Char('/') + name).toStdString();
    Sidecar sidecar;
    std::string error;
    QVERIFY2(readSidecar(base + ".expect", sidecar, error), error.c_str());

    gcode::ParseOptions po = validate::parseOptionsFor(defaultMachine());
    po.fileName = name.toStdString() + ".nc";
    po.tools = sidecar.tools;
    if (sidecar.maxBlocks)
        po.maxBlocks = sidecar.maxBlocks;
    const gcode::Program program = gcode::parseFile(base + ".nc", po);
    const validate::Report report = validateText(program);

    const std::string problems = compare(report.diagnostics, sidecar);
    QVERIFY2(problems.empty(), problems.c_str());
    QCOMPARE(report.valid(), !sidecar.expectsErrors());
    for (const Diagnostic &d : report.diagnostics)
        QVERIFY2(printable(d.message), describe(d).c_str());
    if (report.planned) {
        const validate::Summary &s = report.summary;
        QVERIFY(std::isfinite(s.cycleTimeS) && s.cycleTimeS >= 0.0);
        QVERIFY(std::isfinite(s.pathLengthMm) && s.pathLengthMm >= 0.0);
        QVERIFY(s.envelopeMin.allFinite() && s.envelopeMax.allFinite());
    }
    // The same text given in memory (not mapped) gives the same diagnostics.
    std::ifstream in(base + ".nc", std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const gcode::Program again = gcode::parseProgram(text.str(), po);
    QCOMPARE(again.diagnostics.size(), program.diagnostics.size());
    for (std::size_t i = 0; i < again.diagnostics.size(); ++i)
        QCOMPARE(describe(again.diagnostics[i]), describe(program.diagnostics[i]));
    QCOMPARE(again.commands.size(), program.commands.size());
}

void TestHostile::machines_data()
{
    QTest::addColumn<QString>("name");
    for (const QString &f :
         filesIn(kBadDir + QStringLiteral("/machines"), QStringLiteral("*.json")))
        QTest::newRow(qPrintable(f)) << f.chopped(5);
}

void TestHostile::machines()
{
    QFETCH(QString, name);
    const std::string base = (kBadDir + QStringLiteral("/machines/") + name).toStdString();
    Sidecar sidecar;
    std::string error;
    QVERIFY2(readSidecar(base + ".expect", sidecar, error), error.c_str());
    const MachineLoadResult result = loadMachineFile(base + ".json");
    const std::string problems = compare(result.diagnostics, sidecar);
    QVERIFY2(problems.empty(), problems.c_str());
    QCOMPARE(result.ok(), sidecar.loads);
    QCOMPARE(result.ok(), !sidecar.expectsErrors());
    for (const Diagnostic &d : result.diagnostics)
        QVERIFY2(printable(d.message), describe(d).c_str());
}

void TestHostile::cli_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<bool>("machine");
    int count = 0;
    for (const QString &f : filesIn(kBadDir, QStringLiteral("*.nc"))) {
        Sidecar s;
        std::string error;
        const QString path = kBadDir + QLatin1Char('/') + f;
        if (readSidecar(path.chopped(3).toStdString() + ".expect", s, error) && s.cli) {
            QTest::newRow(qPrintable(f)) << path << false;
            ++count;
        }
    }
    const QString machineDir = kBadDir + QStringLiteral("/machines/");
    for (const QString &f : filesIn(machineDir, QStringLiteral("*.json"))) {
        Sidecar s;
        std::string error;
        if (readSidecar((machineDir + f).chopped(5).toStdString() + ".expect", s, error) && s.cli) {
            QTest::newRow(qPrintable(f)) << machineDir + f << true;
            ++count;
        }
    }
    QVERIFY2(count >= 5, "too few files are checked through the command line");
}

void TestHostile::cli()
{
    QFETCH(QString, path);
    QFETCH(bool, machine);
    Sidecar sidecar;
    std::string error;
    const QString base = path.left(path.lastIndexOf(QLatin1Char('.')));
    QVERIFY2(readSidecar(base.toStdString() + ".expect", sidecar, error), error.c_str());
    const bool invalid = sidecar.expectsErrors();

    if (machine) {
        const ProcessResult r
            = runBinary({QStringLiteral("ik"), QStringLiteral("0"), QStringLiteral("0"),
                         QStringLiteral("500"), QStringLiteral("0"), QStringLiteral("0"),
                         QStringLiteral("0"), QStringLiteral("--machine"), path});
        QCOMPARE(r.exitCode, invalid ? 2 : 0);
        for (const Expected &e : sidecar.diagnostics) {
            if (e.severity != Severity::Error)
                continue;
            const QByteArray where = e.line ? QByteArray(":") + QByteArray::number(e.line) + ':'
                                                  + QByteArray::number(e.column) + ": error: "
                                            : QByteArray(": error: ");
            QVERIFY2(r.err.contains(where + QByteArray::fromStdString(e.code)), r.err.constData());
        }
        return;
    }

    // Text output: one line per diagnostic, file:line:col: severity: code: message.
    const ProcessResult text = runBinary({QStringLiteral("validate"), path});
    QCOMPARE(text.exitCode, invalid ? 1 : 0);
    for (const Expected &e : sidecar.diagnostics) {
        QByteArray prefix = path.toUtf8();
        if (e.line)
            prefix += ':' + QByteArray::number(e.line) + ':' + QByteArray::number(e.column);
        prefix += ": " + QByteArray(severityName(e.severity).data()) + ": "
                  + QByteArray::fromStdString(e.code) + ": ";
        QVERIFY2(text.out.contains(prefix), (prefix + "\n" + text.out).constData());
    }
    // JSON: parses, agrees on validity, lists every expected diagnostic.
    const ProcessResult json
        = runBinary({QStringLiteral("validate"), path, QStringLiteral("--json")});
    QCOMPARE(json.exitCode, invalid ? 1 : 0);
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json.out, &parseError);
    QVERIFY2(parseError.error == QJsonParseError::NoError, json.out.constData());
    QCOMPARE(doc.object().value(QStringLiteral("valid")).toBool(), !invalid);
    const QJsonArray diagnostics = doc.object().value(QStringLiteral("diagnostics")).toArray();
    for (const Expected &e : sidecar.diagnostics) {
        bool found = false;
        for (const QJsonValue &v : diagnostics) {
            const QJsonObject d = v.toObject();
            found
                = found
                  || (d.value(QStringLiteral("code")).toString().toStdString() == e.code
                      && d.value(QStringLiteral("line")).toInt() == int(e.line)
                      && (e.line == 0 || d.value(QStringLiteral("column")).toInt() == int(e.column))
                      && d.value(QStringLiteral("message"))
                             .toString()
                             .contains(QString::fromStdString(e.text)));
        }
        QVERIFY2(found,
                 (QByteArray::fromStdString(e.code) + " missing in\n" + json.out).constData());
    }
}

void TestHostile::hundredMegabyteLine()
{
    // One 100 MB line (a comment that never ends within the line limit), then two real lines.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("long-line.nc")).toStdString();
    constexpr std::size_t kSize = 100u << 20;
    {
        std::ofstream f(path, std::ios::binary);
        f << "G0 X0 Y0 Z450 (";
        const std::string chunk(1u << 20, 'a');
        for (std::size_t written = 0; written < kSize; written += chunk.size())
            f << chunk;
        f << ")\nG0 X1 Y2 Z450\nM2\n";
        QVERIFY(f.good());
    }
    const bool measured = !kSanitized && resetPeakMemory();
    const Memory before = memoryNow();
    QVERIFY(!measured || (before.peakKb > 0 && before.currentKb > 0));
    gcode::ParseOptions po = validate::parseOptionsFor(defaultMachine());
    po.fileName = "long-line.nc";
    const gcode::Program program = gcode::parseFile(path, po);
    const validate::Report report = validateText(program);
    const Memory after = memoryNow();

    QCOMPARE(program.lineCount, 3u);
    QCOMPARE(program.diagnostics.size(), std::size_t(1));
    const Diagnostic &d = program.diagnostics.front();
    QCOMPARE(d.code, std::string("gcode.line-too-long"));
    QCOMPARE(d.line, 1u);
    QCOMPARE(d.column, std::uint32_t(po.maxLineLength + 1));
    // The line after it is read as its own line: one move, then the end.
    QCOMPARE(program.commands.size(), std::size_t(2));
    QCOMPARE(program.commands[0].line, 2u);
    QCOMPARE(program.commands[0].end[1], 2.0);
    QCOMPARE(program.commands[1].line, 3u);
    QVERIFY(!report.valid());
    if (measured) {
        // The mapped file counts as resident while it is read; nothing else may grow with it.
        const long growthKb = after.peakKb - before.currentKb;
        qInfo("peak memory growth %ld kB for a %zu kB file", growthKb, kSize >> 10);
        QVERIFY2(growthKb < long(kSize >> 10) + 64 * 1024, "memory grows with the line length");
    }
}

void TestHostile::tenMillionLines()
{
    // 10^7 tiny lines that do nothing (blank, comment, modal code; LF and CRLF), then a move.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath(QStringLiteral("tiny-lines.nc")).toStdString();
    constexpr std::uint32_t kLines = 10'000'000;
    std::size_t bytes = 0;
    {
        const char *const kinds[] = {"\n", "G90\n", "(c)\n", ";x\r\n", "N1\n", "G17\r\n", " \n"};
        std::string chunk;
        std::ofstream f(path, std::ios::binary);
        for (std::uint32_t i = 0; i < kLines; ++i) {
            chunk += kinds[i % 7];
            if (chunk.size() > (1u << 20)) {
                f << chunk;
                bytes += chunk.size();
                chunk.clear();
            }
        }
        chunk += "G0 X3 Y4 Z450\nM2\n";
        bytes += chunk.size();
        f << chunk;
        QVERIFY(f.good());
    }
    const bool measured = !kSanitized && resetPeakMemory();
    const Memory before = memoryNow();
    QVERIFY(!measured || (before.peakKb > 0 && before.currentKb > 0));
    gcode::ParseOptions po = validate::parseOptionsFor(defaultMachine());
    po.fileName = "tiny-lines.nc";
    const gcode::Program program = gcode::parseFile(path, po);
    const validate::Report report = validateText(program);
    const Memory after = memoryNow();

    QVERIFY2(program.diagnostics.empty(),
             program.diagnostics.empty() ? "" : describe(program.diagnostics.front()).c_str());
    QCOMPARE(program.lineCount, kLines + 2);
    QCOMPARE(program.commands.size(), std::size_t(2));
    QCOMPARE(program.commands[0].line, kLines + 1);
    QCOMPARE(program.commands[0].end[0], 3.0);
    QCOMPARE(program.commands[1].line, kLines + 2);
    QVERIFY(program.commands.capacity() < 4096); // the line-count reserve was given back
    QVERIFY(report.valid());
    if (measured) {
        const long growthKb = after.peakKb - before.currentKb;
        qInfo("peak memory growth %ld kB for a %zu kB file of %u lines", growthKb, bytes >> 10,
              kLines);
        QVERIFY2(growthKb < long(bytes >> 10) + 64 * 1024, "memory grows with the line count");
    }
}

void TestHostile::manyErrors()
{
    // 200000 erroneous lines: the diagnostics are capped, the count says how many were dropped,
    // and the program stays invalid.
    std::string text;
    for (int i = 0; i < 200000; ++i)
        text += "X1\n";
    gcode::ParseOptions po = validate::parseOptionsFor(defaultMachine());
    const gcode::Program program = gcode::parseProgram(text, po);
    QCOMPARE(program.diagnostics.size(), po.maxDiagnostics + 1);
    const Diagnostic &last = program.diagnostics.back();
    QCOMPARE(last.code, std::string("gcode.too-many-diagnostics"));
    QCOMPARE(last.severity, Severity::Error);
    QVERIFY(last.message.find("190000 more") != std::string::npos);
    QVERIFY(program.hasErrors());
    const validate::Report report = validateText(program);
    QVERIFY(!report.valid());
    QVERIFY(report.diagnostics.size() < 1000); // listing is capped per code as well
}

QTEST_GUILESS_MAIN(TestHostile)
#include "tst_hostile.moc"
