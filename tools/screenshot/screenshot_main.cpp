// nxtmap-gui-screenshot: runs one whole simulated session in the GUI, as a user would
// (connect, start, wait for the end), then saves a picture of the main window, its docks
// (the robot panel, the map set, the charts, the log) included; or, with --replay,
// replays a session log and saves the picture with the replay paused at --pause-at. With
// --whole-screen the picture is the whole screen (the window inside it, as it opened: does
// it fit?). Run it under Xvfb with tools/screenshot/screenshot, or with
// QT_QPA_PLATFORM=offscreen. Its window settings go to a temporary folder, not the user's.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 saved; 2 bad command line; 3 the
// window could not connect to the robot; 5 the session or the replay did not get there in
// time, did not finish, or the picture could not be written.

#include <CLI/CLI.hpp>
#include <QAction>
#include <QApplication>
#include <QPixmap>
#include <QScreen>
#include <QLabel>
#include <QSettings>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <iostream>

#include "common/exit_codes.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/replay_bar.h"

namespace {

// Replays `log`, seeks to `pause_at` with the replay paused, and saves the picture.
// At `speed` (0: as fast as possible) the replay runs to `pause_at` and is paused there;
// else it is paused at once and seeks there.
// The window's picture, or the whole screen's with `whole_screen`.
bool SavePicture(nxtmap::gui::MainWindow& window, bool whole_screen, const std::string& png) {
  const QPixmap picture = whole_screen ? QGuiApplication::primaryScreen()->grabWindow(0) : window.grab();
  return picture.save(QString::fromStdString(png));
}

int ReplayScreenshot(nxtmap::gui::MainWindow& window, const std::string& log, int pause_at, double speed,
                     const std::string& png, bool whole_screen, int timeout_ms) {
  using nxtmap::host::HostPhase;
  nxtmap::gui::ReplayBar& bar = window.replay_bar();
  bar.SetSpeed(speed);
  if (!window.ReplayLog(QString::fromStdString(log))) {
    std::cerr << "nxtmap-gui-screenshot: cannot replay " << log << "\n";
    return nxtmap::exit_code::kFailed;
  }
  if (speed > 0.0) {
    if (!QTest::qWaitFor([&] { return bar.slider()->value() >= pause_at - 1; }, timeout_ms)) {
      std::cerr << "nxtmap-gui-screenshot: the replay did not reach step " << pause_at << "\n";
      return nxtmap::exit_code::kFailed;
    }
  }
  window.TogglePause();
  window.host().SeekReplay(pause_at);
  if (!QTest::qWaitFor([&] { return window.host().holding() && bar.slider()->value() == pause_at; }, timeout_ms)) {
    std::cerr << "nxtmap-gui-screenshot: the replay did not pause at step " << pause_at << ":\n"
              << window.log_text().toStdString() << "\n";
    return nxtmap::exit_code::kFailed;
  }
  QTest::qWait(300);  // the last deliveries and a repaint
  const bool saved = SavePicture(window, whole_screen, png);
  std::cout << "replay paused at: " << bar.position_label()->text().toStdString() << "\nscreenshot: " << png
            << "\n";
  window.EmergencyStop();
  const bool ended = QTest::qWaitFor([&] { return window.phase() == HostPhase::kIdle; }, timeout_ms);
  return saved && ended ? nxtmap::exit_code::kOk : nxtmap::exit_code::kFailed;
}

}  // namespace

int main(int argc, char** argv) {
  nxtmap::app::RunOptions options;
  options.robot = "sim:default";
  std::string png = "gui-screenshot.png";
  int particles = 100;
  std::uint64_t seed = 1;
  int width = 0, height = 0;
  bool whole_screen = false, grid = false;
  double timeout_s = 600.0;
  std::string replay_log;
  int pause_at = 20;
  double speed = 0.0;
  CLI::App cli{
      "nxtmap-gui-screenshot: runs a whole simulated session in the GUI and saves a screenshot "
      "of the main window at the end\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "the screenshot is saved (the session finished)"},
           {"2", "bad command line"},
           {"3", "the window could not connect to the robot (or refused the options)"},
           {"5",
            "the session or the replay did not get there within --timeout, the "
            "session did not finish, or the picture could not be written"}})};
  cli.add_option("--robot", options.robot, "Robot endpoint (default sim:default)");
  cli.add_option("--particles", particles, "Maps of the set")->default_val(100);
  cli.add_option("--seed", seed, "Seed")->default_val(1);
  cli.add_option("--out", options.out_dir, "Session output folder (default out/session-...)");
  cli.add_option("--config", options.config_path, "Session config (YAML; default: built-in defaults)")
      ->check(CLI::ExistingFile);
  cli.add_option("--png", png, "The screenshot's path")->default_val("gui-screenshot.png");
  cli.add_option("--size", width, "Window width in pixels (default: the screen's available width)");
  cli.add_option("--height", height, "Window height in pixels (default: the screen's available height)");
  cli.add_flag("--whole-screen", whole_screen, "Save the whole screen, not only the window");
  cli.add_flag("--grid", grid, "Show the map view's metric grid");
  cli.add_option("--timeout", timeout_s, "Give up after this many seconds")->default_val(600.0);
  cli.add_option("--replay", replay_log, "Replay this session log instead of running a session");
  cli.add_option("--pause-at", pause_at, "With --replay: the step to pause the replay at")->default_val(20);
  cli.add_option("--speed", speed, "With --replay: play at this speed up to --pause-at (default: seek there)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-gui-screenshot: " << e.what() << "\n(see nxtmap-gui-screenshot --help)\n";
    return nxtmap::exit_code::kBadInput;
  }
  options.particles = particles;
  options.seed = seed;

  QApplication app(argc, argv);
  QTemporaryDir settings_dir;  // the same picture whatever the user's settings
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  nxtmap::gui::MainWindow window(options);
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  window.resize(width > 0 ? width : available.width(), height > 0 ? height : available.height());
  window.findChild<QAction*>("show_grid")->setChecked(grid);
  window.show();
  const int timeout_ms = static_cast<int>(timeout_s * 1000.0);
  if (!replay_log.empty()) {
    return ReplayScreenshot(window, replay_log, pause_at, speed, png, whole_screen, timeout_ms);
  }
  using nxtmap::host::HostPhase;
  if (!window.ConnectRobot() ||
      !QTest::qWaitFor([&] { return window.phase() == HostPhase::kConnected || window.phase() == HostPhase::kIdle; },
                       timeout_ms) ||
      window.phase() != HostPhase::kConnected) {
    std::cerr << "nxtmap-gui-screenshot: could not connect:\n" << window.log_text().toStdString() << "\n";
    return nxtmap::exit_code::kUnreachable;
  }
  window.StartSession();
  if (!QTest::qWaitFor([&] { return window.last_summary().has_value() && window.phase() == HostPhase::kIdle; },
                       timeout_ms)) {
    std::cerr << "nxtmap-gui-screenshot: the session did not end within " << timeout_s << " s\n";
    window.EmergencyStop();
    return nxtmap::exit_code::kFailed;
  }
  window.map_view().FitToWindow();
  QTest::qWait(200);  // the last deliveries and a repaint
  if (!SavePicture(window, whole_screen, png)) {
    std::cerr << "nxtmap-gui-screenshot: cannot write " << png << "\n";
    return nxtmap::exit_code::kFailed;
  }
  const nxtmap::app::RunSummary& s = *window.last_summary();
  std::cout << "session " << nxtmap::app::ToString(s.end) << ": " << s.counters.nodes_explored << "/"
            << s.counters.nodes_total << " nodes, " << s.counters.sweeps << " sweeps; outputs in " << s.out_dir
            << "\nscreenshot: " << png << "\n";
  return s.end == nxtmap::app::RunEnd::kFinished ? nxtmap::exit_code::kOk
                                                 : nxtmap::exit_code::kFailed;
}
