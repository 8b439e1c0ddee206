// "A newcomer is helped" (issue 16, item 9), offscreen: the empty window lists the examples
// and the recent files and opens one on a click; Help shows the user guide from docs/, the
// shortcuts of the window's own actions and the codes of the interpreter's table; the Open
// dialog starts in the last program's folder, else in the examples.

#include "gcode/code_table.h"
#include "session_prompter.h"
#include "ui/help/help_dialog.h"
#include "ui/help/welcome_page.h"
#include "ui/main_window.h"
#include "ui/program_document.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>

#include <memory>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

struct Window
{
    test::SessionPrompter *fake = new test::SessionPrompter;
    std::unique_ptr<MainWindow> window{new MainWindow(nullptr, std::unique_ptr<Prompter>(fake))};
};

QAction *actionWithText(MainWindow &w, const QString &text)
{
    for (QAction *a : w.findChildren<QAction *>())
        if (a->text() == text)
            return a;
    return nullptr;
}

QPushButton *welcomeButton(MainWindow &w, const QString &kind, const QString &path)
{
    for (QPushButton *b : w.welcomePage()->findChildren<QPushButton *>())
        if (b->property("kind").toString() == kind
            && QFileInfo(b->property("path").toString()) == QFileInfo(path))
            return b;
    return nullptr;
}

const QString kExamples = QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples");

} // namespace

class TestHelp : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init() { QSettings().clear(); }
    void emptyWindowOpensAnExample();
    void emptyWindowListsRecentFiles();
    void typingShowsTheEditor();
    void openDialogStartsInTheLastFolder();
    void guideIsTheDocsFile();
    void shortcutsComeFromTheActions();
    void codesComeFromTheTable();
    void screenshots();
};

void TestHelp::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_help"));
}

void TestHelp::emptyWindowOpensAnExample()
{
    Window tw;
    MainWindow &w = *tw.window;
    w.show();
    auto *stack = qobject_cast<QStackedWidget *>(w.welcomePage()->parentWidget());
    QVERIFY(stack);
    QCOMPARE(stack->currentWidget(), w.welcomePage());
    QCOMPARE(QDir(WelcomePage::examplesDirectory()), QDir(kExamples));
    const QString example = kExamples + QStringLiteral("/arcs-helix.nc");
    QPushButton *b = welcomeButton(w, QStringLiteral("example"), example);
    QVERIFY(b);
    QCOMPARE(b->text(), QStringLiteral("arcs-helix.nc"));
    // Every example is offered.
    QCOMPARE(w.welcomePage()->findChildren<QPushButton *>().size(),
             2 + QDir(kExamples).entryList({QStringLiteral("*.nc")}).size());
    QTest::mouseClick(b, Qt::LeftButton);
    QCOMPARE(QFileInfo(w.document()->filePath()), QFileInfo(example));
    QVERIFY(!w.document()->isModified());
    QVERIFY(stack->currentWidget() != w.welcomePage());
}

void TestHelp::emptyWindowListsRecentFiles()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("mine.ngc"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("G0 X1\nM2\n");
    f.close();
    QSettings().setValue(QStringLiteral("files/recent"),
                         QStringList{path, dir.filePath(QStringLiteral("gone.nc"))});
    Window tw;
    MainWindow &w = *tw.window;
    w.show();
    QPushButton *b = welcomeButton(w, QStringLiteral("recent"), path);
    QVERIFY(b);
    // A recent file that no longer exists is not offered.
    QVERIFY(!welcomeButton(w, QStringLiteral("recent"), dir.filePath(QStringLiteral("gone.nc"))));
    b->click();
    QCOMPARE(QFileInfo(w.document()->filePath()), QFileInfo(path));
}

void TestHelp::typingShowsTheEditor()
{
    Window tw;
    MainWindow &w = *tw.window;
    auto *stack = qobject_cast<QStackedWidget *>(w.welcomePage()->parentWidget());
    QPushButton *newButton
        = w.welcomePage()->findChild<QPushButton *>(QStringLiteral("WelcomeNew"));
    QVERIFY(newButton);
    newButton->click();
    QCOMPARE(stack->currentIndex(), 0); // the editor
    Window other;
    auto *otherStack = qobject_cast<QStackedWidget *>(other.window->welcomePage()->parentWidget());
    other.window->document()->textDocument()->setPlainText(QStringLiteral("G0 X1\n"));
    QCOMPARE(otherStack->currentIndex(), 0);
}

void TestHelp::openDialogStartsInTheLastFolder()
{
    {
        Window tw;
        QAction *open = actionWithText(*tw.window, QStringLiteral("&Open…"));
        QVERIFY(open);
        open->trigger();
        QVERIFY(tw.fake->last(QStringLiteral("open")));
        QCOMPARE(QDir(tw.fake->last(QStringLiteral("open"))->dir), QDir(kExamples));
    }
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("last.nc"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("G0 X1\nM2\n");
    f.close();
    Window tw;
    QVERIFY(tw.window->openFile(path));
    actionWithText(*tw.window, QStringLiteral("&Open…"))->trigger();
    QCOMPARE(QDir(tw.fake->last(QStringLiteral("open"))->dir), QDir(dir.path()));
}

void TestHelp::guideIsTheDocsFile()
{
    QFile f(QStringLiteral(HEXAMILL_SOURCE_DIR "/docs/user-guide.md"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString source = QString::fromUtf8(f.readAll());
    QCOMPARE(HelpDialog::guideMarkdown(), source);
    Window tw;
    QAction *guide = actionWithText(*tw.window, QStringLiteral("&User Guide"));
    QVERIFY(guide);
    QCOMPARE(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
    guide->trigger();
    auto *help = tw.window->findChild<HelpDialog *>();
    QVERIFY(help && help->isVisible());
    const QString shown = help->browser(HelpDialog::Page::Guide)->toPlainText();
    QVERIFY2(shown.contains(QStringLiteral("Nothing is lost")), qPrintable(shown.left(200)));
    QVERIFY(!shown.contains(QStringLiteral("## "))); // rendered, not shown as source
}

void TestHelp::shortcutsComeFromTheActions()
{
    Window tw;
    MainWindow &w = *tw.window;
    QAction *open = actionWithText(w, QStringLiteral("&Open…"));
    QVERIFY(open && !open->shortcut().isEmpty());
    HelpDialog *help = w.showHelp(HelpDialog::Page::Shortcuts);
    QString text = help->browser(HelpDialog::Page::Shortcuts)->toPlainText();
    QVERIFY2(text.contains(open->shortcut().toString(QKeySequence::NativeText)), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("Open…")));
    // Another key for an action: the page follows.
    QAction *place = actionWithText(w, QStringLiteral("&Place on the Machine…"));
    QVERIFY(place);
    const QKeySequence key(Qt::CTRL | Qt::SHIFT | Qt::Key_F9);
    QVERIFY(!text.contains(key.toString(QKeySequence::NativeText)));
    place->setShortcut(key);
    help = w.showHelp(HelpDialog::Page::Shortcuts);
    text = help->browser(HelpDialog::Page::Shortcuts)->toPlainText();
    QVERIFY(text.contains(key.toString(QKeySequence::NativeText)));
    QVERIFY(text.contains(QStringLiteral("Place on the Machine…")));
}

void TestHelp::codesComeFromTheTable()
{
    const QString html = HelpDialog::codesHtml();
    QTextDocument doc;
    doc.setHtml(html);
    const QString text = doc.toPlainText();
    for (const char *code : {"G81", "G41", "G41.1", "G59.3", "M30", "G76"})
        QVERIFY2(text.contains(QLatin1String(code)), code);
    QVERIFY(text.contains(QStringLiteral("Drilling cycle")));
    // Every code of the table, and nothing that is not in it.
    int rows = 0;
    for (const gcode::CodeInfo &c : gcode::allCodes()) {
        QString name = QStringLiteral("%1%2").arg(QLatin1Char(c.letter)).arg(c.tenths / 10);
        if (c.tenths % 10)
            name += QStringLiteral(".%1").arg(c.tenths % 10);
        QVERIFY2(html.contains(QStringLiteral("<b>%1</b>").arg(name)), qPrintable(name));
        ++rows;
    }
    QCOMPARE(int(html.count(QStringLiteral("<tr>"))), rows);
    QVERIFY(!html.contains(QStringLiteral("<b>G81.1</b>")));
    // G76 is refused with its reason.
    const int g76 = text.indexOf(QStringLiteral("G76"));
    QVERIFY(text.mid(g76, 120).contains(QStringLiteral("lathe threading")));
}

void TestHelp::screenshots()
{
    // For a look under xvfb (not a check): HEXAMILL_HELP_SCREENSHOT=dir writes the screen with
    // each Help page open.
    const QString dir = qEnvironmentVariable("HEXAMILL_HELP_SCREENSHOT");
    if (dir.isEmpty())
        QSKIP("set HEXAMILL_HELP_SCREENSHOT=dir to write screenshots");
    Window tw;
    tw.window->showMaximized();
    QTest::qWait(1500);
    QGuiApplication::primaryScreen()->grabWindow(0).save(dir + QStringLiteral("/empty.png"));
    const std::pair<HelpDialog::Page, const char *> pages[]
        = {{HelpDialog::Page::Guide, "guide"},
           {HelpDialog::Page::Shortcuts, "shortcuts"},
           {HelpDialog::Page::Codes, "codes"}};
    for (const auto &[page, name] : pages) {
        tw.window->showHelp(page);
        QTest::qWait(1200);
        QGuiApplication::primaryScreen()->grabWindow(0).save(
            dir + QStringLiteral("/help-%1.png").arg(QLatin1String(name)));
    }
}

QTEST_MAIN(TestHelp)
#include "tst_help.moc"
