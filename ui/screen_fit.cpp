#include "ui/screen_fit.h"

#include "ui/run_panel.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>

#include <algorithm>

namespace hexamill::ui::screen_fit {

namespace {

// Room the window manager's frame takes (title bar, borders) before the window is shown and
// the real frame is known.
constexpr int kFrameWidth = 8, kFrameHeight = 36;

// A saved screen this much larger still counts as this one: a task bar or a panel more or less.
constexpr int kScreenSlack = 48;

} // namespace

QSize firstStartSize(const QRect &available)
{
    return {std::min(1400, available.width() - kFrameWidth),
            std::min(900, available.height() - kFrameHeight)};
}

WindowDocks docksOf(QMainWindow *window)
{
    auto dock = [window](const char *name) {
        return window->findChild<QDockWidget *>(QLatin1String(name));
    };
    return {dock("ProgramDock"), dock("ValidationDock"), dock("DroDock"), dock("ChartsDock"),
            dock("BudgetDock")};
}

void fitFirstStart(QMainWindow *window, const QRect &available, bool noGeometry, bool noState)
{
    if (noState)
        arrangeDocks(window, docksOf(window), available);
    if (noGeometry) {
        const QSize size = firstStartSize(available);
        window->resize(size);
        // A screen smaller than the usual window: all of it (the window manager fits the frame).
        if (size.width() < 1400 || size.height() < 900)
            window->setWindowState(window->windowState() | Qt::WindowMaximized);
    } else {
        keepOnScreen(window, available);
    }
}

void arrangeDocks(QMainWindow *window, const WindowDocks &d, const QRect &available)
{
    const bool shortScreen = available.height() < kRoomyHeight;
    const bool narrowScreen = available.width() < kRoomyWidth;
    if (!shortScreen && !narrowScreen)
        return;
    // The charts leave the bottom: the 3D view and the read-out keep the height. Narrow: one
    // column of tabs, the program first; else the program above the others' tabs.
    window->addDockWidget(Qt::LeftDockWidgetArea, d.charts);
    window->addDockWidget(Qt::LeftDockWidgetArea, d.budget);
    QDockWidget *first = available.width() < 1200 ? d.program : d.validation;
    if (first == d.program)
        window->tabifyDockWidget(d.program, d.validation);
    window->tabifyDockWidget(first, d.charts);
    window->tabifyDockWidget(first, d.budget);
    // MDI and jog (ui/main_window_manual.cpp) joins the same tabs, not a tab group of its own.
    if (auto *manual = window->findChild<QDockWidget *>(QStringLiteral("ManualDock")))
        window->tabifyDockWidget(first, manual);
    d.validation->raise();
    d.program->raise();
    if (available.height() < 400) {
        // The smallest screens (1024×600 at 200 %: 512×300 logical): the active-codes line
        // would push the read-out off the bottom; it stays in View ▸ Docks.
        if (auto *modal = window->findChild<QDockWidget *>(QStringLiteral("ModalDock")))
            modal->hide();
    }
    if (available.width() < 800) {
        // The smallest (1024×600 at 200 %: 512×300): the run buttons narrower, so that the 3D
        // view (a native window, which would overlap a dock squeezed under its minimum), the
        // read-out and the tabs fit side by side.
        if (auto *panel = window->findChild<RunPanel *>())
            panel->setCompact(true);
    }
    // The read-out as narrow as its numbers allow, the program column a third of the rest.
    const int readout = d.readout->widget()->minimumSizeHint().width();
    const int left = std::clamp((available.width() - readout) / 3, 220, 430);
    window->resizeDocks({d.program, d.readout}, {left, readout}, Qt::Horizontal);
}

void scrollDockContent(QDockWidget *dock)
{
    QWidget *content = dock->widget();
    auto *scroll = new QScrollArea(dock);
    scroll->setObjectName(dock->objectName() + QStringLiteral("Scroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);
    dock->setWidget(scroll);
}

bool savedLayoutFits(const QSize &savedScreen, const QRect &available)
{
    // Saved before the screen was stored: trusted where the first start's layout would be the
    // roomy one anyway, as it was before.
    if (!savedScreen.isValid())
        return available.width() >= kRoomyWidth && available.height() >= kRoomyHeight;
    return savedScreen.width() <= available.width() + kScreenSlack
           && savedScreen.height() <= available.height() + kScreenSlack;
}

void keepOnScreen(QWidget *window, const QRect &available)
{
    const QRect frame = window->frameGeometry();
    if (available.contains(frame))
        return;
    const QSize extra = frame.size() - window->geometry().size();
    const QSize inner(std::min(window->width(), available.width() - extra.width()),
                      std::min(window->height(), available.height() - extra.height()));
    window->resize(inner);
    const int x
        = std::max(available.left(),
                   std::min(frame.x(), available.right() + 1 - inner.width() - extra.width()));
    const int y
        = std::max(available.top(),
                   std::min(frame.y(), available.bottom() + 1 - inner.height() - extra.height()));
    window->move(x, y);
}

} // namespace hexamill::ui::screen_fit
