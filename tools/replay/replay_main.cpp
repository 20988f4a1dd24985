// nxtmap-replay: rebuilds a recorded session's maps from its session.log alone, with no
// robot: the effective config and seed come from the log, the robot's replies from its
// frames (server/app/run/replay.h). map.pgm comes out byte for byte as in the live run.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 the replay reproduced the live
// session to its end; 2 bad command line, unreadable log or unusable --out; 5 the replay
// ended unlike the live session (it diverged: another build).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "common/exit_codes.h"
#include "server/app/formats/session_log.h"
#include "server/app/run/progress_printer.h"
#include "server/app/run/replay.h"

int main(int argc, char** argv) {
  std::string log_path, out_dir = "out/replay";
  CLI::App app{
      "nxtmap-replay: rebuilds the maps of a recorded mapping session from its session.log "
      "(the effective config, the seed and every frame of the link are in the log) and "
      "writes the same outputs as nxtmap-server: map.pgm/map.yaml, odometry_map.pgm/.yaml, "
      "map.png, trajectory.csv and metrics.json. map.pgm is identical byte for byte to the "
      "live session's.\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "replayed to the live session's end"},
           {"2",
            "bad command line, an unreadable log (or its config over app.memory_limit_mb), "
            "or an unusable --out (one holding a live session's session.log)"},
           {"5",
            "the replay ended unlike the live session (it diverged), or an output could "
            "not be written"},
           {"128+N", "killed by signal N"}})};
  app.add_option("session_log", log_path, "The session.log of a recorded session")->required();
  app.add_option("--out", out_dir, "Output folder, created if missing")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-replay: " << e.what() << "\n(see nxtmap-replay --help)\n";
    return nxtmap::exit_code::kBadInput;
  }
  nxtmap::app::ProgressPrinter printer(stderr, false);
  nxtmap::Result<nxtmap::app::RunSummary> summary =
      nxtmap::app::ReplaySessionLog(log_path, out_dir, &printer);
  if (!summary.ok()) {
    std::cerr << "nxtmap-replay: " << summary.error().message << "\n";
    return nxtmap::exit_code::kBadInput;
  }
  nxtmap::app::ProgressPrinter out(stdout, false);
  out.PrintSummary(*summary);
  const std::string live_end = summary->metrics.value("live_end", std::string());
  const bool same_end =
      live_end == nxtmap::app::ToString(summary->end) ||
      (live_end == nxtmap::app::kNoEndReason && summary->end != nxtmap::app::RunEnd::kFailed);
  if (!same_end) {
    std::cerr << "nxtmap-replay: the replay ended (" << nxtmap::app::ToString(summary->end)
              << ") unlike the live session (" << live_end << "): " << summary->message << "\n";
    return nxtmap::exit_code::kFailed;
  }
  return nxtmap::exit_code::kOk;
}
