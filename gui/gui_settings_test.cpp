// The window's settings round trip (gui_settings.h): what one window stores when it closes,
// the next one shows. QSettings writes into the test program's temporary folder
// (testing/qt_test_main.cpp), never the user's own settings.

#include "gui/gui_settings.h"

#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QTest>

#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"

namespace nxtmap::gui {
namespace {

// The settings start empty and are left empty.
struct CleanSettings {
  CleanSettings() { OpenGuiSettings()->clear(); }
  ~CleanSettings() { OpenGuiSettings()->clear(); }
};

TEST(GuiSettingsTest, SettingsLiveInTheTestFolderNotTheUsers) {
  const QString file = OpenGuiSettings()->fileName();
  EXPECT_TRUE(file.contains("nxtmap")) << file.toStdString();
  EXPECT_FALSE(file.startsWith(QDir::homePath() + "/.config")) << file.toStdString();
}

TEST(GuiSettingsTest, ANewWindowShowsWhatTheLastOneStored) {
  CleanSettings clean;
  QSize size;
  {
    MainWindow first(app::RunOptions{});
    first.show();
    first.resize(760, 580);  // inside the offscreen screen (800 x 600)
    first.findChild<QAction*>("follow_robot")->setChecked(true);
    first.findChild<QAction*>("show_particles")->setChecked(false);
    first.findChild<QAction*>("show_paths")->setChecked(false);
    first.findChild<QAction*>("seed_palette")->setChecked(true);
    first.replay_bar().SetSpeed(4.0);
    first.findChild<QDockWidget*>("log_dock")->hide();
    RememberFolder(first.settings(), FolderKind::kSessionLog, "/tmp/logs/session.log");
    QTest::qWait(20);
    size = first.size();  // 760 wide; as high as the docks need at least
    first.close();  // stores the settings
  }
  MainWindow second(app::RunOptions{});
  second.show();
  EXPECT_EQ(size.width(), 760);
  EXPECT_EQ(second.size(), size);
  EXPECT_TRUE(second.map_view().follow_robot());
  EXPECT_FALSE(second.map_view().show_particles());
  EXPECT_FALSE(second.map_view().show_paths());
  EXPECT_EQ(second.map_view().palette(), CellPalette::kSeed);
  EXPECT_TRUE(second.findChild<QAction*>("follow_robot")->isChecked());
  EXPECT_DOUBLE_EQ(second.replay_bar().speed(), 4.0);
  EXPECT_DOUBLE_EQ(second.host().replay_speed(), 4.0);
  EXPECT_FALSE(second.findChild<QDockWidget*>("log_dock")->isVisible());
  EXPECT_TRUE(second.findChild<QDockWidget*>("session_dock")->isVisible());
  EXPECT_EQ(LastFolder(second.settings(), FolderKind::kSessionLog), "/tmp/logs");
  EXPECT_TRUE(LastFolder(second.settings(), FolderKind::kSave).isEmpty());
}

TEST(GuiSettingsTest, WithoutStoredSettingsTheDefaultsApply) {
  CleanSettings clean;
  MainWindow window(app::RunOptions{});
  EXPECT_FALSE(window.map_view().follow_robot());
  EXPECT_TRUE(window.map_view().show_particles());
  EXPECT_TRUE(window.map_view().show_paths());
  EXPECT_EQ(window.map_view().palette(), CellPalette::kRvizMap);
  EXPECT_DOUBLE_EQ(window.host().replay_speed(), host::kAsFastAsPossible);
}

TEST(GuiSettingsTest, ViewTogglesAndFoldersRoundTrip) {
  CleanSettings clean;
  std::unique_ptr<QSettings> s = OpenGuiSettings();
  WriteViewToggles(*s, {true, false, true, true});
  WriteReplaySpeed(*s, 0.25);
  RememberFolder(*s, FolderKind::kSave, "/tmp/maps/map.yaml");
  s->sync();
  std::unique_ptr<QSettings> t = OpenGuiSettings();
  const ViewToggles v = ReadViewToggles(*t);
  EXPECT_TRUE(v.seed_palette);
  EXPECT_FALSE(v.particles);
  EXPECT_TRUE(v.paths);
  EXPECT_TRUE(v.follow_robot);
  EXPECT_DOUBLE_EQ(ReadReplaySpeed(*t), 0.25);
  EXPECT_EQ(LastFolder(*t, FolderKind::kSave), "/tmp/maps");
}

}  // namespace
}  // namespace nxtmap::gui
