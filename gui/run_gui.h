#pragma once
// The GUI's entry point: nxtmap-server without --headless calls it (server/main/main.cpp).
// `options` (the command line's --robot, --config, --seed, --particles, --out) fill the
// session dock; nothing starts until the user connects, unless --continue named a session
// to continue, which starts at once (MainWindow::ContinueSession). Returns the Qt event
// loop's exit code.

#include "server/app/run/session_runner.h"

namespace nxtmap::gui {

int RunGui(int argc, char** argv, const app::RunOptions& options);

}  // namespace nxtmap::gui
