// The G-code tokenizer: numbers (exact, LinuxCNC's spacing rules, malformed forms), words and
// their columns, comments and messages, line ends, and every lexical diagnostic.

#include "gcode/diagnostic_sink.h"
#include "gcode/lexer.h"

#include <QTest>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>

using namespace hexamill;
using namespace hexamill::gcode;

Q_DECLARE_METATYPE(hexamill::gcode::NumberStatus)

namespace {

ScannedNumber scan(const std::string &s, bool code = false)
{
    return scanNumber(s.data(), s.data() + s.size(), code);
}

/// All blocks of a text, and the diagnostics.
struct Lexed
{
    std::unique_ptr<std::string> text; // the blocks point into it
    std::vector<Block> blocks;
    std::vector<Diagnostic> diagnostics;
    std::uint32_t lines = 0;
};

Lexed lex(const std::string &text, LexerOptions options = {})
{
    Lexed out;
    out.text = std::make_unique<std::string>(text);
    DiagnosticSink sink(out.diagnostics, "test.nc", 1000);
    Lexer lexer(*out.text, 0, sink, options);
    Block b;
    while (lexer.next(b))
        out.blocks.push_back(b);
    out.lines = lexer.lineCount();
    sink.finish();
    return out;
}

std::string describe(const std::vector<Diagnostic> &diagnostics)
{
    std::string s;
    for (const Diagnostic &d : diagnostics) {
        if (!s.empty())
            s += "; ";
        s += std::string(severityName(d.severity)) + " " + d.code + "@" + std::to_string(d.line)
             + ":" + std::to_string(d.column);
    }
    return s;
}

} // namespace

class TestGcodeLexer : public QObject
{
    Q_OBJECT

private slots:
    void numbers_data();
    void numbers();
    void numbersAreCorrectlyRounded();
    void longNumbersUseTheSlowPath();
    void codeNumbers_data();
    void codeNumbers();
    void utf8();
    void words();
    void columnsCountCharacters();
    void lineEnds_data();
    void lineEnds();
    void commentsAndMessages();
    void blockDeleteAndPercent();
    void diagnostics_data();
    void diagnostics();
    void nulByteReportsOffsetAndKeepsReading();
    void lineTooLongReportedOnce();
    void unknownLettersAreRecorded();
    void languageLinesAreMarked_data();
    void languageLinesAreMarked();
};

void TestGcodeLexer::numbers_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("value");
    QTest::addColumn<NumberStatus>("status");
    QTest::addColumn<int>("length"); // characters that belong to the number

    const auto ok = NumberStatus::Ok;
    QTest::newRow("integer") << "10" << 10.0 << ok << 2;
    QTest::newRow("decimal") << "12.3456" << 12.3456 << ok << 7;
    QTest::newRow("leading dot") << ".5" << 0.5 << ok << 2;
    QTest::newRow("trailing dot") << "5." << 5.0 << ok << 2;
    QTest::newRow("minus leading dot") << "-.5" << -0.5 << ok << 3;
    QTest::newRow("plus") << "+1" << 1.0 << ok << 2;
    QTest::newRow("zero") << "0" << 0.0 << ok << 1;
    QTest::newRow("minus zero") << "-0.000" << -0.0 << ok << 6;
    QTest::newRow("leading zeros") << "007.250" << 7.25 << ok << 7;
    QTest::newRow("stops at letter") << "10Y5" << 10.0 << ok << 2;
    QTest::newRow("blanks inside") << "1 0" << 10.0 << ok << 3;
    QTest::newRow("blanks after sign") << "- 2 . 5" << -2.5 << ok << 7;
    QTest::newRow("blank then letter") << "10 Y" << 10.0 << ok << 2;
    QTest::newRow("tab inside") << "1\t5" << 15.0 << ok << 3;
    QTest::newRow("0.1") << "0.1" << 0.1 << ok << 3;
    QTest::newRow("22 fraction digits") << "0.0000000000000000000001" << 1e-22 << ok << 24;
    QTest::newRow("exponent") << "1.5e-3" << 0.0 << NumberStatus::Exponent << 6;
    QTest::newRow("exponent upper") << "2E5" << 0.0 << NumberStatus::Exponent << 3;
    QTest::newRow("exponent 400") << "1e400" << 0.0 << NumberStatus::Exponent << 5;
    QTest::newRow("decimal comma") << "0,8128" << 0.0 << NumberStatus::DecimalComma << 6;
    QTest::newRow("two points") << "1.2.3" << 0.0 << NumberStatus::TwoPoints << 5;
    QTest::newRow("point alone") << "." << 0.0 << NumberStatus::Missing << 1;
    QTest::newRow("sign alone") << "-" << 0.0 << NumberStatus::Missing << 1;
    QTest::newRow("nothing") << "" << 0.0 << NumberStatus::Missing << 0;
    QTest::newRow("letter") << "Y1" << 0.0 << NumberStatus::Missing << 0;
    QTest::newRow("40 digits") << QString(40, QLatin1Char('7')) << 0.0
                               << NumberStatus::TooManyDigits << 40;
    QTest::newRow("comma then space") << "5, 6" << 5.0 << ok << 1;
}

void TestGcodeLexer::numbers()
{
    QFETCH(QString, text);
    QFETCH(double, value);
    QFETCH(NumberStatus, status);
    QFETCH(int, length);
    const std::string s = text.toStdString();
    const ScannedNumber n = scan(s);
    QCOMPARE(n.status, status);
    QCOMPARE(static_cast<int>(n.end - s.data()), length);
    if (status == NumberStatus::Ok) {
        QCOMPARE(n.value, value);
        QCOMPARE(std::signbit(n.value), std::signbit(value));
    }
}

void TestGcodeLexer::numbersAreCorrectlyRounded()
{
    // Random decimals of 1-17 significant digits with the point anywhere: the fast path must
    // give the correctly rounded double, bit for bit the same as strtod.
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<int> digitCount(1, 17), digit(0, 9), coin(0, 3);
    for (int i = 0; i < 200000; ++i) {
        const int n = digitCount(rng);
        std::string s;
        if (coin(rng) == 0)
            s += '-';
        const int point = std::uniform_int_distribution<int>(0, n)(rng);
        for (int k = 0; k < n; ++k) {
            if (k == point)
                s += '.';
            s += static_cast<char>('0' + digit(rng));
        }
        const ScannedNumber got = scan(s);
        QVERIFY2(got.status == NumberStatus::Ok, s.c_str());
        const double expected = std::strtod(s.c_str(), nullptr);
        if (std::memcmp(&got.value, &expected, sizeof(double)) != 0
            && !(got.value == 0 && expected == 0))
            QFAIL(("not correctly rounded: " + s).c_str());
    }
}

void TestGcodeLexer::longNumbersUseTheSlowPath()
{
    // Beyond 2^53 or 22 fraction digits the fast path cannot be exact: from_chars decides.
    for (const char *s : {"9007199254740993", "123456789012345678901", "0.12345678901234567890123",
                          "3.14159265358979323846264", "98765432109876543210.5"}) {
        const ScannedNumber n = scan(s);
        QVERIFY2(n.status == NumberStatus::Ok, s);
        QCOMPARE(n.value, std::strtod(s, nullptr));
    }
    // Spaced and long: the general reader handles both at once.
    const ScannedNumber n = scan("9007199254 740993");
    QCOMPARE(n.value, 9007199254740993.0);
}

void TestGcodeLexer::codeNumbers_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("tenths");
    QTest::newRow("G1") << "1" << 10;
    QTest::newRow("G01") << "01" << 10;
    QTest::newRow("G0") << "0" << 0;
    QTest::newRow("G59.1") << "59.1" << 591;
    QTest::newRow("G92.10") << "92.10" << 921;
    QTest::newRow("G1.0") << "1.0000000" << 10;
    QTest::newRow("G1.25") << "1.25" << -1;
    QTest::newRow("G-1") << "-1" << -1;
    QTest::newRow("G99999") << "99999" << -1;
    QTest::newRow("M66E0") << "66E0" << 660; // the E is the next word, as in LinuxCNC
}

void TestGcodeLexer::codeNumbers()
{
    QFETCH(QString, text);
    QFETCH(int, tenths);
    QCOMPARE(codeTenths(scan(text.toStdString(), true)), tenths);
}

void TestGcodeLexer::utf8()
{
    const auto len = [](const char *s) { return utf8SequenceLength(s, s + std::strlen(s)); };
    QCOMPARE(len("a"), 1);
    QCOMPARE(len("\xc3\xa9"), 2);         // é
    QCOMPARE(len("\xe2\x82\xac"), 3);     // €
    QCOMPARE(len("\xf0\x9f\x98\x80"), 4); // emoji
    QCOMPARE(len("\xe9"), 0);             // Latin-1 é
    QCOMPARE(len("\xc0\xaf"), 0);         // overlong
    QCOMPARE(len("\xed\xa0\x80"), 0);     // surrogate
    QCOMPARE(len("\xe2\x82"), 0);         // truncated
    QCOMPARE(len("\xf4\x90\x80\x80"), 0); // beyond U+10FFFF
}

void TestGcodeLexer::words()
{
    const Lexed l = lex("G1X10Y-2.5\ng 1 x 1 0 f100\nN20 G90 G01 Z.5 M3 S12000\n");
    QVERIFY(l.diagnostics.empty());
    QCOMPARE(l.blocks.size(), std::size_t(3));
    const Block &a = l.blocks[0];
    QCOMPARE(int(a.gCount), 1);
    QCOMPARE(int(a.g[0]), 10);
    QVERIFY(a.has('X') && a.has('Y') && !a.has('Z'));
    QCOMPARE(a.get('X'), 10.0);
    QCOMPARE(a.get('Y'), -2.5);
    QCOMPARE(a.columnOf('X'), 3u);
    QCOMPARE(a.columnOf('Y'), 6u);
    const Block &b = l.blocks[1];
    QCOMPARE(int(b.g[0]), 10);
    QCOMPARE(b.get('X'), 10.0);
    QCOMPARE(b.get('F'), 100.0);
    QCOMPARE(b.columnOf('X'), 5u);
    const Block &c = l.blocks[2];
    QCOMPARE(int(c.gCount), 2);
    QCOMPARE(int(c.g[0]), 900);
    QCOMPARE(int(c.g[1]), 10);
    QCOMPARE(int(c.mCount), 1);
    QCOMPARE(int(c.m[0]), 30);
    QCOMPARE(c.get('N'), 20.0);
    QCOMPARE(c.get('Z'), 0.5);
    QCOMPARE(c.get('S'), 12000.0);
    QCOMPARE(c.column(c.gOffset[1]), 9u);
}

void TestGcodeLexer::columnsCountCharacters()
{
    // A UTF-8 comment before a word: columns count characters, not bytes.
    const Lexed l = lex("(\xc3\xa9t\xc3\xa9 \xe2\x82\xac) X1 X2\n");
    QCOMPARE(l.diagnostics.size(), std::size_t(1));
    QCOMPARE(l.diagnostics[0].code, std::string(code::kRepeatedWord));
    QCOMPARE(l.diagnostics[0].column, 12u);
    QCOMPARE(l.blocks[0].columnOf('X'), 9u);
}

void TestGcodeLexer::lineEnds_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("lines");
    QTest::newRow("LF") << QByteArray("X1\nX2\nX3\n") << 3;
    QTest::newRow("CRLF") << QByteArray("X1\r\nX2\r\nX3\r\n") << 3;
    QTest::newRow("CR only") << QByteArray("X1\rX2\rX3\r") << 3;
    QTest::newRow("mixed") << QByteArray("X1\r\nX2\rX3\n") << 3;
    QTest::newRow("no final newline") << QByteArray("X1\nX2\nX3") << 3;
    QTest::newRow("blank lines") << QByteArray("X1\n\n\r\n\rX2\nX3\n") << 6;
}

void TestGcodeLexer::lineEnds()
{
    QFETCH(QByteArray, text);
    QFETCH(int, lines);
    const Lexed l = lex(text.toStdString());
    QVERIFY(l.diagnostics.empty());
    QCOMPARE(int(l.lines), lines);
    std::vector<double> xs;
    for (const Block &b : l.blocks)
        if (b.has('X'))
            xs.push_back(b.get('X'));
    QCOMPARE(xs, (std::vector<double>{1, 2, 3}));
    QCOMPARE(l.blocks.back().line, std::uint32_t(lines));
}

void TestGcodeLexer::commentsAndMessages()
{
    const Lexed l = lex("G1 (move) X1 ; the rest ( is a comment\n"
                        "(MSG, Load tool 1 )\n"
                        "(  msg,second) (MSG,third)\n"
                        "(message, not a MSG)\n"
                        + ("(" + std::string(300, 'c') + ") X5\n"));
    QVERIFY2(l.diagnostics.empty(), describe(l.diagnostics).c_str());
    QCOMPARE(l.blocks[0].get('X'), 1.0);
    QCOMPARE(int(l.blocks[1].messageCount), 1);
    QCOMPARE(l.blocks[1].messages[0].view(), std::string_view("Load tool 1"));
    QCOMPARE(l.blocks[1].messages[0].offset, 0u);
    QCOMPARE(int(l.blocks[2].messageCount), 2);
    QCOMPARE(l.blocks[2].messages[0].view(), std::string_view("second"));
    QCOMPARE(l.blocks[2].messages[1].view(), std::string_view("third"));
    QCOMPARE(int(l.blocks[3].messageCount), 0);
    QVERIFY(l.blocks[3].content);
    QCOMPARE(l.blocks[4].get('X'), 5.0); // a 300-character comment is fine
}

void TestGcodeLexer::blockDeleteAndPercent()
{
    const std::string text = "%\n/G1 X1\n  /G1 X2\nG1 X3 / Y2\n";
    const Lexed on = lex(text);
    QCOMPARE(on.blocks[0].kind, Block::Kind::Percent);
    QCOMPARE(on.blocks[1].kind, Block::Kind::Deleted);
    QCOMPARE(on.blocks[2].kind, Block::Kind::Deleted);
    QCOMPARE(on.blocks[3].kind, Block::Kind::Normal);
    // A '/' inside a line is not block delete.
    QCOMPARE(QString::fromStdString(describe(on.diagnostics)),
             QStringLiteral("error gcode.unknown-word@4:7"));

    LexerOptions off;
    off.blockDelete = false;
    const Lexed l = lex(text, off);
    QCOMPARE(l.blocks[1].kind, Block::Kind::Normal);
    QCOMPARE(l.blocks[1].get('X'), 1.0);
    QCOMPARE(l.blocks[2].get('X'), 2.0);
}

void TestGcodeLexer::diagnostics_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("expected"); // "severity code@line:col; ..."

    QTest::newRow("letter without number")
        << QByteArray("G1 X Y F100\n") << "error gcode.bad-number@1:4; error gcode.bad-number@1:6";
    QTest::newRow("exponent") << QByteArray("G1 X1.5e-3\n") << "error gcode.bad-number@1:4";
    QTest::newRow("exponent is not X1.5 E-3")
        << QByteArray("G1 X1.5e-3 Y1\n") << "error gcode.bad-number@1:4";
    QTest::newRow("decimal comma") << QByteArray("G1 Z0,8128\n") << "error gcode.bad-number@1:4";
    QTest::newRow("two points") << QByteArray("\nG1 X1.2.3 Y2\n") << "error gcode.bad-number@2:4";
    QTest::newRow("point alone") << QByteArray("G1 X.\n") << "error gcode.bad-number@1:4";
    QTest::newRow("number without letter") << QByteArray("25 G1\n") << "error gcode.bad-number@1:1";
    // LinuxCNC removes blanks before it reads numbers: "X1 25" is X125, not an error.
    QTest::newRow("blanks inside a number") << QByteArray("G1 X1 25\n") << "";
    QTest::newRow("40 digits") << QByteArray("G1 X" + QByteArray(40, '1') + "\n")
                               << "error gcode.number-range@1:4";
    QTest::newRow("repeated word")
        << QByteArray("G1 X1 Y2 X3\n") << "error gcode.repeated-word@1:10";
    QTest::newRow("unknown character")
        << QByteArray("G1 X1 * Y2\n") << "error gcode.unknown-word@1:7";
    QTest::newRow("dollar") << QByteArray("G1 X1 $\n") << "error gcode.unknown-word@1:7";
    QTest::newRow("non-ASCII letter")
        << QByteArray("G1 X1 \xc3\xa9\n") << "error gcode.unknown-word@1:7";
    QTest::newRow("unmatched paren") << QByteArray("G1 X1 )\n") << "error gcode.unknown-word@1:7";
    QTest::newRow("unknown G") << QByteArray("G1.25 X1\n") << "error gcode.unknown-code@1:1";
    QTest::newRow("negative M") << QByteArray("M-3\n") << "warning gcode.ignored@1:1";
    QTest::newRow("unclosed comment")
        << QByteArray("G1 X1\nG1 (no end\nG1 X2\n") << "error gcode.unclosed-comment@2:4";
    QTest::newRow("nested comment")
        << QByteArray("(outer (inner) text)\n") << "error gcode.nested-comment@1:8";
    QTest::newRow("control character") << QByteArray("G1 X1\x07 Y2\n") << "error gcode.binary@1:6";
    QTest::newRow("NUL in comment") << QByteArray("(abc\0def)\n", 10) << "error gcode.binary@1:5";
    QTest::newRow("Latin-1 in comment (warning)")
        << QByteArray("(caf\xe9) G1 X1\n") << "warning gcode.encoding@1:5";
    QTest::newRow("Latin-1 outside comments")
        << QByteArray("G1 X1 \xe9\n") << "error gcode.encoding@1:7";
    QTest::newRow("U axis") << QByteArray("G1 U5\n") << "error gcode.unsupported@1:4";
    // Polar coordinates are read by the language path: the lexer hands the line over.
    QTest::newRow("polar") << QByteArray("G1 @1.5 ^60\n") << "";
    QTest::newRow("clean") << QByteArray("G1 X1 (ok) ; fine\n") << "";
}

void TestGcodeLexer::diagnostics()
{
    QFETCH(QByteArray, text);
    QFETCH(QString, expected);
    const Lexed l = lex(text.toStdString());
    QCOMPARE(QString::fromStdString(describe(l.diagnostics)), expected);
    for (const Diagnostic &d : l.diagnostics) {
        QVERIFY(d.line >= 1 && d.column >= 1);
        QVERIFY(!d.message.empty());
        QCOMPARE(d.file, std::string("test.nc"));
    }
}

void TestGcodeLexer::nulByteReportsOffsetAndKeepsReading()
{
    const std::string text("G1 X1\nG1 X2\0 Y3\nG1 X4\n", 22);
    const Lexed l = lex(text);
    QCOMPARE(l.diagnostics.size(), std::size_t(1));
    const Diagnostic &d = l.diagnostics[0];
    QCOMPARE(d.code, std::string(code::kBinary));
    QCOMPARE(d.line, 2u);
    QCOMPARE(d.column, 6u);
    QVERIFY2(d.message.find("byte offset 11") != std::string::npos, d.message.c_str());
    QVERIFY(d.message.find("NUL") != std::string::npos);
    // The line is reported and skipped, not cut at the NUL; the next line is read normally.
    QCOMPARE(l.blocks.size(), std::size_t(3));
    QVERIFY(l.blocks[1].error);
    QVERIFY(!l.blocks[1].has('Y'));
    QCOMPARE(l.blocks[2].get('X'), 4.0);
    QCOMPARE(l.blocks[2].line, 3u);
}

void TestGcodeLexer::lineTooLongReportedOnce()
{
    std::string text = "G1 X1\n";
    for (int i = 0; i < 100 * 1024 / 8; ++i)
        text += "G1 X1.5 "; // 100 KB, many (repeated) words: still one diagnostic
    text += "\nG1 X2\n";
    LexerOptions options;
    options.maxLineLength = 4096;
    const Lexed l = lex(text, options);
    QCOMPARE(QString::fromStdString(describe(l.diagnostics)),
             QStringLiteral("error gcode.line-too-long@2:4097"));
    QVERIFY(l.diagnostics[0].message.find("102400") != std::string::npos);
    QVERIFY(l.blocks[1].error);
    QCOMPARE(l.blocks[1].words, 0u);
    QCOMPARE(l.blocks[2].get('X'), 2.0);

    // A 100 KB comment is fine with a higher limit.
    options.maxLineLength = 200000;
    const Lexed big = lex("(" + std::string(100 * 1024, 'x') + ") G1 X3\n", options);
    QVERIFY(big.diagnostics.empty());
    QCOMPARE(big.blocks[0].get('X'), 3.0);
}

void TestGcodeLexer::unknownLettersAreRecorded()
{
    const Lexed l = lex("G1 X- Y1.5 Z2 F.\n");
    const Block &b = l.blocks[0];
    QVERIFY(b.error);
    QCOMPARE(b.unknown, Block::bit('X') | Block::bit('F'));
    QVERIFY(b.has('Z'));
}

void TestGcodeLexer::languageLinesAreMarked_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<bool>("language");
    QTest::newRow("O-word") << QByteArray("o100 sub\n") << true;
    QTest::newRow("named O-word") << QByteArray("O<probe> call [1]\n") << true;
    QTest::newRow("parameter assignment") << QByteArray("#1 = 5\n") << true;
    QTest::newRow("parameter value") << QByteArray("G1 X#1 Y#2\n") << true;
    QTest::newRow("negated parameter") << QByteArray("G1 X-#1\n") << true;
    QTest::newRow("negated with blank") << QByteArray("G1 X - [1]\n") << true;
    QTest::newRow("expression value") << QByteArray("G1 X[1+2]\n") << true;
    QTest::newRow("function value") << QByteArray("G1 X sin[30]\n") << true;
    QTest::newRow("debug comment") << QByteArray("(debug, #1)\n") << true;
    QTest::newRow("print comment") << QByteArray("(PRINT,x)\n") << true;
    QTest::newRow("abort comment") << QByteArray("(abort, stop)\n") << true;
    QTest::newRow("message comment") << QByteArray("(MSG, hello)\n") << false;
    QTest::newRow("plain") << QByteArray("G1 X-1.5 Y+2\n") << false;
    QTest::newRow("comment with hash") << QByteArray("G1 X1 (#1 [2])\n") << false;
}

void TestGcodeLexer::languageLinesAreMarked()
{
    QFETCH(QByteArray, text);
    QFETCH(bool, language);
    const Lexed l = lex(text.toStdString());
    QCOMPARE(l.blocks.size(), 1u);
    QCOMPARE(l.blocks[0].language, language);
    // The lexer never reports the language as an error: the language path reads it.
    QCOMPARE(QString::fromStdString(describe(l.diagnostics)), QString());
}

QTEST_GUILESS_MAIN(TestGcodeLexer)
#include "tst_gcode_lexer.moc"
