// nxtmap-gui-latency: how long the GUI thread is ever blocked while a session runs in the
// window (the GUI must stay responsive: under 50 ms with 1,000 maps). A
// QTimer ticks every --tick-ms on the GUI thread; the longest gap between two ticks, less
// the tick interval, is the longest time the event loop could not run. The window is
// shown and repainted as in use (snapshots at up to 30 a second), so painting the map,
// the 1,000 pose arrows and the grid image all count.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 measured; 2 bad command line; 3
// the window could not connect to the robot; 5 the session did not end in time.

#include <CLI/CLI.hpp>
#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <ctime>
#include <iostream>
#include <vector>

#include "common/exit_codes.h"
#include "gui/main_window.h"
#include "gui/map_view.h"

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
  CLI::App cli{
      "nxtmap-gui-latency: the longest GUI-thread block while a session runs in the GUI\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "measured"},
           {"2", "bad command line"},
           {"3", "the window could not connect to the robot (or refused the options)"},
           {"5", "the session did not end within --timeout"}})};
  cli.add_option("--robot", options.robot, "Robot endpoint (default sim:default)");
  cli.add_option("--particles", particles, "Maps of the set")->default_val(1000);
  cli.add_option("--seed", seed, "Seed")->default_val(1);
  cli.add_option("--out", options.out_dir, "Session output folder (default out/session-...)");
  cli.add_option("--tick-ms", tick_ms, "The probe timer's interval")->default_val(2);
  cli.add_option("--timeout", timeout_s, "Give up after this many seconds")->default_val(1800.0);
  cli.add_option("--baseline", baseline_s, "Seconds of probing with the link idle, before the session")
      ->default_val(3.0);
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
  QElapsedTimer clock;
  qint64 last_ns = -1;
  QTimer probe;
  probe.setTimerType(Qt::PreciseTimer);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.nsecsElapsed();
    if (last_ns >= 0) gaps_ms.push_back(static_cast<double>(now - last_ns) * 1e-6);
    last_ns = now;
  });
  clock.start();
  probe.start(tick_ms);
  // The same probe with the link idle first: what the machine's load alone costs.
  RunEventLoopUntil([] { return false; }, static_cast<int>(baseline_s * 1000.0));
  std::vector<double> idle = gaps_ms;
  gaps_ms.clear();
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
            << "longest GUI-thread block (longest gap - tick): " << std::max(0.0, longest - tick_ms) << " ms\n";
  return nxtmap::exit_code::kOk;
}
