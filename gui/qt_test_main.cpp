// main() of the GUI's gtest programs (gui.md 3.3): QApplication must exist before any
// widget, and test discovery runs the program with no display, so the offscreen platform
// is chosen when neither QT_QPA_PLATFORM nor DISPLAY is set.

#include <gtest/gtest.h>

#include <QApplication>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
