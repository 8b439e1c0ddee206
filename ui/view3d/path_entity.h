#pragma once

#include "ui/view3d/path_geometry.h"
#include "ui/view3d/path_lod.h"

#include <QSize>
#include <Qt3DCore/QEntity>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace Qt3DCore {
class QBuffer;
class QGeometry;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QLayer;
} // namespace Qt3DRender

namespace hexamill::ui {

class LineMaterial;

/// The tool path in the 3D scene: the merged rapid and feed buffers of a PathGeometry, each
/// drawn by one QGeometryRenderer (rapids dashed, feeds solid, both coloured by class in the
/// shader, the executed part grey by a distance uniform), the same renderers again in a dim
/// "x-ray" pass over everything (so the machine never hides the path completely), the
/// highlighted line drawn bright and thick on top by renderers sharing the same buffers with a
/// vertex range, the program envelope (dashed box) and the current position marker. A run only
/// changes uniforms and transforms; nothing is rebuilt until the geometry changes.
///
/// A huge path is drawn at a level of detail (PathLevel, path_lod.h): its simplified buffers
/// instead of the full ones. The highlighted line is then drawn from its own small buffer with
/// the line's original vertices, so it stays exact. Picking and distances use the full
/// geometry either way.
class PathEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// `xray`: a layer drawn after the scene, ignoring depth (the dim path); `overlay`: the
    /// layer drawn last, over everything (the highlighted line).
    PathEntity(Qt3DRender::QLayer *xray, Qt3DRender::QLayer *overlay,
               Qt3DCore::QNode *parent = nullptr);
    ~PathEntity() override;

    /// Uploads a new path (nullptr: none), all of it or, with `level`, that level of it.
    /// Keeps the highlighted line number.
    void setGeometry(std::shared_ptr<const PathGeometry> geometry,
                     std::shared_ptr<const PathLevel> level = nullptr);
    /// Draws another level of the same geometry (nullptr: all of it).
    void setLevel(std::shared_ptr<const PathLevel> level);
    const PathLevel *level() const { return m_level.get(); }
    /// Vertices uploaded for drawing (rapids and feeds; the level's when there is one).
    std::size_t drawnVertexCount() const { return m_drawn; }
    const PathGeometry *geometry() const { return m_geometry.get(); }
    std::shared_ptr<const PathGeometry> geometryPtr() const { return m_geometry; }

    /// Everything before this path distance is drawn executed [mm]; < 0: nothing.
    void setExecutedDistance(double distanceMm);
    double executedDistance() const { return m_executed; }

    /// Highlights the pieces of a source line (0 = none).
    void setHighlightedLine(std::uint32_t line);
    std::uint32_t highlightedLine() const { return m_line; }
    /// The vertex ranges of the full geometry drawn highlighted.
    const PathGeometry::LineRanges &highlightRanges() const { return m_ranges; }

    void setMarker(const Eigen::Vector3d &position, bool visible);
    void setEnvelopeVisible(bool visible);
    bool envelopeVisible() const { return m_envelopeVisible; }

    /// The viewport in pixels (thick lines are drawn again one pixel aside).
    void setViewportSize(const QSize &pixels);
    /// Dash period of the rapids [mm] (the view scales it with the camera distance).
    void setDashLength(float mm);

    Qt3DRender::QGeometryRenderer *renderer(PathBufferKind kind) const;
    Qt3DRender::QGeometryRenderer *highlightRenderer(PathBufferKind kind) const;
    Qt3DCore::QBuffer *buffer(PathBufferKind kind) const;
    Qt3DCore::QEntity *envelope() const { return m_envelope; }
    Qt3DCore::QEntity *marker() const { return m_marker; }
    /// Extra passes of the feeds one pixel aside (0 or 2; 0 on huge paths).
    int feedThickeningPasses() const { return m_thickPasses; }
    /// Whether the dim x-ray pass is drawn (off on huge paths).
    bool xrayEnabled() const { return m_xray; }
    /// The most feed vertices drawn with the extra passes, and the most vertices drawn with
    /// the x-ray pass (both drawn vertices; defaults: 3M and 4M). A software rasteriser gets
    /// lower limits: each pass draws every vertex again.
    void setPassLimits(std::size_t thickFeedVertices, std::size_t xrayVertices);

private:
    struct Layer
    {
        Qt3DCore::QBuffer *buffer = nullptr;
        Qt3DCore::QGeometry *geometry = nullptr;
        Qt3DRender::QGeometryRenderer *renderer = nullptr;
        Qt3DRender::QGeometryRenderer *highlight = nullptr;
        /// The highlighted line's own vertices, drawn when a level is shown.
        Qt3DCore::QBuffer *highlightBuffer = nullptr;
        Qt3DCore::QGeometry *highlightGeometry = nullptr;
        std::vector<Qt3DCore::QEntity *> entities; ///< normal passes
        std::vector<LineMaterial *> materials;     ///< of the normal and x-ray passes
        Qt3DCore::QEntity *xray = nullptr;
        std::vector<Qt3DCore::QEntity *> highlightEntities;
    };
    void buildLayer(Layer &layer, bool rapid);
    void upload(Layer &layer, const PathBuffer &data);
    void uploadDrawn();
    void updatePasses();
    void updateHighlight();
    void highlightRange(Layer &layer, PathBufferKind kind, VertexRange range);
    void updateOffsets();
    void buildEnvelope();

    Qt3DRender::QLayer *m_xrayLayer;
    Qt3DRender::QLayer *m_overlay;
    std::shared_ptr<const PathGeometry> m_geometry;
    std::shared_ptr<const PathLevel> m_level;
    std::size_t m_drawn = 0;
    Layer m_rapids, m_feeds;
    std::vector<LineMaterial *> m_highlightMaterials; ///< with their pixel offsets
    std::vector<QPoint> m_highlightOffsets;
    std::vector<QPoint> m_feedOffsets;
    PathGeometry::LineRanges m_ranges;
    std::uint32_t m_line = 0;
    double m_executed = -1.0;
    QSize m_viewport{1280, 800};
    int m_thickPasses = 2;
    bool m_xray = true;
    std::size_t m_thickFeedLimit, m_xrayLimit;
    bool m_envelopeVisible = true;
    Qt3DCore::QEntity *m_envelope = nullptr;
    Qt3DRender::QGeometryRenderer *m_envelopeRenderer = nullptr;
    Qt3DCore::QBuffer *m_envelopeBuffer = nullptr;
    Qt3DCore::QGeometry *m_envelopeGeometry = nullptr;
    Qt3DCore::QEntity *m_marker = nullptr;
    Qt3DCore::QTransform *m_markerTransform = nullptr;
};

} // namespace hexamill::ui
