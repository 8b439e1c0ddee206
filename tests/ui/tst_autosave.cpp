// "Nothing lost" (issue 16, item 11), offscreen: unsaved edits reach a recovery file by
// themselves; after a SIGKILL the next window offers them and restores them as unsaved
// changes without touching the file on disk; Discard, Save and a clean close remove the
// recovery file; a damaged one gives a message, not a crash. The killed process is this test
// binary started again with --child-edit (a real MainWindow, a real autosave, a real kill -9).

#include "session_prompter.h"
#include "ui/autosave.h"
#include "ui/main_window.h"
#include "ui/program_document.h"
#include "ui/view3d/machine_view3d.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextCursor>
#include <QTextDocument>
#include <QThread>
#include <QVector3D>

#include <cstring>
#include <iostream>
#include <memory>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

constexpr char kProgram[] = "G21 G90\nG0 X0 Y0 Z0\nG1 X10 F300\nM2\n";
constexpr char kEdit[] = "(edited after the last save)\n";

void useTestPaths()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_autosave"));
}

struct Window
{
    test::SessionPrompter *fake = new test::SessionPrompter;
    std::unique_ptr<MainWindow> window{new MainWindow(nullptr, std::unique_ptr<Prompter>(fake))};
};

void typeAtStart(MainWindow &w, const QString &text)
{
    QTextCursor c(w.document()->textDocument());
    c.movePosition(QTextCursor::Start);
    c.insertText(text);
}

QString writeProgram(const QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("part.nc"));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(kProgram) != qint64(std::strlen(kProgram)))
        return {};
    return path;
}

QByteArray fileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList recoveryFiles()
{
    return QDir(Autosave::directory()).entryList({QStringLiteral("*.hmrecovery")}, QDir::Files);
}

/// The child: opens `file`, edits it, says AUTOSAVED once the recovery file holds the edit and
/// waits to be killed.
int childEdit(int argc, char **argv)
{
    QApplication app(argc, argv);
    useTestPaths();
    MainWindow w(nullptr, std::make_unique<test::SessionPrompter>());
    w.autosave()->setInterval(50);
    if (!w.openFile(QString::fromLocal8Bit(argv[2])))
        return 2;
    typeAtStart(w, QString::fromLatin1(kEdit));
    for (int i = 0; i < 400; ++i) {
        QTest::qWait(25);
        const auto data = Autosave::read(w.autosave()->recoveryPath(), nullptr);
        if (data && data->text.startsWith(QLatin1String(kEdit))) {
            std::cout << "AUTOSAVED" << std::endl;
            for (;;)
                QTest::qWait(1000); // until SIGKILL
        }
    }
    return 3;
}

} // namespace

class TestAutosave : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void editReachesTheRecoveryFile();
    void saveRemovesTheRecoveryFile();
    void cleanCloseRemovesTheRecoveryFile();
    void killedEditorIsRecovered();
    void recoveredUntitledStaysUntitled();
    void discardRemovesTheRecoveryFile();
    void laterKeepsTheRecoveryFile();
    void damagedRecoveryFileIsReported();
    void liveInstanceIsNotOffered();
    void lastProgramReopensAtStart();
    void viewComesBackAtStart();
    void largeProgramIsNeverAutosaved();
};

void TestAutosave::initTestCase()
{
    useTestPaths();
}

void TestAutosave::init()
{
    QDir(Autosave::directory()).removeRecursively();
    QSettings().clear();
}

void TestAutosave::editReachesTheRecoveryFile()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    Window tw;
    MainWindow &w = *tw.window;
    w.autosave()->setInterval(50);
    QVERIFY(w.openFile(path));
    QVERIFY(!QFile::exists(w.autosave()->recoveryPath())); // nothing unsaved yet
    typeAtStart(w, QString::fromLatin1(kEdit));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(w.autosave()->recoveryPath()), 10000);
    w.autosave()->waitForIdle();
    QString error;
    const auto data = Autosave::read(w.autosave()->recoveryPath(), &error);
    QVERIFY2(data, qPrintable(error));
    QCOMPARE(data->text, QString::fromLatin1(kEdit) + QString::fromLatin1(kProgram));
    QCOMPARE(data->filePath, QFileInfo(path).absoluteFilePath());
    QVERIFY(data->savedAt.isValid());
    QVERIFY(recoveryFiles().size() == 1);
    // Never over the user's file.
    QCOMPARE(fileBytes(path), QByteArray(kProgram));
    QVERIFY(!w.autosave()->recoveryPath().startsWith(dir.path()));
    // A later edit reaches it too.
    typeAtStart(w, QStringLiteral("(second)\n"));
    QTRY_VERIFY_WITH_TIMEOUT(Autosave::read(w.autosave()->recoveryPath(), nullptr)
                                 ->text.startsWith(QLatin1String("(second)")),
                             10000);
}

void TestAutosave::saveRemovesTheRecoveryFile()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    Window tw;
    MainWindow &w = *tw.window;
    w.autosave()->setInterval(50);
    QVERIFY(w.openFile(path));
    typeAtStart(w, QString::fromLatin1(kEdit));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(w.autosave()->recoveryPath()), 10000);
    QAction *save = nullptr;
    for (QAction *a : w.findChildren<QAction *>())
        if (a->shortcut() == QKeySequence(QKeySequence::Save))
            save = a;
    QVERIFY(save);
    save->trigger();
    QVERIFY(!w.document()->isModified());
    w.autosave()->waitForIdle();
    QCoreApplication::processEvents();
    QTRY_VERIFY(!QFile::exists(w.autosave()->recoveryPath()));
    QVERIFY(recoveryFiles().isEmpty());
    QCOMPARE(fileBytes(path), QByteArray(kEdit) + QByteArray(kProgram));
}

void TestAutosave::cleanCloseRemovesTheRecoveryFile()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    QString recovery;
    {
        Window tw;
        MainWindow &w = *tw.window;
        w.autosave()->setInterval(50);
        QVERIFY(w.openFile(path));
        typeAtStart(w, QString::fromLatin1(kEdit));
        recovery = w.autosave()->recoveryPath();
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(recovery), 10000);
        QVERIFY(w.close()); // the prompter discards the changes
    }
    QVERIFY(!QFile::exists(recovery));
    QVERIFY(recoveryFiles().isEmpty());
    QCOMPARE(fileBytes(path), QByteArray(kProgram));
}

void TestAutosave::killedEditorIsRecovered()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--child-edit"), path});
    QVERIFY(child.waitForStarted());
    QByteArray out;
    while (!out.contains("AUTOSAVED") && child.state() == QProcess::Running
           && child.waitForReadyRead(30000))
        out += child.readAllStandardOutput();
    QVERIFY2(out.contains("AUTOSAVED"), out.constData());
    child.kill(); // SIGKILL: no destructor, no clean-up
    QVERIFY(child.waitForFinished());
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
    QCOMPARE(recoveryFiles().size(), 1);
    const QString orphan = QDir(Autosave::directory()).filePath(recoveryFiles().front());

    const auto saved = Autosave::read(orphan, nullptr);
    QVERIFY(saved && saved->savedAt.isValid());

    Window tw;
    MainWindow &w = *tw.window;
    QVERIFY(w.offerRecovery());
    const auto *asked = tw.fake->last(QStringLiteral("recovery"));
    QVERIFY(asked);
    QVERIFY2(asked->text.contains(QStringLiteral("part.nc")), qPrintable(asked->text));
    QVERIFY2(asked->text.contains(QLocale().toString(saved->savedAt, QLocale::ShortFormat)),
             qPrintable(asked->text));
    QCOMPARE(w.document()->textDocument()->toPlainText(),
             QString::fromLatin1(kEdit) + QString::fromLatin1(kProgram));
    QVERIFY(w.document()->isModified());
    QCOMPARE(w.document()->filePath(), QFileInfo(path).absoluteFilePath());
    QVERIFY(w.isWindowModified());
    // The file on disk is untouched until Save; the old recovery file is replaced by this
    // window's own.
    QCOMPARE(fileBytes(path), QByteArray(kProgram));
    QVERIFY(!QFile::exists(orphan));
    QVERIFY(QFile::exists(w.autosave()->recoveryPath()));
    QVERIFY(!w.offerRecovery()); // offered once
}

void TestAutosave::recoveredUntitledStaysUntitled()
{
    QVERIFY(Autosave::write(QDir(Autosave::directory()).filePath(QStringLiteral("x.hmrecovery")),
                            {QString(), QDateTime::currentDateTime(), QStringLiteral("G0 X1\n")},
                            nullptr));
    Window tw;
    QVERIFY(tw.window->offerRecovery());
    QVERIFY(tw.window->document()->filePath().isEmpty());
    QVERIFY(tw.window->document()->isModified());
    QCOMPARE(tw.window->document()->textDocument()->toPlainText(), QStringLiteral("G0 X1\n"));
}

void TestAutosave::discardRemovesTheRecoveryFile()
{
    const QString orphan = QDir(Autosave::directory()).filePath(QStringLiteral("y.hmrecovery"));
    QVERIFY(Autosave::write(orphan, {QStringLiteral("/tmp/p.nc"), {}, QStringLiteral("G0\n")},
                            nullptr));
    Window tw;
    tw.fake->recoveryAnswer = Prompter::Recovery::Discard;
    QVERIFY(!tw.window->offerRecovery());
    QCOMPARE(tw.fake->count(QStringLiteral("recovery")), 1);
    QVERIFY(!QFile::exists(orphan));
    QVERIFY(tw.window->document()->textDocument()->isEmpty());
    QVERIFY(!tw.window->document()->isModified());
}

void TestAutosave::laterKeepsTheRecoveryFile()
{
    const QString orphan = QDir(Autosave::directory()).filePath(QStringLiteral("z.hmrecovery"));
    QVERIFY(Autosave::write(orphan, {QString(), {}, QStringLiteral("G0\n")}, nullptr));
    Window tw;
    tw.fake->recoveryAnswer = Prompter::Recovery::Later;
    QVERIFY(!tw.window->offerRecovery());
    QVERIFY(QFile::exists(orphan));
}

void TestAutosave::damagedRecoveryFileIsReported()
{
    const QString orphan = QDir(Autosave::directory()).filePath(QStringLiteral("bad.hmrecovery"));
    QVERIFY(Autosave::write(orphan, {QString(), {}, QStringLiteral("G0 X1\n")}, nullptr));
    QFile f(orphan);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QVERIFY(f.resize(f.size() / 2)); // cut mid-text, as a full disk would
    f.close();
    const QString other = QDir(Autosave::directory()).filePath(QStringLiteral("odd.hmrecovery"));
    QFile g(other);
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write("{\"format\":\"something-else\"}");
    g.close();

    Window tw;
    QVERIFY(!tw.window->offerRecovery());
    QCOMPARE(tw.fake->count(QStringLiteral("recovery")), 0);
    QCOMPARE(tw.fake->count(QStringLiteral("warning")), 2);
    QString all;
    for (const auto &p : tw.fake->prompts)
        all += p.text + QLatin1Char('\n');
    QVERIFY2(all.contains(QStringLiteral("is damaged")), qPrintable(all));
    QVERIFY2(all.contains(QStringLiteral("is not a HexaMill recovery file")), qPrintable(all));
    QVERIFY(all.contains(QStringLiteral("bad.hmrecovery")));
    // Not offered again, but kept.
    QVERIFY(QFile::exists(orphan + QStringLiteral(".damaged")));
    QVERIFY(recoveryFiles().isEmpty());
    QVERIFY(!tw.window->offerRecovery());
    QCOMPARE(tw.fake->count(QStringLiteral("warning")), 2);
}

void TestAutosave::liveInstanceIsNotOffered()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    Window first;
    first.window->autosave()->setInterval(50);
    QVERIFY(first.window->openFile(path));
    typeAtStart(*first.window, QString::fromLatin1(kEdit));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(first.window->autosave()->recoveryPath()), 10000);
    // A second window (as a second HexaMill would) does not take the first one's edits.
    Window second;
    QVERIFY(!second.window->offerRecovery());
    QCOMPARE(second.fake->count(QStringLiteral("recovery")), 0);
}

void TestAutosave::lastProgramReopensAtStart()
{
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    {
        Window tw;
        QVERIFY(tw.window->openFile(path));
    }
    Window tw;
    tw.window->startSession({});
    QCOMPARE(tw.window->document()->filePath(), QFileInfo(path).absoluteFilePath());
    QVERIFY(!tw.window->document()->isModified());
}

void TestAutosave::viewComesBackAtStart()
{
    // Issue 16 item 11: "at start, the last program, its offsets and the view come back". The
    // camera left at the last close returns with that program, instead of a fresh framing.
    QTemporaryDir dir;
    const QString path = writeProgram(dir);
    const auto analysed = [](MainWindow &w) {
        QSignalSpy shown(&w, &MainWindow::analysisShown);
        return shown.wait(60000);
    };
    {
        Window tw;
        QVERIFY(tw.window->openFile(path));
        QVERIFY(analysed(*tw.window));
        tw.window->view3d()->setCamera(37.0f, 12.5f, QVector3D(10.0f, -20.0f, 350.0f), 1234.0f);
        QVERIFY(tw.window->close()); // saves the settings, as the application's close does
    }
    Window tw;
    QSignalSpy shown(tw.window.get(), &MainWindow::analysisShown);
    tw.window->startSession({});
    QVERIFY(shown.wait(60000));
    const MachineView3D::Camera c = tw.window->view3d()->camera();
    QCOMPARE(c.azimuthDeg, 37.0f);
    QCOMPARE(c.elevationDeg, 12.5f);
    QCOMPARE(c.target, QVector3D(10.0f, -20.0f, 350.0f));
    QCOMPARE(c.distanceMm, 1234.0f);
    // A program opened by hand is framed as always, and a damaged entry is ignored.
    QSettings().setValue(QStringLiteral("view/camera"), QVariantList{1, QStringLiteral("x")});
    Window again;
    QSignalSpy shownAgain(again.window.get(), &MainWindow::analysisShown);
    again.window->startSession({});
    QVERIFY(shownAgain.wait(60000));
    QVERIFY(again.window->view3d()->camera().distanceMm != 1234.0f);
}

void TestAutosave::largeProgramIsNeverAutosaved()
{
    // A program over the editable size opens read-only: it has no unsaved changes, so the
    // autosave never copies its text (the GUI thread never touches megabytes for it).
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("big.nc"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const QByteArray line("G1 X1.000 Y2.000 Z3.000 F300\n");
    const qint64 lines = ProgramDocument::kEditableBytes / line.size() + 1000;
    for (qint64 i = 0; i < lines; ++i)
        f.write(line);
    f.close();
    Window tw;
    MainWindow &w = *tw.window;
    w.autosave()->setInterval(20);
    QVERIFY(w.openFile(path));
    QVERIFY(w.document()->isLarge());
    QTRY_VERIFY_WITH_TIMEOUT(!w.document()->isLoading(), 30000);
    QTest::qWait(200);
    QVERIFY(!w.document()->isModified());
    QVERIFY(recoveryFiles().isEmpty());
}

int main(int argc, char **argv)
{
    if (argc == 3 && std::strcmp(argv[1], "--child-edit") == 0)
        return childEdit(argc, argv);
    QApplication app(argc, argv);
    TestAutosave test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_autosave.moc"
