#pragma once

#include <QStringList>
#include <QWidget>

class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace hexamill::ui {

/// The MDI line: one G-code command at a time, with a history (Up/Down in the line, kept in
/// the settings between sessions) and the reason a command was refused, with its column. What
/// runs the command is the owner's business (commandEntered).
class MdiPanel : public QWidget
{
    Q_OBJECT

public:
    explicit MdiPanel(QWidget *parent = nullptr);

    QLineEdit *line() const { return m_line; }
    const QStringList &history() const { return m_history; }
    /// A command was accepted: into the history (most recent last), the line is cleared.
    void accepted(const QString &command);
    /// A command was refused: the reason, and the cursor at `column` (1-based; 0: none).
    void refused(const QString &reason, int column);
    void clearMessage();
    /// A note that is not an error (LinuxCNC running the command, then done).
    void showNote(const QString &text);
    QString message() const; ///< for tests
    /// MDI is possible (the machine stands, no program runs) or not, and why.
    void setAvailable(bool available, const QString &reason = {});

    static constexpr int kMaxHistory = 100;

signals:
    void commandEntered(const QString &command);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void submit();
    void browse(int step);
    void retranslate();
    void saveHistory() const;

    QLineEdit *m_line;
    QPushButton *m_send;
    QListWidget *m_list;
    QLabel *m_message;
    QStringList m_history;
    int m_browse = -1; ///< index into m_history while browsing with Up/Down (-1: the new line)
    QString m_draft;   ///< what was typed before browsing
};

} // namespace hexamill::ui
