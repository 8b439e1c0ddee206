#include "ui/run_panel.h"

#include "ui/run_controls.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QTextEdit>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hexamill::ui {

namespace {

QToolButton *runPanelButton(QAction *action, QWidget *parent)
{
    auto *b = new QToolButton(parent);
    b->setDefaultAction(action);
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setIconSize(QSize(24, 24));
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    b->setMinimumHeight(36);
    b->setFocusPolicy(Qt::NoFocus);
    return b;
}

/// A button that triggers `action` and is enabled with it, with its own text (a default
/// action would take the action's "St&op" back at every change).
QToolButton *stopButtonFor(QAction *action, QWidget *parent)
{
    auto *b = new QToolButton(parent);
    b->setIcon(action->icon());
    b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    b->setIconSize(QSize(24, 24));
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    b->setMinimumHeight(36);
    b->setFocusPolicy(Qt::NoFocus);
    QObject::connect(b, &QToolButton::clicked, action, &QAction::trigger);
    auto sync = [b, action] {
        b->setEnabled(action->isEnabled());
        b->setToolTip(action->toolTip());
    };
    QObject::connect(action, &QAction::changed, b, sync);
    sync();
    return b;
}

/// Whether the focus is on a widget that takes typed characters (where − = 0 are text).
bool takesText(const QWidget *w)
{
    if (!w)
        return false;
    if (const auto *line = qobject_cast<const QLineEdit *>(w))
        return !line->isReadOnly();
    if (qobject_cast<const QAbstractSpinBox *>(w))
        return true;
    if (const auto *combo = qobject_cast<const QComboBox *>(w))
        return combo->isEditable();
    if (const auto *plain = qobject_cast<const QPlainTextEdit *>(w))
        return !plain->isReadOnly();
    if (const auto *rich = qobject_cast<const QTextEdit *>(w))
        return !rich->isReadOnly();
    return false;
}

} // namespace

RunPanel::RunPanel(RunControls *controls, QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("RunPanel"));
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(4, 4, 4, 0);
    row->setSpacing(4);
    m_start = runPanelButton(controls->cycleStart(), this);
    m_hold = runPanelButton(controls->feedHold(), this);
    m_stop = stopButtonFor(controls->stop(), this);
    // The STOP is red and bold whatever the style, as on a machine's panel; greyed only while
    // there is nothing to stop.
    m_stop->setObjectName(QStringLiteral("RunPanelStop"));
    m_stop->setStyleSheet(QStringLiteral(
        "QToolButton#RunPanelStop { font-weight: bold; color: white; background: #c02020;"
        " border: 1px solid #801010; border-radius: 3px; padding: 2px 6px; }"
        "QToolButton#RunPanelStop:disabled { background: #b08080; color: #f0e0e0; }"
        "QToolButton#RunPanelStop:pressed { background: #901010; }"));
    row->addWidget(m_start);
    row->addWidget(m_hold);
    row->addWidget(m_stop);
    retranslate();
}

void RunPanel::setCompact(bool compact)
{
    // Compact: Cycle Start and Feed Hold as icons (their names in the tool tips), the STOP
    // still says STOP, under a smaller icon.
    for (QToolButton *b : {m_start, m_hold})
        b->setToolButtonStyle(compact ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextBesideIcon);
    m_stop->setToolButtonStyle(compact ? Qt::ToolButtonTextUnderIcon
                                       : Qt::ToolButtonTextBesideIcon);
    m_stop->setIconSize(compact ? QSize(16, 16) : QSize(24, 24));
}

void RunPanel::retranslate()
{
    // The buttons take text, tip and icon from the actions; the STOP says it in capitals.
    m_stop->setText(tr("STOP", "the on-screen stop button of the run controls"));
}

void RunPanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

void RunPanel::placeAbove(QDockWidget *dock, RunPanel *panel)
{
    QWidget *content = dock->widget();
    auto *column = new QWidget(dock);
    auto *layout = new QVBoxLayout(column);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto *scroll = new QScrollArea(column);
    scroll->setObjectName(QStringLiteral("ReadoutScroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    scroll->setWidget(content);
    panel->setParent(column);
    layout->addWidget(panel);
    layout->addWidget(scroll, 1);
    dock->setWidget(column);
}

RunKeyFilter::RunKeyFilter(RunControls *controls, QWidget *window)
    : QObject(window)
    , m_controls(controls)
    , m_window(window)
{
    qApp->installEventFilter(this);
}

bool RunKeyFilter::runActive() const
{
    return m_controls->stop()->isEnabled();
}

bool RunKeyFilter::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() != QEvent::KeyPress || !runActive())
        return QObject::eventFilter(watched, event);
    const auto &key = static_cast<const QKeyEvent &>(*event);
    if (key.key() == Qt::Key_Escape && key.modifiers() == Qt::NoModifier)
        return stopKey();
    return overrideKey(key) || QObject::eventFilter(watched, event);
}

bool RunKeyFilter::stopKey()
{
    // (The Stop action's own Esc shortcut does it when nothing else holds the keyboard; this
    // sees the key only when a menu, the menu bar, a dialog or a widget took it first.)
    if (QWidget *popup = QApplication::activePopupWidget())
        popup->close();
    m_controls->stop()->trigger();
    return true;
}

bool RunKeyFilter::overrideKey(const QKeyEvent &key)
{
    if (key.modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier))
        return false;
    if (QApplication::activeWindow() != m_window->window() || QApplication::activePopupWidget()
        || takesText(QApplication::focusWidget()))
        return false;
    const double now = m_controls->feedOverride();
    double next = now;
    switch (key.key()) {
    case Qt::Key_Minus:
        next = now - 0.1;
        break;
    case Qt::Key_Equal:
    case Qt::Key_Plus:
        next = now + 0.1;
        break;
    case Qt::Key_0:
        next = 1.0;
        break;
    default:
        return false;
    }
    // Steps land on whole tens of percent, as the slider shows them.
    m_controls->setFeedOverride(std::clamp(std::round(next * 10.0) / 10.0, 0.0, 2.0));
    return true;
}

} // namespace hexamill::ui
