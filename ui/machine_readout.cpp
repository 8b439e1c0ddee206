#include "ui/machine_readout.h"

#include "hexamill/kinematics/inverse_kinematics.h"
#include "hexamill/motion/segment.h"
#include "hexamill/motion/trajectory.h"
#include "ui/charts/charts_panel.h"
#include "ui/dro_panel.h"
#include "ui/view3d/machine_view3d.h"

namespace hexamill::ui {

MachineReadout::MachineReadout(DroPanel *dro, MachineView3D *view, ChartsPanel *charts,
                               QObject *parent)
    : QObject(parent)
    , m_dro(dro)
    , m_view(view)
    , m_charts(charts)
{}

void MachineReadout::showSample(const control::ControlSample &sample, const gcode::Program *program)
{
    m_pose = sample.poseActual;
    m_lengths = sample.lengthActual;
    if (program && sample.command < program->commands.size()) {
        const gcode::Command &c = program->commands[sample.command];
        m_dro->setWorkFrame(WorkFrame::of(program->modalAt(sample.command)));
        std::optional<gcode::Position> toGo;
        if (c.isMotion()) {
            const gcode::Position here = motion::toPosition(sample.poseDesired);
            toGo.emplace();
            for (std::size_t k = 0; k < 6; ++k)
                (*toGo)[k] = c.end[k] - here[k];
        }
        m_dro->setDistanceToGo(toGo);
    }
    m_dro->setSample(sample);
    m_view->setSample(sample);
}

void MachineReadout::showAtRest(const MachineModel &machine,
                                const std::shared_ptr<const motion::Trajectory> &trajectory)
{
    // Where MachineSimulation starts (and goes back to on reset): the trajectory's start pose,
    // with the legs of its first tool.
    if (trajectory) {
        m_pose = trajectory->startPose();
        m_lengths = inverseKinematics(trajectory->geometry(0), m_pose);
    } else {
        m_pose = machine.home;
        m_lengths = inverseKinematics(machine, m_pose);
    }
    showRest();
}

void MachineReadout::showAtRest(const MachineModel &machine, const Pose &pose)
{
    m_pose = pose;
    m_lengths = inverseKinematics(machine, m_pose);
    showRest();
}

void MachineReadout::setRestFrame(const WorkFrame &frame)
{
    m_restFrame = frame;
    m_dro->setWorkFrame(frame);
}

void MachineReadout::showRest()
{
    m_charts->clear();
    m_dro->setLine(0);
    m_dro->setWorkFrame(m_restFrame);
    m_dro->setPose(m_pose, m_lengths);
    m_view->resetToPose(m_pose);
}

} // namespace hexamill::ui
