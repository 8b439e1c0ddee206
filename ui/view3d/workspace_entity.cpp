#include "ui/view3d/workspace_entity.h"

#include "ui/view3d/path_geometry.h"
#include "ui/view3d/scene_nodes.h"
#include "ui/view3d/workspace_mesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DExtras/QPhongAlphaMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>

namespace hexamill::ui {

WorkspaceEntity::WorkspaceEntity(Qt3DRender::QLayer *transparent, Qt3DCore::QNode *parent)
    : Qt3DCore::QEntity(parent)
{
    m_hullBuffer = new Qt3DCore::QBuffer(this);
    m_hullGeometry = makeSurfaceGeometry(m_hullBuffer, 0, this);
    m_hullRenderer = new Qt3DRender::QGeometryRenderer(this);
    m_hullRenderer->setGeometry(m_hullGeometry);
    m_hullRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    auto *glass = new Qt3DExtras::QPhongAlphaMaterial(this);
    glass->setDiffuse(QColor(70, 210, 150));
    glass->setAmbient(QColor(30, 90, 64));
    glass->setSpecular(QColor(60, 60, 60));
    glass->setShininess(20.0f);
    glass->setAlpha(0.10f);
    m_hull = makeEntity(this, {m_hullRenderer, glass, transparent});

    m_cloudBuffer = new Qt3DCore::QBuffer(this);
    m_cloudGeometry = makePathGeometry(m_cloudBuffer, 0, this);
    m_cloudRenderer = new Qt3DRender::QGeometryRenderer(this);
    m_cloudRenderer->setGeometry(m_cloudGeometry);
    m_cloudRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Points);
    auto *dots = new LineMaterial(false, this);
    dots->setFlatColor(QColor(90, 220, 160));
    dots->setPointSize(2.0f);
    m_cloud = makeEntity(this, {m_cloudRenderer, dots});

    m_contourBuffer = new Qt3DCore::QBuffer(this);
    m_contourGeometry = makePathGeometry(m_contourBuffer, 0, this);
    m_contourRenderer = new Qt3DRender::QGeometryRenderer(this);
    m_contourRenderer->setGeometry(m_contourGeometry);
    m_contourRenderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Lines);
    auto *lines = new LineMaterial(false, this);
    lines->setFlatColor(QColor(52, 150, 104));
    m_contours = makeEntity(this, {m_contourRenderer, lines});
    updateEnabled();
}

WorkspaceEntity::~WorkspaceEntity() = default;

void WorkspaceEntity::setWorkspace(const validate::Workspace &workspace)
{
    setMesh(buildWorkspaceMesh(workspace));
}

void WorkspaceEntity::setMesh(const WorkspaceMesh &mesh)
{
    m_triangles = mesh.triangleCount();
    m_points = mesh.pointCount();
    m_hullBuffer->setData(floatBytes(mesh.surface));
    for (Qt3DCore::QAttribute *a : m_hullGeometry->attributes())
        a->setCount(uint(3 * m_triangles));
    m_hullRenderer->setVertexCount(int(3 * m_triangles));

    std::vector<float> points;
    points.reserve(m_points * kPathFloatsPerVertex);
    for (std::size_t i = 0; i < m_points; ++i)
        points.insert(points.end(), {mesh.points[3 * i], mesh.points[3 * i + 1],
                                     mesh.points[3 * i + 2], 0.0f, 0.0f});
    m_cloudBuffer->setData(floatBytes(points));
    for (Qt3DCore::QAttribute *a : m_cloudGeometry->attributes())
        a->setCount(uint(m_points));
    m_cloudRenderer->setVertexCount(int(m_points));

    m_contourSegments = mesh.contourSegmentCount();
    std::vector<float> contour;
    contour.reserve(2 * m_contourSegments * kPathFloatsPerVertex);
    for (std::size_t i = 0; i < 2 * m_contourSegments; ++i)
        contour.insert(contour.end(), {mesh.contours[3 * i], mesh.contours[3 * i + 1],
                                       mesh.contours[3 * i + 2], 0.0f, 0.0f});
    m_contourBuffer->setData(floatBytes(contour));
    for (Qt3DCore::QAttribute *a : m_contourGeometry->attributes())
        a->setCount(uint(2 * m_contourSegments));
    m_contourRenderer->setVertexCount(int(2 * m_contourSegments));
    updateEnabled();
}

void WorkspaceEntity::setStyle(Style style)
{
    m_style = style;
    updateEnabled();
}

void WorkspaceEntity::setShown(bool shown)
{
    m_shown = shown;
    updateEnabled();
}

void WorkspaceEntity::updateEnabled()
{
    m_hull->setEnabled(m_shown && m_triangles > 0 && m_style != Style::Points);
    m_contours->setEnabled(m_shown && m_contourSegments > 0 && m_style != Style::Points);
    m_cloud->setEnabled(m_shown && m_points > 0 && m_style != Style::Hull);
}

} // namespace hexamill::ui
