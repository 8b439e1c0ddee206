#include "ui/view3d/machine_view3d.h"

#include "ui/analysis.h"
#include "ui/view3d/gl_probe.h"
#include "ui/view3d/machine_scene.h"
#include "ui/view3d/orbit_camera.h"
#include "ui/view3d/path_entity.h"
#include "ui/view3d/path_geometry.h"
#include "ui/view3d/path_lod.h"
#include "ui/view3d/scene_nodes.h"
#include "ui/view3d/stock_entity.h"
#include "ui/view3d/workspace_entity.h"

#include <QCoreApplication>
#include <QEvent>
#include <QFutureWatcher>
#include <QLabel>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <Qt3DCore/QEntity>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QFilterKey>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QLayerFilter>
#include <Qt3DRender/QNoDraw>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QSortPolicy>
#include <Qt3DRender/QTechniqueFilter>
#include <Qt3DRender/QViewport>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace hexamill::ui {

/// A built path: its geometry and, when it is too large to draw whole, its level-of-detail
/// index and the level to draw first.
struct BuiltPath
{
    std::shared_ptr<const PathGeometry> geometry;
    std::shared_ptr<const PathLod> lod;
    std::shared_ptr<const PathLevel> level;  ///< null: the whole path is drawn
    std::shared_ptr<const PathLevel> motion; ///< drawn while the camera moves (or null)
};

/// How much is drawn: the vertex caps of the levels and the limits of the extra passes.
struct DrawBudget
{
    std::size_t maxVertices = kLodDefaultMaxVertices; ///< the level drawn at rest
    std::size_t motionVertices = 0;                   ///< the level drawn while moving; 0: none
};

namespace {

/// Programs with more pieces than this get their path built in the background.
constexpr std::size_t kSyncBuildPieces = 50'000;
/// Quiet time after a camera change before the level of detail is checked [ms].
constexpr int kLodDebounceMs = 120;
/// With a software rasteriser (softwareOpenGL()): the most vertices drawn at rest and while
/// the camera moves, and the most drawn with the feeds' extra passes and the x-ray pass.
/// Every frame is drawn on the GUI thread (Qt 6's Qt3D renders synchronously after its jobs);
/// under Mesa's llvmpipe on 2 cores a pass costs ~1.5 µs per vertex, the machine ~30 ms.
constexpr std::size_t kSoftwareMaxVertices = 30'000;
constexpr std::size_t kSoftwareMotionVertices = 8'000;
constexpr std::size_t kSoftwareThickFeedVertices = 4'000;
constexpr std::size_t kSoftwareXrayVertices = 4'000;
/// With a software rasteriser: the most triangles of the workspace hull. The analysis's grid
/// (~1.6 M points) gives a hull whose translucent frame costs ~140 ms under llvmpipe; this one
/// is meshed from the grid sampled every few points (buildWorkspaceMesh()), off the GUI thread.
constexpr std::size_t kSoftwareHullTriangles = 4'000;
/// Mouse travel below which a press-release is a click, not a drag [px].
constexpr int kClickSlopPx = 4;
/// How near the cursor a path point must be to be picked [px].
constexpr double kPickTolerancePx = 6.0;

const QColor kBackground(30, 34, 42);

/// Why there is no 3D view, in the language of the user interface.
QString translatedUnavailableReason()
{
    return QCoreApplication::translate("hexamill::ui::MachineView3D", openGLUnavailableReason());
}

std::size_t vertexCount(const PathGeometry &g)
{
    return g.rapids.vertexCount() + g.feeds.vertexCount();
}

/// Whether `geometry` needs a level-of-detail index with `budget`.
bool needsLevels(const PathGeometry &g, const DrawBudget &budget)
{
    const std::size_t n = vertexCount(g);
    return n > budget.maxVertices || (budget.motionVertices > 0 && n > budget.motionVertices);
}

/// The levels of `geometry` for a request: the one drawn at rest (null when the whole path
/// fits the budget) and the one drawn while moving (null without a motion budget).
void buildLevels(const PathGeometry &g, const PathLod &lod, double requestMm,
                 const DrawBudget &budget, BuiltPath &out)
{
    out.level = vertexCount(g) > budget.maxVertices ? std::make_shared<const PathLevel>(
                    buildPathLevel(g, lod.rapids, lod.feeds, requestMm, budget.maxVertices))
                                                    : nullptr;
    out.motion = budget.motionVertices > 0 && vertexCount(g) > budget.motionVertices
                     ? std::make_shared<const PathLevel>(
                         buildPathLevel(g, lod.rapids, lod.feeds, requestMm, budget.motionVertices))
                     : nullptr;
}

/// `geometry` as it is drawn: whole within the budget, else at the level `view` asks for.
/// The heavy part of a huge path (off the GUI thread).
BuiltPath withLevelOfDetail(std::shared_ptr<const PathGeometry> geometry, const LodView &view,
                            const DrawBudget &budget)
{
    BuiltPath out{std::move(geometry), nullptr, nullptr, nullptr};
    const PathGeometry &g = *out.geometry;
    if (!needsLevels(g, budget))
        return out;
    auto lod = std::make_shared<PathLod>();
    lod->rapids = buildPathLodIndex(g.rapids);
    lod->feeds = buildPathLodIndex(g.feeds);
    buildLevels(g, *lod, lodRequest(g, view), budget, out);
    out.lod = std::move(lod);
    return out;
}

} // namespace

/// Everything of the view; the Qt3D members are null when the placeholder is shown.
class MachineView3D::Private : public QObject
{
public:
    explicit Private(MachineView3D *view)
        : q(view)
    {}

    void createScene();
    Qt3DRender::QFrameGraphNode *createFrameGraph();
    void addLight(const QVector3D &direction, float intensity);
    void applyCamera();
    void buildPath();
    void dropBuilds();
    void startBuild(std::function<BuiltPath()> job);
    void showPath(const BuiltPath &built);
    LodView lodView() const;
    void checkLevel();
    void cameraMoving();
    void cameraResting();
    DrawBudget budget() const;
    void updateToolOffset(std::size_t piece);
    bool eventFilter(QObject *watched, QEvent *event) override;
    std::uint32_t pick(const QPoint &pos) const;

    MachineView3D *q;
    MachineModel machine = defaultMachine();
    Pose pose = defaultMachine().home;
    std::shared_ptr<const motion::Trajectory> trajectory;
    std::vector<float> margins;
    std::shared_ptr<const PathGeometry> geometry;
    std::uint32_t highlighted = 0;
    bool workspaceShown = true, envelopeShown = true, pathReady = true;
    std::size_t pieceHint = 0;
    int generation = 0;
    QFutureWatcher<BuiltPath> *watcher = nullptr;
    /// The level-of-detail index of a huge path (null: drawn whole), the level being rebuilt
    /// and whether the view changed again meanwhile.
    std::shared_ptr<const PathLod> lod;
    /// The levels drawn at rest (null: the whole path) and while the camera moves (null:
    /// none), and whether the latter is drawn now.
    std::shared_ptr<const PathLevel> restLevel, motionLevel;
    bool moving = false;
    QFutureWatcher<BuiltPath> *levelWatcher = nullptr;
    bool levelPending = false;
    QTimer *lodTimer = nullptr;
    /// A software rasteriser draws (softwareOpenGL()): less is drawn, see DrawBudget.
    bool software = false;
    std::size_t maxDrawn = kLodDefaultMaxVertices;
    QLabel *softwareNote = nullptr;
    /// The workspace shown (its mesh is rebuilt only when it changes) and the build of a
    /// large one's mesh off the GUI thread.
    std::shared_ptr<const validate::Workspace> shownWorkspace;
    int workspaceGeneration = 0;

    QLabel *placeholder = nullptr;
    Qt3DExtras::Qt3DWindow *window = nullptr;
    QWidget *container = nullptr;
    Qt3DCore::QEntity *root = nullptr;
    Qt3DRender::QLayer *transparentLayer = nullptr, *xrayLayer = nullptr, *overlayLayer = nullptr;
    MachineScene *scene = nullptr;
    PathEntity *path = nullptr;
    WorkspaceEntity *workspace = nullptr;
    StockEntity *stock = nullptr;
    bool stockShown = true;
    OrbitCamera orbit;

    QPoint pressPos, lastPos;
    Qt::MouseButton pressButton = Qt::NoButton;
    bool dragging = false;
};

MachineView3D::MachineView3D(QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<Private>(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    if (openGLAvailable()) {
        d->createScene();
        layout->addWidget(d->container, 1);
        if (d->software) {
            // The operator should know why the path looks thin and simplified.
            d->softwareNote = new QLabel(
                tr("Software OpenGL (%1): the tool path is drawn simplified and one pixel thin; "
                   "while the view moves, coarser and without the workspace.")
                    .arg(openGLRenderer().section(QLatin1Char(' '), 0, 0)),
                this);
            d->softwareNote->setObjectName(QStringLiteral("view3dSoftwareNote"));
            d->softwareNote->setWordWrap(true);
            d->softwareNote->setContentsMargins(6, 2, 6, 2);
            layout->addWidget(d->softwareNote);
        }
    } else {
        // The reason is marked with QT_TRANSLATE_NOOP in glprobe.cpp; changeEvent() retranslates.
        d->placeholder = new QLabel(translatedUnavailableReason(), this);
        d->placeholder->setAlignment(Qt::AlignCenter);
        d->placeholder->setWordWrap(true);
        d->placeholder->setObjectName(QStringLiteral("view3dPlaceholder"));
        d->placeholder->setAutoFillBackground(true);
        QPalette palette = d->placeholder->palette();
        palette.setColor(QPalette::Window, kBackground);
        palette.setColor(QPalette::WindowText, QColor(200, 205, 215));
        d->placeholder->setPalette(palette);
        layout->addWidget(d->placeholder);
    }
    setMinimumSize(200, 150);
}

void MachineView3D::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange && d->placeholder)
        d->placeholder->setText(translatedUnavailableReason());
    QWidget::changeEvent(event);
}

MachineView3D::~MachineView3D()
{
    if (d->watcher)
        d->watcher->disconnect();
    if (d->levelWatcher)
        d->levelWatcher->disconnect();
}

bool MachineView3D::openGLAvailable()
{
    return hexamill::ui::openGLAvailable();
}

bool MachineView3D::hasScene() const
{
    return d->scene != nullptr;
}

void MachineView3D::Private::createScene()
{
    const bool openGLRenderer = qgetenv("QT3D_RENDERER") == "opengl";
    window = new Qt3DExtras::Qt3DWindow(nullptr, openGLRenderer ? Qt3DRender::API::OpenGL
                                                                : Qt3DRender::API::RHI);
    software = softwareOpenGL();
    if (software) {
        // Qt3DWindow asks for 4x multisampling (for its window and, as the default format,
        // for the context Qt3D creates): a software rasteriser pays for every sample.
        QSurfaceFormat format = window->format();
        format.setSamples(0);
        window->setFormat(format);
        QSurfaceFormat::setDefaultFormat(format);
        maxDrawn = kSoftwareMaxVertices;
    }
    root = new Qt3DCore::QEntity;
    transparentLayer = new Qt3DRender::QLayer(root);
    xrayLayer = new Qt3DRender::QLayer(root);
    overlayLayer = new Qt3DRender::QLayer(root);
    window->setActiveFrameGraph(createFrameGraph());
    window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    addLight(QVector3D(-0.35f, 0.55f, -0.75f), 0.8f);
    addLight(QVector3D(0.6f, 0.35f, -0.25f), 0.35f);
    addLight(QVector3D(-0.2f, -0.7f, 0.35f), 0.25f);

    scene = new MachineScene(machine, root);
    scene->setPose(pose);
    path = new PathEntity(xrayLayer, overlayLayer, root);
    if (software)
        path->setPassLimits(kSoftwareThickFeedVertices, kSoftwareXrayVertices);
    workspace = new WorkspaceEntity(transparentLayer, root);
    stock = new StockEntity(transparentLayer, root);

    window->setRootEntity(root);
    window->installEventFilter(this);
    container = QWidget::createWindowContainer(window, q);
    container->setFocusPolicy(Qt::StrongFocus);
    container->setMinimumSize(160, 120);

    lodTimer = new QTimer(this);
    lodTimer->setSingleShot(true);
    lodTimer->setInterval(kLodDebounceMs);
    connect(lodTimer, &QTimer::timeout, this, [this] { cameraResting(); });

    orbit.setAngles(-112.0f, 24.0f);
    const auto [lo, hi] = scene->bounds();
    orbit.fit(toQt(lo), toQt(hi));
    applyCamera();
}

Qt3DRender::QFrameGraphNode *MachineView3D::Private::createFrameGraph()
{
    auto *surface = new Qt3DRender::QRenderSurfaceSelector;
    surface->setSurface(window);
    auto *viewport = new Qt3DRender::QViewport(surface);
    auto *techniques = new Qt3DRender::QTechniqueFilter(viewport);
    auto *forward = new Qt3DRender::QFilterKey(techniques);
    forward->setName(QStringLiteral("renderingStyle"));
    forward->setValue(QStringLiteral("forward"));
    techniques->addMatch(forward);
    auto *cameraSelector = new Qt3DRender::QCameraSelector(techniques);
    cameraSelector->setCamera(window->camera());

    auto *clear = new Qt3DRender::QClearBuffers(cameraSelector);
    clear->setBuffers(Qt3DRender::QClearBuffers::ColorDepthBuffer);
    clear->setClearColor(kBackground);
    new Qt3DRender::QNoDraw(clear);
    // Opaque first, then the translucent workspace back to front, then the dim x-ray path
    // and the overlay (the highlighted line), whose materials ignore depth. No depth clear in
    // between: with the RHI renderer a clear-only pass also clears the colour.
    auto *opaque = new Qt3DRender::QLayerFilter(cameraSelector);
    opaque->addLayer(transparentLayer);
    opaque->addLayer(xrayLayer);
    opaque->addLayer(overlayLayer);
    opaque->setFilterMode(Qt3DRender::QLayerFilter::DiscardAnyMatchingLayers);
    auto *transparent = new Qt3DRender::QLayerFilter(cameraSelector);
    transparent->addLayer(transparentLayer);
    auto *sort = new Qt3DRender::QSortPolicy(transparent);
    sort->setSortTypes(
        QList<Qt3DRender::QSortPolicy::SortType>{Qt3DRender::QSortPolicy::BackToFront});
    auto *xray = new Qt3DRender::QLayerFilter(cameraSelector);
    xray->addLayer(xrayLayer);
    auto *overlay = new Qt3DRender::QLayerFilter(cameraSelector);
    overlay->addLayer(overlayLayer);
    return surface;
}

void MachineView3D::Private::addLight(const QVector3D &direction, float intensity)
{
    auto *entity = new Qt3DCore::QEntity(root);
    auto *light = new Qt3DRender::QDirectionalLight(entity);
    light->setWorldDirection(direction.normalized());
    light->setIntensity(intensity);
    light->setColor(QColor(255, 252, 246));
    entity->addComponent(light);
}

void MachineView3D::Private::applyCamera()
{
    if (!window)
        return;
    const QSize size = window->size();
    if (!size.isEmpty())
        orbit.setAspectRatio(float(size.width()) / float(size.height()));
    Qt3DRender::QCamera *camera = window->camera();
    camera->lens()->setPerspectiveProjection(orbit.fieldOfViewDeg(), orbit.aspectRatio(),
                                             orbit.nearPlane(), orbit.farPlane());
    camera->setUpVector(orbit.upVector());
    camera->setPosition(orbit.position());
    camera->setViewCenter(orbit.target());
    path->setDashLength(std::max(1.5f, orbit.distance() * 0.004f));
    if (!size.isEmpty())
        path->setViewportSize(size);
    if (lod || moving)
        lodTimer->start(); // (restarted by every move of a drag: checked when it pauses)
}

void MachineView3D::setMachine(const MachineModel &machine)
{
    d->machine = machine;
    d->machine.update();
    if (d->scene)
        d->scene->setMachine(d->machine);
}

void MachineView3D::setTrajectory(std::shared_ptr<const motion::Trajectory> trajectory,
                                  std::vector<float> pieceStrokeMargin)
{
    d->trajectory = std::move(trajectory);
    d->margins = std::move(pieceStrokeMargin);
    d->pieceHint = 0;
    d->buildPath();
}

void MachineView3D::Private::buildPath()
{
    ++generation;
    dropBuilds();
    lod.reset();
    if (!scene) {
        geometry.reset();
        pathReady = true;
        return;
    }
    if (!trajectory) {
        showPath({});
        return;
    }
    const LodView view = lodView();
    const DrawBudget b = budget();
    if (trajectory->pieces().size() <= kSyncBuildPieces) {
        auto built = std::make_shared<const PathGeometry>(buildPathGeometry(*trajectory, margins));
        if (!needsLevels(*built, b)) {
            showPath({std::move(built), nullptr, nullptr, nullptr});
            return;
        }
        // Few pieces but many chords: only the level of detail goes to the background.
        startBuild([built, view, b] {
            lowerBackgroundThreadPriority();
            return withLevelOfDetail(built, view, b);
        });
        return;
    }
    startBuild([trajectory = trajectory, margins = margins, view, b] {
        lowerBackgroundThreadPriority();
        return withLevelOfDetail(
            std::make_shared<const PathGeometry>(buildPathGeometry(*trajectory, margins)), view, b);
    });
}

void MachineView3D::Private::dropBuilds()
{
    // Builds still running: their results are dropped, their watchers go.
    if (watcher) {
        watcher->disconnect();
        watcher->deleteLater();
        watcher = nullptr;
    }
    if (levelWatcher) {
        levelWatcher->disconnect();
        levelWatcher->deleteLater();
        levelWatcher = nullptr;
    }
    levelPending = false;
    if (moving && workspace)
        workspace->setShown(workspaceShown);
    moving = false;
    restLevel.reset();
    motionLevel.reset();
    if (lodTimer)
        lodTimer->stop();
}

void MachineView3D::Private::startBuild(std::function<BuiltPath()> job)
{
    pathReady = false;
    watcher = new QFutureWatcher<BuiltPath>(q);
    const int id = generation;
    connect(watcher, &QFutureWatcherBase::finished, q, [this, id, w = watcher] {
        w->deleteLater();
        if (watcher == w)
            watcher = nullptr; // (the destructor and the next build must not touch it)
        if (id == generation)
            showPath(w->result());
    });
    watcher->setFuture(QtConcurrent::run(std::move(job)));
}

void MachineView3D::Private::showPath(const BuiltPath &built)
{
    geometry = built.geometry;
    lod = built.lod;
    restLevel = built.level;
    motionLevel = built.motion;
    moving = false;
    path->setGeometry(geometry, built.level);
    path->setHighlightedLine(highlighted);
    path->setExecutedDistance(-1.0);
    path->setMarker(pose.position, geometry && !geometry->empty());
    if (trajectory && !trajectory->pieces().empty())
        updateToolOffset(0);
    pathReady = true;
    emit q->pathReady();
    if (lod)
        lodTimer->start(); // the camera may have moved while the level was built
}

LodView MachineView3D::Private::lodView() const
{
    LodView v;
    v.view = toEigen(orbit.viewMatrix());
    v.fovYDeg = orbit.fieldOfViewDeg();
    // Device pixels: a pixel of a high-DPI screen is smaller.
    v.heightPx
        = window && window->height() > 0 ? window->height() * window->devicePixelRatio() : 800.0;
    v.nearPlane = orbit.nearPlane();
    return v;
}

DrawBudget MachineView3D::Private::budget() const
{
    DrawBudget b;
    b.maxVertices = maxDrawn;
    if (software)
        b.motionVertices = std::min(kSoftwareMotionVertices, maxDrawn / 4);
    return b;
}

void MachineView3D::Private::cameraMoving()
{
    // A software rasteriser: while the operator turns the view, a coarser level of the path
    // and no workspace (its translucent hull of ~10^5 triangles costs more than the rest of
    // the scene), so that each frame blocks the GUI thread for less. cameraResting() brings
    // both back.
    if (!software || moving || !path)
        return;
    moving = true;
    if (motionLevel)
        path->setLevel(motionLevel);
    workspace->setShown(false);
}

void MachineView3D::Private::cameraResting()
{
    if (moving && pressButton != Qt::NoButton) {
        // Still dragging, only slower than the debounce (a software frame can take longer):
        // the level drawn at rest comes back at the release, not between two moves.
        lodTimer->start();
        return;
    }
    if (moving) {
        moving = false;
        if (motionLevel)
            path->setLevel(restLevel);
        workspace->setShown(workspaceShown);
    }
    checkLevel();
}

void MachineView3D::Private::checkLevel()
{
    if (!lod || !geometry)
        return;
    if (levelWatcher) {
        levelPending = true; // checked again when the running build is in
        return;
    }
    const DrawBudget b = budget();
    const double request = lodRequest(*geometry, lodView());
    // The level that decides: the one drawn at rest, else (the whole path drawn at rest) the
    // one drawn while moving.
    const PathLevel *decides = restLevel ? restLevel.get() : motionLevel.get();
    if (!decides)
        return;
    const double wanted = lodTolerance(lod->rapids, lod->feeds, request,
                                       restLevel ? b.maxVertices : b.motionVertices);
    if (!lodLevelStale(decides->toleranceMm, wanted))
        return;
    levelWatcher = new QFutureWatcher<BuiltPath>(q);
    const int id = generation;
    connect(levelWatcher, &QFutureWatcherBase::finished, q, [this, id, w = levelWatcher] {
        w->deleteLater();
        if (levelWatcher == w)
            levelWatcher = nullptr;
        if (id != generation)
            return;
        const BuiltPath built = w->result();
        restLevel = built.level;
        motionLevel = built.motion;
        path->setLevel(moving && motionLevel ? motionLevel : restLevel);
        emit q->pathLevelChanged();
        if (levelPending) {
            levelPending = false;
            checkLevel();
        }
    });
    levelWatcher->setFuture(QtConcurrent::run([g = geometry, lod = lod, request, b]() -> BuiltPath {
        lowerBackgroundThreadPriority();
        BuiltPath out{g, lod, nullptr, nullptr};
        buildLevels(*g, *lod, request, b, out);
        return out;
    }));
}

void MachineView3D::setMaxDrawnVertices(std::size_t vertices)
{
    d->maxDrawn = std::max<std::size_t>(vertices, 16);
    if (d->trajectory)
        d->buildPath();
}

bool MachineView3D::softwareRendering() const
{
    return d->software;
}

std::size_t MachineView3D::workspaceTriangles() const
{
    return d->workspace ? d->workspace->triangleCount() : 0;
}

MachineView3D::PathDisplay MachineView3D::pathDisplay() const
{
    PathDisplay out;
    if (!d->geometry || !d->path)
        return out;
    out.fullVertices = d->geometry->rapids.vertexCount() + d->geometry->feeds.vertexCount();
    out.drawnVertices = d->path->drawnVertexCount();
    out.pixelMm = lodRequest(*d->geometry, d->lodView()) / kLodPixelFraction;
    if (const PathLevel *level = d->path->level()) {
        out.simplified = true;
        out.toleranceMm = level->toleranceMm;
        out.capped = level->capped;
    }
    return out;
}

void MachineView3D::Private::updateToolOffset(std::size_t piece)
{
    if (!trajectory || piece >= trajectory->pieces().size())
        return;
    const std::uint16_t tool = trajectory->pieces()[piece].tool;
    if (tool < trajectory->toolOffsets().size())
        scene->setToolOffset(trajectory->toolOffsets()[tool]);
}

bool MachineView3D::isPathReady() const
{
    return d->pathReady;
}

void MachineView3D::setSample(const control::ControlSample &sample)
{
    d->pose = sample.poseActual;
    if (!d->scene)
        return;
    if (d->trajectory && d->geometry) {
        const double distance
            = d->geometry->distanceAt(*d->trajectory, sample.plannedTime, &d->pieceHint);
        d->updateToolOffset(d->pieceHint);
        d->path->setExecutedDistance(distance);
    }
    d->scene->setPose(sample.poseActual);
    d->path->setMarker(sample.poseDesired.position, d->geometry && !d->geometry->empty());
}

Pose MachineView3D::pose() const
{
    return d->pose;
}

void MachineView3D::resetToPose(const Pose &pose)
{
    d->pose = pose;
    d->pieceHint = 0;
    if (!d->scene)
        return;
    if (d->trajectory && !d->trajectory->pieces().empty())
        d->updateToolOffset(0);
    else
        d->scene->setToolOffset(d->machine.toolOffset);
    d->scene->setPose(pose);
    d->path->setExecutedDistance(-1.0);
    d->path->setMarker(pose.position, d->geometry && !d->geometry->empty());
}

void MachineView3D::setHighlightedLine(std::uint32_t line)
{
    d->highlighted = line;
    if (d->path)
        d->path->setHighlightedLine(line);
}

void MachineView3D::setWorkspace(const validate::Workspace &workspace)
{
    if (d->workspace)
        setWorkspace(std::make_shared<const validate::Workspace>(workspace));
}

void MachineView3D::setWorkspace(std::shared_ptr<const validate::Workspace> workspace)
{
    if (!d->workspace || !workspace)
        return;
    // Every analysis brings the machine's workspace along; it changes with the machine only.
    const auto &shown = d->shownWorkspace;
    if (shown
        && (shown == workspace
            || (shown->nx == workspace->nx && shown->ny == workspace->ny
                && shown->nz == workspace->nz && shown->stepMm == workspace->stepMm
                && shown->origin == workspace->origin && shown->margin == workspace->margin)))
        return;
    // Held, not copied: the analysis's grid has ~1.6 M points (two copies cost the GUI thread
    // ~0.3 s as the result came in).
    d->shownWorkspace = workspace;
    const int job = ++d->workspaceGeneration;
    // A tiny grid is meshed at once; a larger one in the background.
    const std::size_t maxTriangles = d->software ? kSoftwareHullTriangles : 0;
    if (workspace->margin.size() <= 2000) {
        d->workspace->setMesh(buildWorkspaceMesh(*workspace, 0.0, maxTriangles));
        return;
    }
    auto *watcher = new QFutureWatcher<std::shared_ptr<const WorkspaceMesh>>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, job, watcher] {
        watcher->deleteLater();
        if (job == d->workspaceGeneration && d->workspace)
            d->workspace->setMesh(*watcher->result());
    });
    watcher->setFuture(
        QtConcurrent::run([workspace, maxTriangles]() -> std::shared_ptr<const WorkspaceMesh> {
            lowerBackgroundThreadPriority();
            return std::make_shared<const WorkspaceMesh>(
                buildWorkspaceMesh(*workspace, 0.0, maxTriangles));
        }));
}

void MachineView3D::setWorkspaceVisible(bool visible)
{
    d->workspaceShown = visible;
    if (d->workspace && !d->moving)
        d->workspace->setShown(visible);
}

void MachineView3D::setEnvelopeVisible(bool visible)
{
    d->envelopeShown = visible;
    if (d->path)
        d->path->setEnvelopeVisible(visible);
}

void MachineView3D::setStock(const std::optional<validate::StockBox> &stock,
                             const validate::StockFrame &frame)
{
    if (d->stock)
        d->stock->setStock(stock, frame);
}

void MachineView3D::setStockVisible(bool visible)
{
    d->stockShown = visible;
    if (d->stock)
        d->stock->setShown(visible);
}

double MachineView3D::stockFixtureHeightMm() const
{
    return d->stock ? d->stock->fixtureHeightMm() : 0.0;
}

void MachineView3D::setWorkspaceStyle(WorkspaceStyle style)
{
    if (!d->workspace)
        return;
    switch (style) {
    case WorkspaceStyle::Hull:
        d->workspace->setStyle(WorkspaceEntity::Style::Hull);
        break;
    case WorkspaceStyle::Points:
        d->workspace->setStyle(WorkspaceEntity::Style::Points);
        break;
    case WorkspaceStyle::HullAndPoints:
        d->workspace->setStyle(WorkspaceEntity::Style::HullAndPoints);
        break;
    }
}

void MachineView3D::setViewPreset(ViewPreset preset)
{
    switch (preset) {
    case ViewPreset::Iso: // from the front left and above: no frame post in front of the legs
        d->orbit.setAngles(-112.0f, 24.0f);
        break;
    case ViewPreset::Top:
        d->orbit.setAngles(-90.0f, 90.0f);
        break;
    case ViewPreset::Front: // the operator's view: from −Y, looking along +Y
        d->orbit.setAngles(-90.0f, 6.0f);
        break;
    case ViewPreset::Side: // from +X
        d->orbit.setAngles(0.0f, 6.0f);
        break;
    }
    d->applyCamera();
}

void MachineView3D::zoomToFit(FitTarget target)
{
    if (!d->scene)
        return;
    if (target == FitTarget::Program && d->geometry && !d->geometry->empty()) {
        const Eigen::Vector3f lo = d->geometry->boundsMin, hi = d->geometry->boundsMax;
        // Keep the tool in the picture: it is drawn down to the path from above.
        d->orbit.fit(QVector3D(lo.x(), lo.y(), lo.z()), QVector3D(hi.x(), hi.y(), hi.z()));
    } else {
        const auto [lo, hi] = d->scene->bounds();
        d->orbit.fit(toQt(lo), toQt(hi));
    }
    d->applyCamera();
}

void MachineView3D::showProgram()
{
    if (!d->scene)
        return;
    d->orbit.setAngles(-112.0f, 10.0f);
    if (!d->geometry || d->geometry->empty()) {
        zoomToFit(FitTarget::Machine);
        return;
    }
    // The path and the platform that carries the tool along it: a box around the path grown
    // by the platform's joint radius and raised by the tool offset, so that the camera stays
    // outside the moving parts and the operator sees what moves where.
    const Eigen::Vector3f lo = d->geometry->boundsMin, hi = d->geometry->boundsMax;
    float radius = 0.0f;
    for (const Eigen::Vector3d &t : d->machine.platformJoints)
        radius = std::max(radius, float(t.head<2>().norm()));
    const float lift = float(d->machine.toolOffset.norm()) + radius * 0.25f;
    d->orbit.fit(QVector3D(lo.x() - radius, lo.y() - radius, lo.z()),
                 QVector3D(hi.x() + radius, hi.y() + radius, hi.z() + lift));
    d->applyCamera();
}

void MachineView3D::setCamera(float azimuthDeg, float elevationDeg, const QVector3D &target,
                              float distanceMm)
{
    d->orbit.setAngles(azimuthDeg, elevationDeg);
    d->orbit.setTarget(target);
    d->orbit.setDistance(distanceMm);
    d->applyCamera();
}

MachineView3D::Camera MachineView3D::camera() const
{
    return {d->orbit.azimuthDeg(), d->orbit.elevationDeg(), d->orbit.target(), d->orbit.distance()};
}

std::uint32_t MachineView3D::lineAt(const QPoint &pos) const
{
    if (!d->container)
        return 0;
    return d->pick(d->container->mapFrom(this, pos));
}

std::uint32_t MachineView3D::Private::pick(const QPoint &pos) const
{
    if (!geometry || geometry->empty() || !window)
        return 0;
    const QSize size = window->size();
    OrbitCamera camera = orbit;
    camera.setAspectRatio(float(size.width()) / float(std::max(1, size.height())));
    const PathPick hit = pickPath(*geometry, toEigen(camera.viewProjectionMatrix()), size.width(),
                                  size.height(), pos.x(), pos.y(), kPickTolerancePx);
    return hit.hit ? hit.line : 0;
}

bool MachineView3D::Private::eventFilter(QObject *watched, QEvent *event)
{
    if (watched != window)
        return false;
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *e = static_cast<QMouseEvent *>(event);
        pressPos = lastPos = e->position().toPoint();
        pressButton = e->button();
        dragging = false;
        return true;
    }
    case QEvent::MouseMove: {
        auto *e = static_cast<QMouseEvent *>(event);
        const QPoint p = e->position().toPoint();
        if (e->buttons() == Qt::NoButton)
            return false;
        if (!dragging && (p - pressPos).manhattanLength() < kClickSlopPx)
            return true;
        dragging = true;
        const QPoint delta = p - lastPos;
        lastPos = p;
        const bool pan = (e->buttons() & (Qt::MiddleButton | Qt::RightButton))
                         || (e->modifiers() & Qt::ShiftModifier);
        if (pan)
            orbit.pan(float(delta.x()), float(delta.y()), float(window->height()));
        else
            orbit.orbit(float(delta.x()), float(delta.y()));
        cameraMoving();
        applyCamera();
        return true;
    }
    case QEvent::MouseButtonRelease: {
        auto *e = static_cast<QMouseEvent *>(event);
        if (!dragging && e->button() == Qt::LeftButton && pressButton == Qt::LeftButton) {
            const std::uint32_t line = pick(e->position().toPoint());
            if (line != 0)
                emit q->linePicked(line);
        }
        dragging = false;
        pressButton = Qt::NoButton;
        if (moving)
            lodTimer->start(); // the level drawn at rest after the debounce
        return true;
    }
    case QEvent::MouseButtonDblClick: {
        auto *e = static_cast<QMouseEvent *>(event);
        if (e->button() == Qt::MiddleButton)
            q->zoomToFit(FitTarget::Program);
        return true;
    }
    case QEvent::Wheel: {
        auto *e = static_cast<QWheelEvent *>(event);
        orbit.zoom(float(e->angleDelta().y()) / 120.0f);
        cameraMoving();
        applyCamera();
        return true;
    }
    case QEvent::Resize:
        // Qt3DWindow sets the camera's aspect itself; keep ours (and the pixel offsets) in step.
        QMetaObject::invokeMethod(
            this, [this] { applyCamera(); }, Qt::QueuedConnection);
        return false;
    default:
        return false;
    }
}

} // namespace hexamill::ui
