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
#include "ui/modal_state_bar.h"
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

/// How far (mm, deg) a machine may stand from a program's validated start: a program is
/// validated from where the machine stands, and a start elsewhere is another path.
constexpr double kStartToleranceMm = 0.001;

bool samePosition(const gcode::Position &a, const gcode::Position &b)
{
    for (std::size_t k = 0; k < a.size(); ++k)
        if (std::abs(a[k] - b[k]) > kStartToleranceMm)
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
    m_recheckAct = machine->addAction(QString(), this, &MainWindow::checkLinuxcncAgain);
    m_recheckAct->setObjectName(QStringLiteral("CheckLinuxcncAgain"));
    m_disconnectAct = machine->addAction(QString(), this, &MainWindow::disconnectLinuxcnc);
    m_machineOnAct->setEnabled(false);
    m_recheckAct->setEnabled(false);
    m_disconnectAct->setEnabled(false);
    addTranslated([this] {
        m_connectAct->setText(tr("Connect to Linux&CNC…"));
        m_connectAct->setStatusTip(
            tr("Run programs on a real machine: LinuxCNC moves, HexaMill validates"));
        m_machineOnAct->setText(tr("LinuxCNC: Estop Reset and &Machine On"));
        m_recheckAct->setText(tr("LinuxCNC: Chec&k the Configuration Again"));
        m_recheckAct->setStatusTip(tr("Compare LinuxCNC's joints with the machine file again "
                                      "(after a refusal), without reconnecting"));
        m_disconnectAct->setText(tr("&Disconnect from LinuxCNC"));
        if (m_stateLabel && linuxcncConnected())
            m_stateLabel->setText(linuxcncStateText());
    });
    connect(m_lcnc, &LinuxcncBackend::linkChanged, this, &MainWindow::onLinuxcncLink);
    connect(m_lcnc, &LinuxcncBackend::sampleReady, this, &MainWindow::onLinuxcncSample);
    // LinuxCNC's active system beside the read-out's (the last one read at rest).
    connect(m_lcnc, &LinuxcncBackend::offsetsChanged, this, [this] {
        if (m_lcnc->offsets() && linuxcncConnected())
            m_dro->setLinuxcncSystem(m_lcnc->activeSystemName());
    });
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
    m_lcncShownTimes.reset();
    m_lcnc->connectTo(connection, m_session->machine(), linuxcncMachineName());
}

QString MainWindow::linuxcncMachineName() const
{
    return m_session->machineFile().isEmpty() ? tr("the built-in machine")
                                              : QFileInfo(m_session->machineFile()).fileName();
}

void MainWindow::checkLinuxcncAgain()
{
    m_lcnc->checkAgain(m_session->machine(), linuxcncMachineName());
    if (m_lcnc->link() == LinuxcncBackend::Link::Checking)
        statusBar()->showMessage(tr("LinuxCNC's configuration is checked again once it is homed"),
                                 6000);
}

gcode::Position MainWindow::validationStart() const
{
    if (linuxcncConnected() && m_lcnc->lcnc().polls() > 0 && m_lcnc->lcncStatus().allHomed())
        return m_lcnc->pose();
    return m_manual->position();
}

void MainWindow::revalidateFrom(const gcode::Position &here)
{
    if (m_loading || (m_document->textDocument()->isEmpty() && m_document->filePath().isEmpty()))
        return; // no program
    if (m_validatedFrom && samePosition(*m_validatedFrom, here))
        return;
    startAnalysis();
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
    m_recheckAct->setEnabled(link == Link::Refused || link == Link::Ready);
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
        // The displays return to the simulated machine, where it stands, and the program is
        // validated from there again.
        m_readout->showAtRest(m_session->machine(), m_manual->pose());
        m_dro->setLinuxcncSystem({});
        showHomed(m_manual->homed());
        m_dro->setStatus(m_sim->status());
        m_timeLabel->setText(timeLabelText(m_sim->status()));
        m_modalBar->setProgress(0, 0, -1.0);
        revalidateFrom(m_manual->position());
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
    // (With the program's own state: the machine's hides it in estop or machine off.)
    int key = int(s.state);
    key = key * 4 + int(m_lcnc->lcncStatus().program);
    key = key * 4 + int(s.homed) * 2 + int(m_lcnc->running());
    key = key * 2 + int(sample.state == control::MachineState::Finished);
    if (key != m_lcncShownKey) {
        m_lcncShownKey = key;
        m_lcncShownTimes.reset();
        m_stateLabel->setText(linuxcncStateText());
        showHomed(s.homed); // (LinuxCNC's homing, not the simulated machine's; updates the run)
    }
    showLinuxcncRun(sample);
    // LinuxCNC came to rest somewhere else (after a run, an MDI command or a jog, or at the
    // first homed poll): the program is validated from there, as after a simulated move.
    // Never while a program runs, and only once per place it stops at.
    if (m_lcnc->atRest())
        revalidateFrom(m_lcnc->pose());
}

void MainWindow::showLinuxcncRun(const control::ControlSample &sample)
{
    // The times as the simulated run shows them: in the read-out's run box, the status bar
    // and the progress bar; only when their text changes (tenths of a second).
    const bool ended = sample.state == control::MachineState::Finished;
    control::RunnerStatus st = m_lcnc->runnerStatus(true);
    st.loaded = programReady() || m_lcnc->running() || ended;
    const QString times = timeLabelText(st);
    if (times == m_lcncShownTimes)
        return;
    m_lcncShownTimes = times;
    m_dro->setStatus(st);
    m_timeLabel->setText(times);
    const auto &result = m_session->result();
    if (m_lcnc->running() && result && result->report.program && st.duration > 0.0)
        m_modalBar->setProgress(sample.line, result->report.program->lineCount,
                                st.plannedTime / st.duration);
    else
        m_modalBar->setProgress(0, 0, -1.0);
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
    else if (const auto &result = m_session->result();
             !result || !result->report.program
             || !samePosition(result->report.program->start, st.pose))
        // (Validated again from there once LinuxCNC stands still: onLinuxcncSample.)
        refusal = tr("LinuxCNC stands elsewhere than where the program was validated from; it "
                     "is validated again from there once LinuxCNC stands still");
    else if (m_document->filePath().isEmpty() || m_document->isModified())
        refusal = tr("save the program first: LinuxCNC reads it from its file");
    if (!refusal.isEmpty()) {
        statusBar()->showMessage(
            tr("HexaMill refuses to send the program to LinuxCNC: %1").arg(refusal), 8000);
        return;
    }
    // LinuxCNC runs the program with its own offsets: they must be the ones HexaMill
    // validated with (the system and offset of the first move; no tool length offset at the
    // start, as HexaMill starts in G49), read now, or nothing is sent.
    const auto &result = m_session->result();
    const int system = result->coordSystem;
    const gcode::Position offset = result->workOffset;
    QPointer<MainWindow> self(this);
    m_lcnc->readOffsets([self, system, offset,
                         validated = result](bool ok, const linuxcnc::LinuxcncOffsets &o) {
        if (!self)
            return;
        QString mismatch = !ok ? tr("LinuxCNC's offsets could not be read")
                               : LinuxcncBackend::offsetMismatch(o, system, offset, 0.0);
        if (mismatch.isEmpty() && self->m_session->result() != validated)
            mismatch = tr("the program was validated again meanwhile: press Cycle Start again");
        if (!mismatch.isEmpty()) {
            self->statusBar()->showMessage(
                tr("HexaMill refuses to send the program to LinuxCNC: %1").arg(mismatch), 15000);
            return;
        }
        self->m_charts->clear();
        self->m_lcnc->startProgram(QFileInfo(self->m_document->filePath()).absoluteFilePath(),
                                   self->m_session->trajectory());
    });
}

} // namespace hexamill::ui
