#include "gui/window_fit.h"

#include <algorithm>

namespace nxtmap::gui {

QRect ClampToScreen(const QRect& frame, const QRect& available, const QSize& minimum) {
  const int width = std::max(minimum.width(), std::min(frame.width(), available.width()));
  const int height = std::max(minimum.height(), std::min(frame.height(), available.height()));
  const int x = std::clamp(frame.x(), available.left(), std::max(available.left(), available.right() + 1 - width));
  const int y = std::clamp(frame.y(), available.top(), std::max(available.top(), available.bottom() + 1 - height));
  return {x, y, width, height};
}

}  // namespace nxtmap::gui
