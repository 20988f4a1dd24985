#pragma once
// How long the emergency stop takes with a dialog open (docs/gui.md 4.6 item 7): a simulated
// session in real time is started in the window, File > Save map as is opened and given
// the focus, Esc is pressed in the dialog, and the time until the STOP frame is in the
// session's log (sent to the robot) is measured.

#include <optional>
#include <string>

#include "server/app/run/session_runner.h"

namespace nxtmap::tools {

struct EmergencyStopTrial {
  std::optional<double> stop_sent_ms;  // none: no STOP within the wait
  std::string error;                   // why the trial could not be run, else empty
};

// One trial with `options` (their robot a simulated one, out_dir a fresh folder).
EmergencyStopTrial MeasureEmergencyStop(app::RunOptions options);

}  // namespace nxtmap::tools
