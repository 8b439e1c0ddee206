#pragma once

#include "hexamill/validate/workspace.h"
#include "ui/view3d/workspace_mesh.h"

#include <Qt3DCore/QEntity>

namespace Qt3DCore {
class QBuffer;
class QGeometry;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QLayer;
} // namespace Qt3DRender

namespace hexamill::ui {

/// The reachable workspace in the 3D scene: a translucent hull (the zero-margin surface of
/// the grid, workspacemesh.h) and/or the reachable points along it.
class WorkspaceEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    enum class Style {
        Hull,          ///< translucent surface with contour lines
        Points,        ///< point cloud of the reachable points next to the boundary
        HullAndPoints, ///< both
    };

    /// `transparent`: the layer drawn after the opaque scene, sorted back to front.
    explicit WorkspaceEntity(Qt3DRender::QLayer *transparent, Qt3DCore::QNode *parent = nullptr);
    ~WorkspaceEntity() override;

    void setWorkspace(const validate::Workspace &workspace);
    /// The same from a mesh built beforehand (buildWorkspaceMesh(), e.g. off the GUI thread).
    void setMesh(const WorkspaceMesh &mesh);
    void setStyle(Style style);
    Style style() const { return m_style; }
    /// Shown at all (the style says how).
    void setShown(bool shown);
    bool shown() const { return m_shown; }

    std::size_t triangleCount() const { return m_triangles; }
    std::size_t pointCount() const { return m_points; }
    Qt3DCore::QEntity *hull() const { return m_hull; }
    Qt3DCore::QEntity *cloud() const { return m_cloud; }
    Qt3DCore::QEntity *contours() const { return m_contours; }
    std::size_t contourSegmentCount() const { return m_contourSegments; }

private:
    void updateEnabled();

    Style m_style = Style::Hull;
    bool m_shown = true;
    std::size_t m_triangles = 0, m_points = 0, m_contourSegments = 0;
    Qt3DCore::QEntity *m_hull = nullptr, *m_cloud = nullptr, *m_contours = nullptr;
    Qt3DCore::QBuffer *m_hullBuffer = nullptr, *m_cloudBuffer = nullptr, *m_contourBuffer = nullptr;
    Qt3DCore::QGeometry *m_hullGeometry = nullptr, *m_cloudGeometry = nullptr,
                        *m_contourGeometry = nullptr;
    Qt3DRender::QGeometryRenderer *m_hullRenderer = nullptr, *m_cloudRenderer = nullptr,
                                  *m_contourRenderer = nullptr;
};

} // namespace hexamill::ui
