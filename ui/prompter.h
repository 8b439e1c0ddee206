#pragma once

#include <QMessageBox>
#include <QString>

#include <optional>

class QWidget;

namespace hexamill::ui {

/// The questions and messages the main window puts to the operator, behind one interface: the
/// window is given one (DialogPrompter by default) and tests give it a fake that answers at
/// once and records what was asked, instead of a modal dialog nobody can click offscreen.
/// Arguments and answers are those of QMessageBox, QFileDialog and QInputDialog.
class Prompter
{
public:
    virtual ~Prompter() = default;

    /// A question with a choice of buttons (QMessageBox::question); the button pressed.
    virtual QMessageBox::StandardButton question(QWidget *parent, const QString &title,
                                                 const QString &text,
                                                 QMessageBox::StandardButtons buttons
                                                 = QMessageBox::Yes | QMessageBox::No,
                                                 QMessageBox::StandardButton defaultButton
                                                 = QMessageBox::NoButton)
        = 0;
    /// A warning, possibly with a choice (QMessageBox::warning); the button pressed.
    virtual QMessageBox::StandardButton warning(QWidget *parent, const QString &title,
                                                const QString &text,
                                                QMessageBox::StandardButtons buttons
                                                = QMessageBox::Ok,
                                                QMessageBox::StandardButton defaultButton
                                                = QMessageBox::NoButton)
        = 0;
    /// A message to acknowledge (QMessageBox::information).
    virtual void information(QWidget *parent, const QString &title, const QString &text) = 0;
    /// An alarm: a critical message that does not block (it stays until closed).
    virtual void alarm(QWidget *parent, const QString &title, const QString &text) = 0;
    /// The About box (QMessageBox::about).
    virtual void about(QWidget *parent, const QString &title, const QString &text) = 0;
    /// A file to open (QFileDialog::getOpenFileName); empty when cancelled.
    virtual QString openFileName(QWidget *parent, const QString &caption, const QString &dir,
                                 const QString &filter)
        = 0;
    /// A file to write (QFileDialog::getSaveFileName); empty when cancelled.
    virtual QString saveFileName(QWidget *parent, const QString &caption, const QString &dir,
                                 const QString &filter)
        = 0;
    /// A whole number in [min, max], starting at `value` (QInputDialog::getInt); empty when
    /// cancelled.
    virtual std::optional<int> integer(QWidget *parent, const QString &title, const QString &label,
                                       int value, int min, int max)
        = 0;

    /// The answer to "recover the unsaved edits of a HexaMill that did not close?".
    enum class Recovery {
        Recover, ///< restore the text into the editor (unsaved)
        Discard, ///< delete the recovery file
        Later,   ///< keep the file and ask at the next start (the dialog was closed)
    };
    /// Asks whether to recover autosaved edits (`text` names the file and the time). Not pure:
    /// the default is the dialog (Recover / Discard), which a test's prompter replaces.
    virtual Recovery recovery(QWidget *parent, const QString &title, const QString &text);
};

/// The operator's prompter: Qt's standard dialogs.
class DialogPrompter final : public Prompter
{
public:
    QMessageBox::StandardButton question(QWidget *parent, const QString &title, const QString &text,
                                         QMessageBox::StandardButtons buttons,
                                         QMessageBox::StandardButton defaultButton) override;
    QMessageBox::StandardButton warning(QWidget *parent, const QString &title, const QString &text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton defaultButton) override;
    void information(QWidget *parent, const QString &title, const QString &text) override;
    void alarm(QWidget *parent, const QString &title, const QString &text) override;
    void about(QWidget *parent, const QString &title, const QString &text) override;
    QString openFileName(QWidget *parent, const QString &caption, const QString &dir,
                         const QString &filter) override;
    QString saveFileName(QWidget *parent, const QString &caption, const QString &dir,
                         const QString &filter) override;
    std::optional<int> integer(QWidget *parent, const QString &title, const QString &label,
                               int value, int min, int max) override;
};

} // namespace hexamill::ui
