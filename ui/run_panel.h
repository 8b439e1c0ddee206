#pragma once

#include <QObject>
#include <QWidget>

class QDockWidget;
class QToolButton;

namespace hexamill::ui {

class RunControls;

/// Cycle Start, Feed Hold and a large red STOP, above the read-out: the controls a machinist
/// must reach at once, never folded into the toolbar's overflow menu on a small screen. The
/// buttons show RunControls' actions, so they are enabled exactly when the toolbar's are.
class RunPanel : public QWidget
{
    Q_OBJECT

public:
    RunPanel(RunControls *controls, QWidget *parent = nullptr);

    QToolButton *startButton() const { return m_start; }
    QToolButton *holdButton() const { return m_hold; }
    QToolButton *stopButton() const { return m_stop; }

    /// Compact, for a very narrow screen: Cycle Start and Feed Hold as icons only.
    void setCompact(bool compact);

    /// Puts `panel` above the dock's widget, which goes into a scroll area (a read-out taller
    /// than a small screen scrolls instead of pushing the window off the screen).
    static void placeAbove(QDockWidget *dock, RunPanel *panel);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QToolButton *m_start, *m_hold, *m_stop;
};

/// The keys of the run that work whatever has the focus, application-wide: Esc stops a
/// running program also when a menu is open (the menu closes too), a dialog is in front or
/// the editor has the focus - before them, so none of them swallows it (issue 16: Esc did
/// nothing once a menu had been opened during the run). While a program runs, − and = change
/// the feed override by 10 % and 0 sets it back to 100 %, as AXIS's 0 does; they act only
/// then, and only when the focus is not on a text field that takes them - during a run the
/// editor is read-only, and jogging, which AXIS puts on the same keys, is an idle-only
/// operation, so the keys clash with neither.
class RunKeyFilter : public QObject
{
    Q_OBJECT

public:
    /// `window`: the main window whose run the keys control (the feed override keys work
    /// only when it is the active window).
    RunKeyFilter(RunControls *controls, QWidget *window);

    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool runActive() const;
    bool stopKey();
    bool overrideKey(const class QKeyEvent &key);

    RunControls *m_controls;
    QWidget *m_window;
};

} // namespace hexamill::ui
