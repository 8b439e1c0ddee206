#pragma once

#include <QDialog>

class QMainWindow;
class QTabWidget;
class QTextBrowser;

namespace hexamill::ui {

/// Help (issue 16, item 9): the user guide (docs/user-guide.md, embedded as a resource), the
/// keyboard shortcuts read from the window's actions, and the G- and M-codes read from the
/// interpreter's code table, so that neither list can drift from what the program does.
class HelpDialog : public QDialog
{
    Q_OBJECT

public:
    enum class Page { Guide, Shortcuts, Codes };

    explicit HelpDialog(QMainWindow *window);

    void showPage(Page page);
    QTextBrowser *browser(Page page) const;

    /// The user guide's Markdown (from the resources).
    static QString guideMarkdown();
    /// Every action of `window` that has a shortcut, by menu, as an HTML table.
    static QString shortcutsHtml(const QMainWindow *window);
    /// The codes of the interpreter's table, by modal group, as an HTML table.
    static QString codesHtml();

protected:
    void changeEvent(QEvent *event) override;

private:
    void fill();

    QMainWindow *m_window;
    QTabWidget *m_tabs = nullptr;
    QTextBrowser *m_guide = nullptr, *m_shortcuts = nullptr, *m_codes = nullptr;
};

} // namespace hexamill::ui
