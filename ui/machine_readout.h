#pragma once

#include "hexamill/control/simulation.h"
#include "hexamill/machine/machine_model.h"
#include "ui/dro_panel.h"

#include <QObject>

#include <memory>

namespace hexamill::motion {
class Trajectory;
} // namespace hexamill::motion

namespace hexamill::ui {

class ChartsPanel;
class DroPanel;
class MachineView3D;

/// The one way the machine's state reaches its displays: the read-out (axes and legs), the 3D
/// machine and the charts are always fed together, from the same sample or the same pose at
/// rest, so that they never disagree after a Reset, a Stop, a trip or a machine change
/// (issue 16: after Reset the 3D machine went home while the read-out kept the old position
/// and leg lengths).
class MachineReadout : public QObject
{
    Q_OBJECT

public:
    MachineReadout(DroPanel *dro, MachineView3D *view, ChartsPanel *charts, QObject *parent);

    /// A sample of the running machine: the read-out and the 3D machine follow it. With the
    /// `program` it runs, the read-out's work coordinates are in the frame of the executing
    /// command and its distance to go is that command's.
    void showSample(const control::ControlSample &sample, const gcode::Program *program = nullptr);
    /// The work frame shown at rest (where MDI would move: the machine's offsets and the MDI
    /// coordinate system); the read-out shows it at once.
    void setRestFrame(const WorkFrame &frame);
    /// A new run (load, unload, Reset): the charts forget the old one, the program line is
    /// none, and every display shows the machine at rest where the simulation starts: the
    /// start of `trajectory`, or the machine's home when there is none.
    void showAtRest(const MachineModel &machine,
                    const std::shared_ptr<const motion::Trajectory> &trajectory);
    /// The same, at `pose` with the machine's legs (a machine that keeps its position between
    /// runs: where it stands).
    void showAtRest(const MachineModel &machine, const Pose &pose);

    /// The pose and leg lengths shown (for tests: what the displays were given last).
    const Pose &pose() const { return m_pose; }
    const LegVector &lengths() const { return m_lengths; }

private:
    void showRest(); ///< every display at m_pose, m_lengths; no run

    DroPanel *m_dro;
    MachineView3D *m_view;
    ChartsPanel *m_charts;
    Pose m_pose;
    LegVector m_lengths{};
    WorkFrame m_restFrame;
};

} // namespace hexamill::ui
