#include "server/session/session.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "server/mapping/grid_geometry.h"
#include "server/session/exploration_plan.h"

namespace nxtmap {
namespace {

// Below this distance (metres) a MoveTo keeps the robot's heading instead of facing a
// direction of travel that atan2 cannot give.
constexpr double kSamePlace_m = 1e-9;

// The centre node, facing options.start_heading_rad.
Pose2 StartPose(const SearchNodes& nodes, const SessionOptions& options) {
  const Vec2 p = nodes.node(nodes.CentreNode()).position;
  return MakePose(p.x, p.y, options.start_heading_rad);
}

}  // namespace

Session::Session(const SessionOptions& options, Robot& robot, Rng& rng)
    : options_(options),
      robot_(robot),
      rng_(rng),
      nodes_(options.explore),
      maps_(GridGeometry::Centred(options.explore.area.centre, options.mapping.grid),
            StartPose(nodes_, options), StartPose(nodes_, options), options.mapping),
      current_node_(nodes_.CentreNode()),
      memory_(nodes_.size()),
      sweep_spec_(options.sweep),
      robot_odom_(StartPose(nodes_, options)),
      dead_reckoned_(StartPose(nodes_, options)) {
  NXTMAP_CHECK(options.sweep.count > 0, "a sweep needs at least one reading");
  NXTMAP_CHECK(options.max_back_off_attempts > 0, "max_back_off_attempts must be > 0");
  odometry_path_.push_back(dead_reckoned_);
  Publish();
}

void Session::AddObserver(SessionObserver* observer) {
  NXTMAP_CHECK(observer != nullptr, "null observer");
  observers_.push_back(observer);
}

void Session::RemoveObserver(SessionObserver* observer) {
  observers_.erase(std::remove(observers_.begin(), observers_.end(), observer), observers_.end());
}

bool Session::Step() {
  if (IsFinished() || IsFailed()) return false;
  ++counters_.requests;
  last_request_ = RequestKind::kNone;
  switch (phase_) {
    case SessionPhase::kSetStartPose: DoSetStartPose(); break;
    case SessionPhase::kFirstSweep: DoFirstSweep(); break;
    case SessionPhase::kPoseAfterSweep: DoPoseAfterSweep(); break;
    case SessionPhase::kSynchronise: DoSynchronise(); break;
    case SessionPhase::kMoveToNode: DoMoveToNode(); break;
    case SessionPhase::kBackOff: DoBackOff(); break;
    case SessionPhase::kSweep: DoSweep(); break;
    case SessionPhase::kFinished:
    case SessionPhase::kFailed: break;
  }
  Publish();
  return true;
}

int Session::Run(int max_steps) {
  int steps = 0;
  while (steps < max_steps && Step()) ++steps;
  return steps;
}

// "connect; initialise maps, nodes, start pose": the link is up when the Robot exists; the
// maps and nodes were built by the constructor; here the robot learns the start pose.
void Session::DoSetStartPose() {
  const Pose2 start = StartPose(nodes_, options_);
  last_request_ = RequestKind::kPose;
  const Status status = robot_.SetPose(start);
  if (!status.ok()) return Fail(status.error());
  robot_odom_ = start;
  phase_ = SessionPhase::kFirstSweep;
}

std::vector<SonarReading> Session::UsableReadings(const std::vector<SonarReading>& readings) {
  std::vector<SonarReading> usable;
  usable.reserve(readings.size());
  for (const SonarReading& r : readings) {
    if (r.failed) {
      ++counters_.failed_readings;
    } else {
      usable.push_back(r);
    }
  }
  return usable;
}

// "sweep at the start node, apply to every map (no weighting)".
void Session::DoFirstSweep() {
  last_request_ = RequestKind::kSweep;
  Result<std::vector<SonarReading>> readings = robot_.Sweep(options_.sweep);
  if (!readings.ok()) return Fail(readings.error());
  maps_.ApplyFirstSweep(UsableReadings(*readings));
  SweepDoneEvent event;
  event.node = current_node_;
  event.weighted = false;
  for (const Particle& p : maps_.particles()) event.weights.push_back(p.weight);
  event.effective_sample_size = maps_.EffectiveSampleSize();
  RecordSweep(std::move(readings).value());
  for (SessionObserver* o : observers_) o->OnSweepDone(event);
  phase_ = SessionPhase::kPoseAfterSweep;
}

// "sweep; weight, apply, resample": weights against the grids as they were before this
// sweep (docs/algorithms.md "Mapping loop"), then the readings are applied, then resampling.
void Session::DoSweep() {
  last_request_ = memory_.Swept(current_node_) ? RequestKind::kRevisitSweep : RequestKind::kSweep;
  if (last_request_ == RequestKind::kRevisitSweep) ++counters_.revisit_sweeps;
  if (sweep_spec_.count < options_.sweep.count) ++counters_.partial_sweeps;
  Result<std::vector<SonarReading>> readings = robot_.Sweep(sweep_spec_);
  if (!readings.ok()) return Fail(readings.error());
  const std::vector<SonarReading> usable = UsableReadings(*readings);
  maps_.WeightSweep(usable);
  SweepDoneEvent swept;
  swept.node = current_node_;
  swept.weighted = true;
  for (const Particle& p : maps_.particles()) swept.weights.push_back(p.weight);
  swept.effective_sample_size = maps_.EffectiveSampleSize();
  maps_.ApplySweep(usable);
  ResampledEvent resampled{maps_.Resample(rng_)};
  RecordSweep(std::move(readings).value());
  for (SessionObserver* o : observers_) o->OnSweepDone(swept);
  for (SessionObserver* o : observers_) o->OnResampled(resampled);
  phase_ = SessionPhase::kPoseAfterSweep;
}

void Session::DoPoseAfterSweep() {
  last_request_ = RequestKind::kPose;
  const Result<Pose2> pose = robot_.GetPose();
  if (!pose.ok()) return Fail(pose.error());
  TrackOdometry(*pose);
  pose_after_sweep_ = *pose;
  phase_ = SessionPhase::kSynchronise;
}

// "synchronise: set the robot's pose to the pose of the best-weighted map" (seed 4.3),
// carried through the sweep's in-place turn (see session.h).
void Session::DoSynchronise() {
  const std::size_t best_index = maps_.BestIndex();
  const Pose2 best = options_.synchronise_to == SynchroniseTo::kWeightedMean
                         ? maps_.WeightedMeanPose()
                         : maps_[best_index].pose;
  const Pose2& reference = maps_.odom_reference();
  // Exactly `best` when the sweep ended where it began, without the rounding of Compose.
  const Pose2 set_pose = pose_after_sweep_ == reference
                             ? best
                             : Compose(best, Between(reference, pose_after_sweep_));
  last_request_ = RequestKind::kPose;
  const Status status = robot_.SetPose(set_pose);
  if (!status.ok()) return Fail(status.error());
  maps_.ResetOdometryReference(best);
  robot_odom_ = set_pose;
  estimated_path_.push_back(best);
  const SynchronisedEvent event{best_index, best, set_pose};
  for (SessionObserver* o : observers_) o->OnSynchronised(event);
  // A frontier's target may have been seen by this sweep: choose again.
  if (options_.explore.strategy == ExploreStrategy::kFrontier) route_broken_ = true;
  ContinueOrPlan();
}

void Session::ContinueOrPlan() {
  if (route_broken_ || route_.empty()) {
    route_broken_ = false;
    const PlanInputs plan{nodes_, maps_.Best().grid, current_node_, robot_odom_.theta,
                          options_.explore, options_.mapping.sonar, options_.sweep};
    PlannedRoute planned = memory_.Route(nodes_, plan);
    route_ = std::move(planned.nodes);
    if (route_.empty()) {
      counters_.unexplored = CountUnexplored(plan);
      phase_ = SessionPhase::kFinished;
      FinishedEvent event{counters_};
      event.counters.nodes_explored = nodes_.ExploredCount();
      event.counters.nodes_total = nodes_.size();
      for (SessionObserver* o : observers_) o->OnFinished(event);
      return;
    }
    // A rescued link (docs/algorithms.md "Reaching every node"): sweep here first, so the
    // robot does not set out again from the pose that was blocked there.
    if (planned.relocalise_first) {
      sweep_spec_ = options_.sweep;
      phase_ = SessionPhase::kSweep;
      return;
    }
  }
  phase_ = SessionPhase::kMoveToNode;
}

void Session::DoMoveToNode() {
  const NodeId target = route_.front();
  last_request_ = RequestKind::kMove;
  const Result<RobotMoveResult> moved = robot_.MoveTo(TargetFor(target));
  if (!moved.ok()) return Fail(moved.error());
  ApplyMove(moved->odom_pose);
  if (moved->outcome == MoveOutcome::kArrived || StoppedAt(target, moved->odom_pose)) {
    memory_.NoteDriven(current_node_, target);
    current_node_ = target;
    route_.erase(route_.begin());
    const NodeReachedEvent event{target, moved->odom_pose};
    for (SessionObserver* o : observers_) o->OnNodeReached(event);
    SweepOrGoOn();
    return;
  }
  last_request_ = RequestKind::kBlockedMove;
  // Blocked (seed 3.3 "Route Traversal"): the connection is never planned again, the
  // robot goes back to the node it set out from, and a new route is planned there.
  nodes_.RemoveConnection(current_node_, target);
  memory_.NoteBlocked(current_node_, target, options_.explore.link_tries);
  ++counters_.blocked_moves;
  route_.clear();
  route_broken_ = true;
  back_off_attempts_ = 0;
  blocked_target_ = target;
  const BlockedEvent event{current_node_, target, moved->odom_pose, false};
  for (SessionObserver* o : observers_) o->OnBlocked(event);
  phase_ = SessionPhase::kBackOff;
}

void Session::DoBackOff() {
  last_request_ = RequestKind::kBackOff;
  ++counters_.back_offs;
  const Result<RobotMoveResult> moved = robot_.MoveTo(TargetFor(current_node_));
  if (!moved.ok()) return Fail(moved.error());
  ApplyMove(moved->odom_pose);
  if (moved->outcome == MoveOutcome::kArrived) {
    SweepOrGoOn();
    return;
  }
  ++back_off_attempts_;
  const BlockedEvent event{blocked_target_, current_node_, moved->odom_pose, true};
  for (SessionObserver* o : observers_) o->OnBlocked(event);
  // Stuck between two nodes (an obstacle the sonar stop sees both ways): rather than end
  // the session, sweep where the robot stands and plan again from the node it set out
  // from; the next move starts from the robot's real odometry pose (TargetFor).
  if (back_off_attempts_ >= options_.max_back_off_attempts) SweepOrGoOn();
}

// Seed Figure 4.2 sweeps wherever the robot arrives; informative sweeps (docs/algorithms.md
// "Informative sweeps") take only the readings the best map says are worth their robot time,
// from the best map's pose, and none when no reading is: the node counts as explored.
void Session::SweepOrGoOn() {
  const Particle& best = maps_.Best();
  sweep_spec_ = memory_.SweepAt(current_node_, nodes_, best.grid, best.pose, options_.sweep,
                                options_.mapping.sonar, options_.explore);
  if (sweep_spec_.count > 0) {
    phase_ = SessionPhase::kSweep;
    return;
  }
  ++counters_.skipped_sweeps;
  nodes_.MarkExplored(current_node_);
  ContinueOrPlan();
}

bool Session::StoppedAt(NodeId node, const Pose2& odom_pose) const {
  return Distance(odom_pose.Position(), nodes_.node(node).position) < options_.explore.arrive_within_m;
}

Pose2 Session::TargetFor(NodeId node) const {
  const Vec2 to = nodes_.node(node).position;
  const double dx = to.x - robot_odom_.x;
  const double dy = to.y - robot_odom_.y;
  const double heading =
      std::hypot(dx, dy) < kSamePlace_m ? robot_odom_.theta : std::atan2(dy, dx);
  return MakePose(to.x, to.y, heading);
}

void Session::TrackOdometry(const Pose2& odom_pose) {
  dead_reckoned_ = Compose(dead_reckoned_, Between(robot_odom_, odom_pose));
  robot_odom_ = odom_pose;
  odometry_path_.push_back(dead_reckoned_);
}

// "get the robot's odometry pose, apply the movement to every map" (seed Algorithm 2).
void Session::ApplyMove(const Pose2& odom_pose) {
  TrackOdometry(odom_pose);
  maps_.ApplyMotion(odom_pose, rng_);
}

void Session::RecordSweep(std::vector<SonarReading> readings) {
  last_readings_ = std::move(readings);
  ++counters_.sweeps;
  nodes_.MarkExplored(current_node_);
  memory_.NoteSwept(current_node_, nodes_, maps_.Best().grid, options_.sweep,
                    options_.mapping.sonar, options_.explore);
}

void Session::Fail(Error error) {
  error_ = std::move(error);
  phase_ = SessionPhase::kFailed;
  for (SessionObserver* o : observers_) o->OnError(*error_);
}

void Session::Publish() {
  const std::size_t best_index = maps_.BestIndex();
  std::vector<MapSummary> summaries;
  summaries.reserve(maps_.size());
  for (const Particle& p : maps_.particles()) summaries.push_back({p.pose, p.weight});
  SessionCounters counters = counters_;
  counters.nodes_explored = nodes_.ExploredCount();
  counters.nodes_total = nodes_.size();
  auto snapshot = std::make_shared<const SessionSnapshot>(SessionSnapshot{
      .phase = phase_,
      .best_index = best_index,
      .maps = std::move(summaries),
      .best_grid = maps_[best_index].grid,
      .nodes = nodes_,
      .current_node = current_node_,
      .target_node = route_.empty() ? std::nullopt : std::optional<NodeId>(route_.back()),
      .route = route_,
      .estimated_path = estimated_path_,
      .odometry_path = odometry_path_,
      .last_readings = last_readings_,
      .counters = counters,
      .error = error_,
      .last_request = last_request_,
  });
  snapshot_ = snapshot;
  for (SessionObserver* o : observers_) o->OnSnapshot(snapshot_);
}

}  // namespace nxtmap
