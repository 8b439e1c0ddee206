#pragma once

// A prompter for the session and help tests: answers at once and records what was asked.

#include "ui/prompter.h"

#include <QList>
#include <QString>

namespace hexamill::test {

class SessionPrompter final : public ui::Prompter
{
public:
    struct Prompt
    {
        QString kind, title, text, dir;
    };

    Recovery recoveryAnswer = Recovery::Recover;
    QList<Prompt> prompts;

    int count(const QString &kind) const
    {
        int n = 0;
        for (const Prompt &p : prompts)
            n += p.kind == kind ? 1 : 0;
        return n;
    }
    const Prompt *last(const QString &kind) const
    {
        for (auto it = prompts.rbegin(); it != prompts.rend(); ++it)
            if (it->kind == kind)
                return &*it;
        return nullptr;
    }

    QMessageBox::StandardButton question(QWidget *, const QString &title, const QString &text,
                                         QMessageBox::StandardButtons,
                                         QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("question"), title, text, {}});
        return QMessageBox::Yes;
    }
    QMessageBox::StandardButton warning(QWidget *, const QString &title, const QString &text,
                                        QMessageBox::StandardButtons buttons,
                                        QMessageBox::StandardButton) override
    {
        prompts.append({QStringLiteral("warning"), title, text, {}});
        return buttons.testFlag(QMessageBox::Discard) ? QMessageBox::Discard : QMessageBox::Ok;
    }
    void information(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("information"), title, text, {}});
    }
    void alarm(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("alarm"), title, text, {}});
    }
    void about(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("about"), title, text, {}});
    }
    QString openFileName(QWidget *, const QString &caption, const QString &dir,
                         const QString &) override
    {
        prompts.append({QStringLiteral("open"), caption, {}, dir});
        return {};
    }
    QString saveFileName(QWidget *, const QString &caption, const QString &dir,
                         const QString &) override
    {
        prompts.append({QStringLiteral("save"), caption, {}, dir});
        return {};
    }
    std::optional<int> integer(QWidget *, const QString &title, const QString &label, int, int,
                               int) override
    {
        prompts.append({QStringLiteral("integer"), title, label, {}});
        return std::nullopt;
    }
    Recovery recovery(QWidget *, const QString &title, const QString &text) override
    {
        prompts.append({QStringLiteral("recovery"), title, text, {}});
        return recoveryAnswer;
    }
};

} // namespace hexamill::test
