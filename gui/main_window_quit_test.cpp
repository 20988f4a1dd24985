// Quitting while a robot is driven asks first; No keeps the session, Yes stops and saves it.

#include <gtest/gtest.h>

#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <filesystem>

#include "gui/main_window.h"
#include "gui/testing/window_session.h"

namespace nxtmap::gui {
namespace {

TEST(MainWindowQuitTest, QuittingMidSessionAsksAndOnlyYesEndsIt) {
  const std::string out = testing::TempDir("quit");
  MainWindow window(testing::SimOptions(out, /*realtime=*/true));
  window.show();
  ASSERT_TRUE(testing::StartMidway(window)) << window.log_text().toStdString();
  EXPECT_FALSE(window.close());  // asked, not closed
  QMessageBox* question = window.findChild<QMessageBox*>("quit_question");
  ASSERT_NE(question, nullptr);
  EXPECT_TRUE(question->isVisible());
  EXPECT_FALSE(question->isModal());
  QTest::mouseClick(question->button(QMessageBox::No), Qt::LeftButton);
  EXPECT_TRUE(window.isVisible());
  EXPECT_TRUE(window.phase() == host::HostPhase::kRunning || window.phase() == host::HostPhase::kPaused);

  window.close();
  question = window.findChild<QMessageBox*>("quit_question");
  ASSERT_NE(question, nullptr);
  QTest::mouseClick(question->button(QMessageBox::Yes), Qt::LeftButton);
  EXPECT_FALSE(window.isVisible());
  ASSERT_TRUE(testing::WaitIdle(window));
  EXPECT_TRUE(std::filesystem::exists(out + "/map.pgm"));  // saved
  std::filesystem::remove_all(out);
}

TEST(MainWindowQuitTest, QuittingWithNoSessionAsksNothing) {
  MainWindow window(app::RunOptions{});
  window.show();
  EXPECT_TRUE(window.close());
  EXPECT_EQ(window.findChild<QMessageBox*>("quit_question"), nullptr);
}

}  // namespace
}  // namespace nxtmap::gui
