// The Config box shows what the next session runs with: the file's values with the Maps and
// Seed boxes on top.

#include <gtest/gtest.h>

#include <QPlainTextEdit>
#include <QSpinBox>
#include <filesystem>
#include <fstream>

#include "gui/main_window.h"
#include "gui/testing/window_session.h"

namespace nxtmap::gui {
namespace {

TEST(MainWindowConfigTest, TheParametersShownAreTheOnesTheSessionUses) {
  const std::string dir = testing::TempDir("config");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/twenty.yaml") << "mapping:\n  maps: 20\n";
  app::RunOptions o;
  o.particles = 100;
  MainWindow window(o);
  ASSERT_TRUE(window.LoadConfig(QString::fromStdString(dir + "/twenty.yaml")));
  const auto parameters = [&] { return window.findChild<QPlainTextEdit*>("parameters")->toPlainText(); };
  EXPECT_TRUE(parameters().contains("maps: 100\n")) << parameters().toStdString();
  EXPECT_FALSE(parameters().contains("maps: 20\n"));
  auto* maps = window.findChild<QSpinBox*>("particles");
  maps->setValue(0);  // "from the config"
  EXPECT_TRUE(parameters().contains("maps: 20\n")) << parameters().toStdString();
  maps->setValue(1000);
  EXPECT_TRUE(parameters().contains("maps: 1000\n"));
  window.findChild<QSpinBox*>("seed")->setValue(4242);
  EXPECT_TRUE(parameters().contains("seed: 4242\n")) << parameters().toStdString();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nxtmap::gui
