#include "gui/gui_session_core.h"

#include <chrono>
#include <cstdio>

#include "common/rng.h"
#include "server/app/odometry_recorder.h"
#include "server/app/session_outputs.h"
#include "server/session/session.h"

namespace nxtmap::gui {
namespace {

using app::RunEnd;
using app::RunSummary;

// As app::RunSessionCore classifies a robot error.
RunEnd EndFor(const Error& e) {
  switch (e.code) {
    case ErrorCode::kCancelled: return RunEnd::kStopped;
    case ErrorCode::kTimeout:
    case ErrorCode::kDisconnected:
    case ErrorCode::kIo: return RunEnd::kLinkLost;
    default: return RunEnd::kFailed;
  }
}

nlohmann::json NodesJson(const SearchNodes& nodes) {
  nlohmann::json list = nlohmann::json::array();
  for (const SearchNode& n : nodes.nodes()) {
    list.push_back({{"x", n.position.x}, {"y", n.position.y}, {"explored", n.explored}});
  }
  return list;
}

std::string Format(const char* format, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

// Turns the session's events into log lines and its snapshots into ViewSnapshots.
class ViewPublisher final : public SessionObserver {
 public:
  ViewPublisher(const Session& session, const GuiCoreHooks& hooks, std::shared_ptr<const sim::World> world,
                std::function<double()> robot_time_s)
      : session_(session), hooks_(hooks), world_(std::move(world)), robot_time_s_(std::move(robot_time_s)),
        start_(std::chrono::steady_clock::now()) {}

  void OnNodeReached(const NodeReachedEvent& e) override {
    const SearchNode& n = session_.nodes().node(e.node);
    Log(Format("reached node %d at (%.2f, %.2f) m", e.node, n.position.x, n.position.y));
  }
  void OnBlocked(const BlockedEvent& e) override {
    Log(Format("blocked %s from node %d to node %d at (%.2f, %.2f) m", e.backing_off ? "backing off" : "moving",
               e.from, e.to, e.odom_pose.x, e.odom_pose.y));
  }
  void OnSweepDone(const SweepDoneEvent& e) override {
    swept_ = true;
    if (e.weighted) n_eff_ = e.effective_sample_size;
    Log(e.weighted ? Format("sweep at node %d: N_eff %.1f of %zu maps", e.node, e.effective_sample_size, e.weights.size())
                   : Format("first sweep at node %d (not weighted)", e.node));
  }
  void OnResampled(const ResampledEvent& e) override {
    if (e.result.resampled) Log("maps resampled");
  }
  void OnFinished(const FinishedEvent& e) override {
    Log(Format("exploration finished: %d of %d nodes explored, %d sweeps, %d blocked moves",
               e.counters.nodes_explored, e.counters.nodes_total, e.counters.sweeps, e.counters.blocked_moves));
  }
  void OnError(const Error& e) override { hooks_.log("robot error: " + e.ToString(), true); }

  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& s) override {
    const ParticleSet& maps = session_.maps();
    if (swept_ && !s->last_readings.empty()) {
      swept_ = false;
      const SonarReading& last = s->last_readings.back();
      sensor_poses_.clear();
      sensor_poses_.reserve(maps.size());
      for (std::size_t i = 0; i < maps.size(); ++i) sensor_poses_.push_back(maps.ReadingSensorPose(i, last));
      last_range_ = last.range_m;
    }
    if (!hooks_.publish) return;
    auto v = std::make_shared<ViewSnapshot>();
    v->session = s;
    v->grids.reserve(maps.size());
    for (const Particle& p : maps.particles()) v->grids.push_back(p.grid);
    v->last_sensor_poses = sensor_poses_;
    v->last_range_m = last_range_;
    v->effective_sample_size = n_eff_;
    v->sonar = session_.options().mapping.sonar;
    v->wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    v->robot_time_s = robot_time_s_ ? robot_time_s_() : v->wall_time_s;
    v->world = world_;
    hooks_.publish(std::move(v));
  }

 private:
  void Log(const std::string& line) {
    if (hooks_.log) hooks_.log(line, false);
  }

  const Session& session_;
  const GuiCoreHooks& hooks_;
  std::shared_ptr<const sim::World> world_;
  std::function<double()> robot_time_s_;
  std::chrono::steady_clock::time_point start_;
  bool swept_ = false;
  std::vector<Pose2> sensor_poses_;
  std::optional<double> last_range_;
  double n_eff_ = 0.0;
};

}  // namespace

RunSummary RunGuiSessionCore(const app::CoreInputs& in, const GuiCoreHooks& hooks,
                             std::shared_ptr<const sim::World> world) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = app::ProcessCpuSeconds(), thread_start = app::ThreadCpuSeconds();
  RunSummary summary;
  summary.out_dir = in.paths.dir;
  summary.map_yaml = in.paths.map_yaml;
  summary.map_png = in.paths.map_png;

  const SessionOptions& options = in.config.session;
  const GridGeometry geometry = GridGeometry::Centred(options.explore.area.centre, options.mapping.grid);
  std::unique_ptr<app::SessionOutputs> outputs;
  app::OdometryRecorder recorder(*in.robot, geometry, options.mapping.sonar,
                                 [&](int index, const std::vector<SonarReading>&) {
                                   app::SweepNote note = in.note_for_sweep ? in.note_for_sweep(index) : app::SweepNote{};
                                   note.index = index;
                                   if (in.log != nullptr) in.log->WriteSweep(note);
                                   if (outputs) outputs->NoteSweep(note);
                                 });
  Result<std::unique_ptr<app::SessionOutputs>> opened = app::SessionOutputs::Open(in.paths, in.world, recorder);
  if (!opened.ok()) {
    summary.end = RunEnd::kFailed;
    summary.message = opened.error().ToString();
    if (in.log != nullptr) in.log->WriteEnd(ToString(summary.end), summary.message);
    return summary;
  }
  outputs = std::move(opened).value();

  Rng rng(options.seed);
  Session session(options, recorder, rng);
  ViewPublisher publisher(session, hooks, std::move(world), in.robot_time_s);
  session.AddObserver(outputs.get());
  session.AddObserver(&publisher);
  publisher.OnSnapshot(session.snapshot());

  bool stopped_by_request = false;
  for (;;) {
    if (in.stop != nullptr && in.stop->load()) {
      stopped_by_request = true;
      break;
    }
    if (hooks.before_step) hooks.before_step();
    if (in.stop != nullptr && in.stop->load()) {
      stopped_by_request = true;
      break;
    }
    if (!session.Step()) break;
  }

  if (session.IsFinished()) {
    summary.end = RunEnd::kFinished;
    summary.message = "exploration finished: every reachable node explored";
  } else if (stopped_by_request) {
    summary.end = RunEnd::kStopped;
    summary.message = "stopped on request";
  } else if (session.error()) {
    summary.end = EndFor(*session.error());
    summary.message = summary.end == RunEnd::kStopped ? "stopped on request" : session.error()->ToString();
  } else {
    summary.end = RunEnd::kFailed;
    summary.message = "the session ended in phase " + std::string(ToString(session.phase()));
  }

  if (Status s = outputs->Finish(); !s.ok()) {
    summary.end = RunEnd::kFailed;
    summary.message = "writing the outputs failed: " + s.error().ToString();
  }
  const std::shared_ptr<const SessionSnapshot> last = session.snapshot();
  summary.counters = last->counters;
  summary.robot_time_s = in.robot_time_s ? in.robot_time_s() : outputs->last_robot_time_s();
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.cpu_time_s = app::ProcessCpuSeconds() - cpu_start;
  summary.session_cpu_time_s = app::ThreadCpuSeconds() - thread_start;

  // The same fields as the headless metrics.json (server/app/session_core.cpp).
  nlohmann::json m = in.metrics_base.is_object() ? in.metrics_base : nlohmann::json::object();
  const int sweeps = summary.counters.sweeps;
  m["end"] = ToString(summary.end);
  m["message"] = summary.message;
  m["maps"] = options.mapping.map_count;
  m["seed"] = options.seed;
  m["nodes_explored"] = summary.counters.nodes_explored;
  m["nodes_total"] = summary.counters.nodes_total;
  m["blocked_moves"] = summary.counters.blocked_moves;
  m["sweeps"] = sweeps;
  m["requests"] = summary.counters.requests;
  m["robot_time_s"] = summary.robot_time_s;
  m["wall_time_s"] = summary.wall_time_s;
  m["cpu_time_s"] = summary.cpu_time_s;
  m["session_cpu_time_s"] = summary.session_cpu_time_s;
  m["wall_time_per_sweep_s"] = sweeps > 0 ? summary.wall_time_s / sweeps : 0.0;
  m["cpu_time_per_sweep_s"] = sweeps > 0 ? summary.cpu_time_s / sweeps : 0.0;
  m["nodes"] = NodesJson(last->nodes);
  m["scores"] = outputs->Scores();
  m["filter"] = outputs->FilterDiagnostics();
  m["outputs"] = {{"map_yaml", in.paths.map_yaml},
                  {"map_pgm", in.paths.map_pgm},
                  {"map_png", in.paths.map_png},
                  {"odometry_map_yaml", in.paths.odometry_map_yaml},
                  {"trajectory_csv", in.paths.trajectory_csv},
                  {"session_log", in.paths.session_log}};
  if (Status s = app::WriteJson(in.paths.metrics_json, m); !s.ok() && summary.end != RunEnd::kFailed) {
    summary.end = RunEnd::kFailed;
    summary.message = "writing metrics.json failed: " + s.error().ToString();
  }
  summary.metrics = std::move(m);
  if (in.log != nullptr) in.log->WriteEnd(ToString(summary.end), summary.message);
  return summary;
}

}  // namespace nxtmap::gui
