// MainWindow's work offsets: the Work Offsets page and its touch-off, the work frame of the
// read-out at rest, the placement Place proposes and the one stored with a program, and the
// refusal to run a machine that is not homed. The offsets themselves are ProgramSession's.

#include "hexamill/validate/placement.h"
#include "ui/analysis.h"
#include "ui/dro_panel.h"
#include "ui/format.h"
#include "ui/machine_readout.h"
#include "ui/main_window.h"
#include "ui/manual_control.h"
#include "ui/placement_controller.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/settings/preferences_dialog.h"
#include "ui/settings/work_offsets_dialog.h"
#include "ui/simulation_controller.h"

#include <QFileInfo>
#include <QStatusBar>

namespace hexamill::ui {

void MainWindow::setWorkOffsets(const std::array<gcode::Position, 9> &table,
                                const gcode::Position &g92)
{
    m_session->setWorkOffsets(table, g92);
    fillWorkOffsetsPage();
    showRestFrame();
    showWorkOffset();
    // Validated again: an offset decides whether the program is in reach.
    startAnalysis();
}

WorkOffsetsDialog *MainWindow::workOffsetsPage()
{
    if (!m_offsetsPage) {
        m_offsetsPage = new WorkOffsetsDialog(this);
        connect(m_offsetsPage, &WorkOffsetsDialog::applied, this,
                [this] { setWorkOffsets(m_offsetsPage->table(), m_offsetsPage->g92()); });
        // Touch-off is at the machine's position now: kept current while the page is open.
        connect(m_manual, &ManualControl::positionChanged, m_offsetsPage,
                [this] { m_offsetsPage->setMachinePosition(m_manual->position()); });
    }
    fillWorkOffsetsPage();
    return m_offsetsPage;
}

void MainWindow::showWorkOffsetsPage()
{
    WorkOffsetsDialog *page = workOffsetsPage();
    if (!page->isVisible()) {
        // At the window's left: the read-out on the right stays in sight while touching off.
        page->adjustSize();
        const QRect frame = geometry();
        page->move(frame.left() + 8,
                   frame.top() + std::max(0, (frame.height() - page->height()) / 3));
    }
    page->show();
    page->raise();
    page->activateWindow();
}

void MainWindow::fillWorkOffsetsPage()
{
    if (!m_offsetsPage)
        return;
    QString note;
    if (m_session->programPlacement())
        note = tr("G54 is the placement stored with %1 (Place on the Machine); it applies while "
                  "that program is open, and an edit of G54 is stored with it.")
                   .arg(m_document->displayName());
    m_offsetsPage->setInches(PreferencesDialog::inches()); // in the read-out's unit
    m_offsetsPage->setOffsets(m_session->workOffsets(), m_session->g92(),
                              m_manual->modal().coordSystem, note);
    m_offsetsPage->setMachinePosition(m_manual->position());
}

WorkFrame MainWindow::restFrame() const
{
    WorkFrame f;
    f.system = m_manual->modal().coordSystem;
    f.origin = m_session->workOffsets()[std::size_t(std::clamp(f.system, 0, 8))];
    f.local = m_session->g92();
    f.rotationDeg = m_manual->modal().rotationDeg;
    return f;
}

void MainWindow::showRestFrame()
{
    // During a run the samples bring the executing command's frame.
    if (!machineBusy())
        m_readout->setRestFrame(restFrame());
}

void MainWindow::useProgramOffsets()
{
    const bool stored = m_session->setProgram(m_document->filePath());
    if (stored)
        statusBar()->showMessage(tr("G54 is the placement stored with %1: %2")
                                     .arg(QFileInfo(m_document->filePath()).fileName(),
                                          workOffsetText(m_session->workOffset())),
                                 8000);
    fillWorkOffsetsPage();
    showRestFrame();
    showWorkOffset();
}

void MainWindow::proposePlacement(const PlacementProposal &proposal)
{
    const validate::Placement &p = proposal.placement;
    const QString g10 = QString::fromStdString(validate::placementGcode(p.offset));
    const QString where = m_document->filePath().isEmpty()
                              ? tr("The program is not saved: the offset is used, not stored.")
                              : tr("It is stored with %1 and comes back when you open it again; "
                                   "other programs keep the machine's G54.")
                                    .arg(QFileInfo(m_document->filePath()).fileName());
    // The validation's margin (the one the validation panel will show after Yes), not the
    // search's own score over its sampled poses.
    const QString checked
        = proposal.valid
              ? tr("Validated there from where the machine stands: smallest stroke margin %1 mm "
                   "(actuator %2, line %3).")
                    .arg(proposal.strokeMarginMm, 0, 'f', 2)
                    .arg(proposal.strokeLeg + 1)
                    .arg(proposal.strokeLine)
              : tr("Validated there from where the machine stands, the program is not valid: "
                   "%n error(s); the validation panel lists them after Yes.",
                   "", int(proposal.errors));
    const QMessageBox::StandardButton answer
        = m_prompter->question(this, tr("Place program"),
                               tr("Work offset found: %1\n%2\n\nUse it as G54 for this program? "
                                  "%3",
                                  "%1 = the G10 line, %2 = its validation, %3 = where it is stored")
                                   .arg(g10, checked, where));
    if (answer != QMessageBox::Yes) {
        statusBar()->showMessage(tr("Placement not used: the work offsets are unchanged."), 6000);
        return;
    }
    m_session->setProgramPlacement(p.offset);
    setWorkOffsets(m_session->workOffsets(), m_session->g92());
}

void MainWindow::showHomed(bool homed)
{
    m_homedLabel->setText(homed ? QString() : tr("<b style='color:#c03030'>NOT HOMED</b>"));
    m_homedLabel->setToolTip(homed ? QString()
                                   : tr("Programs and MDI moves are refused until the machine "
                                        "is homed (Home all); jogging works."));
    m_homedLabel->setVisible(!homed);
    updateRunState();
}

bool MainWindow::refuseUnhomed()
{
    if (m_manual->homed())
        return false;
    statusBar()->showMessage(tr("Refused: the machine is not homed. Press Home all first."), 8000);
    return true;
}

} // namespace hexamill::ui
