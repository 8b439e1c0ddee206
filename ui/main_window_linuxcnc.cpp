// MainWindow and LinuxCNC (issue 18 item 2): Machine ▸ Connect to LinuxCNC…, the run controls
// routed to LinuxCNC while it is connected, its polls on the read-out, the charts and the
// status bar, and its errors in the diagnostics panel. The work is LinuxcncBackend's.

#include "hexamill/common/units.h"
#include "ui/charts/charts_panel.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/dro_panel.h"
#include "ui/editor/program_editor.h"
#include "ui/linuxcnc_backend.h"
#include "ui/machine_readout.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/password_store.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/run_controls.h"
#include "ui/settings/linuxcnc_dialog.h"
#include "ui/simulation_backend.h"
#include "ui/simulation_controller.h"

#include <QAction>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QPointer>
#include <QStatusBar>
#include <QTimer>

#include <cmath>

namespace hexamill::ui {

namespace {

/// Whether LinuxCNC's pose (mm, deg) is the pose the program was validated from: a program is
/// validated from where the machine stands, and a start elsewhere is another path.
bool standsWhereValidated(const Pose &validatedFrom, const std::array<double, 6> &lcncPose)
{
    for (int k = 0; k < 3; ++k)
        if (std::abs(validatedFrom.position[k] - lcncPose[std::size_t(k)]) > 0.001
            || std::abs(radToDeg(validatedFrom.angles[k]) - lcncPose[std::size_t(k + 3)]) > 0.001)
            return false;
    return true;
}

} // namespace

MachineBackend *MainWindow::backend() const
{
    return linuxcncConnected() ? static_cast<MachineBackend *>(m_lcnc)
                               : static_cast<MachineBackend *>(m_simBackend);
}

bool MainWindow::linuxcncConnected() const
{
    return m_lcnc->connected();
}

void MainWindow::createLinuxcncActions(QMenu *machine)
{
    machine->addSeparator();
    m_connectAct = machine->addAction(QString(), this, &MainWindow::showLinuxcncDialog);
    m_connectAct->setObjectName(QStringLiteral("ConnectLinuxcnc"));
    m_machineOnAct = machine->addAction(QString(), this, [this] { backend()->machineOn(); });
    m_disconnectAct = machine->addAction(QString(), this, &MainWindow::disconnectLinuxcnc);
    m_machineOnAct->setEnabled(false);
    m_disconnectAct->setEnabled(false);
    addTranslated([this] {
        m_connectAct->setText(tr("Connect to Linux&CNC…"));
        m_connectAct->setStatusTip(
            tr("Run programs on a real machine: LinuxCNC moves, HexaMill validates"));
        m_machineOnAct->setText(tr("LinuxCNC: Estop Reset and &Machine On"));
        m_disconnectAct->setText(tr("&Disconnect from LinuxCNC"));
        if (m_stateLabel && linuxcncConnected())
            m_stateLabel->setText(linuxcncStateText());
    });
    connect(m_lcnc, &LinuxcncBackend::linkChanged, this, &MainWindow::onLinuxcncLink);
    connect(m_lcnc, &LinuxcncBackend::sampleReady, this, &MainWindow::onLinuxcncSample);
    connect(m_lcnc, &LinuxcncBackend::message, this, &MainWindow::onMachineMessage);
    connect(m_simBackend, &MachineBackend::message, this, &MainWindow::onMachineMessage);
    connect(m_lcnc, &LinuxcncBackend::runEnded, this, [this](const control::Metrics &metrics) {
        m_charts->setMetrics(metrics, true, true);
        statusBar()->showMessage(tr("LinuxCNC finished the program"), 6000);
    });
}

void MainWindow::showLinuxcncDialog()
{
    auto *dialog = new LinuxcncDialog(m_passwords, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const LinuxcncConnection c = dialog->connection();
        QPointer<MainWindow> self(this);
        dialog->store([self](const QString &error) {
            if (self && !error.isEmpty())
                self->statusBar()->showMessage(
                    tr("The passwords were not stored in the keyring: %1").arg(error), 8000);
        });
        connectLinuxcnc(c);
    });
    dialog->open();
}

void MainWindow::connectLinuxcnc(const LinuxcncConnection &connection)
{
    if (m_sim->busy()) {
        m_prompter->information(this, tr("LinuxCNC"),
                                tr("Stop the simulation before connecting to LinuxCNC."));
        return;
    }
    m_diagnostics->clearMachineMessages();
    m_lcncShownKey = -1;
    const QString machineName = m_session->machineFile().isEmpty()
                                    ? tr("the built-in machine")
                                    : QFileInfo(m_session->machineFile()).fileName();
    m_lcnc->connectTo(connection, m_session->machine(), machineName);
}

void MainWindow::disconnectLinuxcnc()
{
    m_lcnc->disconnectFrom();
    statusBar()->showMessage(tr("Disconnected from LinuxCNC"), 6000);
}

QString MainWindow::linuxcncStateText() const
{
    using Link = LinuxcncBackend::Link;
    const QString where = m_lcnc->where();
    switch (m_lcnc->link()) {
    case Link::Offline:
        return tr("LinuxCNC %1: disconnected").arg(where);
    case Link::Connecting:
        return tr("LinuxCNC %1: connecting…").arg(where);
    case Link::Refused:
        return tr("LinuxCNC %1: configuration does not match, refused").arg(where);
    case Link::Checking:
    case Link::Ready:
        break;
    }
    const MachineStatus s = m_lcnc->machineStatus();
    QString state;
    switch (s.state) {
    case MachineStatus::State::EStop:
        state = tr("ESTOP");
        break;
    case MachineStatus::State::MachineOff:
        state = tr("machine off");
        break;
    case MachineStatus::State::Running:
        state = tr("running");
        break;
    case MachineStatus::State::Held:
        state = tr("held", "LinuxCNC paused: stopped on the path");
        break;
    default:
        state = s.homed ? tr("idle") : tr("not homed");
    }
    return tr("LinuxCNC %1: %2", "%1 = host:port, %2 = its state").arg(where, state);
}

void MainWindow::onLinuxcncLink()
{
    using Link = LinuxcncBackend::Link;
    const Link link = m_lcnc->link();
    m_disconnectAct->setEnabled(link != Link::Offline);
    m_machineOnAct->setEnabled(link == Link::Checking || link == Link::Ready);
    m_stateLabel->setText(linuxcncStateText());
    m_lcncShownKey = -1;
    switch (link) {
    case Link::Ready:
        statusBar()->showMessage(
            tr("LinuxCNC %1 matches the machine file: programs run on it").arg(m_lcnc->where()),
            8000);
        break;
    case Link::Refused:
        // After the poll's callback returns: a modal box must not run inside the socket's.
        QTimer::singleShot(0, this, [this] {
            if (m_lcnc->link() == LinuxcncBackend::Link::Refused)
                m_prompter->warning(this, tr("LinuxCNC"),
                                    tr("HexaMill refuses to run programs on this LinuxCNC.\n\n%1")
                                        .arg(m_lcnc->refusal()),
                                    QMessageBox::Ok, QMessageBox::Ok);
        });
        break;
    case Link::Offline:
        statusBar()->showMessage(tr("LinuxCNC %1: disconnected").arg(m_lcnc->where()), 8000);
        // The displays return to the simulated machine, where it stands.
        m_readout->showAtRest(m_session->machine(), m_manual->pose());
        showHomed(m_manual->homed());
        break;
    default:
        break;
    }
    updateRunState();
}

void MainWindow::onLinuxcncSample(const control::ControlSample &sample)
{
    const bool running = m_lcnc->running() && sample.state != control::MachineState::Idle;
    m_readout->showSample(sample);
    if (running) {
        m_charts->appendSamples({sample});
        setExecutingLine(int(sample.line));
        m_shownLine = sample.line;
        m_lineShown = true;
        m_lineLabel->setText(lineLabelText());
    }
    // The labels and the run controls only when LinuxCNC's state changes (25 polls a second).
    const MachineStatus s = m_lcnc->machineStatus();
    const int key = int(s.state) * 4 + int(s.homed) * 2 + int(m_lcnc->running());
    if (key != m_lcncShownKey) {
        m_lcncShownKey = key;
        m_stateLabel->setText(linuxcncStateText());
        m_dro->setStatus(m_lcnc->runnerStatus(programReady()));
        showHomed(s.homed); // (LinuxCNC's homing, not the simulated machine's; updates the run)
    }
}

void MainWindow::onMachineMessage(bool error, const QString &text)
{
    const int line = linuxcncConnected() ? m_lcnc->lcncStatus().programLine : 0;
    m_diagnostics->addMachineMessage(error ? Severity::Error : Severity::Note, text, line);
    statusBar()->showMessage(error ? tr("LinuxCNC error: %1").arg(text) : text, 8000);
}

void MainWindow::cycleStartOnLinuxcnc()
{
    const linuxcnc::LinuxcncStatus &st = m_lcnc->lcncStatus();
    if (st.program == linuxcnc::ProgramStatus::Paused) {
        m_lcnc->resume();
        return;
    }
    if (st.program == linuxcnc::ProgramStatus::Running)
        return;
    QString refusal;
    if (!programReady())
        refusal = notReadyReason();
    else if (m_lcnc->link() == LinuxcncBackend::Link::Refused)
        refusal = tr("LinuxCNC's configuration does not match the machine file");
    else if (m_lcnc->link() != LinuxcncBackend::Link::Ready)
        refusal = tr("LinuxCNC is not homed: press Home all first");
    else if (!standsWhereValidated(m_manual->pose(), st.pose))
        refusal = tr("the program was validated from where the simulated machine stands, and "
                     "LinuxCNC stands elsewhere: move it there first");
    else if (m_document->filePath().isEmpty() || m_document->isModified())
        refusal = tr("save the program first: LinuxCNC reads it from its file");
    if (!refusal.isEmpty()) {
        statusBar()->showMessage(
            tr("HexaMill refuses to send the program to LinuxCNC: %1").arg(refusal), 8000);
        return;
    }
    m_charts->clear();
    m_lcnc->startProgram(QFileInfo(m_document->filePath()).absoluteFilePath(),
                         m_session->trajectory());
}

} // namespace hexamill::ui
