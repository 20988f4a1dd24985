#include "gui/window_fit.h"

#include <gtest/gtest.h>

namespace nxtmap::gui {
namespace {

TEST(WindowFitTest, AWindowSavedOnALargerScreenComesBackInsideTheSmallerOne) {
  const QRect laptop(0, 0, 1366, 728);
  const QRect clamped = ClampToScreen(QRect(300, 200, 1600, 1000), laptop, QSize(900, 600));
  EXPECT_EQ(clamped, QRect(0, 0, 1366, 728));
}

TEST(WindowFitTest, AWindowThatFitsIsOnlyMovedBackOnScreen) {
  const QRect screen(0, 0, 1920, 1080);
  EXPECT_EQ(ClampToScreen(QRect(100, 50, 1000, 700), screen, QSize(900, 600)), QRect(100, 50, 1000, 700));
  EXPECT_EQ(ClampToScreen(QRect(1500, 900, 1000, 700), screen, QSize(900, 600)), QRect(920, 380, 1000, 700));
  EXPECT_EQ(ClampToScreen(QRect(-300, -20, 1000, 700), screen, QSize(900, 600)), QRect(0, 0, 1000, 700));
}

TEST(WindowFitTest, TheMinimumWinsOverATinyScreen) {
  const QRect tiny(10, 10, 640, 480);
  EXPECT_EQ(ClampToScreen(QRect(50, 50, 1000, 700), tiny, QSize(900, 600)), QRect(10, 10, 900, 600));
}

}  // namespace
}  // namespace nxtmap::gui
