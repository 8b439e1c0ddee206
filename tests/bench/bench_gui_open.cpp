// The operator's view of a large program, end to end: drop a generated five-axis file of N
// lines (default 10^6) on the main window and measure, on the GUI thread's wall clock,
//   drop -> validation shown (diagnostics, metrics, Cycle Start state),
//   drop -> tool path drawn in 3D (geometry built and uploaded; absent without OpenGL),
// and the worst gap of the event loop over the whole time: a 1 ms precise timer records the
// time between its consecutive runs, so anything that blocks the GUI thread (file reading,
// the editor, the model, geometry upload) shows as a gap. Prints one JSON object.
//
// Then it orbits the view with the mouse for 5 s (a drag, one move every 16 ms) and reports
// the worst gap over that time apart, and what the view draws: the path's vertices, those
// drawn (a level of detail above 200,000) and the level's error bound in mm and in pixels at
// the path's nearest depth.
//
//   bench_gui_open [LINES] [--repeat N] [--orbit-ms MS]
// Run it under xvfb-run (xcb, Mesa renders the path) or with QT_QPA_PLATFORM=offscreen (no
// OpenGL: the 3D view is off and only validation is timed). scripts/bench does the former.

#include "program_generator.h"
#include "ui/main_window.h"
#include "ui/prompter.h"
#include "ui/view3d/gl_probe.h"
#include "ui/view3d/machine_view3d.h"

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>
#include <QWindow>

#include <algorithm>
#include <cstdio>
#include <sys/resource.h>

using namespace hexamill;

namespace {

double peakRssMb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0;
}

/// Largest time between two consecutive runs of a 1 ms timer on the GUI thread.
class GapMonitor : public QObject
{
public:
    GapMonitor()
    {
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(1);
        connect(&m_timer, &QTimer::timeout, this, [this] {
            const qint64 now = m_clock.nsecsElapsed();
            const double gapMs = double(now - m_last) * 1e-6;
            m_last = now;
            m_worstMs = std::max(m_worstMs, gapMs);
            if (gapMs > 50.0)
                ++m_over50;
        });
    }
    void start()
    {
        m_clock.start();
        m_last = 0;
        m_worstMs = 0;
        m_over50 = 0;
        m_timer.start();
    }
    void stop()
    {
        // A block that ends the watch is a gap too, though the timer has not run after it.
        const double gapMs = double(m_clock.nsecsElapsed() - m_last) * 1e-6;
        m_worstMs = std::max(m_worstMs, gapMs);
        if (gapMs > 50.0)
            ++m_over50;
        m_timer.stop();
    }
    double worstMs() const { return m_worstMs; }
    int over50() const { return m_over50; }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_last = 0;
    double m_worstMs = 0;
    int m_over50 = 0;
};

/// With HEXAMILL_BENCH_TRACE=1: every event delivery on the GUI thread that takes > 20 ms is
/// printed to stderr (receiver class, event type, nesting), to find what blocks the loop.
class TracingApplication : public QApplication
{
public:
    using QApplication::QApplication;
    bool notify(QObject *receiver, QEvent *event) override
    {
        if (!m_trace)
            return QApplication::notify(receiver, event);
        QElapsedTimer t;
        t.start();
        ++m_depth;
        const int type = int(event->type());
        const char *cls = receiver->metaObject()->className();
        const QString name = receiver->objectName();
        const bool r = QApplication::notify(receiver, event);
        --m_depth;
        const qint64 ms = t.elapsed();
        if (ms > 20)
            std::fprintf(stderr, "trace: %*s%lld ms %s '%s' event %d\n", 2 * m_depth, "", ms, cls,
                         qPrintable(name), type);
        return r;
    }
    bool m_trace = qEnvironmentVariableIntValue("HEXAMILL_BENCH_TRACE") != 0;
    int m_depth = 0;
};

/// The 3D view's Qt3D window (a child window inside the view's container), or nullptr.
QWindow *sceneWindow()
{
    const auto windows = QGuiApplication::allWindows();
    for (QWindow *w : windows)
        if (w->inherits("Qt3DExtras::Qt3DWindow"))
            return w;
    return nullptr;
}

/// Drags the left mouse button across `window` (an orbit of the view) for `ms` milliseconds,
/// one 3 px move every 16 ms, as a hand would; returns the moves sent.
int orbitFor(QWindow *window, int ms)
{
    const QPointF centre(window->width() / 2.0, window->height() / 2.0);
    QMouseEvent press(QEvent::MouseButtonPress, centre, centre, Qt::LeftButton, Qt::LeftButton,
                      Qt::NoModifier);
    QCoreApplication::sendEvent(window, &press);
    QElapsedTimer clock;
    clock.start();
    int moves = 0;
    QPointF p = centre;
    QTimer tick;
    QEventLoop loop;
    QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
        if (clock.elapsed() >= ms) {
            loop.quit();
            return;
        }
        // Back and forth over 300 px, slightly up and down.
        const int phase = moves % 200;
        p += QPointF(phase < 100 ? 3.0 : -3.0, (moves / 50) % 2 ? 0.5 : -0.5);
        QMouseEvent move(QEvent::MouseMove, p, p, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(window, &move);
        ++moves;
    });
    tick.start(16);
    loop.exec();
    QMouseEvent release(QEvent::MouseButtonRelease, p, p, Qt::LeftButton, Qt::NoButton,
                        Qt::NoModifier);
    QCoreApplication::sendEvent(window, &release);
    return moves;
}

void drop(QWidget &target, const QString &path)
{
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&target, &enter);
    QDropEvent dropEvent(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&target, &dropEvent);
}

/// Runs the event loop (sleeping when idle, as the application's own loop does: a busy loop
/// would take a core from the analysis) until done() or the timeout [ms]; false on timeout.
template<class Done>
bool spin(Done done, int timeoutMs)
{
    if (done())
        return true;
    QEventLoop loop;
    QTimer poll, timeout;
    bool finished = false;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done()) {
            finished = true;
            loop.quit();
        }
    });
    QObject::connect(&timeout, &QTimer::timeout, &loop, &QEventLoop::quit);
    poll.start(5);
    timeout.setSingleShot(true);
    timeout.start(timeoutMs);
    loop.exec();
    return finished;
}

} // namespace

/// Answers every prompt at once: unsaved changes are discarded, nothing else is asked of
/// anyone (the benchmark measures the window, not a modal dialog).
class DiscardingPrompter final : public ui::Prompter
{
public:
    QMessageBox::StandardButton question(QWidget *, const QString &, const QString &,
                                         QMessageBox::StandardButtons buttons,
                                         QMessageBox::StandardButton defaultButton) override
    {
        return answer(buttons, defaultButton);
    }
    QMessageBox::StandardButton warning(QWidget *, const QString &, const QString &,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton defaultButton) override
    {
        return answer(buttons, defaultButton);
    }
    void information(QWidget *, const QString &, const QString &) override {}
    void alarm(QWidget *, const QString &, const QString &) override {}
    void about(QWidget *, const QString &, const QString &) override {}
    QString openFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    QString saveFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    std::optional<int> integer(QWidget *, const QString &, const QString &, int, int, int) override
    {
        return std::nullopt;
    }

private:
    static QMessageBox::StandardButton answer(QMessageBox::StandardButtons buttons,
                                              QMessageBox::StandardButton defaultButton)
    {
        return buttons.testFlag(QMessageBox::Discard) ? QMessageBox::Discard : defaultButton;
    }
};

int main(int argc, char **argv)
{
    TracingApplication app(argc, argv);
    // Its own settings, so the operator's recent files and layout are not touched.
    QApplication::setOrganizationName(QStringLiteral("HexaMill-bench"));
    QApplication::setApplicationName(QStringLiteral("bench_gui_open"));
    qint64 lines = 1000000;
    int repeat = 1, orbitMs = 5000;
    const QStringList args = app.arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--repeat") && i + 1 < args.size())
            repeat = std::max(1, args[++i].toInt());
        else if (args[i] == QLatin1String("--orbit-ms") && i + 1 < args.size())
            orbitMs = std::max(0, args[++i].toInt());
        else
            lines = std::max<qint64>(16, args[i].toLongLong());
    }

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("large.nc"));
    {
        bench::GeneratorOptions o;
        o.lines = std::size_t(lines);
        const std::string text = bench::generateProgram(o);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)
            || f.write(text.data(), qint64(text.size())) != qint64(text.size())) {
            std::fprintf(stderr, "bench_gui_open: cannot write %s\n", qPrintable(path));
            return 2;
        }
    }
    const double baseRss = peakRssMb();

    ui::MainWindow window(nullptr, std::make_unique<DiscardingPrompter>());
    window.resize(1600, 1000);
    window.show();
    auto *view = window.findChild<ui::MachineView3D *>();
    const bool has3d = view && view->hasScene();
    // Let the window come up (first frame, GL probe) before the clock starts.
    spin([] { return false; }, 1500);

    QJsonArray runs;
    bool ok = true;
    for (int r = 0; r < repeat && ok; ++r) {
        bool analysed = false, drawn = false;
        QElapsedTimer clock;
        double analysedS = -1, drawnS = -1;
        // The path counts as drawn when the view is ready after the analysis: opening the file
        // clears the old path first (a pathReady of its own), and a large path is built after
        // the analysis is shown.
        auto c1 = QObject::connect(&window, &ui::MainWindow::analysisShown, [&] {
            if (!analysed && window.programReady()) {
                analysed = true;
                analysedS = double(clock.nsecsElapsed()) * 1e-9;
                if (has3d && view->isPathReady()) {
                    drawn = true;
                    drawnS = analysedS;
                }
            }
        });
        QMetaObject::Connection c2;
        if (has3d)
            c2 = QObject::connect(view, &ui::MachineView3D::pathReady, [&] {
                if (analysed && !drawn) {
                    drawn = true;
                    drawnS = double(clock.nsecsElapsed()) * 1e-9;
                }
            });
        GapMonitor gaps;
        gaps.start();
        // One turn of the loop so the monitor has a reference run before the drop.
        spin([] { return false; }, 20);
        clock.start();
        drop(window, path);
        ok = spin([&] { return analysed && (drawn || !has3d); }, 120000);
        // Keep watching a little: a frame drawn after the signal still blocks the loop.
        spin([] { return false; }, 300);
        gaps.stop();
        QObject::disconnect(c1);
        QObject::disconnect(c2);
        QJsonObject run;
        // Then orbit the view for 5 s: each drag step re-renders the path.
        if (QWindow *scene = has3d ? sceneWindow() : nullptr; scene && ok && orbitMs > 0) {
            GapMonitor orbitGaps;
            orbitGaps.start();
            run[QStringLiteral("orbit_moves")] = orbitFor(scene, orbitMs);
            spin([] { return false; }, 300);
            orbitGaps.stop();
            run[QStringLiteral("orbit_s")] = orbitMs / 1000.0;
            run[QStringLiteral("orbit_worst_event_loop_gap_ms")] = orbitGaps.worstMs();
            run[QStringLiteral("orbit_gaps_over_50ms")] = orbitGaps.over50();
        }
        run[QStringLiteral("drop_to_validated_s")] = analysedS;
        run[QStringLiteral("drop_to_path_drawn_s")] = drawnS;
        run[QStringLiteral("worst_event_loop_gap_ms")] = gaps.worstMs();
        run[QStringLiteral("gaps_over_50ms")] = gaps.over50();
        if (has3d) {
            // What the view draws after the orbit (path_lod.h: the level of detail).
            const ui::MachineView3D::PathDisplay shown = view->pathDisplay();
            run[QStringLiteral("path_vertices")] = double(shown.fullVertices);
            run[QStringLiteral("drawn_vertices")] = double(shown.drawnVertices);
            run[QStringLiteral("level_of_detail")] = shown.simplified;
            run[QStringLiteral("error_bound_mm")] = shown.toleranceMm;
            run[QStringLiteral("error_bound_px")] = shown.errorPx();
            run[QStringLiteral("error_bound_capped")] = shown.capped;
            run[QStringLiteral("workspace_triangles")] = double(view->workspaceTriangles());
        }
        runs.append(run);
        // The next run opens the same file again: give the window a fresh start.
        spin([] { return false; }, 200);
    }

    QJsonObject out;
    out[QStringLiteral("benchmark")] = QStringLiteral("gui_open_large_program");
    out[QStringLiteral("lines")] = double(lines);
    out[QStringLiteral("platform")] = QGuiApplication::platformName();
    out[QStringLiteral("view3d")] = has3d;
    // Mesa's llvmpipe under xvfb: the view draws less (MachineView3D::softwareRendering()).
    out[QStringLiteral("gl_renderer")] = ui::openGLRenderer();
    out[QStringLiteral("software_rendering")] = has3d && view->softwareRendering();
    out[QStringLiteral("completed")] = ok;
    out[QStringLiteral("runs")] = runs;
    out[QStringLiteral("peak_rss_MB")] = peakRssMb();
    out[QStringLiteral("rss_before_window_MB")] = baseRss;
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
    std::fflush(stdout);
    return ok ? 0 : 1;
}
