#include "server/app/host/view_session_core.h"

#include <chrono>

#include "server/app/host/printf_text.h"
#include "server/session/session.h"

namespace nxtmap::host {
namespace {

// Turns the session's events into log lines and its snapshots into ViewSnapshots.
class ViewPublisher final : public SessionObserver {
 public:
  ViewPublisher(const Session& session, const ViewHooks& hooks, std::shared_ptr<const world::World> world,
                std::function<double()> robot_time_s, std::function<app::SweepNote(int)> note_for_sweep)
      : session_(session), hooks_(hooks), world_(std::move(world)), robot_time_s_(std::move(robot_time_s)),
        note_for_sweep_(std::move(note_for_sweep)), start_(std::chrono::steady_clock::now()) {}

  void OnNodeReached(const NodeReachedEvent& e) override {
    const SearchNode& n = session_.nodes().node(e.node);
    Log(PrintfText("reached node %d at (%.2f, %.2f) m", e.node, n.position.x, n.position.y));
  }
  void OnBlocked(const BlockedEvent& e) override {
    Log(PrintfText("blocked %s from node %d to node %d at (%.2f, %.2f) m", e.backing_off ? "backing off" : "moving",
               e.from, e.to, e.odom_pose.x, e.odom_pose.y));
  }
  void OnSweepDone(const SweepDoneEvent& e) override {
    swept_ = true;
    if (e.weighted) n_eff_ = e.effective_sample_size;
    last_sweep_ = e;
    Log(e.weighted ? PrintfText("sweep at node %d: N_eff %.1f of %zu maps", e.node, e.effective_sample_size, e.weights.size())
                   : PrintfText("first sweep at node %d (not weighted)", e.node));
  }
  void OnResampled(const ResampledEvent& e) override {
    if (e.result.resampled) Log("maps resampled");
  }
  void OnFinished(const FinishedEvent& e) override {
    Log(PrintfText("exploration finished: %d of %d nodes explored, %d sweeps, %d blocked moves",
               e.counters.nodes_explored, e.counters.nodes_total, e.counters.sweeps, e.counters.blocked_moves));
  }
  // A command cut short on request (Stop, an emergency stop) is the user's doing, not the
  // robot's failure.
  void OnError(const Error& e) override {
    if (e.code == ErrorCode::kCancelled) {
      hooks_.log("the robot's command was cut short on request", false);
    } else {
      hooks_.log("robot error: " + e.ToString(), true);
    }
  }

  void OnSnapshot(const std::shared_ptr<const SessionSnapshot>& s) override {
    const ParticleSet& maps = session_.maps();
    if (!s->maps.empty() && s->best_index < s->maps.size()) {
      const Pose2& best = s->maps[s->best_index].pose;
      if (trail_.empty() || !(trail_.back() == best)) trail_.push_back(best);
      trail_shared_ = std::make_shared<const std::vector<Pose2>>(trail_);
    }
    if (last_sweep_ && s->counters.sweeps > static_cast<int>(stats_.size())) {
      const int index = s->counters.sweeps - 1;
      std::optional<Pose2> truth;
      if (note_for_sweep_) truth = note_for_sweep_(index).truth;
      const Pose2 odometry = s->odometry_path.empty() ? Pose2{} : s->odometry_path.back();
      stats_.push_back(MakeSweepStat(index, last_sweep_->weighted, last_sweep_->weights,
                                     last_sweep_->effective_sample_size, s->maps[s->best_index].pose, odometry,
                                     truth));
      last_sweep_.reset();
      stats_shared_ = std::make_shared<const std::vector<SweepStat>>(stats_);
    }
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
    if (stats_shared_) v->sweep_stats = stats_shared_;
    if (trail_shared_) v->estimated_trail = trail_shared_;
    hooks_.publish(std::move(v));
  }

 private:
  void Log(const std::string& line) {
    if (hooks_.log) hooks_.log(line, false);
  }

  const Session& session_;
  const ViewHooks& hooks_;
  std::shared_ptr<const world::World> world_;
  std::function<double()> robot_time_s_;
  std::function<app::SweepNote(int)> note_for_sweep_;
  std::chrono::steady_clock::time_point start_;
  std::optional<SweepDoneEvent> last_sweep_;  // not yet in stats_
  std::vector<SweepStat> stats_;
  std::vector<Pose2> trail_;
  std::shared_ptr<const std::vector<SweepStat>> stats_shared_;
  std::shared_ptr<const std::vector<Pose2>> trail_shared_;
  bool swept_ = false;
  std::vector<Pose2> sensor_poses_;
  std::optional<double> last_range_;
  double n_eff_ = 0.0;
};

}  // namespace

void AttachViewHooks(app::CoreInputs& in, const ViewHooks& hooks, std::shared_ptr<const world::World> world) {
  in.make_observer = [&hooks, world = std::move(world), robot_time_s = in.robot_time_s,
                      note_for_sweep = in.note_for_sweep](const Session& session) -> std::unique_ptr<SessionObserver> {
    return std::make_unique<ViewPublisher>(session, hooks, world, robot_time_s, note_for_sweep);
  };
  in.before_step = hooks.before_step;
}

app::RunSummary RunViewSessionCore(app::CoreInputs in, const ViewHooks& hooks,
                                   std::shared_ptr<const world::World> world) {
  AttachViewHooks(in, hooks, std::move(world));
  return app::RunSessionCore(in);
}

}  // namespace nxtmap::host
