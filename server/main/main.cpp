// nxtmap-server: the mapping server. With --headless it runs one whole mapping session
// against a robot endpoint and saves the maps (server/app/README.md); without it, the GUI.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 finished; 2 bad command line,
// config, --continue log or --out (nothing run); 3 robot unreachable or no handshake; 4
// link lost for good; 5 the session failed (a robot error, an output that could not be
// written); 128 + N stopped by signal N (SIGINT 130, SIGTERM 143), everything saved. This
// is the program's composition root: the only file outside gui/ and tools/ that includes
// gui/ (docs/layering.md), and only when built with Qt.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "common/exit_codes.h"
#include "common/world/arenas.h"
#include "common/world/world.h"
#include "server/app/run/app_config.h"
#include "server/app/run/continuation.h"
#include "server/app/run/progress_printer.h"
#include "server/app/run/session_runner.h"
#ifdef NXTMAP_WITH_GUI
#include "gui/run_gui.h"
#endif

namespace {

// A signal handler reaches the program only through globals: the running session (to ask
// it to stop) and the signal's number (for the exit code).
nxtmap::app::SessionRunner* g_runner = nullptr;
volatile std::sig_atomic_t g_signal = 0;

extern "C" void OnSignal(int signal) {
  g_signal = signal;
  if (g_runner != nullptr) g_runner->RequestStop();  // a lock-free atomic store
}

std::string ArenaList() {
  std::string list;
  for (const std::string& name : nxtmap::world::BuiltInArenaNames())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

int main(int argc, char** argv) {
  nxtmap::app::RunOptions options;
  bool headless = false;
  std::uint64_t seed = 0;
  int particles = 0;
  double connect_timeout_s = 0.0;

  CLI::App app{
      "nxtmap-server: maps a room with a LEGO NXT robot's sonar (a particle set of occupancy "
      "grids, frontier exploration; the seed's cone model and breadth-first nodes with "
      "'preset: seed' in --config). With --headless it runs one mapping session to the "
      "end and writes map.pgm/map.yaml (ROS map_server format), map.png, trajectory.csv, "
      "session.log and metrics.json to --out.\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "exploration finished (every reachable node explored); everything saved"},
           {"2",
            "bad command line, config value, world file, --continue log or --out (e.g. a "
            "folder holding an earlier session, or maps over app.memory_limit_mb); nothing ran"},
           {"3", "the robot could not be reached, or did not complete the handshake, in time"},
           {"4",
            "the link was lost for good (no new link within app.reconnect_for_s); "
            "everything saved"},
           {"5",
            "the session failed: the robot refused a command or cannot move, or an "
            "output could not be written"},
           {"128+N", "stopped by signal N (Ctrl-C 130, SIGTERM 143); everything saved"}})};
  app.add_flag("--headless", headless, "Run one session without a window (the GUI is the default)");
  app.add_option("--robot", options.robot,
                 "Robot endpoint: tcp://HOST:PORT, serial:///dev/ttyX?baud=N, "
                 "rfcomm://AA:BB:CC:DD:EE:FF/CH, or sim:WORLD (the simulated robot in process; "
                 "WORLD a world file or a built-in arena: " +
                     ArenaList() + ")")
      ->default_val("sim:default");
  app.add_option("--config", options.config_path,
                 "Session config (YAML; every key and default: server/session/default_config.yaml, "
                 "plus the app section in server/app/README.md); default: built-in defaults");
  app.add_option("--seed", seed,
                 "Seed of the session's generator and of the simulator (default: the config's, 1)")
      ->check(
          [](const std::string& v) -> std::string {
            // A uint64 would take "-1" as 2^64-1 without a word.
            const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
            return digits ? "" : "must be a non-negative integer, got '" + v + "'";
          },
          "UINT64");
  app.add_option("--particles", particles,
                 "Number of maps of the particle set (default: the config's, 100)");
  app.add_option("--out", options.out_dir,
                 "Output folder, created if missing; refused when it holds an earlier session "
                 "(session.log, metrics.json, map.pgm or trajectory.csv) unless --overwrite. "
                 "Default: a new folder out/session-YYYYmmdd-HHMMSS (-2, -3, ... when taken)")
      ->check([](const std::string& v) -> std::string {
        return v.empty() ? "must name a folder (an empty --out would fall back silently)" : "";
      })
      ->default_str("out/session-YYYYmmdd-HHMMSS");
  app.add_flag("--overwrite", options.overwrite,
               "Let --out name an earlier session's folder: once the robot has answered, that "
               "session's outputs are removed and replaced (other files are kept); a run that "
               "cannot reach the robot leaves them as they were");
  app.add_option("--token-file", options.token_file,
                 "a shared token: the HELLO proves it and the robot (nxtmap-robot --token-file "
                 "with the same file) must prove it back (protocol/README.md, \"Shared token\")");
  app.add_flag(
      "--realtime", options.realtime_sim,
      "sim: let the simulated robot's motions take real time (default: as fast as possible)");
  app.add_option(
      "--connect-timeout", connect_timeout_s,
      "Seconds to open the link and handshake (default: the config's app.connect_timeout_s, 5)");
  app.add_option("--continue", options.continue_log,
                 "Continue the session recorded in this session.log: it is replayed to its end "
                 "(its config and seed, so no --config, --seed or --particles), then --robot goes on "
                 "from where it was left, writing a new folder (--out, never the earlier one's)");
  int stop_after_sweeps = 0;
  app.add_option("--stop-after-sweeps", stop_after_sweeps,
                 "With --headless: stop the session (as Ctrl-C, but exit 0) once this many sweeps "
                 "are done; go on later with --continue")
      ->check(CLI::Range(1, 1'000'000));
  int memory_limit_mb = 0;
  app.add_option("--memory-limit-mb", memory_limit_mb,
                 "The most memory the map set may need, in MiB, estimated from the maps and the "
                 "grid before anything is allocated (default: the config's app.memory_limit_mb, "
                 "4096)")
      ->check(CLI::Range(1, nxtmap::app::kMaxMemoryLimitMb));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-server: " << e.what() << "\n(see nxtmap-server --help)\n";
    return nxtmap::exit_code::kBadInput;
  }
  if (app.count("--seed") > 0) options.seed = seed;
  if (app.count("--particles") > 0) options.particles = particles;
  if (app.count("--memory-limit-mb") > 0) options.memory_limit_mb = memory_limit_mb;
  if (app.count("--stop-after-sweeps") > 0) {
    if (!headless) {
      std::cerr << "nxtmap-server: --stop-after-sweeps needs --headless (in the window, Stop ends a session)\n";
      return nxtmap::exit_code::kBadInput;
    }
    options.stop_after_sweeps = stop_after_sweeps;
  }
  if (nxtmap::Status s = nxtmap::app::CheckContinueOptions(options); !s.ok()) {
    std::cerr << "nxtmap-server: " << s.error().message << "\n";
    return nxtmap::exit_code::kBadInput;
  }
  if (app.count("--connect-timeout") > 0) {
    if (!(connect_timeout_s > 0.0 && connect_timeout_s <= nxtmap::app::kMaxAppSeconds)) {
      std::cerr << "nxtmap-server: --connect-timeout: must be in (0, 86400] s\n";
      return nxtmap::exit_code::kBadInput;
    }
    options.connect_timeout_override = nxtmap::FromSeconds(connect_timeout_s);
  }
  if (!headless) {
#ifdef NXTMAP_WITH_GUI
    return nxtmap::gui::RunGui(argc, argv, options);  // server/main/CMakeLists.txt links nxtmap_gui
#else
    std::cerr << "nxtmap-server: this build has no GUI (NXTMAP_BUILD_GUI=OFF); run a session with "
                 "--headless (see nxtmap-server --help)\n";
    return nxtmap::exit_code::kBadInput;
#endif
  }

  nxtmap::app::SessionRunner runner(options);
  nxtmap::app::ProgressPrinter printer(stderr, isatty(fileno(stderr)) != 0);
  runner.SetObserver(&printer);
  g_runner = &runner;
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  nxtmap::Result<nxtmap::app::RunSummary> result = runner.Run();
  g_runner = nullptr;
  if (!result.ok()) {
    std::cerr << "nxtmap-server: " << result.error().message << "\n";
    return nxtmap::app::ExitCodeFor(runner.start_failure());
  }
  nxtmap::app::ProgressPrinter summary_printer(stdout, false);
  summary_printer.PrintSummary(*result);
  return nxtmap::app::ExitCodeFor(result->end, g_signal);
}
