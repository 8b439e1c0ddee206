#pragma once

#include "hexamill/control/runner.h"
#include "hexamill/gcode/program.h"
#include "hexamill/machine/machine_model.h"

#include <QWidget>

#include <array>
#include <optional>

class QGroupBox;
class QLabel;
class QToolButton;

namespace hexamill::ui {

/// One leg's stroke as a bar: the stroke range, the length now, and how close it is to either
/// end (green, amber within 10 % of the stroke, red at the end).
class LegBar : public QWidget
{
    Q_OBJECT

public:
    explicit LegBar(QWidget *parent = nullptr);
    void setRange(double minMm, double maxMm);
    void setLength(double mm);
    double length() const { return m_length; }
    QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    double m_min = 0.0, m_max = 1.0, m_length = 0.0;
};

/// Where program zero is, for the work coordinates of the read-out: the origin of the active
/// coordinate system and the G92/G52 offset in machine coordinates [mm, deg], the system's XY
/// rotation (G10 L2 R) [deg], and which system (0 = G54 ... 8 = G59.3).
struct WorkFrame
{
    gcode::Position origin{};
    gcode::Position local{};
    double rotationDeg = 0.0;
    int system = 0;

    /// The frame a command runs in (from the interpreter's modal state).
    static WorkFrame of(const gcode::ModalState &modal);
    bool g92() const; ///< a G92/G52 offset is part of it
    /// Machine -> work coordinates as LinuxCNC's canonical interface: X and Y turned back
    /// about the system's origin, then less the G92 offset; the other axes less both.
    gcode::Position toWork(const gcode::Position &machine) const;
    /// "G55", "G55 + G92".
    QString name() const;
};

/// Digital read-out: commanded and actual X Y Z A B C, the six legs (length with a stroke bar,
/// rate), the current line, elapsed and remaining time from the planned trajectory.
class DroPanel : public QWidget
{
    Q_OBJECT

public:
    explicit DroPanel(QWidget *parent = nullptr);

    void setMachine(const MachineModel &machine);
    void setSample(const control::ControlSample &sample);
    /// The line shown for the last sample, when it is not the sample's own: the program's line
    /// of a call, with the subroutine file and its line (`file` empty: just `line`; line 0:
    /// none, a new run).
    void setLine(std::uint32_t line, const QString &file = {}, std::uint32_t fileLine = 0);
    QString lineText() const; ///< for tests
    void setStatus(const control::RunnerStatus &status);
    void setPose(const Pose &commanded, const LegVector &lengths); ///< at rest
    void setInches(bool inches);
    /// The frame of the work coordinates (the executing command's, or at rest the one MDI
    /// would move in).
    void setWorkFrame(const WorkFrame &frame);
    /// LinuxCNC's active system ("G55"), shown beside the frame's while connected; empty:
    /// none.
    void setLinuxcncSystem(const QString &name);
    /// Distance to go of the executing move per axis (end - commanded) [mm, deg]; empty: none
    /// (at rest, or not a move), shown as zero.
    void setDistanceToGo(const std::optional<gcode::Position> &toGo);
    /// Work coordinates (program zero) or machine coordinates in the axes' columns (the
    /// toggle; remembered).
    void setWorkCoordinates(bool work);
    bool workCoordinates() const { return m_work; }
    QToolButton *workButton() const { return m_workButton; }       ///< for tests
    QToolButton *machineButton() const { return m_machineButton; } ///< for tests

    QString axisText(int axis, bool actual) const; ///< for tests: as shown
    QString toGoText(int axis) const;              ///< for tests
    QString systemText() const;                    ///< for tests: "G55 + G92"
    QString stateText() const;                     ///< for tests
    QString legText(int leg) const;                ///< for tests: its length

protected:
    void changeEvent(QEvent *event) override;

private:
    // The three groups: tool position, legs, the run.
    QGroupBox *buildAxesBox();
    QGroupBox *buildLegsBox();
    QGroupBox *buildRunBox();
    void retranslate();
    void showState();
    void showAxes(); ///< m_shownCommanded, m_shownActual and the distance to go, in the frame

    std::array<QLabel *, 6> m_commanded{}, m_actual{}, m_toGo{};
    QToolButton *m_workButton, *m_machineButton;
    QLabel *m_system, *m_toGoHeader;
    Pose m_shownCommanded, m_shownActual;
    WorkFrame m_frame;
    QString m_lcncSystem;
    void showSystem();
    std::optional<gcode::Position> m_toGoValue;
    bool m_work = true;
    std::array<QLabel *, 6> m_legLength{}, m_legRate{};
    std::array<LegBar *, 6> m_legBars{};
    QLabel *m_state, *m_line, *m_elapsed, *m_remaining, *m_feed;
    QGroupBox *m_axesBox, *m_legsBox, *m_runBox;
    QLabel *m_commandedHeader, *m_actualHeader, *m_strokeHeader, *m_lengthHeader, *m_rateHeader;
    QLabel *m_lineCaption, *m_elapsedCaption, *m_remainingCaption, *m_feedCaption;
    control::MachineState m_shownState = control::MachineState::Idle;
    bool m_hasStatus = false, m_shownAborted = false, m_shownFrozen = false;
    bool m_inches = false;
};

} // namespace hexamill::ui
