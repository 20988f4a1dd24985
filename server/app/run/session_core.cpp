#include "server/app/run/session_core.h"

#include <sys/resource.h>

#include <chrono>
#include <ctime>

#include "common/rng.h"

namespace nxtmap::app {
namespace {

RunEnd EndFor(const Error& e) {
  switch (e.code) {
    case ErrorCode::kCancelled:
      return RunEnd::kStopped;
    case ErrorCode::kTimeout:
    case ErrorCode::kDisconnected:
    case ErrorCode::kIo:
      return RunEnd::kLinkLost;
    default:
      return RunEnd::kFailed;
  }
}

// Forwards snapshots to the run's observer (the GUI).
class SnapshotForwarder final : public SessionObserver {
 public:
  explicit SnapshotForwarder(RunObserver* observer) : observer_(observer) {}
  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& s) override {
    if (observer_ != nullptr) observer_->OnSnapshot(s);
  }

 private:
  RunObserver* observer_;
};

// Each node's position and state; at an exploration's end also why it was left ("left":
// exploration_plan.h CountUnexplored).
nlohmann::json NodesJson(const SearchNodes& nodes, const UnexploredCounts& unexplored) {
  nlohmann::json list = nlohmann::json::array();
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const SearchNode& n = nodes.node(id);
    nlohmann::json node = {{"x", n.position.x}, {"y", n.position.y}, {"explored", n.explored}};
    const std::size_t i = static_cast<std::size_t>(id);
    if (i < unexplored.per_node.size()) node["left"] = ToString(unexplored.per_node[i]);
    list.push_back(std::move(node));
  }
  return list;
}

}  // namespace

double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

namespace {

// "exploration finished: every reachable node explored", and when nodes were left, how many
// and why (docs/algorithms.md "Reaching every node").
std::string FinishedMessage(const SessionCounters& c) {
  std::string m = "exploration finished: every reachable node explored";
  const auto part = [](int n, const char* what) {
    return n > 0 ? std::to_string(n) + " " + what : std::string();
  };
  if (c.unexplored.Unreachable() > 0) {
    std::string why;
    for (const std::string& p : {part(c.unexplored.Count(NodeLeft::kEveryLinkBlocked), "blocked on every link"),
                                 part(c.unexplored.Count(NodeLeft::kCutOff), "cut off by blocked links"),
                                 part(c.unexplored.Count(NodeLeft::kInsideObstacle), "inside an obstacle on the map")}) {
      if (!p.empty()) why += (why.empty() ? "" : ", ") + p;
    }
    m += "; " + std::to_string(c.unexplored.Unreachable()) + " of " + std::to_string(c.nodes_total) +
         " nodes unreachable (" + why + ")";
  }
  if (c.unexplored.Count(NodeLeft::kKnownUnvisited) > 0) {
    m += "; " + std::to_string(c.unexplored.Count(NodeLeft::kKnownUnvisited)) + " known without a visit";
  }
  if (c.unexplored.Count(NodeLeft::kNeverSeen) > 0) {
    m += "; " + std::to_string(c.unexplored.Count(NodeLeft::kNeverSeen)) + " never seen free (outside the room)";
  }
  return m;
}

nlohmann::json RobotTimeJson(const RobotTimeByKind& t) {
  return {{"sweeps", t.sweeps_s},           {"revisit_sweeps", t.revisit_sweeps_s},
          {"moves", t.moves_s},             {"blocked_moves", t.blocked_moves_s},
          {"back_offs", t.back_offs_s},     {"pose_requests", t.pose_s}};
}

// Runs the session step by step until it ends by itself or a stop is requested (before a
// step, or during the before_step hook); true when a stop request ended it. `after_sweep`
// is called after every step that completed a sweep. Each step's robot time goes to the
// kind of request it made (robot_time.h) in `robot_time`.
bool StepToEnd(const CoreInputs& in, Session& session, const std::function<void()>& after_sweep,
               RobotTimeByKind& robot_time) {
  int sweeps = session.snapshot()->counters.sweeps;
  const auto progress = [&] {
    const std::shared_ptr<const SessionSnapshot> s = session.snapshot();
    if (in.observer != nullptr) {
      in.observer->OnProgress({s->phase, s->counters, in.robot_time_s ? in.robot_time_s() : 0.0});
    }
    if (s->counters.sweeps != sweeps) {
      sweeps = s->counters.sweeps;
      after_sweep();
    }
  };
  const auto stop_requested = [&] { return in.stop != nullptr && in.stop->load(); };
  progress();
  for (;;) {
    if (stop_requested()) return true;
    if (in.before_step) {
      in.before_step();
      if (stop_requested()) return true;
    }
    const double before_s = in.robot_time_s ? in.robot_time_s() : 0.0;
    if (!session.Step()) return false;
    const double after_s = in.robot_time_s ? in.robot_time_s() : 0.0;
    robot_time.Add(session.snapshot()->last_request, after_s - before_s);
    progress();
  }
}

// The clocks of a run, from its start.
class RunClocks {
 public:
  RunClocks()
      : wall_start_(std::chrono::steady_clock::now()),
        cpu_start_(ProcessCpuSeconds()),
        thread_start_(ThreadCpuSeconds()) {}
  // The wall, process and session-thread times so far into `summary`.
  void Fill(RunSummary& summary) const {
    summary.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    summary.cpu_time_s = ProcessCpuSeconds() - cpu_start_;
    summary.session_cpu_time_s = ThreadCpuSeconds() - thread_start_;
  }

 private:
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_;
  double thread_start_;
};

// How the session ended, in the summary's words.
void Conclude(const Session& session, bool stopped_by_request, RunSummary& summary) {
  if (session.IsFinished()) {
    summary.end = RunEnd::kFinished;
    summary.message = FinishedMessage(session.snapshot()->counters);
  } else if (stopped_by_request) {
    summary.end = RunEnd::kStopped;
    summary.message = "stopped on request";
  } else if (session.error()) {
    summary.end = EndFor(*session.error());
    summary.message = session.error()->ToString();
    if (summary.end == RunEnd::kStopped) summary.message = "stopped on request";
  } else {
    summary.end = RunEnd::kFailed;
    summary.message = "the session ended in phase " + std::string(ToString(session.phase()));
  }
}

// metrics.json (server/app/README.md, "Outputs"): `base` (what was known beforehand) with
// the run's counts, times, nodes, scores (null while running: `scores` false) and filter
// diagnostics; `end` is ToString(summary.end), or "running" before the end.
nlohmann::json MetricsJson(const CoreInputs& in, const std::string& end, const RunSummary& summary,
                           const SessionSnapshot& last, const SessionOutputs& outputs,
                           bool scores) {
  nlohmann::json m = in.metrics_base.is_object() ? in.metrics_base : nlohmann::json::object();
  const SessionOptions& options = in.config.session;
  const int sweeps = summary.counters.sweeps;
  m["end"] = end;
  m["message"] = summary.message;
  m["maps"] = options.mapping.map_count;
  m["seed"] = options.seed;
  m["nodes_explored"] = summary.counters.nodes_explored;
  m["nodes_total"] = summary.counters.nodes_total;
  m["blocked_moves"] = summary.counters.blocked_moves;
  m["failed_readings"] = summary.counters.failed_readings;
  m["sweeps"] = sweeps;
  m["requests"] = summary.counters.requests;
  m["robot_time_s"] = summary.robot_time_s;
  m["robot_time_by_kind_s"] = RobotTimeJson(summary.robot_time);
  m["revisit_sweeps"] = summary.counters.revisit_sweeps;
  m["partial_sweeps"] = summary.counters.partial_sweeps;
  m["skipped_sweeps"] = summary.counters.skipped_sweeps;
  m["back_offs"] = summary.counters.back_offs;
  m["nodes_unreachable"] = {
      {"every_link_blocked", summary.counters.unexplored.Count(NodeLeft::kEveryLinkBlocked)},
      {"cut_off", summary.counters.unexplored.Count(NodeLeft::kCutOff)},
      {"inside_obstacle", summary.counters.unexplored.Count(NodeLeft::kInsideObstacle)}};
  m["nodes_known_unvisited"] = summary.counters.unexplored.Count(NodeLeft::kKnownUnvisited);
  m["nodes_never_seen"] = summary.counters.unexplored.Count(NodeLeft::kNeverSeen);
  m["explore"] = {{"strategy", ToString(options.explore.strategy)},
                  {"route_order", ToString(options.explore.route_order)},
                  {"sweeps", ToString(options.explore.sweeps)},
                  {"area", options.explore.auto_area ? "auto" : "set"}};
  m["wall_time_s"] = summary.wall_time_s;
  m["cpu_time_s"] = summary.cpu_time_s;
  m["session_cpu_time_s"] = summary.session_cpu_time_s;
  m["wall_time_per_sweep_s"] = sweeps > 0 ? summary.wall_time_s / sweeps : 0.0;
  m["cpu_time_per_sweep_s"] = sweeps > 0 ? summary.cpu_time_s / sweeps : 0.0;
  m["nodes"] = NodesJson(last.nodes, last.counters.unexplored);
  m["scores"] = scores ? outputs.Scores() : nlohmann::json(nullptr);
  m["filter"] = outputs.FilterDiagnostics();
  m["outputs"] = {{"map_yaml", in.paths.map_yaml},
                  {"map_pgm", in.paths.map_pgm},
                  {"map_png", in.paths.map_png},
                  {"odometry_map_yaml", in.paths.odometry_map_yaml},
                  {"trajectory_csv", in.paths.trajectory_csv},
                  {"session_log", in.paths.session_log}};
  if (in.add_metrics) in.add_metrics(m);
  return m;
}

// metrics.json while the session runs: its counts and times so far. A failure is reported
// once (the final write reports its own).
void WriteRunningMetrics(const CoreInputs& in, const RunClocks& clocks, const Session& session,
                         const SessionOutputs& outputs, const std::string& message,
                         const RobotTimeByKind& robot_time, bool& warned) {
  const std::shared_ptr<const SessionSnapshot> now = session.snapshot();
  RunSummary so_far;
  so_far.robot_time = robot_time;
  so_far.message = message;
  so_far.counters = now->counters;
  so_far.robot_time_s = in.robot_time_s ? in.robot_time_s() : outputs.last_robot_time_s();
  clocks.Fill(so_far);
  const Status s =
      WriteJson(in.paths.metrics_json, MetricsJson(in, "running", so_far, *now, outputs, false));
  if (!s.ok() && !warned && in.observer != nullptr) {
    warned = true;
    in.observer->OnInfo("warning: " + s.error().ToString());
  }
}

// The end record of a live run's log, then the summary as it stands.
RunSummary Ended(const CoreInputs& in, RunSummary summary) {
  if (in.log != nullptr) in.log->WriteEnd(ToString(summary.end), summary.message);
  return summary;
}

}  // namespace

// The steps: open the outputs (behind the odometry recorder, which notes every sweep), make
// the Session and attach its observers, step it to its end, conclude, finish the outputs,
// time the run and write metrics.json.
RunSummary RunSessionCore(const CoreInputs& in) {
  const RunClocks clocks;
  RunSummary summary;
  summary.out_dir = in.paths.dir;
  summary.map_yaml = in.paths.map_yaml;
  summary.map_png = in.paths.map_png;

  const SessionOptions& options = in.config.session;
  const GridGeometry geometry =
      GridGeometry::Centred(options.explore.area.centre, options.mapping.grid);
  std::unique_ptr<SessionOutputs> outputs;
  OdometryRecorder recorder(
      *in.robot, geometry, options.mapping.sonar, [&](int index, const std::vector<SonarReading>&) {
        SweepNote note = in.note_for_sweep ? in.note_for_sweep(index) : SweepNote{};
        note.index = index;
        if (in.log != nullptr && (!in.log_sweep_note || in.log_sweep_note(index))) in.log->WriteSweep(note);
        if (outputs) outputs->NoteSweep(note);
      });
  Result<std::unique_ptr<SessionOutputs>> opened =
      SessionOutputs::Open(in.paths, in.world, recorder);
  if (!opened.ok()) {
    summary.end = RunEnd::kFailed;
    summary.message = opened.error().ToString();
    return Ended(in, std::move(summary));
  }
  outputs = std::move(opened).value();

  Rng rng(options.seed);
  Session session(options, recorder, rng);
  SnapshotForwarder forwarder(in.observer);
  session.AddObserver(outputs.get());
  session.AddObserver(&forwarder);
  std::unique_ptr<SessionObserver> watcher = in.make_observer ? in.make_observer(session) : nullptr;
  if (watcher) session.AddObserver(watcher.get());
  // The initial state, so that a session stopped before its first step saves its empty maps.
  outputs->OnSnapshot(session.snapshot());
  if (watcher) watcher->OnSnapshot(session.snapshot());
  bool metrics_warned = false;
  RobotTimeByKind robot_time;
  WriteRunningMetrics(in, clocks, session, *outputs, "the session started", robot_time,
                      metrics_warned);

  const bool stopped = StepToEnd(
      in, session,
      [&] {
        WriteRunningMetrics(in, clocks, session, *outputs,
                            "sweep " + std::to_string(session.snapshot()->counters.sweeps) + " done",
                            robot_time, metrics_warned);
      },
      robot_time);
  summary.robot_time = robot_time;
  Conclude(session, stopped, summary);
  if (Status s = outputs->Finish(); !s.ok()) {
    summary.end = RunEnd::kFailed;
    summary.message = "writing the outputs failed: " + s.error().ToString();
  }
  const std::shared_ptr<const SessionSnapshot> last = session.snapshot();
  summary.counters = last->counters;
  summary.robot_time_s = in.robot_time_s ? in.robot_time_s() : outputs->last_robot_time_s();
  clocks.Fill(summary);

  nlohmann::json m = MetricsJson(in, ToString(summary.end), summary, *last, *outputs, true);
  if (Status s = WriteJson(in.paths.metrics_json, m); !s.ok() && summary.end != RunEnd::kFailed) {
    summary.end = RunEnd::kFailed;
    summary.message = "writing metrics.json failed: " + s.error().ToString();
  }
  summary.metrics = std::move(m);
  return Ended(in, std::move(summary));
}

}  // namespace nxtmap::app
