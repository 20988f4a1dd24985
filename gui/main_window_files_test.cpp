// The file actions through their non-modal dialogs: the picture saved is what the view
// shows, and a file that exists is replaced only when the user agrees.

#include <gtest/gtest.h>

#include <QAction>
#include <QFileDialog>
#include <QImage>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <filesystem>
#include <thread>

#include "gui/gui_test_support.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/testing/window_session.h"

namespace nxtmap::gui {
namespace {

// Chooses `path` in the window's open file dialog.
void Choose(MainWindow& w, const QString& path) {
  QFileDialog* dialog = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] { return (dialog = w.findChild<QFileDialog*>("file_dialog")) != nullptr; }, 5000));
  EXPECT_FALSE(dialog->isModal());
  dialog->selectFile(path);
  QMetaObject::invokeMethod(dialog, "accept");  // as its Save button does
}

TEST(MainWindowFilesTest, TheMapPictureIsWhatTheViewShows) {
  const std::string dir = testing::TempDir("picture");
  std::filesystem::create_directories(dir);
  MainWindow window(app::RunOptions{});
  window.show();
  std::thread host_thread([&] { window.bridge().OnSnapshot(testing::MakeTestSnapshot()); });
  host_thread.join();
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.map_view().snapshot() != nullptr; }, 5000));
  window.findChild<QAction*>("seed_palette")->setChecked(true);
  window.findChild<QAction*>("show_grid")->setChecked(true);
  const QString path = QString::fromStdString(dir + "/shown.png");
  window.findChild<QAction*>("save_map_picture")->trigger();
  Choose(window, path);
  ASSERT_TRUE(QTest::qWaitFor([&] { return std::filesystem::exists(path.toStdString()); }, 5000))
      << window.log_text().toStdString();
  const QImage saved(path);
  const QImage shown = window.map_view().grab().toImage().convertToFormat(saved.format());
  EXPECT_EQ(saved.size(), shown.size());
  EXPECT_TRUE(saved == shown);

  // Saving again asks before replacing; No keeps the file as it was.
  std::filesystem::resize_file(path.toStdString(), 10);
  window.findChild<QAction*>("save_map_picture")->trigger();
  Choose(window, path);
  QMessageBox* question = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] { return (question = window.findChild<QMessageBox*>("replace_question")) != nullptr; }, 5000));
  EXPECT_FALSE(question->isModal());
  QTest::mouseClick(question->button(QMessageBox::No), Qt::LeftButton);
  EXPECT_EQ(std::filesystem::file_size(path.toStdString()), 10u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nxtmap::gui
