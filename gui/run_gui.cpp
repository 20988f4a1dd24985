#include "gui/run_gui.h"

#include <QApplication>

#include "gui/main_window.h"

namespace nxtmap::gui {

int RunGui(int argc, char** argv, const app::RunOptions& options) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("nxtmap-server");
  app::RunOptions dock = options;
  dock.continue_log.clear();  // once, now: not for every later Connect
  MainWindow window(dock);
  window.show();
  if (!options.continue_log.empty()) window.ContinueSession(QString::fromStdString(options.continue_log));
  return QApplication::exec();
}

}  // namespace nxtmap::gui
