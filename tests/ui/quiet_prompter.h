#pragma once

// A prompter for the main-window tests: it never opens a dialog. Every question gets
// `answer`, a warning that offers Discard discards (unsaved edits never block a test), and
// what was asked is recorded for the test to check.

#include "ui/prompter.h"

#include <QString>
#include <QStringList>

namespace hexamill::test {

class QuietPrompter final : public ui::Prompter
{
public:
    explicit QuietPrompter(QMessageBox::StandardButton answer = QMessageBox::Yes)
        : answer(answer)
    {}

    QMessageBox::StandardButton answer;
    QStringList questions; ///< "title\ntext" of each question
    QStringList warnings;  ///< the text of each warning
    QStringList alarms;    ///< the text of each alarm

    QMessageBox::StandardButton question(QWidget *, const QString &title, const QString &text,
                                         QMessageBox::StandardButtons,
                                         QMessageBox::StandardButton) override
    {
        questions << title + QLatin1Char('\n') + text;
        return answer;
    }
    QMessageBox::StandardButton warning(QWidget *, const QString &, const QString &text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton) override
    {
        warnings << text;
        return buttons.testFlag(QMessageBox::Discard) ? QMessageBox::Discard : QMessageBox::Ok;
    }
    void information(QWidget *, const QString &, const QString &) override {}
    void alarm(QWidget *, const QString &, const QString &text) override { alarms << text; }
    void about(QWidget *, const QString &, const QString &) override {}
    QString openFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    QString saveFileName(QWidget *, const QString &, const QString &, const QString &) override
    {
        return {};
    }
    std::optional<int> integer(QWidget *, const QString &, const QString &, int, int, int) override
    {
        return std::nullopt;
    }
};

} // namespace hexamill::test
