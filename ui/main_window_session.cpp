// MainWindow's session: autosave and crash recovery, reopening the last program at start,
// the welcome page of an empty window, the Open dialog's first folder, and the Help menu
// (issue 16, items 9 and 11). The window's other files call into here through a few hooks.

#include "ui/autosave.h"
#include "ui/editor/program_editor.h"
#include "ui/help/help_dialog.h"
#include "ui/help/welcome_page.h"
#include "ui/main_window.h"
#include "ui/program_document.h"
#include "ui/program_session.h"
#include "ui/prompter.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTextDocument>

#include <cmath>

namespace hexamill::ui {

void MainWindow::createSessionParts()
{
    m_autosave = new Autosave(m_document, this);
    connect(m_autosave, &Autosave::tooLarge, this, [this] {
        statusBar()->showMessage(
            tr("The program is too large to autosave: save it yourself (Ctrl+S)."), 10000);
    });
    m_welcome = new WelcomePage(this);
    m_programStack->addWidget(m_welcome);
    m_programStack->setCurrentWidget(m_welcome);
    // The keyboard starts here, as it started in the editor this page covers (inside the
    // program panel, where the jog keys stay off).
    m_welcome->setFocus();
    connect(m_welcome, &WelcomePage::openRequested, this,
            [this](const QString &path) { openFile(path); });
    connect(m_welcome, &WelcomePage::openDialogRequested, this, &MainWindow::openDialog);
    connect(m_welcome, &WelcomePage::newRequested, this, [this] {
        newFile();
        m_editor->setFocus();
    });
    // Text that arrives another way (a test, a recovery) shows the editor.
    connect(m_document, &ProgramDocument::changed, this, [this] {
        if (m_programStack->currentWidget() == m_welcome && !m_document->isEmpty())
            showProgramPage();
    });
}

void MainWindow::startSession(const QStringList &files)
{
    if (offerRecovery())
        return;
    if (!files.isEmpty()) {
        openFile(files.constFirst());
        return;
    }
    // The last program comes back (if it is still there).
    QSettings s;
    const QStringList recent = s.value(QStringLiteral("files/recent")).toStringList();
    if (recent.isEmpty() || !QFileInfo(recent.constFirst()).isFile())
        return;
    // And the 3D view as it was left, if it was left on this program (numbers checked: a
    // damaged entry is ignored and the program framed as usual).
    if (QFileInfo(s.value(QStringLiteral("view/cameraProgram")).toString())
        == QFileInfo(recent.constFirst())) {
        QList<double> camera;
        for (const QVariant &v : s.value(QStringLiteral("view/camera")).toList()) {
            bool ok = false;
            const double x = v.toDouble(&ok);
            if (ok && std::isfinite(x))
                camera << x;
        }
        // (After openFile(), which forgets any camera: its analysis ends later, in the loop.)
        if (openFile(recent.constFirst()) && camera.size() == 6 && camera[5] > 0.0)
            m_startCamera = camera;
        return;
    }
    openFile(recent.constFirst());
}

bool MainWindow::offerRecovery()
{
    for (const OrphanRecovery &orphan : Autosave::orphans()) {
        QString error;
        const std::optional<RecoveryData> data = Autosave::read(orphan.path, &error);
        if (!data) {
            // Kept for whoever wants to look, but not offered again.
            const QString kept = orphan.path + QStringLiteral(".damaged");
            QFile::remove(kept);
            QFile::rename(orphan.path, kept);
            Autosave::discard(orphan.path);
            m_prompter->warning(
                this, tr("Recover Unsaved Changes"),
                tr("%1\n\nThe file was kept as %2.").arg(error, QDir::toNativeSeparators(kept)));
            continue;
        }
        const QString name = data->filePath.isEmpty() ? m_document->displayName()
                                                      : QFileInfo(data->filePath).fileName();
        const QDateTime when = data->savedAt.isValid() ? data->savedAt : orphan.modified;
        const Prompter::Recovery answer = m_prompter->recovery(
            this, tr("Recover Unsaved Changes"),
            tr("HexaMill did not close properly. Unsaved changes to %1 were autosaved at %2.\n\n"
               "Recover them? They open as unsaved changes; the file on disk stays as it is "
               "until you save.")
                .arg(name, QLocale().toString(when, QLocale::ShortFormat)));
        if (answer == Prompter::Recovery::Later)
            return false;
        if (answer == Prompter::Recovery::Discard) {
            Autosave::discard(orphan.path);
            continue;
        }
        restoreRecovered(*data);
        Autosave::discard(orphan.path); // this window's own recovery file holds the text now
        return true;
    }
    return false;
}

void MainWindow::restoreRecovered(const RecoveryData &data)
{
    m_loading = true;
    m_document->restoreRecovered(data.filePath, data.text);
    m_loading = false;
    m_editor->attachDocument(m_document->textDocument());
    showProgramPage();
    forgetLastRun();
    m_session->textChanged();
    m_fitPathOnLoad = true;
    startAnalysis();
    m_autosave->saveNow();
    m_autosave->waitForIdle();
    statusBar()->showMessage(tr("Recovered unsaved changes to %1").arg(m_document->displayName()),
                             8000);
}

QString MainWindow::openDialogFolder()
{
    // The folder of the last program, else the examples.
    const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &f : recent)
        if (QFileInfo(f).dir().exists())
            return QFileInfo(f).absolutePath();
    return WelcomePage::examplesDirectory();
}

QMenu *MainWindow::createHelpMenu()
{
    QMenu *help = menuBar()->addMenu(QString());
    QAction *guideAct = help->addAction(QString(), QKeySequence::HelpContents, this,
                                        [this] { showHelp(HelpDialog::Page::Guide); });
    QAction *keysAct
        = help->addAction(QString(), this, [this] { showHelp(HelpDialog::Page::Shortcuts); });
    QAction *codesAct
        = help->addAction(QString(), this, [this] { showHelp(HelpDialog::Page::Codes); });
    help->addSeparator();
    addTranslated([=] {
        guideAct->setText(tr("&User Guide"));
        keysAct->setText(tr("&Keyboard Shortcuts"));
        codesAct->setText(tr("Supported &G-codes"));
    });
    return help;
}

HelpDialog *MainWindow::showHelp(HelpDialog::Page page)
{
    if (!m_help)
        m_help = new HelpDialog(this);
    m_help->showPage(page);
    return m_help;
}

} // namespace hexamill::ui
