// MainWindow's MDI and jog while LinuxCNC is connected (issue 18): each MDI line and each
// jog is parsed and validated by ManualControl from LinuxCNC's pose, then sent to LinuxCNC
// (LinuxcncBackend::sendMdi, sendJog); the simulated machine does not move. What only the
// simulation has (continuous jog, single block, step, reset, its speed) is disabled with
// the reason as its tool tip.

#include "hexamill/common/units.h"
#include "hexamill/motion/trajectory.h"
#include "ui/jog_panel.h"
#include "ui/linuxcnc_backend.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/mdi_panel.h"
#include "ui/modal_state_bar.h"
#include "ui/program_session.h"
#include "ui/run_controls.h"
#include "ui/simulation_controller.h"

#include <QPointer>
#include <QStatusBar>

namespace hexamill::ui {

namespace {

/// LinuxCNC's pose (mm, deg) as HexaMill's (mm, rad).
Pose poseOf(const std::array<double, 6> &p)
{
    return Pose{{p[0], p[1], p[2]}, {degToRad(p[3]), degToRad(p[4]), degToRad(p[5])}};
}

} // namespace

void MainWindow::connectLinuxcncManual()
{
    connect(m_lcnc, &LinuxcncBackend::manualFinished, this, &MainWindow::onLinuxcncManualFinished);
    // What MDI and jog may do follows LinuxCNC's state (checked on each poll, shown on a
    // change).
    connect(m_lcnc, &LinuxcncBackend::sampleReady, this, [this] {
        const MachineStatus st = m_lcnc->machineStatus();
        const QString key = m_lcnc->manualRefusal()
                            + QString::number(int(m_lcnc->manualRunning()) * 100
                                              + int(st.state) * 10 + int(st.homed));
        if (key == m_lcncManualKey)
            return;
        m_lcncManualKey = key;
        m_jog->setHomed(st.homed);
        updateManualState(m_sim->status());
    });
    connect(m_lcnc, &LinuxcncBackend::linkChanged, this, [this] {
        m_lcncManualKey.clear();
        const bool on = linuxcncConnected();
        m_jog->setHomed(on ? m_lcnc->machineStatus().homed : m_manual->homed());
        updateManualState(m_sim->status());
        m_run->setSimulationOnly(
            on ? tr("The simulation's: not available while connected to LinuxCNC, which runs "
                    "the program whole")
               : QString());
        m_jog->setContinuousAllowed(
            !on, tr("Not while connected to LinuxCNC: a continuous jog could not be stopped "
                    "for sure when the link drops; LinuxCNC jogs by increments"));
        updateRunState(); // (the run controls again, now with or without the simulation's)
    });
}

void MainWindow::runMdiOnLinuxcnc(const QString &command)
{
    QString error = m_lcnc->manualRefusal();
    if (!error.isEmpty()) {
        m_mdi->refused(error, 0);
        return;
    }
    // Validated from where LinuxCNC stands, with the MDI modal state HexaMill keeps.
    auto move = std::make_shared<ManualMove>(
        m_manual->buildMdiFrom(command, poseOf(m_lcnc->lcncStatus().pose)));
    if (!move->trajectory) {
        m_mdi->refused(move->error, move->errorColumn);
        return;
    }
    const motion::Trajectory &t = *move->trajectory;
    const bool moves = !t.pieces().empty();
    std::array<double, 6> target = m_lcnc->lcncStatus().pose;
    if (moves) {
        motion::TrajectorySample end;
        motion::TrajectoryCursor cursor;
        t.sample(t.duration(), end, cursor);
        target = {end.pose.position.x(),         end.pose.position.y(),
                  end.pose.position.z(),         radToDeg(end.pose.angles.x()),
                  radToDeg(end.pose.angles.y()), radToDeg(end.pose.angles.z())};
    }
    if (!moves) {
        sendMdiToLinuxcnc(command, move, target);
        return;
    }
    // A move runs with LinuxCNC's offsets: they must be the ones HexaMill validated it with
    // (the MDI modal state's system, its origin plus G92, its tool length), read now.
    const gcode::ModalState &modal = m_manual->modal();
    if (move->endModal.coordSystem != modal.coordSystem) {
        m_mdi->refused(tr("Select %1 on a line of its own first: LinuxCNC's offsets of a system "
                          "are compared only while it is active.")
                           .arg(linuxcnc::coordSystemName(move->endModal.coordSystem)),
                       0);
        return;
    }
    const int system = modal.coordSystem;
    gcode::Position offset = m_session->workOffsets()[std::size_t(system)];
    for (std::size_t k = 0; k < offset.size(); ++k)
        offset[k] += m_session->g92()[k];
    const double toolLength = modal.toolLengthMm;
    QPointer<MainWindow> self(this);
    m_lcnc->readOffsets([self, command, move, target, system, offset,
                         toolLength](bool ok, const linuxcnc::LinuxcncOffsets &o) {
        if (!self)
            return;
        const QString mismatch
            = !ok ? tr("LinuxCNC's offsets could not be read")
                  : LinuxcncBackend::offsetMismatch(o, system, offset, toolLength);
        if (!mismatch.isEmpty()) {
            self->m_mdi->refused(tr("Not sent to LinuxCNC: %1").arg(mismatch), 0);
            self->statusBar()->showMessage(tr("MDI on LinuxCNC: %1").arg(mismatch), 15000);
            return;
        }
        self->sendMdiToLinuxcnc(command, move, target);
    });
}

void MainWindow::sendMdiToLinuxcnc(const QString &command, std::shared_ptr<const ManualMove> move,
                                   const std::array<double, 6> &target)
{
    QString error;
    const bool moves = move->trajectory && !move->trajectory->pieces().empty();
    if (!m_lcnc->sendMdi(command, moves, target, &error)) {
        m_mdi->refused(error, 0);
        return;
    }
    m_lcncMove = std::move(move);
    m_lcncManualText = command;
    m_mdi->accepted(command);
    m_mdi->showNote(tr("Running on LinuxCNC: %1").arg(command));
    m_modalBar->setProgress(0, 0, -1.0, tr("MDI", "manual data input running"));
    updateManualState(m_sim->status());
}

void MainWindow::jogOnLinuxcnc(int axis, int sign)
{
    const double step = m_jog->increment(axis);
    QString error = m_lcnc->manualRefusal();
    if (error.isEmpty() && step <= 0.0)
        error = tr("LinuxCNC jogs by increments only: choose a step.");
    if (error.isEmpty()) {
        QString note;
        const ManualMove move
            = m_manual->buildJogFrom(axis, sign * step, poseOf(m_lcnc->lcncStatus().pose), &note);
        if (!move.trajectory)
            error = move.error;
        else if (m_lcnc->sendJog(axis, move.jogDistance,
                                 axis >= 3 ? m_jog->angularSpeed() : m_jog->linearSpeed(),
                                 &error)) {
            m_lcncMove.reset();
            m_lcncManualText = note;
            m_modalBar->setProgress(0, 0, -1.0, tr("Jogging"));
        }
    }
    if (!error.isEmpty())
        statusBar()->showMessage(tr("Jog: %1").arg(error), 5000);
    updateManualState(m_sim->status());
}

void MainWindow::onLinuxcncManualFinished(bool ok, const QString &message)
{
    const bool mdi = bool(m_lcncMove);
    if (mdi) {
        if (ok) {
            // Its modal state (G91, G55, F, G92 ...) is the next command's, as in LinuxCNC.
            m_manual->adoptModal(*m_lcncMove);
            m_mdi->showNote(tr("Done on LinuxCNC: %1").arg(m_lcncManualText));
        } else {
            m_mdi->refused(tr("%1: %2").arg(m_lcncManualText, message), 0);
        }
    }
    QString text;
    if (!ok)
        text = mdi ? tr("MDI on LinuxCNC: %1").arg(message) : tr("Jog: %1").arg(message);
    else if (!mdi && !m_lcncManualText.isEmpty())
        text = tr("Jog %1.").arg(m_lcncManualText);
    if (!text.isEmpty())
        statusBar()->showMessage(text, 6000);
    m_lcncMove.reset();
    m_lcncManualText.clear();
    m_modalBar->setModal(m_manual->modal(), -1.0, false);
    m_modalBar->setProgress(0, 0, -1.0);
    updateManualState(m_sim->status());
}

void MainWindow::updateManualStateLinuxcnc()
{
    const QString why = m_lcnc->manualRefusal();
    const bool manual = m_lcnc->manualRunning() != LinuxcncBackend::Manual::None;
    // As with the simulation: the MDI line stays editable while a manual command runs.
    m_mdi->setAvailable(why.isEmpty() || manual, why);
    m_jog->setAvailable(why.isEmpty(), why);
    using Link = LinuxcncBackend::Link;
    const auto &st = m_lcnc->lcncStatus();
    const bool homeable = (m_lcnc->link() == Link::Checking || m_lcnc->link() == Link::Ready)
                          && !st.estop && st.machineOn && !m_lcnc->running() && !manual
                          && st.program != linuxcnc::ProgramStatus::Running
                          && st.program != linuxcnc::ProgramStatus::Paused;
    m_jog->setHomeAvailable(homeable, why);
}

} // namespace hexamill::ui
