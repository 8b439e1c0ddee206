// MainWindow's file handling: new, open (large programs read in the background), save,
// the recent files and machines, closing with unsaved changes, and dropped files.

#include "ui/analysis.h"
#include "ui/diagnostics/diagnostics_panel.h"
#include "ui/editor/large_program_view.h"
#include "ui/editor/program_editor.h"
#include "ui/large_file_reader.h"
#include "ui/main_window.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/prompter.h"
#include "ui/simulation_controller.h"
#include "ui/view3d/machine_view3d.h"

#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>

namespace hexamill::ui {

namespace {

constexpr int kMaxRecentFiles = 10;

} // namespace

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1[*] - HexaMill").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
}

bool MainWindow::maybeSave()
{
    if (!m_document->isModified())
        return true;
    const QMessageBox::StandardButton answer = m_prompter->warning(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::resetProgram()
{
    m_loading = true;
    m_document->clear();
    m_loading = false;
    m_editor->attachDocument(m_document->textDocument());
    showProgramPage();
}

void MainWindow::newFile()
{
    if (machineBusy() || !maybeSave())
        return;
    m_reader->cancel();
    resetProgram();
    m_session->clearResult();
    m_diagnostics->clear();
    forgetLastRun();
    updateRunState();
}

void MainWindow::forgetLastRun()
{
    // The path, the line and the times of the program before go at once, not when the new one
    // is validated: the simulation drops it (runReset shows the machine at rest, no line).
    m_view->setTrajectory(nullptr, {});
    clearStock();
    m_sim->unload();
    m_session->setRunLoaded(false);
    useProgramOffsets();
}

bool MainWindow::openFile(const QString &path)
{
    if (machineBusy()) {
        m_prompter->information(this, tr("Open"),
                                tr("A program is running. Stop it before opening another."));
        return false;
    }
    if (!maybeSave())
        return false;
    if (ProgramDocument::opensReadOnly(path))
        return openLarge(path);
    m_reader->cancel();
    QString error;
    m_loading = true;
    const bool ok = m_document->load(path, &error);
    m_loading = false;
    if (!ok) {
        statusBar()->showMessage(error, 8000);
        m_prompter->warning(this, tr("Open"), error);
        return false;
    }
    m_editor->attachDocument(m_document->textDocument());
    showProgramPage();
    forgetLastRun();
    if (!m_editor->highlighterActive())
        statusBar()->showMessage(tr("Long program: syntax colouring is off"), 6000);
    addRecent(m_document->filePath());
    m_session->textChanged();
    m_fitPathOnLoad = true;
    m_startCamera.clear(); // a program opened by hand is framed
    startAnalysis();
    return true;
}

bool MainWindow::openLarge(const QString &path)
{
    // The analysis reads the file itself (memory-mapped) and starts at once; the text for the
    // view is read and indexed meanwhile, off the GUI thread.
    m_reader->cancel();
    m_loading = true;
    m_document->beginLargeLoad(path);
    m_loading = false;
    m_editor->attachDocument(m_document->textDocument());
    m_largeView->setText(nullptr);
    m_largeBanner->setText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    showProgramPage();
    forgetLastRun();
    m_session->clearResult();
    m_session->textChanged();
    m_fitPathOnLoad = true;
    m_startCamera.clear(); // a program opened by hand is framed
    startAnalysis();
    m_reader->read(m_document->filePath());
    return true;
}

void MainWindow::onLargeRead(const QString &path,
                             const std::shared_ptr<const LineIndexedText> &text,
                             const QString &error)
{
    if (!text) {
        m_analysis->cancel();
        resetProgram();
        m_diagnostics->clear();
        m_view->setTrajectory(nullptr, {});
        statusBar()->showMessage(error, 8000);
        m_prompter->warning(this, tr("Open"), error);
        updateRunState();
        return;
    }
    m_loading = true;
    m_document->setLargeText(text);
    m_loading = false;
    m_largeView->setText(text);
    // Lines as the parser counts them (the view shows the empty line after a final line end).
    int programLines = text->lineCount();
    if (!text->bytes.isEmpty() && (text->bytes.back() == '\n' || text->bytes.back() == '\r'))
        --programLines;
    m_largeBanner->setText(
        tr("%1: %Ln lines, shown read-only (programs over %2 MB are not edited here, so that "
           "opening them stays instant).",
           nullptr, programLines)
            .arg(QFileInfo(path).fileName())
            .arg(ProgramDocument::kEditableBytes >> 20));
    if (const auto &result = m_session->result())
        m_largeView->setDiagnostics(ownDiagnostics(result->report));
    addRecent(path);
    updateTitle();
    updateRunState();
}

void MainWindow::showProgramPage()
{
    m_programStack->setCurrentIndex(m_document->isLarge() ? 1 : 0);
}

void MainWindow::goToProgramLine(int line, int column)
{
    if (m_document->isLarge())
        m_largeView->goToLine(line, column);
    else
        m_editor->goToLine(line, column);
}

void MainWindow::setExecutingLine(int line)
{
    if (m_document->isLarge())
        m_largeView->setExecutingLine(line);
    else
        m_editor->setExecutingLine(line);
}

int MainWindow::currentProgramLine() const
{
    return m_document->isLarge() ? m_largeView->currentLine() : m_editor->currentLine();
}

void MainWindow::openDialog()
{
    const QString path = m_prompter->openFileName(
        this, tr("Open G-code program"), openDialogFolder(),
        tr("G-code programs (*.nc *.ngc *.gcode *.tap *.cnc);;All files (*)"));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    QString error;
    if (!m_document->save(m_document->filePath(), &error)) {
        m_prompter->warning(this, tr("Save"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_document->filePath()), 4000);
    return true;
}

bool MainWindow::saveAs()
{
    const QString path
        = m_prompter->saveFileName(this, tr("Save program as"), m_document->filePath(),
                                   tr("G-code programs (*.nc *.ngc *.gcode)"));
    if (path.isEmpty())
        return false;
    QString error;
    if (!m_document->save(path, &error)) {
        m_prompter->warning(this, tr("Save"), error);
        return false;
    }
    addRecent(path);
    return true;
}

void MainWindow::addRecent(const QString &path)
{
    QSettings s;
    QStringList files = s.value(QStringLiteral("files/recent")).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    s.setValue(QStringLiteral("files/recent"), files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &f : files) {
        QAction *a
            = m_recentMenu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); });
        a->setToolTip(f);
        a->setStatusTip(f);
    }
    m_recentMenu->setEnabled(!files.isEmpty());
    rebuildMachineBox();
}

void MainWindow::rebuildMachineBox()
{
    // Machine selector: the built-in machine, the one in use, machines used before.
    if (!m_machineBox)
        return;
    const QString &current = m_session->machineFile();
    m_machineBox->clear();
    m_machineBox->addItem(tr("Built-in: %1").arg(QString::fromStdString(defaultMachine().name)),
                          QString());
    QStringList machines = ProgramSession::recentMachineFiles();
    if (!current.isEmpty() && !machines.contains(current))
        machines.prepend(current);
    for (const QString &m : machines)
        m_machineBox->addItem(QFileInfo(m).fileName(), m);
    m_machineBox->addItem(tr("Load machine file…"), QStringLiteral("<load>"));
    m_machineBox->setCurrentIndex(std::max(0, m_machineBox->findData(current)));
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (machineBusy()) {
        const QMessageBox::StandardButton answer
            = m_prompter->question(this, tr("Quit"), tr("A program is running. Stop it and quit?"),
                                   QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
    }
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) {
        event->ignore();
        return;
    }
    const QString path = urls.front().toLocalFile();
    if (!isProgramFile(path)) {
        event->ignore();
        const QString msg = tr("HexaMill opens G-code programs (.nc, .ngc, .gcode, .tap, .cnc); "
                               "%1 is not one.")
                                .arg(QFileInfo(path).fileName());
        statusBar()->showMessage(msg, 8000);
        m_prompter->information(this, tr("Open"), msg);
        return;
    }
    event->acceptProposedAction();
    openFile(path);
}

} // namespace hexamill::ui
