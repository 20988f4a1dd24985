// nxtmap-gui-latency: how long the GUI thread is ever blocked while a session runs in the
// window (the GUI must stay responsive: under 16 ms, one frame at 60 Hz, with 1,000 maps),
// and then, over --estop-trials, how long the emergency stop takes with a dialog open
// (under 200 ms; estop_latency.h). A
// QTimer ticks every --tick-ms on the GUI thread; the longest gap between two ticks, less
// the tick interval, is the longest time the event loop could not run. The window is
// shown and repainted as in use (snapshots at up to 30 a second), so painting the map,
// the 1,000 pose arrows and the grid image all count.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 measured; 2 bad command line; 3
// the window could not connect to the robot; 5 the session did not end in time, or an
// emergency stop trial could not run or sent no STOP.

#include <CLI/CLI.hpp>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <vector>

#include "common/exit_codes.h"
#include "gui/main_window.h"
#include "gui/map_view.h"
#include "gui/testing/window_session.h"
#include "tools/gui_latency/estop_latency.h"

namespace {

// Runs the GUI's own event loop (not QTest::qWaitFor, which sleeps 10 ms between its
// polls and would hide or add gaps) until `done` or `timeout_ms`; false on timeout.
template <typename Predicate>
bool RunEventLoopUntil(Predicate done, int timeout_ms) {
  QEventLoop loop;
  QElapsedTimer elapsed;
  elapsed.start();
  QTimer check;
  bool met = false;
  QObject::connect(&check, &QTimer::timeout, [&] {
    if (done()) {
      met = true;
      loop.quit();
    } else if (elapsed.elapsed() >= timeout_ms) {
      loop.quit();
    }
  });
  check.start(5);
  loop.exec();
  return met;
}

// Times `trials` emergency stops, each a fresh simulated session with a dialog open;
// kFailed when one could not run or sent no STOP.
int MeasureEmergencyStops(const nxtmap::app::RunOptions& session, int trials) {
  nxtmap::app::RunOptions options = session;
  options.particles = 10;  // the stop's latency does not depend on the maps
  double worst_ms = 0.0;
  for (int i = 0; i < trials; ++i) {
    options.out_dir = nxtmap::gui::testing::TempDir("estop-" + std::to_string(i));
    const nxtmap::tools::EmergencyStopTrial t = nxtmap::tools::MeasureEmergencyStop(options);
    std::filesystem::remove_all(options.out_dir);
    if (!t.error.empty() || !t.stop_sent_ms) {
      std::cerr << "nxtmap-gui-latency: emergency stop trial " << i + 1 << ": "
                << (t.error.empty() ? "no STOP was sent" : t.error) << "\n";
      return nxtmap::exit_code::kFailed;
    }
    std::cout << "emergency stop " << i + 1 << " with a dialog open: STOP sent after " << *t.stop_sent_ms << " ms\n";
    worst_ms = std::max(worst_ms, *t.stop_sent_ms);
  }
  if (trials > 0) std::cout << "emergency stop, worst of " << trials << ": " << worst_ms << " ms\n";
  return nxtmap::exit_code::kOk;
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  nxtmap::app::RunOptions options;
  options.robot = "sim:default";
  int particles = 1000;
  std::uint64_t seed = 1;
  int tick_ms = 2;
  double timeout_s = 1800.0;
  double baseline_s = 3.0;
  int estop_trials = 3;
  CLI::App cli{
      "nxtmap-gui-latency: the longest GUI-thread block while a session runs in the GUI\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "measured"},
           {"2", "bad command line"},
           {"3", "the window could not connect to the robot (or refused the options)"},
           {"5", "the session did not end within --timeout, or an emergency stop trial sent no STOP"}})};
  cli.add_option("--robot", options.robot, "Robot endpoint (default sim:default)");
  cli.add_option("--particles", particles, "Maps of the set")->default_val(1000);
  cli.add_option("--seed", seed, "Seed")->default_val(1);
  cli.add_option("--out", options.out_dir, "Session output folder (default out/session-...)");
  cli.add_option("--tick-ms", tick_ms, "The probe timer's interval")->default_val(2);
  cli.add_option("--timeout", timeout_s, "Give up after this many seconds")->default_val(1800.0);
  cli.add_option("--baseline", baseline_s, "Seconds of probing with the link idle, before the session")
      ->default_val(3.0);
  cli.add_option("--estop-trials", estop_trials, "Emergency stops to time with a dialog open (0: none)")
      ->default_val(3)
      ->check(CLI::NonNegativeNumber);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-gui-latency: " << e.what() << "\n(see nxtmap-gui-latency --help)\n";
    return nxtmap::exit_code::kBadInput;
  }
  options.particles = particles;
  options.seed = seed;

  QApplication app(argc, argv);
  nxtmap::gui::MainWindow window(options);
  window.show();
  using nxtmap::host::HostPhase;
  if (!window.ConnectRobot() ||
      !QTest::qWaitFor([&] { return window.phase() == HostPhase::kConnected || window.phase() == HostPhase::kIdle; },
                       20'000) ||
      window.phase() != HostPhase::kConnected) {
    std::cerr << "nxtmap-gui-latency: could not connect:\n" << window.log_text().toStdString() << "\n";
    return nxtmap::exit_code::kUnreachable;
  }

  std::vector<double> gaps_ms;
  // The GUI thread's own CPU time between two ticks: what the window's work blocked it for,
  // without the time other processes held the CPU (a loaded machine's gaps are longer).
  std::vector<double> busy_ms;
  QElapsedTimer clock;
  qint64 last_ns = -1;
  double last_cpu_s = 0.0;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    const double cpu_s = ThreadCpuSeconds();
    if (last_ns >= 0) {
      gaps_ms.push_back(static_cast<double>(now - last_ns) * 1e-6);
      busy_ms.push_back((cpu_s - last_cpu_s) * 1e3);
    }
    last_ns = now;
    last_cpu_s = cpu_s;
  });
  clock.start();
  probe.start(tick_ms);
  // The same probe with the link idle first: what the machine's load alone costs.
  RunEventLoopUntil([] { return false; }, static_cast<int>(baseline_s * 1000.0));
  std::vector<double> idle = gaps_ms;
  gaps_ms.clear();
  busy_ms.clear();
  std::sort(idle.begin(), idle.end());
  clock.restart();
  last_ns = -1;
  const int deliveries_before = window.bridge().deliveries();
  const double gui_cpu_before = ThreadCpuSeconds();
  window.StartSession();
  const bool ended = RunEventLoopUntil(
      [&] { return window.last_summary().has_value() && window.phase() == HostPhase::kIdle; },
      static_cast<int>(timeout_s * 1000.0));
  probe.stop();
  const double gui_cpu_s = ThreadCpuSeconds() - gui_cpu_before;
  const double wall_s = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
  if (!ended) {
    std::cerr << "nxtmap-gui-latency: the session did not end within " << timeout_s << " s\n";
    window.EmergencyStop();
    return nxtmap::exit_code::kFailed;
  }
  std::vector<double> sorted = gaps_ms;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) { return sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(q * (sorted.size() - 1))]; };
  const double longest = sorted.empty() ? 0.0 : sorted.back();
  const nxtmap::app::RunSummary& s = *window.last_summary();
  std::cout << "session " << nxtmap::app::ToString(s.end) << " with " << particles << " maps: "
            << s.counters.sweeps << " sweeps, " << s.counters.nodes_explored << "/" << s.counters.nodes_total
            << " nodes, " << wall_s << " s wall\n"
            << "GUI deliveries: " << (window.bridge().deliveries() - deliveries_before) << " ("
            << (window.bridge().deliveries() - deliveries_before) / wall_s << " per second)\n"
            << "GUI thread CPU: " << gui_cpu_s << " s (" << 100.0 * gui_cpu_s / wall_s << " % of wall; "
            << 1000.0 * gui_cpu_s / std::max(1, window.bridge().deliveries() - deliveries_before)
            << " ms per delivery, probe ticks included)\n"
            << "probe ticks: " << gaps_ms.size() << " at " << tick_ms << " ms\n"
            << "tick gap: median " << at(0.5) << " ms, p99 " << at(0.99) << " ms, p99.9 " << at(0.999)
            << " ms, longest " << longest << " ms\n"
            << "idle baseline (" << baseline_s << " s, no session): median "
            << (idle.empty() ? 0.0 : idle[idle.size() / 2]) << " ms, longest " << (idle.empty() ? 0.0 : idle.back())
            << " ms\n"
            << "longest GUI-thread block (longest gap - tick): " << std::max(0.0, longest - tick_ms) << " ms\n"
            << "longest GUI-thread work between two ticks (its own CPU time): "
            << (busy_ms.empty() ? 0.0 : *std::max_element(busy_ms.begin(), busy_ms.end())) << " ms\n";
  return MeasureEmergencyStops(options, estop_trials);
}
