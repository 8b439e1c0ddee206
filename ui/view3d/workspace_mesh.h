#pragma once

#include "hexamill/validate/workspace.h"

#include <vector>

namespace hexamill::ui {

/// Floats per vertex of a WorkspaceMesh surface: x, y, z [mm], nx, ny, nz (unit outward
/// normal).
inline constexpr int kSurfaceFloatsPerVertex = 6;

/// The boundary of the reachable workspace as a triangle soup (three vertices per triangle,
/// counter-clockwise seen from outside), plus the reachable grid points next to it.
struct WorkspaceMesh
{
    std::vector<float> surface; ///< kSurfaceFloatsPerVertex floats per vertex
    std::vector<float> points;  ///< x, y, z [mm] of reachable points with an unreachable neighbour
    /// Contour lines of the surface at constant z (every `contourSpacingMm`): x, y, z [mm] per
    /// end point, two end points per segment.
    std::vector<float> contours;
    double contourSpacingMm = 0.0;
    /// The grid was sampled at every `stride`-th point along each axis (1: the whole grid).
    int stride = 1;
    std::size_t triangleCount() const { return surface.size() / (3 * kSurfaceFloatsPerVertex); }
    std::size_t pointCount() const { return points.size() / 3; }
    std::size_t contourSegmentCount() const { return contours.size() / 6; }
};

/// The surface where the stroke margin crosses zero (marching tetrahedra on the grid, with the
/// margin interpolated linearly along the edges and normals from its gradient), so the hull is
/// smooth and within a fraction of a grid step of the true boundary. Points whose joint limits
/// are exceeded (NaN) count as unreachable; outside the grid everything is unreachable, so the
/// surface is closed. Contours every `contourSpacingMm` (0: twice the grid step, at least
/// 10 mm), at multiples of the spacing.
WorkspaceMesh buildWorkspaceMesh(const validate::Workspace &workspace,
                                 double contourSpacingMm = 0.0);

/// The same with at most `maxTriangles` triangles (0: no limit): meshed from the grid sampled
/// at the smallest stride (subsampledWorkspace()) whose surface fits, so it lies within about
/// a stride's steps of the full one. For a software rasteriser, which pays per vertex.
WorkspaceMesh buildWorkspaceMesh(const validate::Workspace &workspace, double contourSpacingMm,
                                 std::size_t maxTriangles);

/// `workspace` at every `stride`-th grid point along each axis (the step `stride` times
/// larger, the same origin); points past the grid's far end count as unreachable (NaN), so
/// the coarse grid covers the whole box. The volume and bounds are the original's.
validate::Workspace subsampledWorkspace(const validate::Workspace &workspace, int stride);

} // namespace hexamill::ui
