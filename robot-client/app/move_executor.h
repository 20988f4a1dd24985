#pragma once
// A MoveTo carried out as rotate-translate-rotate (docs/algorithms.md, "Session flow", the robot
// client paragraph): turn to face the target, drive straight to it while polling the sonar,
// stopping short of an obstacle closer than the stop distance ("blocked"), then turn to the
// target heading. Each phase is planned from the odometry pose the previous one reached,
// so the robot ends where its odometry says the target is. Steppable: Start(), then Step()
// until it reports done, so the caller keeps the link alive while the robot moves.
//
// The stop is predicted. Over Bluetooth a check (a drive poll and a ping) costs several
// round trips (docs/nxt.md §1.8: about 60 ms or more each), so the robot drives on a long way
// between two readings and again before a brake lands. The executor measures how much the
// range closes per check from the readings themselves (no clock and no extra round trip) and
// counts a reading as close when the range, less what the robot will still travel before a
// stop could take hold, is under the stop distance. Until a travel's echoes have measured a
// rate, it assumes what the last travel drove per check by the odometry.

#include <array>
#include <optional>

#include "common/pose2.h"
#include "common/result.h"
#include "protocol/messages.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/hardware/range_sensor.h"

namespace nxtmap::robot {

struct MoveOptions {
  // An obstacle closer than this (to the sonar) stops a forward travel: "blocked".
  double stop_distance_m = 0.15;
  // Consecutive pings under the stop distance needed to stop, so one spurious echo does
  // not end a move.
  int blocked_pings = 2;
  // Distances and turns smaller than these are not driven at all.
  double min_travel_m = 0.002;
  double min_turn_rad = 0.002;
  // A travel that ends (e.g. stopped by contact) this much short of its goal is blocked.
  double short_travel_tolerance_m = 0.02;
  // Predict the stop (the header comment); false: a reading is close when it is under the
  // stop distance, however far the robot drives between checks.
  bool predict_stop = true;
  // The part of a check the robot still rolls between a reading and its brake's hold: the
  // reading's reply, the brake telegrams and the brake itself. A check is a two-round-trip
  // poll and a ping of about one (docs/nxt.md §1.8); on the virtual NXT the roll measured
  // 0.6-0.7 of a check at 60 ms a telegram.
  double brake_lag_checks = 0.75;
  // How far under the stop distance a stop may end: the prediction leaves out this much of
  // what the robot rolls after a reading, so with fast hardware (a few mm a check) a stop
  // ends just under the stop distance, as without prediction.
  double stop_tolerance_m = 0.02;
};

// The range the robot still closes after a reading before a stop can hold, less the
// tolerance: `closing_per_check_m` times (`options.blocked_pings` checks until the stop is
// sent, plus `options.brake_lag_checks`), less `options.stop_tolerance_m`, at least 0.
double StopMargin(double closing_per_check_m, const MoveOptions& options);

// The first rotation of rotate-translate-rotate from `from` to `to`: the signed turn that
// faces the target, or 0 when the target position is (nearly) where the robot is.
double TurnToFace(const Pose2& from, const Pose2& to, double min_travel_m);

class MoveExecutor {
 public:
  MoveExecutor(Drive& drive, RangeSensor& sensor, MoveOptions options);

  // Begins a move to the absolute odometry pose `target`. Fails if the drive refuses.
  Status Start(const Pose2& target);

  // Advances the move: drives the current phase, pings the sonar while travelling, starts
  // the next phase. Returns true while the move is in progress; once false, result() holds
  // the outcome. A drive or sensor failure stops the motors and is returned.
  Result<bool> Step();

  // Stops the motors now and ends the move as blocked at the pose reached (a Stop command,
  // the watchdog, a lost link).
  Status Abort();

  bool active() const { return phase_ != Phase::kIdle; }
  // The outcome of the last finished move.
  const std::optional<protocol::MoveResult>& result() const { return result_; }

 private:
  enum class Phase { kIdle, kRotateToFace, kTravel, kRotateToHeading };

  Status BeginTravel();
  Status BeginFinalTurn();
  Status Finish(protocol::MoveOutcome outcome);
  // One ping before (`travelling` false: no prediction) or while travelling forward; true
  // when the obstacle rule says stop.
  Result<bool> ObstacleAhead(bool travelling);
  // Updates the range closed per check from `range_m`: the median of the last three rates
  // between successive echoes of the travel (the mean of two), so one spurious echo (a rate
  // too high, then one too low) or an obstacle that comes into the beam moves it little.
  void ObserveRange(double range_m);
  // Learns from a travel that ended at the odometry pose `end` the distance it drove per
  // check: the rate a later travel assumes until its own echoes measure one (a wall that
  // comes into the sonar's range, 0.5 m reliable, leaves little time to measure).
  void LearnTravelRate(const Pose2& end);

  // Travels shorter than this many checks teach no rate (mostly their acceleration).
  static constexpr int kMinChecksToLearn = 3;

  Drive& drive_;
  RangeSensor& sensor_;
  MoveOptions options_;
  Phase phase_ = Phase::kIdle;
  Pose2 target_;
  Pose2 travel_start_;
  double travel_goal_m_ = 0.0;
  int close_pings_ = 0;
  // Checks of the current travel so far; its last echo (range, check) and the rates closed
  // per check between its last echoes (newest first); the range closed per check from them.
  int checks_ = 0;
  std::optional<double> last_range_m_;
  int last_range_check_ = 0;
  std::array<double, 3> rates_{};
  int rate_count_ = 0;
  double closing_per_check_m_ = 0.0;
  std::optional<double> travel_rate_m_per_check_;  // learned from the last travels
  std::optional<protocol::MoveResult> result_;
};

}  // namespace nxtmap::robot
