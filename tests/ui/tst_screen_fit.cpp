// The main window on real screens (issue 16), under xvfb with a window manager: at the screen
// size and QT_SCALE_FACTOR ctest gives it (1024×600, 1280×720, 1366×768 at 100, 150 and
// 200 %), the window lies inside the screen, and Cycle Start, Feed Hold, STOP and the
// read-out are on it, unclipped. HEXAMILL_SCREENSHOT=file.png saves the screen as well;
// HEXAMILL_TEST_LANGUAGE=de (or id) runs it in that language (German words are the longest).
// savedLargeLayoutIsFitted: a dock layout saved on a larger screen passes the same checks.

#include "quiet_prompter.h"
#include "ui/application.h"
#include "ui/dro_panel.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/prompter.h"
#include "ui/run_controls.h"
#include "ui/run_panel.h"
#include "ui/screen_fit.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QGroupBox>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QToolButton>

using namespace hexamill;
using hexamill::test::QuietPrompter;
using namespace hexamill::ui;

namespace {

/// The part of `w` that is drawn (not covered by its parents' edges), in screen pixels.
QRect shownOnScreen(const QWidget *w)
{
    const QRect visible = w->visibleRegion().boundingRect();
    return QRect(w->mapToGlobal(visible.topLeft()), visible.size());
}

QString describe(const QRect &r)
{
    return QStringLiteral("%1,%2 %3×%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height());
}

/// The window lies inside its screen, and Cycle Start, Feed Hold, STOP, the read-out, the status
/// bar and the menu bar are on it, unclipped (logs what makes the window's minimum).
void checkWindowFitsScreen(MainWindow &w)
{
    const QRect screen = w.screen()->geometry();
    qInfo("screen %s at scale %s: window %s, frame %s, minimum %dx%d", qPrintable(describe(screen)),
          qgetenv("QT_SCALE_FACTOR").constData(), qPrintable(describe(w.geometry())),
          qPrintable(describe(w.frameGeometry())), w.minimumSizeHint().width(),
          w.minimumSizeHint().height());
    // What makes the window's minimum, for the log of a failure.
    for (const QDockWidget *dock : w.findChildren<QDockWidget *>())
        qInfo("  %s: minimum %dx%d%s", qPrintable(dock->objectName()),
              dock->minimumSizeHint().width(), dock->minimumSizeHint().height(),
              dock->isVisible() ? "" : " (hidden)");
    for (const QTabBar *tabs : w.findChildren<QTabBar *>(Qt::FindDirectChildrenOnly))
        qInfo("  dock tabs: minimum %dx%d, at %s", tabs->minimumSizeHint().width(),
              tabs->minimumSizeHint().height(), qPrintable(describe(tabs->geometry())));
    for (const QToolBar *bar : w.findChildren<QToolBar *>())
        qInfo("  tool bar: minimum %dx%d", bar->minimumSizeHint().width(),
              bar->minimumSizeHint().height());
    qInfo("  central %dx%d, status bar %dx%d, menu bar %dx%d",
          w.centralWidget()->minimumSizeHint().width(),
          w.centralWidget()->minimumSizeHint().height(), w.statusBar()->minimumSizeHint().width(),
          w.statusBar()->minimumSizeHint().height(), w.menuBar()->minimumSizeHint().width(),
          w.menuBar()->minimumSizeHint().height());
    // (One pixel of rounding between device and scaled pixels at 150 and 200 %.)
    const QRect screenRounded = screen.adjusted(-1, -1, 1, 1);
    QVERIFY2(screenRounded.contains(w.frameGeometry()), qPrintable(describe(w.frameGeometry())));
    QVERIFY(w.minimumSizeHint().width() <= screen.width());
    QVERIFY(w.minimumSizeHint().height() <= screen.height());
    // The run controls: whole, on the screen.
    const QList<QToolButton *> controls
        = {w.runPanel()->startButton(), w.runPanel()->holdButton(), w.runPanel()->stopButton()};
    for (QToolButton *b : controls) {
        QVERIFY2(b->isVisible(), qPrintable(b->text()));
        QCOMPARE(b->visibleRegion().boundingRect(), b->rect()); // not clipped
        QVERIFY2(b->width() >= b->minimumSizeHint().width() / 2, qPrintable(b->text()));
        QVERIFY2(screenRounded.contains(shownOnScreen(b)), qPrintable(describe(shownOnScreen(b))));
    }
    // The read-out: its state and the tool's position are drawn, on the screen, unscrolled:
    // all six axes where the screen has the height (480 px), X Y Z from 340 px, and on the
    // smallest (1024×600 at 200 %: 512×300) the state and X, the rest by scrolling.
    QVERIFY(w.dro()->isVisible());
    const auto *axes = w.dro()->findChildren<QGroupBox *>().constFirst();
    QStringList rows = {QStringLiteral("X")};
    if (screen.height() >= 340)
        rows << QStringLiteral("Y") << QStringLiteral("Z");
    if (screen.height() >= 480)
        rows << QStringLiteral("A") << QStringLiteral("B") << QStringLiteral("C");
    for (const QLabel *label : axes->findChildren<QLabel *>()) {
        if (!rows.contains(label->text()))
            continue;
        QVERIFY2(label->isVisible(), qPrintable(label->text()));
        QVERIFY2(label->visibleRegion().boundingRect() == label->rect(),
                 qPrintable(QStringLiteral("%1: %2 of %3")
                                .arg(label->text(), describe(label->visibleRegion().boundingRect()),
                                     describe(label->rect()))));
        QVERIFY2(screenRounded.contains(shownOnScreen(label)), qPrintable(label->text()));
    }
    // The status bar and the menu bar too.
    QVERIFY(screenRounded.contains(shownOnScreen(w.statusBar())));
    QVERIFY(screenRounded.contains(shownOnScreen(w.menuBar())));
}

} // namespace

class TestScreenFit : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void windowAndRunControlsOnScreen();
    void savedLayoutFitsOnlyItsScreen();
    void savedLargeLayoutIsFitted_data();
    void savedLargeLayoutIsFitted();

private:
    QTemporaryDir m_settings;
};

void TestScreenFit::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("HexaMillTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_screen_fit"));
    // Settings of this process alone: ctest runs the screen sizes in parallel, and a saved
    // large layout (savedLargeLayoutIsFitted) must not reach another size's window.
    QVERIFY(m_settings.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_settings.path());
    QVERIFY2(QSettings().fileName().startsWith(m_settings.path()),
             qPrintable(QSettings().fileName()));
    // As the application: "1 error", not "1 error(s)"; a translation where ctest asks for one.
    const QString language = qEnvironmentVariable("HEXAMILL_TEST_LANGUAGE", QStringLiteral("en"));
    QCOMPARE(installTranslations(language), language);
}

void TestScreenFit::init()
{
    QSettings().remove(QStringLiteral("window")); // each start as a first start, unless told
}

void TestScreenFit::windowAndRunControlsOnScreen()
{
    MainWindow w(nullptr, std::make_unique<QuietPrompter>(QMessageBox::No));
    QVERIFY(w.openFile(
        QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc")));
    w.show(); // as the application shows it
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady(), 60000); // the panels hold a validated program
    QTest::qWait(1500); // the window manager's maximising and frame settle
    checkWindowFitsScreen(w);
    if (QTest::currentTestFailed())
        return;
    if (const QByteArray shot = qgetenv("HEXAMILL_SCREENSHOT"); !shot.isEmpty())
        w.screen()->grabWindow(0).save(QString::fromLocal8Bit(shot));

    // For the documentation: the screen during the run as well (name-running.png).
    if (const QByteArray shot = qgetenv("HEXAMILL_SCREENSHOT"); !shot.isEmpty()) {
        w.manual()->homeAll(); // (at home: at once) a program runs on a homed machine only
        if (!QTest::qWaitFor([&] { return w.runControls()->cycleStart()->isEnabled(); }, 30000))
            qWarning("Cycle Start stays disabled: %s", qPrintable(w.notReadyReason()));
        w.runControls()->cycleStart()->trigger();
        QTest::qWait(5000);
        QString running = QString::fromLocal8Bit(shot);
        running.insert(running.lastIndexOf(QLatin1Char('.')), QStringLiteral("-running"));
        w.screen()->grabWindow(0).save(running);
        w.runControls()->stop()->trigger();
    }
}

void TestScreenFit::savedLayoutFitsOnlyItsScreen()
{
    const QRect laptop(0, 0, 1280, 720), desktop(0, 0, 1920, 1080);
    QVERIFY(screen_fit::savedLayoutFits(QSize(1280, 720), laptop));
    QVERIFY(screen_fit::savedLayoutFits(QSize(1280, 760), laptop)); // a panel less
    QVERIFY(screen_fit::savedLayoutFits(QSize(1280, 720), desktop));
    QVERIFY(!screen_fit::savedLayoutFits(QSize(1920, 1080), laptop));
    QVERIFY(!screen_fit::savedLayoutFits(QSize(1920, 720), laptop));
    QVERIFY(!screen_fit::savedLayoutFits(QSize(1280, 1080), laptop));
    // Saved before the screen was stored: kept on a roomy screen only.
    QVERIFY(screen_fit::savedLayoutFits(QSize(), desktop));
    QVERIFY(!screen_fit::savedLayoutFits(QSize(), laptop));
}

void TestScreenFit::savedLargeLayoutIsFitted_data()
{
    QTest::addColumn<bool>("screenStored");
    QTest::newRow("saved on 1920x1080") << true;
    QTest::newRow("saved before the screen was stored") << false;
}

void TestScreenFit::savedLargeLayoutIsFitted()
{
    QFETCH(bool, screenStored);
    {
        // As the window is closed on a large screen: 1900×1050, the program and the read-out
        // wide, the charts tall (not shown to the window manager, which would fit it to this
        // screen).
        MainWindow big(nullptr, std::make_unique<QuietPrompter>(QMessageBox::No));
        big.setAttribute(Qt::WA_DontShowOnScreen);
        big.setWindowState(Qt::WindowNoState); // (maximised: its first start on this screen)
        big.setGeometry(10, 40, 1900, 1050);
        big.show();
        // The charts and the accuracy budget back at the bottom, as a large screen has them.
        const WindowDocks docks = screen_fit::docksOf(&big);
        big.addDockWidget(Qt::BottomDockWidgetArea, docks.charts);
        big.addDockWidget(Qt::BottomDockWidgetArea, docks.budget);
        big.tabifyDockWidget(docks.charts, docks.budget);
        docks.charts->raise();
        big.resizeDocks({docks.program, docks.readout}, {800, 560}, Qt::Horizontal);
        big.resizeDocks({docks.charts}, {420}, Qt::Vertical);
        QTest::qWait(100);
        QCOMPARE(big.size(), QSize(1900, 1050));
        QVERIFY(docks.readout->width() >= 500);
        QVERIFY(big.close()); // saves the settings, as the application does
    }
    QSettings s;
    QVERIFY(!s.value(QStringLiteral("window/state")).toByteArray().isEmpty());
    if (screenStored)
        s.setValue(QStringLiteral("window/screen"), QSize(1920, 1050));
    else
        s.remove(QStringLiteral("window/screen"));

    MainWindow w(nullptr, std::make_unique<QuietPrompter>(QMessageBox::No));
    QVERIFY(w.openFile(
        QStringLiteral(HEXAMILL_SOURCE_DIR "/resources/examples/paper-square-reachable.nc")));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.programReady(), 60000);
    QTest::qWait(1500); // the window manager's maximising and frame settle
    checkWindowFitsScreen(w);
    if (const QByteArray shot = qgetenv("HEXAMILL_SCREENSHOT_SAVED"); !shot.isEmpty())
        w.screen()->grabWindow(0).save(QString::fromLocal8Bit(shot));
}

QTEST_MAIN(TestScreenFit)
#include "tst_screen_fit.moc"
