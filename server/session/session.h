#pragma once
// The seed's mapping and exploration flow (docs/algorithms.md "Session flow"; seed Figure 4.2 and
// 4.3) as a steppable state machine over an abstract Robot: each Step() makes exactly one
// robot request and does the processing that follows it, so a test drives a whole
// exploration against a scripted robot with no threads and no sleeping (docs/style.md rule 11).
//
// The requests, in order:
//   SetPose(start)                        the robot's odometry frame becomes the maps' frame
//   Sweep -> applied to every map         first sweep, no weighting, no resampling
//   GetPose, SetPose(best)                synchronise (below)
//   then per node of each route (seed Algorithm 6, replanned when a route ends or breaks):
//     MoveTo(node) arrived -> ApplyMotion to every map
//                  blocked -> remove the connection, ApplyMotion,
//                             MoveTo(previous node) -> ApplyMotion
//     Sweep -> WeightSweep, ApplySweep, Resample
//     GetPose, SetPose(best)
//
// The figure's "get the robot's pose" after a move is the odometry pose that MoveTo's
// reply already carries (RobotMoveResult::odom_pose), so no GetPose is sent there. After a
// sweep one GetPose is sent: the sweep turns the robot in place, and only the robot knows
// where the turning ended. Synchronising sets the robot's odometry to the best map's pose
// carried through that turn, Best().pose (+) Between(odom_reference, pose after the
// sweep), which is exactly Best().pose when the robot ends a sweep where it began it; the
// maps' odometry reference becomes Best().pose (particle_set.h, "Frames"). The seed's
// synchronisation keeps the robot's odometry from drifting away from the search nodes.
//
// The exploration's options (docs/algorithms.md "Exploration strategies") change only which
// node comes next and what is swept on arrival: a sweep may be partial or skipped
// (ExplorationMemory::SweepAt; a skipped one is followed by the next move at once), and with
// the frontier strategy a new route is planned after every sweep. The seed's exploration
// (SeedExploration) makes exactly the requests above.
//
// A robot error stops the session in kFailed; the error and everything recorded so far
// stay available. A move back to the previous node that is blocked too is retried up to
// SessionOptions::max_back_off_attempts times; then the robot sweeps where it stands and
// a new route is planned from the previous node, so a stuck robot never ends a session.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "common/rng.h"
#include "common/sonar_reading.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/particle_set.h"
#include "server/session/exploration_memory.h"
#include "server/session/exploration_plan.h"
#include "server/session/robot.h"
#include "server/session/robot_time.h"
#include "server/session/session_events.h"
#include "server/session/session_options.h"
#include "server/session/session_snapshot.h"

namespace nxtmap {

class Session {
 public:
  // `robot` and `rng` must outlive the session. The maps start at the centre node of
  // options.explore (heading 0) over a grid of options.mapping.grid centred there.
  Session(const SessionOptions& options, Robot& robot, Rng& rng);

  // One robot request and its processing. Returns false, doing nothing, once the session
  // is finished or failed.
  bool Step();
  // Steps until finished or failed, or `max_steps` steps; returns the steps taken.
  int Run(int max_steps);

  SessionPhase phase() const { return phase_; }
  bool IsFinished() const { return phase_ == SessionPhase::kFinished; }
  bool IsFailed() const { return phase_ == SessionPhase::kFailed; }
  // The robot's error in kFailed.
  const std::optional<Error>& error() const { return error_; }

  // The state after the last Step() (or the initial state); never null.
  std::shared_ptr<const SessionSnapshot> snapshot() const { return snapshot_; }

  // Non-owning; `observer` must outlive the session or be removed first.
  void AddObserver(SessionObserver* observer);
  void RemoveObserver(SessionObserver* observer);

  const ParticleSet& maps() const { return maps_; }
  const SearchNodes& nodes() const { return nodes_; }
  const SessionOptions& options() const { return options_; }

 private:
  void DoSetStartPose();
  void DoFirstSweep();
  void DoPoseAfterSweep();
  void DoSynchronise();
  void DoMoveToNode();
  void DoBackOff();
  void DoSweep();

  // Plans the next route when the current one is done; kFinished when it is empty.
  void ContinueOrPlan();
  // At a node just reached (or where a stuck back-off left the robot): the sweep to take
  // there (phase kSweep), or, when none is worth taking, on to the next node.
  void SweepOrGoOn();
  // Whether a stop at odom_pose is close enough to `node` to count as arriving there
  // (ExploreOptions::arrive_within_m).
  bool StoppedAt(NodeId node, const Pose2& odom_pose) const;
  // A MoveTo target: the node's position, facing the direction of travel from the robot's
  // last known odometry pose (so the final turn of rotate-translate-rotate is zero).
  Pose2 TargetFor(NodeId node) const;
  // Takes in a new odometry pose from the robot: the dead-reckoned path advances by the
  // odometry change.
  void TrackOdometry(const Pose2& odom_pose);
  void ApplyMove(const Pose2& odom_pose);
  // Records a sweep's readings, marks the current node explored.
  void RecordSweep(std::vector<SonarReading> readings);
  // The readings the maps use: every one but those the sensor failed on (counted).
  std::vector<SonarReading> UsableReadings(const std::vector<SonarReading>& readings);
  void Fail(Error error);
  void Publish();

  SessionOptions options_;
  Robot& robot_;
  Rng& rng_;
  SearchNodes nodes_;
  ParticleSet maps_;
  std::vector<SessionObserver*> observers_;

  SessionPhase phase_ = SessionPhase::kSetStartPose;
  NodeId current_node_;
  ExplorationMemory memory_;        // what was swept and blocked
  SweepSpec sweep_spec_;            // the sweep phase kSweep takes
  RequestKind last_request_ = RequestKind::kNone;
  std::vector<NodeId> route_;       // next node first
  bool route_broken_ = false;       // a blocked move: replan after the back-off's sweep
  int back_off_attempts_ = 0;
  NodeId blocked_target_ = 0;       // the node of the last blocked move
  Pose2 robot_odom_;                // the robot's last reported (or set) odometry pose
  Pose2 pose_after_sweep_;          // GetPose after the last sweep
  Pose2 dead_reckoned_;             // odometry alone, in the start frame
  std::vector<Pose2> estimated_path_;
  std::vector<Pose2> odometry_path_;
  std::vector<SonarReading> last_readings_;
  SessionCounters counters_;
  std::optional<Error> error_;
  std::shared_ptr<const SessionSnapshot> snapshot_;
};

}  // namespace nxtmap
