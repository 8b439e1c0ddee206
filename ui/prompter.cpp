#include "ui/prompter.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QInputDialog>
#include <QPushButton>

namespace hexamill::ui {

Prompter::Recovery Prompter::recovery(QWidget *parent, const QString &title, const QString &text)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::NoButton, parent);
    box.setObjectName(QStringLiteral("RecoveryDialog"));
    QPushButton *recover = box.addButton(
        QCoreApplication::translate("hexamill::ui::Prompter", "&Recover"), QMessageBox::AcceptRole);
    QPushButton *discard
        = box.addButton(QCoreApplication::translate("hexamill::ui::Prompter", "&Discard"),
                        QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.setEscapeButton(QMessageBox::NoButton); // Esc or the close button: ask again next time
    box.exec();
    if (box.clickedButton() == recover)
        return Recovery::Recover;
    if (box.clickedButton() == discard)
        return Recovery::Discard;
    return Recovery::Later;
}

QMessageBox::StandardButton DialogPrompter::question(QWidget *parent, const QString &title,
                                                     const QString &text,
                                                     QMessageBox::StandardButtons buttons,
                                                     QMessageBox::StandardButton defaultButton)
{
    return QMessageBox::question(parent, title, text, buttons, defaultButton);
}

QMessageBox::StandardButton DialogPrompter::warning(QWidget *parent, const QString &title,
                                                    const QString &text,
                                                    QMessageBox::StandardButtons buttons,
                                                    QMessageBox::StandardButton defaultButton)
{
    return QMessageBox::warning(parent, title, text, buttons, defaultButton);
}

void DialogPrompter::information(QWidget *parent, const QString &title, const QString &text)
{
    QMessageBox::information(parent, title, text);
}

void DialogPrompter::alarm(QWidget *parent, const QString &title, const QString &text)
{
    // Not modal: the operator sees the machine and the program while the alarm is up.
    auto *box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void DialogPrompter::about(QWidget *parent, const QString &title, const QString &text)
{
    QMessageBox::about(parent, title, text);
}

QString DialogPrompter::openFileName(QWidget *parent, const QString &caption, const QString &dir,
                                     const QString &filter)
{
    return QFileDialog::getOpenFileName(parent, caption, dir, filter);
}

QString DialogPrompter::saveFileName(QWidget *parent, const QString &caption, const QString &dir,
                                     const QString &filter)
{
    return QFileDialog::getSaveFileName(parent, caption, dir, filter);
}

std::optional<int> DialogPrompter::integer(QWidget *parent, const QString &title,
                                           const QString &label, int value, int min, int max)
{
    bool ok = false;
    const int v = QInputDialog::getInt(parent, title, label, value, min, max, 1, &ok);
    if (!ok)
        return std::nullopt;
    return v;
}

} // namespace hexamill::ui
