// The main window on a laptop's screen: a minimum size inside 1366 x 768 with every dock
// shown, a status bar that does not clip there, and a saved geometry brought back inside
// the screen.

#include <gtest/gtest.h>

#include <QDockWidget>
#include <QLabel>
#include <QScreen>
#include <QStatusBar>
#include <QTest>
#include <algorithm>

#include "gui/main_window.h"
#include "gui/window_fit.h"

namespace nxtmap::gui {
namespace {

TEST(MainWindowFitTest, TheMinimumSizeFitsALaptopScreenWithEveryDockShown) {
  MainWindow window(app::RunOptions{});
  window.show();
  const QList<QDockWidget*> docks = window.findChildren<QDockWidget*>();
  ASSERT_EQ(docks.size(), 5);
  for (QDockWidget* d : docks) ASSERT_TRUE(d->isVisible()) << d->objectName().toStdString();
  // The smallest the window can be made: what its layout allows (a minimum size hint
  // alone undercounts the dock areas' corners).
  window.resize(1, 1);
  QTest::qWait(20);
  const QSize minimum = window.size();
  RecordProperty("minimum_size", QString("%1x%2").arg(minimum.width()).arg(minimum.height()).toStdString());
  EXPECT_LE(minimum.width(), kLaptopWindowRoom.width());
  EXPECT_LE(minimum.height(), kLaptopWindowRoom.height());
  // At that room every dock still shows a part of itself, none is floating or collapsed.
  window.resize(kLaptopWindowRoom);
  QTest::qWait(20);
  EXPECT_LE(window.width(), kLaptopWindowRoom.width());
  EXPECT_LE(window.height(), kLaptopWindowRoom.height());
  for (QDockWidget* d : docks) {
    EXPECT_FALSE(d->isFloating());
    EXPECT_GT(d->height(), 40) << d->objectName().toStdString();
    EXPECT_GT(d->width(), 100) << d->objectName().toStdString();
    EXPECT_TRUE(window.rect().contains(d->geometry())) << d->objectName().toStdString();
  }
}

TEST(MainWindowFitTest, AGeometrySavedOnALargerScreenComesBackInsideThisOne) {
  QSize stored;
  {
    MainWindow first(app::RunOptions{});
    first.show();
    first.resize(1600, 1000);
    QTest::qWait(20);
    stored = first.size();
    first.close();  // stores the settings
  }
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  ASSERT_GT(stored.width(), available.width()) << "the test screen is wider than the stored window";
  MainWindow second(app::RunOptions{});
  second.show();
  EXPECT_LE(second.width(), std::max(available.width(), second.minimumSizeHint().width()));
  EXPECT_LE(second.height(), std::max(available.height(), second.minimumSizeHint().height()));
  EXPECT_TRUE(available.contains(second.geometry().topLeft()));
  second.close();
}

// Every label at its longest still fits a laptop's width, with room for a message.
TEST(MainWindowFitTest, TheStatusBarDoesNotClipOnALaptop) {
  MainWindow window(app::RunOptions{});
  window.show();
  const auto set = [&](const char* name, const QString& text) {
    QLabel* l = window.findChild<QLabel*>(name);
    ASSERT_NE(l, nullptr) << name;
    l->setText(text);
  };
  set("status_phase", "session: replaying (paused)");
  set("status_link", "link: reconnecting, 30 s left");
  set("status_rtt", "RTT 123.4 ms");
  set("status_lost", "lost 12345, retx 12345");
  set("status_crc", "CRC errors 12345");
  set("status_nodes", "nodes 123/456");
  set("status_sweeps", "sweeps 180");
  set("status_per_sweep", "12.34 s/sweep");
  set("status_cursor", "x -12.345 m, y -12.345 m");
  constexpr int kRoomForAMessage = 200;
  EXPECT_LE(window.statusBar()->sizeHint().width() + kRoomForAMessage, kLaptopScreen.width());
}

}  // namespace
}  // namespace nxtmap::gui
