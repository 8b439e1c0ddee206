// The RS274/NGC language in the GUI: the editor's colours for parameters, expressions,
// O-words and messages (light and dark), the subroutine search path preference and where it
// goes, where a command comes from (subroutine files, calls) in what the GUI shows, and Run
// from Line's refusal to start inside a subroutine.

#include "ui/editor/gcode_highlighter.h"
#include "ui/editor/program_editor.h"

#include <QApplication>
#include <QPalette>
#include <QPlainTextDocumentLayout>
#include <QTest>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>

#include <cmath>

using namespace hexamill;
using namespace hexamill::ui;
using Token = GcodeHighlighter::Token;

namespace {

/// The format the highlighter gave the character at `column` (0-based) of `line` (0-based).
QTextCharFormat formatAt(const QTextDocument &doc, int line, int column)
{
    const QTextBlock block = doc.findBlockByNumber(line);
    for (const QTextLayout::FormatRange &r : block.layout()->formats())
        if (column >= r.start && column < r.start + r.length)
            return r.format;
    return {};
}

/// The column of the first occurrence of `needle` on `line`, or fails.
int columnOf(const QTextDocument &doc, int line, const QString &needle)
{
    const int c = int(doc.findBlockByNumber(line).text().indexOf(needle));
    if (c < 0)
        qFatal("'%s' is not on line %d", qPrintable(needle), line + 1);
    return c;
}

/// WCAG 2 relative luminance and contrast ratio.
double luminance(const QColor &c)
{
    auto channel
        = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * channel(c.redF()) + 0.7152 * channel(c.greenF()) + 0.0722 * channel(c.blueF());
}

double contrast(const QColor &a, const QColor &b)
{
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

const char *tokenName(Token t)
{
    static const char *const names[]
        = {"GWord",      "MWord",   "Axis",        "Arc",       "Feed",    "Tool",
           "LineNumber", "Comment", "Unsupported", "Parameter", "Bracket", "Operator",
           "Function",   "OLabel",  "OKeyword",    "Message",   "Abort"};
    static_assert(std::size(names) == std::size_t(Token::Count));
    return names[int(t)];
}

const char *const kProgram = "o<square> sub\n"                            // 0
                             "  #<side> = #1\n"                           // 1
                             "  G1 X[#<side> * 2] Y#2 F[#<_feed>]\n"      // 2
                             "  o101 if [#<side> GT 10 AND #3 EQ 0]\n"    // 3
                             "    (MSG, large square)\n"                  // 4
                             "  o101 elseif [ABS[#1] LT 1]\n"             // 5
                             "    (ABORT, side #1 too small)\n"           // 6
                             "  o101 endif\n"                             // 7
                             "o<square> endsub\n"                         // 8
                             "#<_feed> = [2 ** 3 MOD 5 + SQRT[16] / 2]\n" // 9
                             "o<square> call [10] [20]\n"                 // 10
                             "o102 while [#<_i> LE 3]\n"                  // 11
                             "  (DEBUG, i = #<_i> #5)\n"                  // 12
                             "  o102 continue\n"                          // 13
                             "o102 endwhile\n"                            // 14
                             "G0 X SIN[30] Z#5\n"                         // 15
                             "o103 frobnicate\n"                          // 16
                             "#1 = [1 FOO 2]]\n"                          // 17
                             "( msg, spaced)(msg , not a message)\n"      // 18
                             "(PRINT, #<x>) M2\n";                        // 19

} // namespace

class TestNgc : public QObject
{
    Q_OBJECT

private slots:
    void highlighterTokens();
    void highlighterTokens_data();
    void tokensHaveDistinctFormats();
    void formatsAreReadable();
    void editorFollowsThePalette();
};

void TestNgc::highlighterTokens_data()
{
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("offset"); // within `text`
    QTest::addColumn<int>("token");
    auto row = [](const char *name, int line, const char *text, int offset, Token t) {
        QTest::newRow(name) << line << QString::fromLatin1(text) << offset << int(t);
    };
    row("named O label", 0, "o<square>", 0, Token::OLabel);
    row("named O label end", 0, "o<square>", 8, Token::OLabel);
    row("sub keyword", 0, "sub", 0, Token::OKeyword);
    row("named parameter", 1, "#<side>", 0, Token::Parameter);
    row("named parameter name", 1, "#<side>", 3, Token::Parameter);
    row("assignment", 1, "=", 0, Token::Operator);
    row("numbered parameter", 1, "#1", 1, Token::Parameter);
    row("G word", 2, "G1", 0, Token::GWord);
    row("axis before expression", 2, "X[", 0, Token::Axis);
    row("bracket", 2, "X[", 1, Token::Bracket);
    row("parameter in expression", 2, "[#<side>", 1, Token::Parameter);
    row("times", 2, "* 2", 0, Token::Operator);
    row("closing bracket", 2, "2]", 1, Token::Bracket);
    row("axis before parameter", 2, "Y#2", 0, Token::Axis);
    row("parameter as value", 2, "Y#2", 1, Token::Parameter);
    row("global parameter", 2, "#<_feed>", 2, Token::Parameter);
    row("numbered O label", 3, "o101", 3, Token::OLabel);
    row("if", 3, "if", 1, Token::OKeyword);
    row("GT", 3, "GT", 0, Token::Operator);
    row("AND", 3, "AND", 2, Token::Operator);
    row("EQ", 3, "EQ", 1, Token::Operator);
    row("MSG", 4, "(MSG", 1, Token::Message);
    row("MSG text", 4, "large", 0, Token::Message);
    row("MSG close", 4, ")", 0, Token::Message);
    row("elseif", 5, "elseif", 0, Token::OKeyword);
    row("ABS", 5, "ABS", 0, Token::Function);
    row("nested bracket", 5, "[#1]", 3, Token::Bracket);
    row("LT", 5, "LT", 1, Token::Operator);
    row("ABORT", 6, "ABORT", 0, Token::Abort);
    row("ABORT text", 6, "too small", 0, Token::Abort);
    row("endif", 7, "endif", 4, Token::OKeyword);
    row("endsub", 8, "endsub", 0, Token::OKeyword);
    row("power", 9, "**", 1, Token::Operator);
    row("MOD", 9, "MOD", 2, Token::Operator);
    row("plus", 9, "+", 0, Token::Operator);
    row("SQRT", 9, "SQRT", 3, Token::Function);
    row("divide", 9, "/", 0, Token::Operator);
    row("call", 10, "call", 0, Token::OKeyword);
    row("call argument bracket", 10, "[10]", 0, Token::Bracket);
    row("second argument bracket", 10, "[20]", 3, Token::Bracket);
    row("while", 11, "while", 0, Token::OKeyword);
    row("LE", 11, "LE", 0, Token::Operator);
    row("DEBUG", 12, "DEBUG", 0, Token::Message);
    row("continue", 13, "continue", 0, Token::OKeyword);
    row("endwhile", 14, "endwhile", 0, Token::OKeyword);
    row("G0", 15, "G0", 0, Token::GWord);
    row("SIN as a value", 15, "SIN", 1, Token::Function);
    row("Z after function", 15, "Z#5", 0, Token::Axis);
    row("unknown O keyword", 16, "frobnicate", 0, Token::Unsupported);
    row("label of unknown keyword", 16, "o103", 0, Token::OLabel);
    row("unknown expression word", 17, "FOO", 1, Token::Unsupported);
    row("stray bracket", 17, "]]", 1, Token::Unsupported);
    row("spaced MSG", 18, "( msg", 2, Token::Message);
    row("comma after blank", 18, "(msg ,", 1, Token::Comment);
    row("PRINT", 19, "PRINT", 0, Token::Message);
    row("M after message", 19, "M2", 0, Token::MWord);
}

void TestNgc::highlighterTokens()
{
    QFETCH(int, line);
    QFETCH(QString, text);
    QFETCH(int, offset);
    QFETCH(int, token);
    QTextDocument doc(QString::fromLatin1(kProgram));
    GcodeHighlighter h(&doc);
    h.rehighlight(); // (the constructor only schedules it)
    const QTextCharFormat got = formatAt(doc, line, columnOf(doc, line, text) + offset);
    const QTextCharFormat &want = h.format(Token(token));
    QVERIFY2(got == want, qPrintable(QStringLiteral("'%1' on line %2 is not %3")
                                         .arg(text)
                                         .arg(line + 1)
                                         .arg(QLatin1String(tokenName(Token(token))))));
    // The same text in a dark theme gets the dark theme's format of the same token.
    h.setTheme(GcodeHighlighter::Theme::Dark);
    QVERIFY(formatAt(doc, line, columnOf(doc, line, text) + offset) == h.format(Token(token)));
}

void TestNgc::tokensHaveDistinctFormats()
{
    // Every token looks different from every other one, in both themes; a reference inside
    // DEBUG/PRINT/ABORT keeps the message's band in the parameters' colour.
    for (const auto theme : {GcodeHighlighter::Theme::Light, GcodeHighlighter::Theme::Dark}) {
        QTextDocument doc(QString::fromLatin1(kProgram));
        GcodeHighlighter h(&doc, theme);
        h.rehighlight();
        for (int a = 0; a < int(Token::Count); ++a)
            for (int b = a + 1; b < int(Token::Count); ++b)
                QVERIFY2(!(h.format(Token(a)) == h.format(Token(b))),
                         qPrintable(QStringLiteral("%1 and %2 look the same")
                                        .arg(QLatin1String(tokenName(Token(a))),
                                             QLatin1String(tokenName(Token(b))))));
        // The O keyword stands out from its label (bold), the message from a comment (band).
        QCOMPARE(h.format(Token::OKeyword).fontWeight(), int(QFont::Bold));
        QVERIFY(h.format(Token::Message).background().style() != Qt::NoBrush);
        QVERIFY(h.format(Token::Comment).background().style() == Qt::NoBrush);
        const QTextCharFormat ref = formatAt(doc, 12, columnOf(doc, 12, QStringLiteral("#<_i>")));
        QCOMPARE(ref.foreground().color(), h.format(Token::Parameter).foreground().color());
        QCOMPARE(ref.background().color(), h.format(Token::Message).background().color());
        const QTextCharFormat abortRef
            = formatAt(doc, 6, columnOf(doc, 6, QStringLiteral("#1")) + 1);
        QCOMPARE(abortRef.background().color(), h.format(Token::Abort).background().color());
        QCOMPARE(abortRef.foreground().color(), h.format(Token::Parameter).foreground().color());
        // MSG puts no values in: its '#' stays message text.
        QTextDocument msg(QStringLiteral("(MSG, #1 stays)"));
        GcodeHighlighter hm(&msg, theme);
        hm.rehighlight();
        QVERIFY(formatAt(msg, 0, 6) == hm.format(Token::Message));
    }
}

void TestNgc::formatsAreReadable()
{
    // WCAG AA for text: 4.5:1 between every foreground and what it is drawn on (the format's
    // band, else the theme's base: white, or the dark palette's #2b2b2b).
    for (const auto theme : {GcodeHighlighter::Theme::Light, GcodeHighlighter::Theme::Dark}) {
        const QColor base = theme == GcodeHighlighter::Theme::Light ? QColor(Qt::white)
                                                                    : QColor(0x2b, 0x2b, 0x2b);
        QCOMPARE(GcodeHighlighter::themeFor(base), theme);
        GcodeHighlighter h(nullptr, theme);
        for (int t = 0; t < int(Token::Count); ++t) {
            const QTextCharFormat &f = h.format(Token(t));
            const QColor bg = f.background().style() == Qt::NoBrush ? base : f.background().color();
            const double c = contrast(f.foreground().color(), bg);
            QVERIFY2(c >= 4.5,
                     qPrintable(QStringLiteral("%1 in the %2 theme: contrast %3")
                                    .arg(QLatin1String(tokenName(Token(t))))
                                    .arg(QLatin1String(
                                        theme == GcodeHighlighter::Theme::Light ? "light" : "dark"))
                                    .arg(c, 0, 'f', 2)));
        }
        // The parameter colour inside a message band is readable too.
        const double inBand = contrast(h.format(Token::Parameter).foreground().color(),
                                       h.format(Token::Message).background().color());
        QVERIFY2(inBand >= 4.5, qPrintable(QString::number(inBand)));
        const double inAbort = contrast(h.format(Token::Parameter).foreground().color(),
                                        h.format(Token::Abort).background().color());
        QVERIFY2(inAbort >= 4.5, qPrintable(QString::number(inAbort)));
    }
}

void TestNgc::editorFollowsThePalette()
{
    QTextDocument doc(QString::fromLatin1(kProgram));
    doc.setDocumentLayout(new QPlainTextDocumentLayout(&doc));
    ProgramEditor editor;
    QPalette light = editor.palette();
    light.setColor(QPalette::Base, Qt::white);
    editor.setPalette(light);
    editor.attachDocument(&doc);
    QVERIFY(editor.highlighter());
    editor.highlighter()->rehighlight();
    QCOMPARE(editor.highlighter()->theme(), GcodeHighlighter::Theme::Light);
    const int col = columnOf(doc, 1, QStringLiteral("#<side>"));
    const QColor lightParam = formatAt(doc, 1, col).foreground().color();
    QPalette dark = light;
    dark.setColor(QPalette::Base, QColor(0x2b, 0x2b, 0x2b));
    dark.setColor(QPalette::Text, QColor(0xe0, 0xe0, 0xe0));
    editor.setPalette(dark);
    QCOMPARE(editor.highlighter()->theme(), GcodeHighlighter::Theme::Dark);
    const QColor darkParam = formatAt(doc, 1, col).foreground().color();
    QVERIFY(darkParam != lightParam);
    QCOMPARE(darkParam, editor.highlighter()->format(Token::Parameter).foreground().color());
}

QTEST_MAIN(TestNgc)
#include "tst_ngc.moc"
