#include "ui/view3d/path_entity.h"

#include "ui/view3d/scene_nodes.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>

namespace hexamill::ui {

namespace {

/// Above this many feed vertices the feeds are drawn once (1 px) instead of three times.
constexpr std::size_t kThickFeedVertexLimit = 3'000'000;
/// Above this many vertices (both buffers) there is no x-ray pass.
constexpr std::size_t kXrayVertexLimit = 4'000'000;

/// `c` mixed towards the view's background: how the path looks through the machine.
QColor dimmed(const QColor &c)
{
    const QColor background(30, 34, 42);
    constexpr double k = 0.42;
    return QColor::fromRgbF(float(k * c.redF() + (1 - k) * background.redF()),
                            float(k * c.greenF() + (1 - k) * background.greenF()),
                            float(k * c.blueF() + (1 - k) * background.blueF()));
}

void setVertexCount(Qt3DCore::QGeometry *geometry, std::size_t count)
{
    const auto attributes = geometry->attributes();
    for (Qt3DCore::QAttribute *a : attributes)
        a->setCount(uint(count));
}

} // namespace

PathEntity::PathEntity(Qt3DRender::QLayer *xray, Qt3DRender::QLayer *overlay,
                       Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent)
    , m_xrayLayer(xray)
    , m_overlay(overlay)
    , m_thickFeedLimit(kThickFeedVertexLimit)
    , m_xrayLimit(kXrayVertexLimit)
{
    m_feedOffsets = {QPoint(0, 0), QPoint(1, 0), QPoint(0, 1)};
    m_highlightOffsets = {QPoint(0, 0), QPoint(1, 0), QPoint(-1, 0), QPoint(0, 1), QPoint(0, -1)};
    buildLayer(m_rapids, true);
    buildLayer(m_feeds, false);

    m_envelopeBuffer = new Qt3DCore::QBuffer(this);
    m_envelopeGeometry = makePathGeometry(m_envelopeBuffer, 0, this);
    m_envelopeRenderer = new Qt3DRender::QGeometryRenderer(this);
    m_envelopeRenderer->setGeometry(m_envelopeGeometry);
    m_envelopeRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    auto *envelopeMaterial = new LineMaterial(false, this);
    envelopeMaterial->setFlatColor(QColor(196, 160, 255));
    envelopeMaterial->setDashLength(8.0f);
    m_envelope = makeEntity(this, {m_envelopeRenderer, envelopeMaterial});
    m_envelope->setEnabled(false);

    auto *ball = new Qt3DExtras::QSphereMesh(this);
    ball->setRadius(4.5f);
    ball->setSlices(20);
    ball->setRings(12);
    m_markerTransform = new Qt3DCore::QTransform(this);
    m_marker = makeEntity(this, {ball, m_markerTransform,
                                 makeSolidMaterial(QColor(90, 255, 170), 10.0f, this, 0.3f, 0.8f)});
    m_marker->setEnabled(false);
}

PathEntity::~PathEntity() = default;

void PathEntity::buildLayer(Layer &layer, bool rapid)
{
    layer.buffer = new Qt3DCore::QBuffer(this);
    layer.geometry = makePathGeometry(layer.buffer, 0, this);
    layer.renderer = new Qt3DRender::QGeometryRenderer(this);
    layer.renderer->setGeometry(layer.geometry);
    layer.renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::LineStrip);
    layer.renderer->setVertexCount(0);
    const QColor normal = rapid ? QColor(205, 208, 222) : QColor(64, 168, 255);
    const QColor small = rapid ? QColor(255, 206, 96) : QColor(255, 176, 32);
    const QColor violation = rapid ? QColor(255, 96, 96) : QColor(255, 56, 56);
    const QColor executed = rapid ? QColor(96, 100, 112) : QColor(118, 124, 136);
    const int passes = rapid ? 1 : int(m_feedOffsets.size());
    for (int p = 0; p <= passes; ++p) {
        const bool xray = p == passes;
        auto *m = new LineMaterial(xray, this);
        m->setClassColors(xray ? dimmed(normal) : normal, xray ? dimmed(small) : small,
                          xray ? dimmed(violation) : violation);
        m->setExecutedColor(xray ? dimmed(executed) : executed);
        if (rapid)
            m->setDashLength(4.0f);
        layer.materials.push_back(m);
        if (xray) {
            layer.xray = makeEntity(this, {layer.renderer, m, m_xrayLayer});
            layer.xray->setEnabled(false);
        } else {
            auto *e = makeEntity(this, {layer.renderer, m});
            e->setEnabled(false);
            layer.entities.push_back(e);
        }
    }

    layer.highlightBuffer = new Qt3DCore::QBuffer(this);
    layer.highlightGeometry = makePathGeometry(layer.highlightBuffer, 0, this);
    layer.highlight = new Qt3DRender::QGeometryRenderer(this);
    layer.highlight->setGeometry(layer.geometry);
    layer.highlight->setPrimitiveType(Qt3DRender::QGeometryRenderer::LineStrip);
    layer.highlight->setVertexCount(0);
    for (std::size_t p = 0; p < m_highlightOffsets.size(); ++p) {
        auto *m = new LineMaterial(true, this);
        m->setFlatColor(p == 0 ? QColor(255, 255, 255) : QColor(255, 240, 150));
        m_highlightMaterials.push_back(m);
        auto *e = makeEntity(this, {layer.highlight, m, m_overlay});
        e->setEnabled(false);
        layer.highlightEntities.push_back(e);
    }
    updateOffsets();
}

void PathEntity::upload(Layer &layer, const PathBuffer &data)
{
    const std::size_t n = data.vertexCount();
    layer.buffer->setData(floatBytes(data.data));
    setVertexCount(layer.geometry, n);
    layer.renderer->setVertexCount(int(n));
}

void PathEntity::updatePasses()
{
    m_thickPasses = std::size_t(m_feeds.renderer->vertexCount()) > m_thickFeedLimit ? 0 : 2;
    m_xray = m_drawn <= m_xrayLimit;
    for (Layer *layer : {&m_rapids, &m_feeds}) {
        const bool any = layer->renderer->vertexCount() > 0;
        for (std::size_t i = 0; i < layer->entities.size(); ++i) {
            const bool thick = i == 0 || m_thickPasses > 0;
            layer->entities[i]->setEnabled(any && thick);
        }
        layer->xray->setEnabled(any && m_xray);
    }
}

void PathEntity::setGeometry(std::shared_ptr<const PathGeometry> geometry,
                             std::shared_ptr<const PathLevel> level)
{
    m_geometry = std::move(geometry);
    m_level = m_geometry ? std::move(level) : nullptr;
    uploadDrawn();
    buildEnvelope();
    updateHighlight();
}

void PathEntity::setLevel(std::shared_ptr<const PathLevel> level)
{
    m_level = m_geometry ? std::move(level) : nullptr;
    uploadDrawn();
    updateHighlight();
}

void PathEntity::uploadDrawn()
{
    static const PathBuffer none;
    const PathBuffer &rapids
        = m_level ? m_level->rapids.buffer : (m_geometry ? m_geometry->rapids : none);
    const PathBuffer &feeds
        = m_level ? m_level->feeds.buffer : (m_geometry ? m_geometry->feeds : none);
    // The extra passes follow what is drawn: a level brings them back on a huge path.
    m_drawn = rapids.vertexCount() + feeds.vertexCount();
    upload(m_rapids, rapids);
    upload(m_feeds, feeds);
    updatePasses();
}

void PathEntity::setPassLimits(std::size_t thickFeedVertices, std::size_t xrayVertices)
{
    if (thickFeedVertices == m_thickFeedLimit && xrayVertices == m_xrayLimit)
        return;
    m_thickFeedLimit = thickFeedVertices;
    m_xrayLimit = xrayVertices;
    updatePasses();
}

void PathEntity::buildEnvelope()
{
    std::vector<float> lines;
    if (m_geometry && !m_geometry->empty()) {
        const Eigen::Vector3f lo = m_geometry->boundsMin, hi = m_geometry->boundsMax;
        auto corner = [&](int k) {
            return Eigen::Vector3f(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                   k & 4 ? hi.z() : lo.z());
        };
        // The 12 edges: corners that differ in one bit.
        for (int a = 0; a < 8; ++a) {
            for (int bit = 1; bit < 8; bit <<= 1) {
                if (a & bit)
                    continue;
                const Eigen::Vector3f p = corner(a), q = corner(a | bit);
                lines.insert(lines.end(), {p.x(), p.y(), p.z(), 0.0f, 0.0f});
                lines.insert(lines.end(), {q.x(), q.y(), q.z(), (q - p).norm(), 0.0f});
            }
        }
    }
    const std::size_t n = lines.size() / kPathFloatsPerVertex;
    m_envelopeBuffer->setData(floatBytes(lines));
    setVertexCount(m_envelopeGeometry, n);
    m_envelopeRenderer->setVertexCount(int(n));
    m_envelope->setEnabled(n > 0 && m_envelopeVisible);
}

void PathEntity::setExecutedDistance(double distanceMm)
{
    m_executed = distanceMm;
    for (Layer *layer : {&m_rapids, &m_feeds})
        for (LineMaterial *m : layer->materials)
            m->setExecutedDistance(float(distanceMm));
}

void PathEntity::setHighlightedLine(std::uint32_t line)
{
    m_line = line;
    updateHighlight();
}

void PathEntity::updateHighlight()
{
    m_ranges = m_geometry ? m_geometry->lineRanges(m_line) : PathGeometry::LineRanges{};
    highlightRange(m_rapids, PathBufferKind::Rapid, m_ranges.rapids);
    highlightRange(m_feeds, PathBufferKind::Feed, m_ranges.feeds);
}

void PathEntity::highlightRange(Layer &layer, PathBufferKind kind, VertexRange range)
{
    if (m_level && !range.empty()) {
        // The level's chords may run far past the line: draw the line's own vertices.
        const PathBuffer &full = m_geometry->buffer(kind);
        layer.highlightBuffer->setData(
            floatBytes(full.data.data() + std::size_t(range.first) * kPathFloatsPerVertex,
                       std::size_t(range.count) * kPathFloatsPerVertex));
        setVertexCount(layer.highlightGeometry, range.count);
        layer.highlight->setGeometry(layer.highlightGeometry);
        range.first = 0;
    } else {
        layer.highlight->setGeometry(layer.geometry);
    }
    layer.highlight->setFirstVertex(int(range.first));
    layer.highlight->setVertexCount(int(range.count));
    for (Qt3DCore::QEntity *e : layer.highlightEntities)
        e->setEnabled(!range.empty());
}

void PathEntity::setMarker(const Eigen::Vector3d &position, bool visible)
{
    m_markerTransform->setTranslation(toQt(position));
    m_marker->setEnabled(visible);
}

void PathEntity::setEnvelopeVisible(bool visible)
{
    m_envelopeVisible = visible;
    m_envelope->setEnabled(visible && m_envelopeRenderer->vertexCount() > 0);
}

void PathEntity::setViewportSize(const QSize &pixels)
{
    if (pixels.isEmpty() || pixels == m_viewport)
        return;
    m_viewport = pixels;
    updateOffsets();
}

void PathEntity::updateOffsets()
{
    const float sx = 2.0f / float(std::max(1, m_viewport.width()));
    const float sy = 2.0f / float(std::max(1, m_viewport.height()));
    for (std::size_t i = 0; i < m_feeds.materials.size() && i < m_feedOffsets.size(); ++i)
        m_feeds.materials[i]->setScreenOffset(
            QVector2D(float(m_feedOffsets[i].x()) * sx, float(m_feedOffsets[i].y()) * sy));
    for (std::size_t i = 0; i < m_highlightMaterials.size(); ++i) {
        const QPoint o = m_highlightOffsets[i % m_highlightOffsets.size()];
        m_highlightMaterials[i]->setScreenOffset(QVector2D(float(o.x()) * sx, float(o.y()) * sy));
    }
}

void PathEntity::setDashLength(float mm)
{
    for (LineMaterial *m : m_rapids.materials)
        m->setDashLength(mm);
}

Qt3DRender::QGeometryRenderer *PathEntity::renderer(PathBufferKind kind) const
{
    return kind == PathBufferKind::Rapid ? m_rapids.renderer : m_feeds.renderer;
}

Qt3DRender::QGeometryRenderer *PathEntity::highlightRenderer(PathBufferKind kind) const
{
    return kind == PathBufferKind::Rapid ? m_rapids.highlight : m_feeds.highlight;
}

Qt3DCore::QBuffer *PathEntity::buffer(PathBufferKind kind) const
{
    return kind == PathBufferKind::Rapid ? m_rapids.buffer : m_feeds.buffer;
}

} // namespace hexamill::ui
