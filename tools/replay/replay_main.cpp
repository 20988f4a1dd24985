// nxtmap-replay: rebuilds a recorded session's maps from its session.log alone, with no
// robot: the effective config and seed come from the log, the robot's replies from its
// frames (server/app/run/replay.h). map.pgm comes out byte for byte as in the live run.
// Exit codes: 0 the replay reproduced the live session to its end; 2 bad command line or
// unreadable log; 5 the replay ended unlike the live session (it diverged: another build).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "server/app/run/progress_printer.h"
#include "server/app/run/replay.h"

int main(int argc, char** argv) {
  std::string log_path, out_dir = "out/replay";
  CLI::App app{
      "nxtmap-replay: rebuilds the maps of a recorded mapping session from its session.log "
      "(the effective config, the seed and every frame of the link are in the log) and "
      "writes the same outputs as nxtmap-server: map.pgm/map.yaml, odometry_map.pgm/.yaml, "
      "map.png, trajectory.csv and metrics.json. map.pgm is identical byte for byte to the "
      "live session's.\n\nExit codes: 0 replayed to the live session's end; 2 bad command "
      "line or unreadable log; 5 the replay ended unlike the live session (it diverged)."};
  app.add_option("session_log", log_path, "The session.log of a recorded session")->required();
  app.add_option("--out", out_dir, "Output folder, created if missing")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-replay: " << e.what() << "\n(see nxtmap-replay --help)\n";
    return 2;
  }
  nxtmap::app::ProgressPrinter printer(stderr, false);
  nxtmap::Result<nxtmap::app::RunSummary> summary =
      nxtmap::app::ReplaySessionLog(log_path, out_dir, &printer);
  if (!summary.ok()) {
    std::cerr << "nxtmap-replay: " << summary.error().message << "\n";
    return 2;
  }
  nxtmap::app::ProgressPrinter out(stdout, false);
  out.PrintSummary(*summary);
  const std::string live_end = summary->metrics.value("live_end", std::string());
  const bool same_end =
      live_end == nxtmap::app::ToString(summary->end) ||
      (live_end == "none (crashed)" && summary->end != nxtmap::app::RunEnd::kFailed);
  if (!same_end) {
    std::cerr << "nxtmap-replay: the replay ended (" << nxtmap::app::ToString(summary->end)
              << ") unlike the live session (" << live_end << "): " << summary->message << "\n";
    return 5;
  }
  return 0;
}
