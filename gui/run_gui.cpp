#include "gui/run_gui.h"

#include <QApplication>

#include "gui/main_window.h"

namespace nxtmap::gui {

int RunGui(int argc, char** argv, const app::RunOptions& options) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("nxtmap-server");
  MainWindow window(options);
  window.show();
  return QApplication::exec();
}

}  // namespace nxtmap::gui
