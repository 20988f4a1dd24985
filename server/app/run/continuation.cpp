#include "server/app/run/continuation.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "server/app/run/logged_config.h"

namespace nxtmap::app {

Status CheckContinueOptions(const RunOptions& options) {
  if (options.continue_log.empty()) return Status::Ok();
  const auto refuse = [&](const std::string& flag) {
    return MakeError(ErrorCode::kInvalidArgument,
                     flag + " cannot be given with --continue " + options.continue_log +
                         ": the continued session runs the earlier session's config and seed as "
                         "its log records them (otherwise the replay of its log would diverge)");
  };
  if (!options.config_path.empty()) return refuse("--config");
  if (options.seed) return refuse("--seed");
  if (options.particles) return refuse("--particles");
  return Status::Ok();
}

Result<std::unique_ptr<Continuation>> Continuation::Load(const std::string& log_path) {
  const auto named = [&](const Error& e) { return MakeError(e.code, "--continue: " + e.message); };
  Result<SessionLog> log = ReadSessionLog(log_path);
  if (!log.ok()) return named(log.error());
  Result<AppConfig> config = LoggedConfig(*log, log_path);
  if (!config.ok()) return named(config.error());
  Result<ReplayRobot> replay = ReplayRobot::FromLog(*log);
  if (!replay.ok()) return named(MakeError(replay.error().code, log_path + ": " + replay.error().message));
  std::unique_ptr<Continuation> c(new Continuation());
  c->log_path_ = log_path;
  c->end_ = FindLogEndPose(replay->events(), log->sweeps);
  c->log_ = std::move(log).value();
  c->config_ = std::move(config).value();
  c->replay_.emplace(std::move(replay).value());
  return c;
}

Result<std::unique_ptr<Continuation>> Continuation::ForRun(const RunOptions& options,
                                                           const std::function<void(const std::string&)>& info) {
  if (Status s = CheckContinueOptions(options); !s.ok()) return s.error();
  Result<std::unique_ptr<Continuation>> c = Load(options.continue_log);
  if (!c.ok()) return c.error();
  if (Status s = (*c)->CheckOutDir(options.out_dir); !s.ok()) return s.error();
  if (const std::string note = (*c)->EarlierEndNote(); !note.empty() && info) info(note);
  return c;
}

std::string Continuation::EarlierEndNote() const {
  if (!log_.end || log_.end->reason != "finished") return {};
  return "note: " + log_path_ +
         " ended finished (every reachable node explored): the continued session ends as finished "
         "once it is replayed, without asking the robot to move";
}

std::optional<Pose2> Continuation::SimStart() const { return end_.truth ? end_.truth : end_.odometry; }

Status Continuation::CheckOutDir(const std::string& out_dir) const {
  if (out_dir.empty()) return Status::Ok();
  namespace fs = std::filesystem;
  // The same folder however it is written (relative, through links, with a trailing /).
  const auto folder = [](fs::path p) {
    if (p.empty()) p = ".";
    std::error_code ec;
    fs::path full = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return full.has_filename() ? full : full.parent_path();
  };
  if (folder(out_dir) != folder(fs::path(log_path_).parent_path())) return Status::Ok();
  return MakeError(ErrorCode::kInvalidArgument,
                   "--out " + out_dir + " is the folder of the session being continued (" + log_path_ +
                       "), which is never written; choose another folder, or leave --out out for a fresh one");
}

Status Continuation::WriteLogStart(SessionLogWriter& log, std::optional<Pose2> sim_start) const {
  log.WriteConfig(*log_.seed, log_.config_yaml);
  ContinueRecord record;
  record.from = log_path_;
  record.earlier_end = EndReason(log_);
  record.alignment = end_.odometry;
  record.sim_start = sim_start;
  return log.WriteContinuation(log_path_, log_, record);
}

void Continuation::Continue(CoreInputs& in, std::function<void()> keep_alive, std::function<void()> on_switch) {
  std::function<SweepNote(int)> live_note = std::move(in.note_for_sweep);
  std::function<double()> live_time = std::move(in.robot_time_s);
  const auto now_live_s = [live_time] { return live_time ? live_time() : 0.0; };
  double earlier_s = 0.0;  // the robot's time at the earlier log's last note
  for (const SweepNote& n : log_.sweeps) earlier_s = std::max(earlier_s, n.robot_time_s);

  ReplayThenLiveRobot::Hooks hooks;
  hooks.while_replaying = std::move(keep_alive);
  // Read after `on_switch`, which may restart the live clock (LiveRobot restarts a real
  // robot's wall clock there): the continued time runs on by the live time since the switch.
  hooks.on_switch = [this, now_live_s, on_switch = std::move(on_switch)] {
    if (on_switch) on_switch();
    live_time_at_switch_s_ = now_live_s();
  };
  robot_ = std::make_unique<ReplayThenLiveRobot>(*replay_, *in.robot, end_.odometry, in.stop, std::move(hooks));
  in.robot = robot_.get();
  in.stop = nullptr;  // the robot's to honour, from the switch on

  const auto live_s = [this, earlier_s, now_live_s] { return earlier_s + (now_live_s() - live_time_at_switch_s_); };
  in.note_for_sweep = [this, live_note, live_s](int index) {
    if (const SweepNote* earlier = FirstSweepNote(log_, index)) {
      replayed_time_s_ = earlier->robot_time_s;
      return *earlier;
    }
    SweepNote note = live_note ? live_note(index) : SweepNote{};
    note.index = index;
    if (robot_->live()) {
      note.robot_time_s = live_s();
    } else {  // replayed, but the earlier log lost its note (it crashed right after the sweep)
      note.robot_time_s = replayed_time_s_;
      note.truth.reset();
    }
    return note;
  };
  in.log_sweep_note = [this](int index) { return FirstSweepNote(log_, index) == nullptr; };
  in.robot_time_s = [this, live_s] { return robot_->live() ? live_s() : replayed_time_s_; };
  if (!in.metrics_base.is_object()) in.metrics_base = nlohmann::json::object();
  in.metrics_base["continued_from"] = log_path_;
  in.metrics_base["earlier_end"] = EndReason(log_);
}

void Continuation::NoteInSummary(RunSummary& summary) const {
  if (went_live()) return;
  summary.message += summary.end == RunEnd::kFinished
                         ? "; the earlier session (" + log_path_ +
                               ") had explored every reachable node already: the robot was not asked to move"
                         : "; it ended while the earlier session's log was replayed, before the robot was asked "
                           "anything";
  if (summary.metrics.is_object()) summary.metrics["message"] = summary.message;
}

}  // namespace nxtmap::app
