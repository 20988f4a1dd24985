#pragma once
// For the window's tests that drive a simulated robot: fresh output folders, the options of
// a small simulated session, and connecting and starting one from the window.

#include <QTest>
#include <string>

#include "common/testing/temp_files.h"
#include "gui/main_window.h"
#include "gui/map_view.h"

namespace nxtmap::gui::testing {

inline constexpr int kConnectTimeoutMs = 20'000;
inline constexpr int kSessionTimeoutMs = 90'000;

inline std::string TempDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_gui_window", name).string();
}

// Ten maps in the default arena; `realtime`: the simulated motions take real time, so a
// session is surely mid-way when a test acts.
inline app::RunOptions SimOptions(const std::string& out_dir, bool realtime = false) {
  app::RunOptions o;
  o.robot = "sim:default";
  o.particles = 10;
  o.seed = 7;
  o.out_dir = out_dir;
  o.realtime_sim = realtime;
  return o;
}

inline bool Connect(MainWindow& w) {
  return w.ConnectRobot() &&
         QTest::qWaitFor([&] { return w.phase() == host::HostPhase::kConnected; }, kConnectTimeoutMs);
}

inline int Requests(MainWindow& w) {
  return w.map_view().snapshot() ? w.map_view().snapshot()->session->counters.requests : 0;
}

// Connected, started, and at least one robot request made.
inline bool StartMidway(MainWindow& w) {
  return Connect(w) && w.StartSession() && QTest::qWaitFor([&] { return Requests(w) >= 1; }, kSessionTimeoutMs);
}

inline bool WaitIdle(MainWindow& w) {
  return QTest::qWaitFor([&] { return w.phase() == host::HostPhase::kIdle; }, kSessionTimeoutMs);
}

}  // namespace nxtmap::gui::testing
