#pragma once

#include "hexamill/control/simulation.h"
#include "hexamill/machine/machine_model.h"
#include "hexamill/motion/trajectory.h"
#include "hexamill/validate/stock.h"
#include "hexamill/validate/workspace.h"

#include <QVector3D>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace hexamill::ui {

/// The 3D view of the machine: frame and table, base and platform with their joints, the six
/// legs (cylinder + rod) at their current lengths, spindle and tool, the program's tool path
/// (rapids and feeds styled apart, coloured by validity, executed part apart from the rest,
/// the current position, the line under the editor cursor), the workspace at the current
/// orientation and the program envelope. Everything is drawn from the MachineModel the
/// kinematics use.
///
/// Without an OpenGL context (e.g. QT_QPA_PLATFORM=offscreen) the view shows a placeholder
/// and never creates the Qt3D window: Qt3D's RHI renderer would crash there.
class MachineView3D : public QWidget
{
    Q_OBJECT

public:
    /// Camera directions of setViewPreset().
    enum class ViewPreset {
        Iso,   ///< from the front left and above
        Top,   ///< from above, looking down
        Front, ///< the operator's view: from −Y, looking along +Y
        Side,  ///< from +X
    };
    /// What zoomToFit() frames.
    enum class FitTarget {
        Program, ///< the tool path (the machine when there is none)
        Machine, ///< the machine's frame
    };
    /// How the workspace is drawn.
    enum class WorkspaceStyle {
        Hull,          ///< translucent surface
        Points,        ///< reachable points along the boundary
        HullAndPoints, ///< both
    };

    explicit MachineView3D(QWidget *parent = nullptr);
    ~MachineView3D() override;

    /// Whether a usable OpenGL context can be created on this platform (probed once).
    static bool openGLAvailable();
    /// True when this view is showing the 3D scene (false: the placeholder).
    bool hasScene() const;

    void setMachine(const MachineModel &machine);
    /// The program to draw; `pieceStrokeMargin` (per trajectory piece, mm, < 0 = violation)
    /// colours it. nullptr clears the path.
    void setTrajectory(std::shared_ptr<const motion::Trajectory> trajectory,
                       std::vector<float> pieceStrokeMargin);
    /// Live state: the platform follows the actual pose and leg lengths; the path is split
    /// into executed and remaining at the sample's planned time.
    void setSample(const control::ControlSample &sample);
    /// Back to the machine at rest at `pose` (nothing executed).
    void resetToPose(const Pose &pose);
    /// The platform's pose shown (the last sample's actual pose, or the pose at rest).
    Pose pose() const;
    /// Highlights the path of a source line (0 = none).
    void setHighlightedLine(std::uint32_t line);
    void setWorkspace(const validate::Workspace &workspace);
    /// The same without a copy (the analysis result's grid: ~1.6 M points); it is meshed in
    /// the background.
    void setWorkspace(std::shared_ptr<const validate::Workspace> workspace);
    void setWorkspaceVisible(bool visible);
    void setEnvelopeVisible(bool visible);
    /// The stock (work coordinates) where `frame` puts it, with its fixture on the table
    /// (StockEntity); nullopt: none.
    void setStock(const std::optional<validate::StockBox> &stock,
                  const validate::StockFrame &frame);
    void setStockVisible(bool visible);
    /// The stock's fixture height from the table top [mm] (0: none or no scene).
    double stockFixtureHeightMm() const;

    void setWorkspaceStyle(WorkspaceStyle style);

    void setViewPreset(ViewPreset preset);
    void zoomToFit(FitTarget target);
    /// The view for a newly opened program: from the front left, low enough to see the path
    /// under the platform, framing the path and the platform.
    void showProgram();
    /// Places the camera: looking at `target` [mm] from `distanceMm` away, in the direction
    /// azimuth (from +X towards +Y) and elevation (above the XY plane) [deg]. Z stays up.
    void setCamera(float azimuthDeg, float elevationDeg, const QVector3D &target, float distanceMm);
    /// Where the camera is, as setCamera() takes it (kept with the settings, restored at start).
    struct Camera
    {
        float azimuthDeg = 0.0f, elevationDeg = 0.0f;
        QVector3D target;
        float distanceMm = 0.0f;
    };
    Camera camera() const;

    /// The source line of the tool path drawn at `pos` (widget pixels, within a few pixels),
    /// 0 when there is none. What a click does before emitting linePicked().
    std::uint32_t lineAt(const QPoint &pos) const;
    /// Whether the path of the last setTrajectory() is built and shown (large programs are
    /// built in the background; pathReady() says when).
    bool isPathReady() const;

    /// How the path is drawn: all of it, or (a huge one) at a level of detail.
    struct PathDisplay
    {
        std::size_t fullVertices = 0;  ///< of the whole path (rapids and feeds)
        std::size_t drawnVertices = 0; ///< uploaded for drawing
        bool simplified = false;       ///< a level of detail is drawn
        double toleranceMm = 0.0;      ///< its bound: no drawn point is farther from the path
        double pixelMm = 0.0;          ///< one pixel at the path's nearest depth, now [mm]
        bool capped = false;           ///< the vertex cap raised the tolerance above a pixel
        /// The bound in pixels at the nearest depth (≤ 1 unless capped or a rebuild is due).
        double errorPx() const { return pixelMm > 0.0 ? toleranceMm / pixelMm : 0.0; }
    };
    PathDisplay pathDisplay() const;
    /// Whether a software rasteriser draws the view (softwareOpenGL(): less is drawn).
    bool softwareRendering() const;
    /// Triangles of the workspace hull as meshed now (0: none yet, or no scene). With a
    /// software rasteriser at most 4,000, meshed from a coarser sample of the grid.
    std::size_t workspaceTriangles() const;
    /// The most vertices drawn: a larger path is drawn at a level of detail (default
    /// kLodDefaultMaxVertices, 200,000; 60,000 with a software rasteriser, which also draws a
    /// level of at most 12,000 while the camera moves). Rebuilds the path shown.
    void setMaxDrawnVertices(std::size_t vertices);

signals:
    /// The operator clicked a point of the tool path: its source line.
    void linePicked(std::uint32_t line);
    /// The path geometry of the last setTrajectory() is built and uploaded.
    void pathReady();
    /// Another level of detail of the path is drawn (the view changed enough).
    void pathLevelChanged();

protected:
    void changeEvent(QEvent *event) override;

private:
    class Private;
    std::unique_ptr<Private> d;
};

} // namespace hexamill::ui
