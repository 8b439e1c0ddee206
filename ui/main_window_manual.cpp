// MainWindow's manual operation: the MDI line, jogging, Home all, and the modal state line
// with the live values. The work itself is ManualControl's; here it is wired to the panels.

#include "ui/analysis.h"
#include "ui/jog_panel.h"
#include "ui/linuxcnc_backend.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/mdi_panel.h"
#include "ui/modal_state_bar.h"
#include "ui/program_session.h"
#include "ui/run_controls.h"
#include "ui/screen_fit.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QDockWidget>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

namespace {

bool runnerBusy(const control::RunnerStatus &st)
{
    using control::MachineState;
    return st.loaded
           && (st.state == MachineState::Running || st.state == MachineState::Stepping
               || st.state == MachineState::Holding || st.state == MachineState::Held
               || st.state == MachineState::Stopping);
}

} // namespace

void MainWindow::createManualPanels()
{
    m_mdi = new MdiPanel(this);
    m_jog = new JogPanel(this);
    auto *manual = new QWidget(this);
    auto *layout = new QVBoxLayout(manual);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_mdi);
    layout->addWidget(m_jog, 1);
    auto *manualDock = new QDockWidget(this);
    manualDock->setObjectName(QStringLiteral("ManualDock"));
    manualDock->setWidget(manual);
    // It scrolls on a small screen rather than set the window's minimum height (ui/screen_fit).
    screen_fit::scrollDockContent(manualDock);
    // A tab beside the validation: the read-out on the right stays in sight while jogging.
    if (auto *validation = findChild<QDockWidget *>(QStringLiteral("ValidationDock"))) {
        addDockWidget(Qt::LeftDockWidgetArea, manualDock);
        tabifyDockWidget(validation, manualDock);
        validation->raise();
    } else {
        addDockWidget(Qt::RightDockWidgetArea, manualDock);
    }

    m_modalBar = new ModalStateBar(this);
    auto *modalDock = new QDockWidget(this);
    modalDock->setObjectName(QStringLiteral("ModalDock"));
    modalDock->setWidget(m_modalBar);
    modalDock->setFeatures(QDockWidget::DockWidgetClosable);
    modalDock->setTitleBarWidget(new QWidget(modalDock)); // one line of codes, no title over it
    addDockWidget(Qt::TopDockWidgetArea, modalDock);
    addTranslated([=, this] {
        manualDock->setWindowTitle(tr("MDI and jog", "dock title: manual data input, jogging"));
        modalDock->setWindowTitle(tr("Active codes", "dock title: the modal G-codes in effect"));
    });
    m_dockActions << manualDock->toggleViewAction() << modalDock->toggleViewAction();
}

void MainWindow::connectManual()
{
    m_jog->attachKeys(this);
    m_jog->excludeFromKeys(m_programStack);
    m_jog->setHomed(m_manual->homed());
    m_manual->setJogSpeed(m_jog->linearSpeed(), m_jog->angularSpeed());
    m_modalBar->setModal(m_manual->modal(), -1.0, false);

    connect(m_mdi, &MdiPanel::commandEntered, this, &MainWindow::runMdi);
    connectLinuxcncManual();
    connect(m_jog, &JogPanel::jogPressed, this, &MainWindow::onJogPressed);
    connect(m_jog, &JogPanel::jogReleased, this, &MainWindow::onJogReleased);
    connect(m_jog, &JogPanel::homeRequested, this, &MainWindow::homeAll);
    connect(m_jog, &JogPanel::speedChanged, this,
            [this] { m_manual->setJogSpeed(m_jog->linearSpeed(), m_jog->angularSpeed()); });
    connect(m_manual, &ManualControl::homedChanged, m_jog, &JogPanel::setHomed);
    connect(m_manual, &ManualControl::homedChanged, this, &MainWindow::showHomed);
    addTranslated([this] { showHomed(m_manual->homed()); });
    // An MDI G92 is kept as the session's G92: the page, the status bar and the read-out.
    connect(m_manual, &ManualControl::offsetsChanged, this, [this] {
        fillWorkOffsetsPage();
        showWorkOffset();
        startAnalysis();
    });
    connect(m_manual, &ManualControl::manualFinished, this, &MainWindow::onManualFinished);
    // The machine stands somewhere else: the program is validated again from there.
    connect(m_manual, &ManualControl::positionChanged, this, [this] {
        m_session->setRunLoaded(false);
        startAnalysis();
    });
    // Reset clears the alarm; the machine stays where it is.
    connect(m_run->reset(), &QAction::triggered, m_manual, &ManualControl::reset);
    // A Cycle Start waiting for the validation from here is called off by Stop and Reset.
    for (QAction *a : {m_run->reset(), m_run->stop()})
        connect(a, &QAction::triggered, this, [this] { m_startWhenAnalysed = false; });
}

void MainWindow::runMdi(const QString &command)
{
    if (linuxcncConnected()) {
        runMdiOnLinuxcnc(command); // never the simulated machine while connected
        return;
    }
    QString error;
    int column = 0;
    if (!m_manual->runMdi(command, &error, &column)) {
        m_mdi->refused(error, column);
        return;
    }
    m_mdi->accepted(command);
    updateManualState(m_sim->status());
}

void MainWindow::onJogPressed(int axis, int sign)
{
    if (linuxcncConnected()) {
        jogOnLinuxcnc(axis, sign);
        return;
    }
    const double step = m_jog->increment(axis);
    QString error;
    if (!m_manual->jog(axis, sign * (step > 0.0 ? step : 1.0), step == 0.0, &error))
        statusBar()->showMessage(tr("Jog: %1").arg(error), 5000);
    updateManualState(m_sim->status());
}

void MainWindow::onJogReleased(int axis)
{
    if (linuxcncConnected())
        return; // (LinuxCNC jogs by increments: each one ends by itself)
    if (m_jog->increment(axis) == 0.0)
        m_manual->jogStop();
}

void MainWindow::homeAll()
{
    QString error;
    if (!backend()->homeAll(&error))
        statusBar()->showMessage(tr("Home all: %1").arg(error), 5000);
    updateManualState(m_sim->status());
}

void MainWindow::onManualFinished(const QString &message)
{
    showRestFrame();
    if (!message.isEmpty())
        statusBar()->showMessage(message, 6000);
    m_modalBar->setModal(m_manual->modal(), -1.0, false);
    m_modalBar->setActualFeed(-1.0);
    m_modalBar->setProgress(0, 0, -1.0);
    updateManualState(m_sim->status());
}

void MainWindow::updateManualState(const control::RunnerStatus &st)
{
    // MDI and jog while the machine stands: not while a program runs or holds, nor in alarm.
    // During a manual move the MDI line stays editable (the next command may be typed; Enter
    // is refused until the machine stands), so it keeps the keyboard focus.
    if (linuxcncConnected()) {
        updateManualStateLinuxcnc();
        return;
    }
    const bool alarm = st.loaded && st.state == control::MachineState::Alarm;
    const bool manual = m_manual->running() != ManualControl::Kind::None;
    const bool program = runnerBusy(st) && !manual;
    const QString reason = alarm ? tr("The machine is in alarm: press Reset first.")
                                 : tr("Not while the machine moves or a program is held.");
    m_mdi->setAvailable(!(program || alarm), program || alarm ? reason : QString());
    m_jog->setAvailable(!(program || alarm || manual), reason);
    m_jog->setHomeAvailable(!(program || alarm || manual), reason);
    if (!manual && !runnerBusy(st))
        m_modalBar->setActualFeed(-1.0);
}

bool MainWindow::resultStartsHere() const
{
    const auto &result = m_session->result();
    if (!result || !result->report.program)
        return false;
    const gcode::Position &start = result->report.program->start;
    const gcode::Position here = m_manual->position();
    for (std::size_t i = 0; i < start.size(); ++i)
        if (std::abs(start[i] - here[i]) > 1e-9)
            return false;
    return true;
}

void MainWindow::showLiveValues(const std::vector<control::ControlSample> &samples)
{
    const control::ControlSample &last = samples.back();
    const auto &trajectory = m_sim->trajectory();
    if (!trajectory)
        return;
    const gcode::Program &program = trajectory->program();
    if (last.command < program.commands.size()) {
        // The feed of the move executing, or (at a dwell, a stop, ...) of the last one before.
        double feed = -1.0;
        bool rapid = false;
        const std::size_t lookBack = std::min<std::size_t>(last.command + 1, 64);
        for (std::size_t k = 0; k < lookBack; ++k) {
            const gcode::Command &c = program.commands[last.command - k];
            if (c.isMotion()) {
                rapid = k == 0 && c.motion == gcode::MotionKind::Rapid;
                if (rapid || c.motion != gcode::MotionKind::Rapid) {
                    feed = rapid ? -1.0 : c.value;
                    break;
                }
            }
        }
        m_modalBar->setModal(program.modalAt(last.command), feed, rapid);
    }
    // The tool tip's speed over the batch (about 30 ms).
    const control::ControlSample &first = samples.front();
    const double dt = last.time - first.time;
    if (dt > 0.0)
        m_modalBar->setActualFeed((last.poseActual.position - first.poseActual.position).norm() / dt
                                  * 60.0);
    const control::RunnerStatus st = m_sim->status();
    const double fraction = st.duration > 0.0 ? last.plannedTime / st.duration : 0.0;
    switch (m_manual->running()) {
    case ManualControl::Kind::None:
        m_modalBar->setProgress(executingLocation(program, last.command, last.line).line,
                                program.lineCount, fraction);
        break;
    case ManualControl::Kind::Mdi:
        m_modalBar->setProgress(0, 0, fraction, tr("MDI", "manual data input running"));
        break;
    case ManualControl::Kind::Jog:
        m_modalBar->setProgress(0, 0, -1.0, tr("Jogging"));
        break;
    case ManualControl::Kind::Home:
        m_modalBar->setProgress(0, 0, fraction, tr("Homing"));
        break;
    }
}

} // namespace hexamill::ui
