#include "common/world/arenas.h"
#include "server/app/run/replay.h"

#include <algorithm>
#include <filesystem>
#include <vector>

#include "protocol/frame_parser.h"
#include "protocol/messages.h"
#include "protocol/transport/endpoint_uri.h"
#include "server/app/robot/replay_robot.h"
#include "server/app/run/logged_config.h"
#include "server/app/run/session_core.h"

namespace nxtmap::app {
namespace {

// When each command ReplayRobot::RemainingCommands counts was sent, in log order: the
// outgoing command frames, less retransmitted duplicates within a connection (dropped as
// ReplayRobot::FromLog drops them) and STOPs.
std::vector<double> CommandTimes(const SessionLog& log) {
  std::vector<double> times;
  int connection = -1;
  bool any_reliable = false;  // in this connection
  std::uint8_t last_reliable_seq = 0;
  for (const LoggedFrame& f : log.frames) {
    if (f.direction != protocol::FrameDirection::kOutgoing) continue;
    protocol::FrameParser parser;
    parser.Feed(f.bytes);
    const std::optional<protocol::Frame> frame = parser.Next();
    if (!frame) continue;
    if (connection != f.connection) {
      connection = f.connection;
      any_reliable = false;
    }
    if (frame->header.ack_requested()) {
      const bool repeated = any_reliable && last_reliable_seq == frame->header.seq;
      if (frame->header.retransmit() && repeated) continue;
      any_reliable = true;
      last_reliable_seq = frame->header.seq;
    }
    if (ReplayRobot::IsSessionStep(static_cast<protocol::MessageType>(frame->header.type))) times.push_back(static_cast<double>(f.t_ns) * 1e-9);
  }
  return times;
}

// The robot's clock at log time `t_s`, from `log`'s sweep notes (ReplayStep::robot_time_s):
// 0 at `start_s` (the first command), each note's robot time at its log time, linear in
// between, and running at the log's rate after the last note.
class RobotClockOfLog {
 public:
  RobotClockOfLog(const SessionLog& log, double start_s) {
    points_.push_back({start_s, 0.0});
    for (const SweepNote& n : log.sweeps) {
      const double t = static_cast<double>(n.t_ns) * 1e-9;
      if (t >= points_.back().log_s && n.robot_time_s >= points_.back().robot_s) {
        points_.push_back({t, n.robot_time_s});
      }
    }
  }

  double At(double t_s) const {
    if (t_s <= points_.front().log_s) return points_.front().robot_s;
    const auto after = std::upper_bound(points_.begin(), points_.end(), t_s,
                                        [](double t, const Point& p) { return t < p.log_s; });
    if (after == points_.end()) return points_.back().robot_s + (t_s - points_.back().log_s);
    const Point& a = *(after - 1);
    const Point& b = *after;
    if (b.log_s <= a.log_s) return b.robot_s;
    return a.robot_s + (b.robot_s - a.robot_s) * (t_s - a.log_s) / (b.log_s - a.log_s);
  }

 private:
  struct Point {
    double log_s;
    double robot_s;
  };
  std::vector<Point> points_;
};

}  // namespace

Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    RunObserver* observer) {
  ReplayOptions options;
  options.observer = observer;
  return ReplaySessionLog(log_path, out_dir, options);
}

Result<RunSummary> ReplaySessionLog(const std::string& log_path, const std::string& out_dir,
                                    const ReplayOptions& options) {
  RunObserver* observer = options.observer;
  Result<SessionLog> log = ReadSessionLog(log_path);
  if (!log.ok()) return log.error();
  Result<AppConfig> logged = LoggedConfig(*log, log_path);
  if (!logged.ok()) return logged.error();
  const AppConfig& config = *logged;
  Result<ReplayRobot> robot = ReplayRobot::FromLog(*log);
  if (!robot.ok()) return MakeError(robot.error().code, log_path + ": " + robot.error().message);
  if (const std::string cut = DescribeCut(*log, log_path); !cut.empty() && observer != nullptr) {
    observer->OnInfo("note: " + cut);
  }

  std::shared_ptr<const world::World> world;
  if (Result<transport::EndpointUri> uri = transport::ParseEndpointUri(log->header.robot);
      uri.ok() && uri->kind == transport::EndpointKind::kSim) {
    if (Result<world::World> w = world::LoadWorld(uri->world); w.ok()) {
      world = std::make_shared<const world::World>(std::move(w).value());
    } else if (observer != nullptr) {
      observer->OnInfo("note: no scores: " + w.error().message);
    }
  }

  // A live session's folder holds the only copy of its log's outputs: a replay would
  // replace them. An earlier replay's outputs are the replay's to replace.
  if (std::filesystem::exists(OutputPaths::In(out_dir).session_log)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--out " + out_dir +
                         " holds a live session (session.log): a replay would "
                         "replace its outputs; choose another folder");
  }
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir)) {
    return MakeError(ErrorCode::kIo, "--out " + out_dir + ": cannot create the folder");
  }
  OutputPaths paths = OutputPaths::In(out_dir);
  paths.session_log = log_path;

  CoreInputs in;
  in.config = config;
  in.robot = &*robot;
  in.world = world.get();
  in.paths = paths;
  double robot_time_s = 0.0;  // the robot's time at the last replayed sweep
  in.note_for_sweep = [&logged = *log, &robot_time_s](int index) {
    const SweepNote* note = FirstSweepNote(logged, index);
    if (note == nullptr) return SweepNote{};
    robot_time_s = note->robot_time_s;
    return *note;
  };
  in.robot_time_s = [&robot_time_s] { return robot_time_s; };
  in.observer = observer;
  in.stop = options.stop;
  in.metrics_base = {
      {"program", options.program},
      {"replay_of", log_path},
      {"robot", log->header.robot},
      {"world", world ? nlohmann::json(world->name) : nlohmann::json(nullptr)},
      {"live_end", EndReason(*log)}};
  if (options.prepare) options.prepare(in, world);
  if (options.before_step) {
    const std::vector<double> times = CommandTimes(*log);
    const double end_s =
        log->frames.empty() ? 0.0 : static_cast<double>(log->frames.back().t_ns) * 1e-9;
    const int total = robot->RemainingCommands();
    const RobotClockOfLog robot_clock(*log, times.empty() ? 0.0 : times.front());
    in.before_step = [&options, &robot, times, end_s, total, robot_clock,
                      inner = std::move(in.before_step)] {
      ReplayStep step;
      step.total = total;
      step.index = std::clamp(total - robot->RemainingCommands(), 0, total);
      const auto at = static_cast<std::size_t>(step.index);
      step.log_time_s = at < times.size() ? times[at] : end_s;
      step.log_end_s = end_s;
      step.robot_time_s = robot_clock.At(step.log_time_s);
      step.robot_end_s = robot_clock.At(end_s);
      options.before_step(step);
      if (inner) inner();
    };
  }
  RunSummary summary = RunSessionCore(in);
  summary.metrics["unreplayed_commands"] = robot->RemainingCommands();
  if (const std::string cut = DescribeCut(*log, log_path); !cut.empty()) {
    summary.metrics["log_cut_short"] = cut;
  }
  if (Status s = WriteJson(paths.metrics_json, summary.metrics); !s.ok() && observer != nullptr) {
    observer->OnInfo("warning: " + s.error().ToString());
  }
  return summary;
}

}  // namespace nxtmap::app
