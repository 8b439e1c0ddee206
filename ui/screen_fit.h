#pragma once

#include <QRect>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace hexamill::ui {

/// The main window's docks, as screen_fit arranges them.
struct WindowDocks
{
    QDockWidget *program = nullptr, *validation = nullptr, *readout = nullptr, *charts = nullptr,
                *budget = nullptr;
};

/// Fitting the main window to the screen it is on (issue 16: at least 1400×975 with a program
/// loaded, so on 1280×720 and 1366×768 the read-out was cut off and the charts and the status
/// bar lay off-screen, at 150 % scaling the read-out started off-screen). Sizes are in
/// device-independent pixels, as Qt gives the screen at any QT_SCALE_FACTOR.
namespace screen_fit {

/// Screens smaller than this (either way) get the compact arrangement.
constexpr int kRoomyWidth = 1500, kRoomyHeight = 940;

/// The size of a first start: 1400×900, or less on a smaller screen (its frame included).
QSize firstStartSize(const QRect &available);

/// Docks for a small screen: the charts and the accuracy budget tabbed with the validation
/// under the program (the 3D view and the read-out keep the full height); on a narrow one
/// also the program and the validation in one column of tabs, narrower.
void arrangeDocks(QMainWindow *window, const WindowDocks &docks, const QRect &available);

/// Puts `content` of a dock into a scroll area, so that its minimum size (a panel of fixed
/// rows and tables) does not become the window's.
void scrollDockContent(QDockWidget *dock);

/// The docks of the main window, found by their object names.
WindowDocks docksOf(QMainWindow *window);

/// At start: `noState` (no saved dock layout) arranges the docks for the screen, `noGeometry`
/// (no saved size) sizes the window for it, maximised on a small screen; a saved size that
/// does not fit this screen is shrunk onto it.
void fitFirstStart(QMainWindow *window, const QRect &available, bool noGeometry, bool noState);

/// Whether a window size and dock layout saved on a screen whose available area was
/// `savedScreen` (device-independent pixels; invalid when not stored, before this was saved)
/// still suit `available`. A layout from a larger screen or a smaller scale factor does not:
/// shrinking the window keeps its docks' places and sizes, so the read-out or the charts end up
/// clipped or off-screen; such a start takes the layout of a first start instead.
bool savedLayoutFits(const QSize &savedScreen, const QRect &available);

/// Shrinks and moves the window (frame included) into `available` when it does not lie there.
void keepOnScreen(QWidget *window, const QRect &available);

} // namespace screen_fit

} // namespace hexamill::ui
