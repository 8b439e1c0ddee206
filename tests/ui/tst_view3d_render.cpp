// The 3D view rendered for real: run under xvfb-run (QT_QPA_PLATFORM=xcb, Mesa llvmpipe) with
// the default machine and the five-axis example program. Qt3D's surface cannot be grabbed
// with QWidget::grab(), so the test takes a screenshot of the X screen (ImageMagick's
// `import -window root`) and checks it loosely: not blank, the machine in the middle, the
// tool path's colour present, and the picture changes when the platform moves.
//
// HEXAMILL_VIEW3D_SCREENSHOT=<file.png> keeps a copy of the final screenshot.

#include "hexamill/gcode/parser.h"
#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/validate/validator.h"
#include "hexamill/validate/workspace.h"
#include "testutil.h"
#include "ui/view3d/machine_view3d.h"

#include <QApplication>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QWindow>

using namespace hexamill;
using namespace hexamill::ui;

namespace {

/// The screen as an image (empty on failure). With HEXAMILL_VIEW3D_KEEP_DIR set, every
/// screenshot is also kept there (numbered).
QImage screenshot(const QString &path)
{
    static int counter = 0;
    const QString keepDir = qEnvironmentVariable("HEXAMILL_VIEW3D_KEEP_DIR");
    QProcess import;
    import.start(QStringLiteral("import"),
                 {QStringLiteral("-window"), QStringLiteral("root"), path});
    if (!import.waitForFinished(30000) || import.exitCode() != 0)
        return {};
    QImage image(path);
    if (!keepDir.isEmpty())
        image.save(
            QStringLiteral("%1/shot-%2.png").arg(keepDir).arg(++counter, 2, 10, QLatin1Char('0')));
    return image;
}

bool nearColor(QRgb a, QRgb b, int tolerance)
{
    return std::abs(qRed(a) - qRed(b)) <= tolerance && std::abs(qGreen(a) - qGreen(b)) <= tolerance
           && std::abs(qBlue(a) - qBlue(b)) <= tolerance;
}

/// Pixels of `image` inside `rect` within `tolerance` of `color`.
int countColor(const QImage &image, const QRect &rect, QRgb color, int tolerance)
{
    int n = 0;
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x)
            n += nearColor(image.pixel(x, y), color, tolerance);
    return n;
}

/// Takes screenshots until `done(shot)` holds - the renderer needs frames after a change, and
/// llvmpipe compiles its shaders first - for at most `timeoutMs`; the last screenshot (null if
/// none could be taken).
template<class Done>
QImage screenshotUntil(const QString &path, Done done, int timeoutMs = 30000)
{
    QImage shot;
    // On a timeout the caller's checks on the last screenshot fail, with their messages.
    (void) QTest::qWaitFor(
        [&] {
            shot = screenshot(path);
            return !shot.isNull() && done(shot);
        },
        timeoutMs);
    return shot;
}

/// The first screenshot that differs from `before` and then stays (two in a row the same):
/// the picture after a change, once drawn.
QImage changedScreenshot(const QString &path, const QImage &before)
{
    screenshotUntil(path, [&](const QImage &shot) { return shot != before; });
    QImage previous;
    return screenshotUntil(path, [&](const QImage &shot) {
        const bool same = shot == previous;
        previous = shot;
        return same;
    });
}

struct ImageStats
{
    int distinctColors = 0;        ///< quantised to 4 bits per channel
    double foreground = 0.0;       ///< share of pixels not the background colour
    double centreForeground = 0.0; ///< same, in the middle third of the view
    int pathPixels = 0;            ///< the feed colour (azure) or the highlight
};

ImageStats analyse(const QImage &image, const QRect &view, QRgb background)
{
    ImageStats s;
    QSet<int> colors;
    long fg = 0, total = 0, cfg = 0, ctotal = 0;
    const QRect centre(view.x() + view.width() / 3, view.y() + view.height() / 3, view.width() / 3,
                       view.height() / 3);
    for (int y = view.top(); y <= view.bottom(); y += 2) {
        for (int x = view.left(); x <= view.right(); x += 2) {
            const QRgb c = image.pixel(x, y);
            colors.insert((qRed(c) >> 4) << 8 | (qGreen(c) >> 4) << 4 | (qBlue(c) >> 4));
            const bool isFg = !nearColor(c, background, 6);
            fg += isFg;
            ++total;
            if (centre.contains(x, y)) {
                cfg += isFg;
                ++ctotal;
            }
        }
    }
    for (int y = view.top(); y <= view.bottom(); ++y) {
        for (int x = view.left(); x <= view.right(); ++x) {
            const QRgb c = image.pixel(x, y);
            // Feed lines: azure (64, 168, 255) or executed grey; the highlight: white/yellow.
            if (nearColor(c, qRgb(64, 168, 255), 40))
                ++s.pathPixels;
        }
    }
    s.distinctColors = int(colors.size());
    s.foreground = double(fg) / double(std::max(1L, total));
    s.centreForeground = double(cfg) / double(std::max(1L, ctotal));
    return s;
}

} // namespace

class TestView3DRender : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void rendersTheMachineAndThePath();
    void hugePathIsDrawnAtALevel();

private:
    QTemporaryDir m_dir;
};

void TestView3DRender::initTestCase()
{
    if (QGuiApplication::platformName() != QStringLiteral("xcb"))
        QSKIP("needs an X display (run under xvfb-run with QT_QPA_PLATFORM=xcb)");
    if (QStandardPaths::findExecutable(QStringLiteral("import")).isEmpty())
        QSKIP("ImageMagick's import is not installed");
    if (!MachineView3D::openGLAvailable())
        QSKIP("no OpenGL context on this display");
    QVERIFY(m_dir.isValid());
}

void TestView3DRender::rendersTheMachineAndThePath()
{
    const MachineModel &machine = defaultMachine();
    const std::string text
        = test::readFile(HEXAMILL_SOURCE_DIR "/resources/examples/five-axis-tilt.nc");
    QVERIFY(!text.empty());
    gcode::ParseOptions parseOptions = validate::parseOptionsFor(machine);
    parseOptions.fileName = "five-axis-tilt.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, parseOptions));
    validate::ValidateOptions options;
    options.threads = 2;
    const auto [trajectory, report] = validate::validateProgram(program, machine, options);
    QVERIFY(trajectory);

    MachineView3D view;
    QVERIFY(view.hasScene());
    view.setWindowFlag(Qt::FramelessWindowHint);
    view.setGeometry(0, 0, 1280, 800);
    view.setMachine(machine);
    view.setTrajectory(trajectory, report.pieceStrokeMargin);
    QVERIFY(view.isPathReady());
    validate::WorkspaceOptions wsOptions;
    wsOptions.stepMm = 10.0;
    wsOptions.threads = 2;
    view.setWorkspace(validate::computeWorkspace(machine, wsOptions));
    view.setHighlightedLine(12); // G01 X40 B8
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setViewPreset(MachineView3D::ViewPreset::Iso);
    view.zoomToFit(MachineView3D::FitTarget::Machine);
    // Half-way through the program: part of the path executed, the platform tilted.
    motion::TrajectoryCursor cursor;
    motion::TrajectorySample planned;
    const double t = 0.55 * trajectory->duration();
    trajectory->sample(t, planned, cursor);
    control::ControlSample sample;
    sample.plannedTime = t;
    sample.poseDesired = sample.poseActual = planned.pose;
    sample.lengthDesired = sample.lengthActual = planned.length;
    view.setSample(sample);

    const QRect viewRect(view.mapToGlobal(QPoint(0, 0)), view.size());
    const QRgb background = qRgb(30, 34, 42);
    const QString shotPath = m_dir.filePath(QStringLiteral("shot.png"));
    ImageStats stats;
    // llvmpipe needs a while for the first frames (shader compilation).
    QImage shot = screenshotUntil(shotPath, [&](const QImage &image) {
        stats = analyse(image, viewRect.intersected(image.rect()), background);
        return stats.foreground > 0.15 && stats.distinctColors >= 40;
    });
    QVERIFY2(!shot.isNull(), "import -window root failed");
    qInfo("overview: distinct colours %d, foreground %.1f %%, centre foreground %.1f %%",
          stats.distinctColors, 100.0 * stats.foreground, 100.0 * stats.centreForeground);
    QVERIFY2(stats.distinctColors >= 40, "the picture has too few colours: not rendered?");
    QVERIFY2(stats.foreground > 0.15, "almost everything is background");
    QVERIFY2(stats.centreForeground > 0.25, "nothing of the machine in the middle of the view");
    // The background is the clear colour (the scene is drawn, not a grey window).
    QVERIFY(nearColor(shot.pixel(viewRect.left() + 4, viewRect.top() + 4), background, 6));
    // The machine: the platform (light grey) in the middle third, the joints (orange).
    int orange = 0;
    for (int y = viewRect.top(); y <= viewRect.bottom(); ++y)
        for (int x = viewRect.left(); x <= viewRect.right(); ++x)
            orange += nearColor(shot.pixel(x, y), qRgb(236, 142, 36), 60);
    qInfo("joint pixels %d", orange);
    QVERIFY2(orange > 30, "no joints drawn");
    // The workspace hull is meshed (in the background); a software rasteriser gets one of at
    // most 4,000 triangles from a coarser sample of the 10 mm grid.
    QTRY_VERIFY_WITH_TIMEOUT(view.workspaceTriangles() > 0, 20000);
    qInfo("workspace hull: %zu triangles (software rendering: %d)", view.workspaceTriangles(),
          int(view.softwareRendering()));
    if (view.softwareRendering())
        QVERIFY(view.workspaceTriangles() <= 4000);
    else
        QVERIFY(view.workspaceTriangles() > 4000);

    // Zoomed on the program from the front, under the platform: the feeds' colour and the
    // highlighted line are there.
    view.setViewPreset(MachineView3D::ViewPreset::Front);
    view.zoomToFit(MachineView3D::FitTarget::Program);
    const QRgb highlightColor = qRgb(255, 240, 150);
    int highlight = 0;
    QImage before = shot;
    shot = screenshotUntil(shotPath, [&](const QImage &image) {
        if (image == before)
            return false; // not drawn from the new camera yet
        const QRect rect = viewRect.intersected(image.rect());
        stats = analyse(image, rect, background);
        highlight = countColor(image, rect, highlightColor, 30);
        return stats.pathPixels > 200 && highlight > 50;
    });
    qInfo("program: path pixels %d, highlight pixels %d", stats.pathPixels, highlight);
    QVERIFY2(stats.pathPixels > 200, "the tool path's colour is missing");
    QVERIFY2(highlight > 50, "the highlighted line is missing");

    // Clicking the highlighted line picks it (lines 12-14 run over the same chords). The line
    // runs along X: look for a horizontal run of its colour (not the tool's reflections).
    QPoint onLine(-1, -1);
    for (int y = viewRect.top(); y <= viewRect.bottom() && onLine.x() < 0; ++y) {
        int run = 0;
        for (int x = viewRect.left(); x <= viewRect.right(); ++x) {
            run = nearColor(shot.pixel(x, y), qRgb(255, 240, 150), 30) ? run + 1 : 0;
            if (run == 20) {
                onLine = QPoint(x - 10, y) - viewRect.topLeft();
                break;
            }
        }
    }
    QVERIFY(onLine.x() >= 0);
    const std::uint32_t under = view.lineAt(onLine);
    qInfo("line under the highlight at (%d, %d): %u", onLine.x(), onLine.y(), under);
    QVERIFY(under >= 12 && under <= 14);
    QWindow *scene = nullptr;
    for (QWindow *w : QGuiApplication::allWindows())
        if (w->inherits("Qt3DExtras::Qt3DWindow"))
            scene = w;
    QVERIFY(scene);
    QSignalSpy picked(&view, &MachineView3D::linePicked);
    QTest::mouseClick(scene, Qt::LeftButton, {}, scene->mapFromGlobal(view.mapToGlobal(onLine)));
    QCOMPARE(picked.count(), 1);
    QCOMPARE(picked.front().front().value<std::uint32_t>(), under);

    // From the top the platform hides the path: the dim x-ray pass still shows it.
    view.setViewPreset(MachineView3D::ViewPreset::Top);
    view.zoomToFit(MachineView3D::FitTarget::Program);
    int xray = 0;
    before = shot;
    shot = screenshotUntil(shotPath, [&](const QImage &image) {
        if (image == before)
            return false;
        xray = countColor(image, viewRect.intersected(image.rect()), qRgb(44, 90, 131), 14);
        return xray > 100;
    });
    qInfo("top view: x-ray path pixels %d", xray);
    QVERIFY2(xray > 100, "the path is not seen through the platform");

    // Moving the platform changes the picture (transforms update without a rebuild).
    view.setViewPreset(MachineView3D::ViewPreset::Iso);
    view.zoomToFit(MachineView3D::FitTarget::Machine);
    shot = changedScreenshot(shotPath, shot);
    Pose low = machine.home;
    low.position.z() -= 120.0;
    low.angles.x() = degToRad(10.0);
    view.resetToPose(low);
    const auto changedPixels = [&](const QImage &moved) {
        long changed = 0;
        for (int y = viewRect.top(); y <= viewRect.bottom(); y += 2)
            for (int x = viewRect.left(); x <= viewRect.right(); x += 2)
                changed += !nearColor(shot.pixel(x, y), moved.pixel(x, y), 10);
        return changed;
    };
    long changed = 0;
    const QImage moved
        = screenshotUntil(m_dir.filePath(QStringLiteral("moved.png")), [&](const QImage &image) {
              changed = changedPixels(image);
              return changed > 2000;
          });
    QVERIFY(!moved.isNull());
    qInfo("pixels changed by moving the platform: %ld", changed);
    QVERIFY(changed > 2000);

    // The picture for the documentation: the hexapod from the front, a little to the left,
    // half-way through the program.
    view.resetToPose(planned.pose);
    view.setSample(sample);
    view.setCamera(-105.0f, 11.0f, QVector3D(0.0f, 0.0f, 650.0f), 2350.0f);
    // HEXAMILL_VIEW3D_CAMERA="azimuth,elevation,x,y,z,distance" overrides that camera.
    const QList<QByteArray> camera = qgetenv("HEXAMILL_VIEW3D_CAMERA").split(',');
    if (camera.size() == 6)
        view.setCamera(camera[0].toFloat(), camera[1].toFloat(),
                       QVector3D(camera[2].toFloat(), camera[3].toFloat(), camera[4].toFloat()),
                       camera[5].toFloat());
    shot = changedScreenshot(shotPath, moved);
    stats = analyse(shot, viewRect.intersected(shot.rect()), background);
    QVERIFY(stats.centreForeground > 0.25);
    const QByteArray keep = qgetenv("HEXAMILL_VIEW3D_SCREENSHOT");
    if (!keep.isEmpty())
        QVERIFY(shot.copy(viewRect).save(QString::fromLocal8Bit(keep)));
}

void TestView3DRender::hugePathIsDrawnAtALevel()
{
    // A spiral of 6000 short moves drawn with a cap of 1500 vertices: a level of detail, built
    // in the background, rebuilt when the camera moves far enough, drawn on the screen.
    std::string text = "G21 G90 G64\nG0 X20 Y0 Z400\n";
    for (int i = 0; i <= 6000; ++i) {
        const double r = 20.0 + i * 0.01, a = i * 0.05;
        text += "G1 X" + std::to_string(r * std::cos(a)) + " Y" + std::to_string(r * std::sin(a))
                + " Z" + std::to_string(400.0 + i * 0.002) + " F3000\n";
    }
    text += "M30\n";
    const MachineModel &machine = defaultMachine();
    gcode::ParseOptions parseOptions = validate::parseOptionsFor(machine);
    parseOptions.fileName = "spiral.nc";
    auto program = std::make_shared<gcode::Program>(gcode::parseProgram(text, parseOptions));
    validate::ValidateOptions options;
    options.threads = 2;
    const auto [trajectory, report] = validate::validateProgram(program, machine, options);
    QVERIFY(trajectory);

    MachineView3D view;
    view.setWindowFlag(Qt::FramelessWindowHint);
    view.setGeometry(0, 0, 1280, 800);
    view.setMaxDrawnVertices(1500);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy levels(&view, &MachineView3D::pathLevelChanged);
    view.setTrajectory(trajectory, report.pieceStrokeMargin);
    QTRY_VERIFY_WITH_TIMEOUT(view.isPathReady(), 20000);
    MachineView3D::PathDisplay shown = view.pathDisplay();
    QVERIFY(shown.fullVertices > 6000);
    QVERIFY(shown.simplified);
    QVERIFY(shown.drawnVertices <= 1500);

    // Framed: the spiral's points are a few pixels apart, so the cap decides the tolerance.
    view.setViewPreset(MachineView3D::ViewPreset::Iso);
    view.zoomToFit(MachineView3D::FitTarget::Program);
    QTest::qWait(400); // the debounce and, if due, a rebuild
    QTRY_VERIFY_WITH_TIMEOUT(view.pathDisplay().capped, 10000);
    shown = view.pathDisplay();
    qInfo("framed: %zu of %zu vertices, %.4f mm = %.2f px", shown.drawnVertices, shown.fullVertices,
          shown.toleranceMm, shown.errorPx());
    QVERIFY(shown.drawnVertices <= 1500);
    const QRect viewRect(view.mapToGlobal(QPoint(0, 0)), view.size());
    const QRgb background = qRgb(30, 34, 42);
    ImageStats stats;
    const QImage shot
        = screenshotUntil(m_dir.filePath(QStringLiteral("lod.png")), [&](const QImage &image) {
              stats = analyse(image, viewRect.intersected(image.rect()), background);
              return stats.pathPixels > 1000;
          });
    qInfo("level of detail: path pixels %d", stats.pathPixels);
    QVERIFY2(stats.pathPixels > 1000, "the simplified path is not drawn");

    // Far away: a pixel is large, the cap no longer binds and the bound is within a pixel.
    const int before = int(levels.count());
    view.setCamera(-112.0f, 24.0f, QVector3D(0.0f, 0.0f, 400.0f), 40000.0f);
    QTRY_VERIFY_WITH_TIMEOUT(levels.count() > before && !view.pathDisplay().capped, 10000);
    shown = view.pathDisplay();
    qInfo("far: %zu of %zu vertices, %.4f mm = %.2f px", shown.drawnVertices, shown.fullVertices,
          shown.toleranceMm, shown.errorPx());
    QVERIFY(shown.errorPx() <= 1.0);
    QVERIFY(shown.drawnVertices < 1500);

    // Mesa's llvmpipe draws here: while the operator turns the view, a coarser level (a
    // quarter of the cap) is drawn; when the camera rests, the level drawn at rest is back.
    QVERIFY(view.softwareRendering() || !qEnvironmentVariableIsEmpty("HEXAMILL_SOFTWARE_GL"));
    if (!view.softwareRendering())
        return;
    view.setCamera(-112.0f, 24.0f, QVector3D(0.0f, 0.0f, 400.0f), 600.0f);
    QTRY_VERIFY_WITH_TIMEOUT(view.pathDisplay().capped, 10000);
    const std::size_t atRest = view.pathDisplay().drawnVertices;
    QVERIFY(atRest > 375);
    QWindow *scene = nullptr;
    for (QWindow *w : QGuiApplication::allWindows())
        if (w->inherits("Qt3DExtras::Qt3DWindow"))
            scene = w;
    QVERIFY(scene);
    const QPoint centre(scene->width() / 2, scene->height() / 2);
    QTest::mousePress(scene, Qt::LeftButton, {}, centre);
    for (int i = 1; i <= 10; ++i)
        QTest::mouseMove(scene, centre + QPoint(3 * i, 0), 5);
    shown = view.pathDisplay();
    qInfo("moving: %zu of %zu vertices (at rest %zu)", shown.drawnVertices, shown.fullVertices,
          atRest);
    QVERIFY(shown.drawnVertices <= 375);
    QTest::mouseRelease(scene, Qt::LeftButton, {}, centre + QPoint(30, 0));
    QTRY_VERIFY_WITH_TIMEOUT(view.pathDisplay().drawnVertices > 375, 5000);
}

QTEST_MAIN(TestView3DRender)
#include "tst_view3d_render.moc"
