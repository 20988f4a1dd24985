// main() of the GUI's gtest programs (docs/gui.md 3.3): QApplication must exist before any
// widget, and test discovery runs the program with no display, so the offscreen platform
// is chosen when neither QT_QPA_PLATFORM nor DISPLAY is set. The windows' settings
// (gui/gui_settings.h) go to a temporary folder, never the user's.

#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QTemporaryDir settings_dir;
  if (!settings_dir.isValid()) return 2;
  for (QSettings::Format format : {QSettings::NativeFormat, QSettings::IniFormat}) {
    QSettings::setPath(format, QSettings::UserScope, settings_dir.path());
    QSettings::setPath(format, QSettings::SystemScope, settings_dir.path() + "/system");
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
