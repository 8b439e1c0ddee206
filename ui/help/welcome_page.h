#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QVBoxLayout;

namespace hexamill::ui {

/// The program panel of an empty window (issue 16, item 9): a new program, Open…, the
/// example programs and the recent files, each one click away.
class WelcomePage : public QWidget
{
    Q_OBJECT

public:
    explicit WelcomePage(QWidget *parent = nullptr);

    /// Lists the examples and the recent files again (they are read when the page is shown).
    void refresh();

    /// The folder of the example programs shipped with HexaMill (empty: none found).
    static QString examplesDirectory();
    /// The example programs, by file name.
    static QStringList examples();

signals:
    void openRequested(const QString &path);
    void newRequested();
    void openDialogRequested();

protected:
    void changeEvent(QEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void retranslate();
    void fillList(QVBoxLayout *layout, const QStringList &paths, const QString &kind);

    QLabel *m_title = nullptr, *m_examplesTitle = nullptr, *m_recentTitle = nullptr;
    QLabel *m_noRecent = nullptr;
    QPushButton *m_new = nullptr, *m_open = nullptr;
    QVBoxLayout *m_examples = nullptr, *m_recent = nullptr;
};

} // namespace hexamill::ui
