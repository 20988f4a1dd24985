#include "tools/gui_latency/estop_latency.h"

#include <QAction>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QTest>

#include "gui/main_window.h"
#include "gui/testing/logged_messages.h"
#include "gui/testing/window_session.h"

namespace nxtmap::tools {
namespace {

constexpr int kDialogWaitMs = 5000;
constexpr int kStopWaitMs = 5000;

}  // namespace

EmergencyStopTrial MeasureEmergencyStop(app::RunOptions options) {
  EmergencyStopTrial trial;
  options.realtime_sim = true;  // the robot is mid-command when Esc comes
  const std::string log = options.out_dir + "/session.log";
  gui::MainWindow window(options);
  window.show();
  if (!gui::testing::StartMidway(window)) {
    trial.error = "the session did not start:\n" + window.log_text().toStdString();
    return trial;
  }
  window.findChild<QAction*>("save_map_as")->trigger();
  QFileDialog* dialog = nullptr;
  if (!QTest::qWaitFor([&] { return (dialog = window.findChild<QFileDialog*>("file_dialog")) != nullptr; },
                       kDialogWaitMs)) {
    trial.error = "the Save map as dialog did not open";
    window.EmergencyStop();
    return trial;
  }
  dialog->activateWindow();
  (void)QTest::qWaitForWindowActive(dialog);
  QElapsedTimer since_esc;
  since_esc.start();
  QTest::keyClick(dialog, Qt::Key_Escape);
  // The log is flushed record by record: the STOP is there once it was written to the link.
  while (since_esc.elapsed() < kStopWaitMs) {
    if (gui::testing::SentA(log, protocol::MessageType::kStop)) {
      trial.stop_sent_ms = static_cast<double>(since_esc.nsecsElapsed()) * 1e-6;
      break;
    }
    QTest::qWait(1);
  }
  (void)gui::testing::WaitIdle(window);
  return trial;
}

}  // namespace nxtmap::tools
