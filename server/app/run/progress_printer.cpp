#include "server/app/run/progress_printer.h"

namespace nxtmap::app {

std::string ProgressPrinter::FormatProgress(const RunProgress& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "nodes %d/%d  sweeps %d  blocked %d  robot time %.1f s  [%s]",
                p.counters.nodes_explored, p.counters.nodes_total, p.counters.sweeps,
                p.counters.blocked_moves, p.robot_time_s, ToString(p.phase));
  return buf;
}

void ProgressPrinter::EndLine() {
  if (line_open_) std::fputc('\n', out_);
  line_open_ = false;
}

void ProgressPrinter::OnInfo(const std::string& line) {
  EndLine();
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void ProgressPrinter::OnProgress(const RunProgress& progress) {
  if (interactive_) {
    std::fprintf(out_, "\r\033[K%s", FormatProgress(progress).c_str());
    line_open_ = true;
  } else {
    if (progress.counters.sweeps == last_sweeps_) return;  // one plain line per sweep
    std::fprintf(out_, "%s\n", FormatProgress(progress).c_str());
  }
  last_sweeps_ = progress.counters.sweeps;
  std::fflush(out_);
}

void ProgressPrinter::PrintSummary(const RunSummary& s) {
  EndLine();
  const SessionCounters& c = s.counters;
  std::fprintf(out_, "session %s: %s\n", ToString(s.end), s.message.c_str());
  std::fprintf(out_, "  nodes explored %d of %d, %d sweeps, %d blocked moves", c.nodes_explored,
               c.nodes_total, c.sweeps, c.blocked_moves);
  // Only when the sensor failed: a clean run's summary reads as before.
  if (c.failed_readings > 0) std::fprintf(out_, ", %d failed readings", c.failed_readings);
  std::fprintf(out_, "\n");
  std::fprintf(out_, "  robot time %.1f s, wall time %.2f s, CPU time %.2f s", s.robot_time_s,
               s.wall_time_s, s.cpu_time_s);
  if (c.sweeps > 0) {
    std::fprintf(out_, " (%.3f s wall, %.3f s CPU per sweep)", s.wall_time_s / c.sweeps,
                 s.cpu_time_s / c.sweeps);
  }
  std::fprintf(out_, "\n");
  // Where the robot's time went (docs/algorithms.md "Robot time"); the sweep counts beside.
  const RobotTimeByKind& t = s.robot_time;
  std::fprintf(out_,
               "  robot time: sweeps %.1f s, revisit sweeps %.1f s, moves %.1f s, blocked moves "
               "%.1f s, back-offs %.1f s (%d revisit, %d partial, %d skipped sweeps)\n",
               t.sweeps_s, t.revisit_sweeps_s, t.moves_s, t.blocked_moves_s, t.back_offs_s,
               c.revisit_sweeps, c.partial_sweeps, c.skipped_sweeps);
  if (s.metrics.contains("sonar") && s.metrics["sonar"].is_object()) {
    std::fprintf(out_, "  preset %s; sonar", s.metrics.value("preset", std::string("?")).c_str());
    for (const auto& [key, v] : s.metrics["sonar"].items()) {
      std::fprintf(out_, " %s %.3g (%s)", key.c_str(), v.value("value", 0.0),
                   v.value("source", std::string()).c_str());
    }
    std::fprintf(out_, "\n");
  }
  if (s.metrics.contains("scores") && s.metrics["scores"].is_object()) {
    const auto& sc = s.metrics["scores"];
    for (const char* which : {"filter", "odometry_only"}) {
      const auto& m = sc[which];
      std::fprintf(out_,
                   "  %-13s path RMS %.3f m, occupied precision %.2f recall %.2f, free accuracy "
                   "%.2f, coverage %.2f\n",
                   which, m.value("path_rms_m", 0.0), m.value("occupied_precision", 0.0),
                   m.value("occupied_recall", 0.0), m.value("free_accuracy", 0.0),
                   m.value("coverage", 0.0));
    }
  }
  std::fprintf(out_, "  outputs in %s\n", s.out_dir.c_str());
  std::fprintf(out_, "map: %s\n", s.map_yaml.c_str());
  std::fprintf(out_, "picture: %s\n", s.map_png.c_str());
  std::fflush(out_);
}

}  // namespace nxtmap::app
