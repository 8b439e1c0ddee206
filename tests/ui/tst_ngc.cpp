// The RS274/NGC language in the GUI: the editor's colours for parameters, expressions,
// O-words and messages (light and dark), the subroutine search path preference and where it
// goes, where a command comes from (subroutine files, calls) in what the GUI shows, and Run
// from Line's refusal to start inside a subroutine.

#include "hexamill/gcode/parser.h"
#include "hexamill/gcode/tool_table.h"
#include "hexamill/validate/placement.h"
#include "hexamill/validate/validator.h"
#include "ui/analysis.h"
#include "ui/diagnostics/diagnostics_model.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/gcode_highlighter.h"
#include "ui/editor/program_editor.h"
#include "ui/editor/source_viewer.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/placement_controller.h"
#include "ui/program_document.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/run_from_line_controller.h"
#include "ui/settings/preferences_dialog.h"
#include "ui/settings/tool_table.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QListWidget>
#include <QPalette>
#include <QPlainTextDocumentLayout>
#include <QPushButton>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextLayout>
#include <QTimer>

#include <cmath>
#include <set>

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

/// Answers every prompt at once and records it: questions get Yes, the unsaved-changes
/// warning gets `choice`, number prompts `number`; file dialogs are cancelled.
class FakePrompter final : public Prompter
{
public:
    struct Prompt
    {
        QString kind, title, text;
    };
    QMessageBox::StandardButton choice = QMessageBox::Discard;
    std::optional<int> number;
    QList<Prompt> prompts;

    /// The prompts with this title so far.
    QList<Prompt> titled(const QString &title) const
    {
        QList<Prompt> out;
        for (const Prompt &p : prompts)
            if (p.title == title)
                out << p;
        return out;
    }

    QMessageBox::StandardButton question(QWidget *, const QString &title, const QString &text,
                                         QMessageBox::StandardButtons,
                                         QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("question"), title, text});
        return QMessageBox::Yes;
    }
    QMessageBox::StandardButton warning(QWidget *, const QString &title, const QString &text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("warning"), title, text});
        return buttons.testFlag(choice) ? choice : QMessageBox::Ok;
    }
    void information(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("information"), title, text});
    }
    void alarm(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("alarm"), title, text});
    }
    void about(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("about"), title, text});
    }
    QString openFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    QString saveFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    std::optional<int> integer(QWidget *, const QString &title, const QString &label, int, int,
                               int) override
    {
        prompts.append({QStringLiteral("integer"), title, label});
        return number;
    }
};

/// A main window whose prompts `fake` answers (owned by the window).
struct TestWindow
{
    FakePrompter *fake = new FakePrompter;
    MainWindow *window = new MainWindow(nullptr, std::unique_ptr<Prompter>(fake));

    // Homed (at home already: at once): programs are refused on a machine not homed.
    TestWindow() { window->manual()->homeAll(); }
    ~TestWindow() { delete window; }
    TestWindow(const TestWindow &) = delete;
    TestWindow &operator=(const TestWindow &) = delete;
};

bool waitForAnalysis(MainWindow &w, int ms = 60000)
{
    QSignalSpy spy(&w, &MainWindow::analysisShown);
    if (!w.analysis()->running() && w.analysisResult())
        return true;
    return spy.wait(ms) || spy.count() > 0;
}

QAction *action(MainWindow &w, const QString &text)
{
    for (QAction *a : w.findChildren<QAction *>())
        if (a->text() == text)
            return a;
    return nullptr;
}

void writeFile(const QString &path, const QByteArray &text)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
        qFatal("cannot write %s", qPrintable(path));
}

void setSubroutineFolders(const QStringList &folders)
{
    QSettings().setValue(QStringLiteral("gcode/subroutinePath"), folders);
}

/// A square on the machine, its two sides drawn by a subroutine file (side.ngc).
const char *const kSquareMain = "(square, its sides from a subroutine file)\n" // 1
                                "G21 G90 G17 G94\n"                            // 2
                                "G0 X0 Y0 Z300\n"                              // 3
                                "F1200\n"                                      // 4
                                "o<side> call [60] [0]\n"                      // 5
                                "o<side> call [60] [90]\n"                     // 6
                                "G0 X0 Y0 Z400\n"                              // 7
                                "M30\n";                                       // 8
const char *const kSide = "o<side> sub\n"                                      // 1
                          "  G1 X[#1 * COS[#2]] Y[#1 * SIN[#2]]\n"             // 2
                          "  G1 X0 Y0\n"                                       // 3
                          "o<side> endsub\n";                                  // 4

} // namespace

class TestNgc : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void highlighterTokens();
    void highlighterTokens_data();
    void tokensHaveDistinctFormats();
    void formatsAreReadable();
    void editorFollowsThePalette();
    void numberedSubroutinesAndUpperCase();
    void preferencesKeepSubroutineFolders();
    void subroutinePathReachesEveryParse();
    void executingLineOfSubroutineFiles();
    void diagnosticsOfSubroutineFiles();
    void runFromLineRefusesLoopsAndSubroutines();
    void toolTableImportExport();
};

void TestNgc::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_ngc"));
    setSubroutineFolders({});
}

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

void TestNgc::numberedSubroutinesAndUpperCase()
{
    // Numbered subroutines, predefined parameters, upper-case O, and every message kind.
    QTextDocument doc(QStringLiteral("o100 sub\n"                       // 0
                                     "  #<_x> = [#5420 MOD 2]\n"        // 1
                                     "O100 ENDSUB\n"                    // 2
                                     "O<G20sub> CALL [#<_x>]\n"         // 3
                                     "(print, x=#<_x>)\n"               // 4
                                     "(ABORT,stop #1)\n"                // 5
                                     "G1 X[FUP[#<_x>] XOR 1] F100\n")); // 6
    for (const auto theme : {GcodeHighlighter::Theme::Light, GcodeHighlighter::Theme::Dark}) {
        GcodeHighlighter h(&doc, theme);
        h.rehighlight();
        const auto is = [&](int line, const char *text, int offset, Token t) {
            const QTextCharFormat got
                = formatAt(doc, line, columnOf(doc, line, QLatin1String(text)) + offset);
            if (!(got == h.format(t)))
                qWarning("'%s' on line %d is not %s", text, line + 1, tokenName(t));
            return got == h.format(t);
        };
        QVERIFY(is(0, "o100", 0, Token::OLabel));
        QVERIFY(is(0, "sub", 0, Token::OKeyword));
        QVERIFY(is(1, "#<_x>", 3, Token::Parameter));
        QVERIFY(is(1, "#5420", 4, Token::Parameter));
        QVERIFY(is(1, "MOD", 0, Token::Operator));
        QVERIFY(is(2, "O100", 0, Token::OLabel));
        QVERIFY(is(2, "ENDSUB", 0, Token::OKeyword));
        QVERIFY(is(3, "O<G20sub>", 5, Token::OLabel));
        QVERIFY(is(3, "CALL", 0, Token::OKeyword));
        QVERIFY(is(3, "[#<_x>]", 2, Token::Parameter));
        QVERIFY(is(4, "print", 0, Token::Message));
        // PRINT substitutes: a reference, in the parameters' colour on the message's band.
        const QTextCharFormat ref = formatAt(doc, 4, columnOf(doc, 4, QStringLiteral("#<_x>")) + 1);
        QCOMPARE(ref.foreground().color(), h.format(Token::Parameter).foreground().color());
        QCOMPARE(ref.background().color(), h.format(Token::Message).background().color());
        QVERIFY(is(5, "ABORT", 0, Token::Abort));
        QVERIFY(is(6, "FUP", 0, Token::Function));
        QVERIFY(is(6, "XOR", 0, Token::Operator));
        QVERIFY(is(6, "F100", 0, Token::Feed));
    }
}

void TestNgc::preferencesKeepSubroutineFolders()
{
    setSubroutineFolders({});
    QTemporaryDir a, b;
    {
        PreferencesDialog d;
        QVERIFY(d.listedSubroutineFolders().isEmpty());
        QVERIFY(d.addSubroutineFolder(a.path()));
        QVERIFY(d.addSubroutineFolder(b.path() + QStringLiteral("/")));
        QVERIFY(!d.addSubroutineFolder(a.path()));  // listed already
        QVERIFY(!d.addSubroutineFolder(QString())); // nothing
        QVERIFY(d.addSubroutineFolder(QStringLiteral("/no/such/folder")));
        QCOMPARE(d.listedSubroutineFolders(),
                 QStringList({a.path(), b.path(), QStringLiteral("/no/such/folder")}));
        // A missing folder is kept (a network drive may be away) but marked.
        QVERIFY(!d.subroutineList()->item(2)->icon().isNull());
        QVERIFY(d.subroutineList()->item(0)->icon().isNull());
        // Remove takes the selected folder out.
        QPushButton *remove = nullptr;
        for (QPushButton *button : d.findChildren<QPushButton *>())
            if (button->text() == QStringLiteral("Remove"))
                remove = button;
        QVERIFY(remove);
        QVERIFY(!remove->isEnabled());
        d.subroutineList()->setCurrentRow(0);
        QVERIFY(remove->isEnabled());
        remove->click();
        QCOMPARE(d.listedSubroutineFolders(),
                 QStringList({b.path(), QStringLiteral("/no/such/folder")}));
        // Nothing is stored before OK.
        QVERIFY(PreferencesDialog::subroutineFolders().isEmpty());
        d.accept();
    }
    QCOMPARE(PreferencesDialog::subroutineFolders(),
             QStringList({b.path(), QStringLiteral("/no/such/folder")}));
    const std::vector<std::string> path = PreferencesDialog::subroutinePath();
    QCOMPARE(path.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(path[0]), QDir::toNativeSeparators(b.path()));
    // A new dialog shows what is stored; Cancel keeps it.
    {
        PreferencesDialog d;
        QCOMPARE(d.listedSubroutineFolders(), PreferencesDialog::subroutineFolders());
        d.addSubroutineFolder(a.path());
        d.reject();
    }
    QCOMPARE(PreferencesDialog::subroutineFolders().size(), 2);
    setSubroutineFolders({});
}

void TestNgc::subroutinePathReachesEveryParse()
{
    QTemporaryDir programs, subs;
    const QString mainPath = programs.filePath(QStringLiteral("square.ngc"));
    writeFile(mainPath, kSquareMain);
    writeFile(subs.filePath(QStringLiteral("side.ngc")), kSide);
    setSubroutineFolders({});
    const auto cleanup = qScopeGuard([] { setSubroutineFolders({}); });

    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    QVERIFY(w.openFile(mainPath));
    QVERIFY(waitForAnalysis(w));
    // side.ngc is in no folder searched: the call is an error at its line.
    QVERIFY(!w.analysisResult()->report.valid());
    const Diagnostic *missing = nullptr;
    for (const Diagnostic &d : w.analysisResult()->report.diagnostics)
        if (d.severity == Severity::Error && !missing)
            missing = &d;
    QVERIFY(missing);
    QCOMPARE(missing->line, std::uint32_t(5));
    QVERIFY2(missing->message.find("side") != std::string::npos, missing->message.c_str());

    // The folder added in Preferences: the open program is validated again, and is valid.
    QAction *prefs = action(w, QStringLiteral("&Preferences…"));
    QVERIFY(prefs);
    bool added = false;
    std::function<void()> fill;
    fill = [&] {
        auto *d = qobject_cast<PreferencesDialog *>(QApplication::activeModalWidget());
        if (!d) {
            QTimer::singleShot(20, fill);
            return;
        }
        added = d->addSubroutineFolder(subs.path());
        d->accept();
    };
    QTimer::singleShot(0, fill);
    QSignalSpy shown(&w, &MainWindow::analysisShown);
    prefs->trigger();
    QVERIFY(added);
    QTRY_VERIFY_WITH_TIMEOUT(shown.count() > 0, 60000);
    const std::shared_ptr<const AnalysisResult> result = w.analysisResult();
    const validate::Report &r = result->report;
    QVERIFY2(r.valid(), r.diagnostics.empty() ? "" : r.diagnostics.front().message.c_str());
    QCOMPARE(r.program->files.size(), std::size_t(2));
    QCOMPARE(QString::fromStdString(r.program->files[1]),
             QDir(subs.path()).filePath(QStringLiteral("side.ngc")));
    QTRY_VERIFY(w.programReady());

    // An edit (unsaved: the text is parsed, not the file) finds it too.
    QTextCursor c(w.document()->textDocument());
    c.movePosition(QTextCursor::End);
    c.insertText(QStringLiteral("(edited)\n"));
    QVERIFY(w.document()->isModified());
    QSignalSpy again(&w, &MainWindow::analysisShown);
    QVERIFY(again.wait(60000));
    QVERIFY(w.analysisResult()->report.valid());

    // Placement parses like the analysis: with the program's file and the folders it finds
    // side.ngc; without them the parse fails and no placement is found.
    const auto always = [](double) { return true; };
    ProgramSource source;
    source.fileName = mainPath.toStdString();
    source.subroutinePath = PreferencesDialog::subroutinePath();
    const auto placed
        = PlacementController::run(w.document()->utf8(), w.machine(), {}, always, source);
    QVERIFY2(placed->found, placed->obstacle.c_str());
    const auto blind = PlacementController::run(w.document()->utf8(), w.machine(), {}, always);
    QVERIFY(!blind->found);
    QVERIFY2(blind->obstacle.find("the program has errors") != std::string::npos,
             blind->obstacle.c_str());
    QVERIFY2(blind->obstacle.find(":5:") != std::string::npos, blind->obstacle.c_str());
    // Run from Line resumes the program parsed with the folders (the call on line 6).
    const auto resumed
        = RunFromLineController::run(*r.program, 6, w.machine(), [](double) { return true; });
    QVERIFY2(resumed->runnable(), resumed->error.c_str());
    w.document()->textDocument()->setModified(false);
}

void TestNgc::executingLineOfSubroutineFiles()
{
    // The executing line of a command from a subroutine file is its call's line in the
    // program; a subroutine of the program's own file keeps its own line.
    const std::string dir = HEXAMILL_TEST_DATA_DIR "/ngc/";
    gcode::ParseOptions po;
    po.fileName = dir + "file_sub.ngc";
    po.subroutinePath = {dir + "sub"};
    const gcode::Program p = gcode::parseFile(po.fileName, po);
    QVERIFY(!p.hasErrors());
    QVERIFY(p.files.size() >= 2);
    std::set<std::uint32_t> callLines;
    for (std::size_t i = 0; i < p.commands.size(); ++i) {
        const gcode::SourceRun run = p.runOf(i);
        const MainWindow::ExecutingLocation at
            = MainWindow::executingLocation(p, std::uint32_t(i), p.commands[i].line);
        if (run.file == 0) {
            QCOMPARE(at.line, p.commands[i].line);
            QVERIFY(at.file.isEmpty());
        } else {
            QCOMPARE(at.line, run.callLine);
            QCOMPARE(at.fileLine, p.commands[i].line);
            QCOMPARE(at.file, QString::fromStdString(p.files[run.file]));
            callLines.insert(at.line);
        }
    }
    // o<FS_Rect> call on line 7, o<fs_grid> on 9, o<fs_spiral> on 11.
    QCOMPARE(callLines, std::set<std::uint32_t>({7, 9, 11}));
    // A subroutine defined in the program itself: its body's lines.
    gcode::ParseOptions own;
    own.fileName = "own.ngc";
    const gcode::Program q
        = gcode::parseProgram("o<s> sub\nG1 X1 F100\no<s> endsub\no<s> call\nM2\n", own);
    QVERIFY(!q.hasErrors());
    QCOMPARE(MainWindow::executingLocation(q, 0, q.commands[0].line).line, std::uint32_t(2));

    // In the window, during a run: the editor's executing line is a call line while the
    // commands of side.ngc run, and the status bar names side.ngc and its line.
    QTemporaryDir programs, subs;
    const QString mainPath = programs.filePath(QStringLiteral("square.ngc"));
    writeFile(mainPath, kSquareMain);
    writeFile(subs.filePath(QStringLiteral("side.ngc")), kSide);
    setSubroutineFolders({subs.path()});
    const auto cleanup = qScopeGuard([] { setSubroutineFolders({}); });
    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    QVERIFY(w.openFile(mainPath));
    QVERIFY(waitForAnalysis(w));
    QVERIFY(w.analysisResult()->report.valid());
    QTRY_VERIFY(w.programReady());
    // side.ngc on show in the viewer: it marks its own line while it runs.
    QVERIFY(w.showSourceLine(QDir(subs.path()).filePath(QStringLiteral("side.ngc")), 1));
    int inSide = 0, wrong = 0;
    connect(w.simulation(), &SimulationController::samplesReady, this, [&] {
        const int line = w.editor()->executingLine();
        const int inViewer = w.sourceViewer()->editor()->executingLine();
        if (w.lineLabelText().contains(QStringLiteral("side.ngc:"))) {
            ++inSide;
            if (line != 5 && line != 6)
                ++wrong;
            if (inViewer != 2 && inViewer != 3)
                ++wrong;
            // The read-out too: the call's line, then the file's.
            if (!w.dro()->lineText().startsWith(QString::number(line)
                                                + QStringLiteral(" (side.ngc:")))
                ++wrong;
        } else if (line == 2 || inViewer != 0) {
            ++wrong; // side.ngc's line 2 shown as the program's, or side.ngc marked
        }
    });
    w.runControls()->setSpeed(2.0); // (slow enough to see several batches)
    w.runControls()->cycleStart()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.simulation()->status().state == control::MachineState::Finished,
                             120000);
    QVERIFY(inSide > 0);
    QCOMPARE(wrong, 0);
    // Reset: a new run, no line on show in the read-out.
    QSignalSpy reset(w.simulation(), &SimulationController::runReset);
    w.simulation()->reset();
    QVERIFY(reset.wait(10000));
    QCOMPARE(w.dro()->lineText(), QStringLiteral("–"));
    QCOMPARE(w.editor()->executingLine(), 0);
    QCOMPARE(w.sourceViewer()->editor()->executingLine(), 0);
}

void TestNgc::diagnosticsOfSubroutineFiles()
{
    // An error inside a subroutine file: listed with that file and its line; double-click
    // shows the file read-only at the line; the program's unsaved edits stay.
    QTemporaryDir programs, subs;
    const QString mainFile = programs.filePath(QStringLiteral("main.ngc"));
    writeFile(mainFile, "G21 G90 G17 G94\nG0 X0 Y0 Z300\nF600\no<deep> call\nM30\n");
    // (The sub's line 3 goes 300 mm down: beyond the stroke.)
    const QString subPath = QDir(subs.path()).filePath(QStringLiteral("deep.ngc"));
    writeFile(subPath, "o<deep> sub\n  G1 X10\n  G1 Z0\no<deep> endsub\n");
    setSubroutineFolders({subs.path()});
    const auto cleanup = qScopeGuard([] { setSubroutineFolders({}); });

    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    QVERIFY(w.openFile(mainFile));
    QVERIFY(waitForAnalysis(w));
    const std::shared_ptr<const AnalysisResult> result = w.analysisResult();
    const validate::Report &r = result->report;
    QVERIFY(!r.valid());
    int inSub = 0;
    for (const Diagnostic &d : r.diagnostics)
        if (d.severity == Severity::Error) {
            QCOMPARE(QString::fromStdString(d.file), subPath);
            QCOMPARE(d.line, std::uint32_t(3));
            ++inSub;
        }
    QVERIFY(inSub > 0);
    // Not underlined in the program's editor (its line 3 is another line).
    for (const Diagnostic &d : MainWindow::ownDiagnostics(r))
        QVERIFY(d.severity != Severity::Error);
    QVERIFY(w.notReadyReason().contains(QStringLiteral("deep.ngc:3")));

    // The table names the file and its line.
    DiagnosticsPanel *panel = w.diagnosticsPanel();
    QModelIndex row;
    for (int i = 0; i < panel->filter()->rowCount(); ++i) {
        const QModelIndex index = panel->filter()->index(i, DiagnosticsModel::LineColumn);
        if (!index.data(DiagnosticsModel::FileRole).toString().isEmpty())
            row = index;
    }
    QVERIFY(row.isValid());
    QCOMPARE(row.data().toString(), QStringLiteral("deep.ngc:3"));
    QCOMPARE(row.data(DiagnosticsModel::FileRole).toString(), subPath);
    QVERIFY(row.data(Qt::ToolTipRole).toString().contains(QDir::toNativeSeparators(subPath)));

    // Unsaved edits of the program, then a double-click on the subroutine's error.
    QTextCursor c(w.document()->textDocument());
    c.movePosition(QTextCursor::End);
    c.insertText(QStringLiteral("(my edit)\n"));
    QVERIFY(w.document()->isModified());
    QSignalSpy ownLine(panel, &DiagnosticsPanel::lineActivated);
    emit panel->view()->doubleClicked(row);
    QCOMPARE(ownLine.count(), 0); // not a line of the program
    SourceViewer *viewer = w.sourceViewer();
    QVERIFY(viewer);
    QVERIFY(viewer->isVisible());
    QCOMPARE(viewer->filePath(), subPath);
    QVERIFY(viewer->editor()->isReadOnly());
    QCOMPARE(viewer->editor()->currentLine(), 3);
    QVERIFY(viewer->windowTitle().contains(QStringLiteral("deep.ngc")));
    QVERIFY(viewer->editor()->toPlainText().contains(QStringLiteral("G1 Z0")));
    QCOMPARE(w.document()->filePath(), mainFile);
    QVERIFY(w.document()->isModified());
    // "Open in the editor": the unsaved-changes question comes first; Cancel keeps all.
    tw.fake->choice = QMessageBox::Cancel;
    QPushButton *open = nullptr;
    for (QPushButton *b : viewer->findChildren<QPushButton *>())
        if (b->text() == QStringLiteral("Open in the editor"))
            open = b;
    QVERIFY(open);
    open->click();
    QCOMPARE(tw.fake->titled(QStringLiteral("Unsaved changes")).size(), 1);
    QCOMPARE(w.document()->filePath(), mainFile);
    QVERIFY(w.document()->textDocument()->toPlainText().contains(QStringLiteral("(my edit)")));
    QVERIFY(viewer->isVisible());
    // A file that cannot be read: the operator is told which file and line.
    QVERIFY(!w.showSourceLine(QStringLiteral("/no/such/dir/gone.ngc"), 4));
    const auto shown = tw.fake->titled(QStringLiteral("Subroutine file"));
    QCOMPARE(shown.size(), 1);
    QVERIFY(shown.front().text.contains(QStringLiteral("gone.ngc:4")));
    w.document()->textDocument()->setModified(false);
}

void TestNgc::runFromLineRefusesLoopsAndSubroutines()
{
    QTemporaryDir programs;
    const QString path = programs.filePath(QStringLiteral("loop.ngc"));
    writeFile(path, "G21 G90 G17 G94\n"      // 1
                    "G0 X0 Y0 Z300\n"        // 2
                    "F1200\n"                // 3
                    "#1 = 0\n"               // 4
                    "o100 while [#1 LT 3]\n" // 5
                    "  G1 X[#1 * 20] Y10\n"  // 6
                    "  #1 = [#1 + 1]\n"      // 7
                    "o100 endwhile\n"        // 8
                    "G0 X0 Y0 Z400\n"        // 9
                    "M30\n");                // 10
    TestWindow tw;
    MainWindow &w = *tw.window;
    w.show();
    QVERIFY(w.openFile(path));
    QVERIFY(waitForAnalysis(w));
    QVERIFY(w.analysisResult()->report.valid());
    QTRY_VERIFY(w.programReady());
    QAction *fromLine = action(w, QStringLiteral("Run from &Line…"));
    QVERIFY(fromLine);
    tw.fake->number = 6;
    fromLine->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(tw.fake->prompts.back().kind == QStringLiteral("warning"), 30000);
    const QString text = tw.fake->prompts.back().text;
    QCOMPARE(tw.fake->prompts.back().title, QStringLiteral("Run from line"));
    QVERIFY2(text.contains(QStringLiteral("Starting at line 6 is not possible")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("inside the loop o100 (lines 5-8)")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("start at line 5 instead")), qPrintable(text));
    QCOMPARE(w.simulation()->status().state, control::MachineState::Idle);
    // On the loop's own line it runs.
    w.runControls()->setSpeed(0.0);
    tw.fake->number = 5;
    const int prompts = int(tw.fake->prompts.size());
    fromLine->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w.simulation()->status().state == control::MachineState::Finished,
                             120000);
    QCOMPARE(int(tw.fake->prompts.size()), prompts + 1); // the line prompt only
}

void TestNgc::toolTableImportExport()
{
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("good.tbl"));
    writeFile(good, "T1 P1 Z12.5 D6 ;6 mm end mill\n"
                    "t2 p2 d10 z30.25\n");
    ToolTableDialog d({{7, {1.0, 2.0, "old"}}});
    QCOMPARE(d.tools().size(), std::size_t(1));
    QString problems;
    QVERIFY(d.importTbl(good, &problems));
    QVERIFY2(problems.isEmpty(), qPrintable(problems));
    gcode::ToolTable tools = d.tools();
    QCOMPARE(tools.size(), std::size_t(2)); // replaced, not merged
    QCOMPARE(tools.at(1).lengthMm, 12.5);
    QCOMPARE(tools.at(1).diameterMm, 6.0);
    QCOMPARE(tools.at(1).description, std::string("6 mm end mill"));
    QCOMPARE(tools.at(2).lengthMm, 30.25);

    // Errors: nothing changes, every error with its file and line.
    const QString bad = dir.filePath(QStringLiteral("bad.tbl"));
    writeFile(bad, "T3 P3 Z1\nT3 P4 Z2\nT4 P5 Zx\n");
    QVERIFY(!d.importTbl(bad, &problems));
    QVERIFY2(problems.contains(QDir::toNativeSeparators(bad) + QStringLiteral(":2:")),
             qPrintable(problems));
    QVERIFY2(problems.contains(QDir::toNativeSeparators(bad) + QStringLiteral(":3:")),
             qPrintable(problems));
    QCOMPARE(d.tools().size(), std::size_t(2));
    QCOMPARE(d.tools().at(1).lengthMm, 12.5);
    // Warnings only: imported, the warnings told.
    const QString warned = dir.filePath(QStringLiteral("warned.tbl"));
    writeFile(warned, "T5 P5 Z3 X1\n");
    QVERIFY(d.importTbl(warned, &problems));
    QVERIFY2(problems.contains(QDir::toNativeSeparators(warned) + QStringLiteral(":1:")),
             qPrintable(problems));
    QCOMPARE(d.tools().size(), std::size_t(1));
    // A file that cannot be read.
    QVERIFY(!d.importTbl(dir.filePath(QStringLiteral("none.tbl")), &problems));
    QVERIFY(problems.contains(QStringLiteral("none.tbl")));
    QCOMPARE(d.tools().size(), std::size_t(1));

    // Export, and LinuxCNC's reader gives the same table back.
    QVERIFY(d.importTbl(good, &problems));
    const QString out = dir.filePath(QStringLiteral("out.tbl"));
    QString error;
    QVERIFY(d.exportTbl(out, &error));
    const gcode::ToolTableFile back = gcode::readToolTable(out.toStdString());
    QVERIFY(!back.hasErrors());
    QCOMPARE(back.tools.size(), std::size_t(2));
    QCOMPARE(back.tools.at(1).lengthMm, 12.5);
    QCOMPARE(back.tools.at(1).description, std::string("6 mm end mill"));
    QCOMPARE(back.tools.at(2).diameterMm, 10.0);
    QVERIFY(!d.exportTbl(dir.filePath(QStringLiteral("no/such/dir/out.tbl")), &error));
    QVERIFY(error.contains(QStringLiteral("out.tbl")));
    // A row that OK would refuse is not exported either.
    auto *table = d.findChild<QTableWidget *>();
    QVERIFY(table);
    table->item(0, 1)->setText(QStringLiteral("long"));
    const QString refused = dir.filePath(QStringLiteral("refused.tbl"));
    QVERIFY(!d.exportTbl(refused, &error));
    QVERIFY2(error.contains(QStringLiteral("Row 1")), qPrintable(error));
    QVERIFY(!QFile::exists(refused));
}

QTEST_MAIN(TestNgc)
#include "tst_ngc.moc"
