#pragma once
// Making the main window fit the screen it opens on (docs/gui.md 4.6 item 13): a laptop's
// 1366 x 768 screen must hold the whole window with every dock shown, and a geometry saved
// on a larger screen must come back inside the current one.

#include <QRect>
#include <QSize>

namespace nxtmap::gui {

// The smallest screen the window is laid out for, less a desktop's panel and the window's
// title bar.
inline constexpr QSize kLaptopScreen{1366, 768};
inline constexpr int kDesktopPanelPx = 40;
inline constexpr int kTitleBarPx = 32;
inline constexpr QSize kLaptopWindowRoom{kLaptopScreen.width(), kLaptopScreen.height() - kDesktopPanelPx - kTitleBarPx};

// `frame` moved and shrunk to lie inside `available` (the screen's available geometry),
// never smaller than `minimum` (then it starts at `available`'s top left corner).
QRect ClampToScreen(const QRect& frame, const QRect& available, const QSize& minimum);

}  // namespace nxtmap::gui
