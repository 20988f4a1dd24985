#include "robot-client/nxt/nxt_drive.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "robot-client/hardware/wheel_degrees.h"

namespace nxtmap::nxt {
namespace {

constexpr double kDegreesPerTurn = 360.0;
constexpr std::uint8_t kDriveMode = kModeMotorOn | kModeBrake | kModeRegulated;
constexpr double kMinMotionDeg = 0.5;  // a wheel motion under half a degree is none
// Readings on a clock that stands still are still ordered.
constexpr Duration kFrozenClockStep = std::chrono::microseconds(1);

// Counts turned from `from` to `to`, across an int32 wrap.
double CountDelta(std::int32_t from, std::int32_t to) {
  return static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(to) -
                                                       static_cast<std::uint32_t>(from)));
}

}  // namespace

Status ValidateNxtDriveConfig(const NxtDriveConfig& c) {
  if (c.left_port >= kOutputPortCount) return InvalidArgument("left_port must be 0 (A), 1 (B) or 2 (C)");
  if (c.right_port >= kOutputPortCount) return InvalidArgument("right_port must be 0 (A), 1 (B) or 2 (C)");
  if (c.left_port == c.right_port) return InvalidArgument("left_port and right_port must differ");
  if (!(c.wheel_diameter_m > 0.0)) return InvalidArgument("wheel_diameter_m must be > 0");
  if (!(c.track_width_m > 0.0)) return InvalidArgument("track_width_m must be > 0");
  if (c.travel_power < 1 || c.travel_power > 100) return InvalidArgument("travel_power must be in [1, 100]");
  if (c.rotate_power < 1 || c.rotate_power > 100) return InvalidArgument("rotate_power must be in [1, 100]");
  if (c.approach_power < 1 || c.approach_power > 100) return InvalidArgument("approach_power must be in [1, 100]");
  if (c.stall_timeout <= Duration::zero()) return InvalidArgument("stall_timeout must be > 0");
  return Status::Ok();
}

Result<std::unique_ptr<NxtDrive>> NxtDrive::Create(NxtBrick& brick, Clock& clock,
                                                   NxtDriveConfig config) {
  if (Status valid = ValidateNxtDriveConfig(config); !valid.ok()) {
    return InvalidArgument("NXT drive config: " + valid.error().message);
  }
  std::unique_ptr<NxtDrive> drive(new NxtDrive(brick, clock, config));
  for (Wheel& w : drive->wheels_) {
    auto state = brick.GetOutputState(w.port);
    if (!state) return state.error();
    w.state = *state;
  }
  return drive;
}

NxtDrive::NxtDrive(NxtBrick& brick, Clock& clock, NxtDriveConfig config)
    : brick_(brick), clock_(clock), config_(config), last_stamp_(clock.Now()) {
  wheels_[0].port = config_.left_port;
  wheels_[1].port = config_.right_port;
}

Status NxtDrive::Poll() {
  std::array<OutputState, 2> read;
  std::array<TimePoint, 2> stamps;
  // Only a request the brick was free for measures the link: one behind a no-reply
  // command (a start or a brake just sent) waits for that command's time too. The second
  // request follows the first's reply, so each poll measures at least once.
  Duration round_trips = Duration::zero();
  int measured = 0;
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    const bool queued = brick_.sent_since_reply();
    const TimePoint asked = clock_.Now();
    auto state = brick_.GetOutputState(wheels_[i].port);
    if (!state) return state.error();
    if (!queued) {
      round_trips += clock_.Now() - asked;
      ++measured;
    }
    read[i] = *state;
    stamps[i] = last_stamp_ = std::max(clock_.Now(), last_stamp_ + kFrozenClockStep);
  }
  if (measured > 0) timing_.round_trip = round_trips / measured;
  // The interval the loop polls at, without this drive's own waits.
  // Not after a start that skipped its poll: the last reading is then from before the rest.
  if (moving_ && !start_unpolled_) timing_.poll_interval = stamps[0] - wheels_[0].stamp - waited_;
  start_unpolled_ = false;
  waited_ = Duration::zero();
  const double sign = config_.reversed ? -1.0 : 1.0;
  const double metres_per_degree = kPi * config_.wheel_diameter_m / kDegreesPerTurn;
  const double dl = sign * CountDelta(wheels_[0].state.tacho_count, read[0].tacho_count) * metres_per_degree;
  const double dr = sign * CountDelta(wheels_[1].state.tacho_count, read[1].tacho_count) * metres_per_degree;
  for (std::size_t i = 0; i < wheels_.size(); ++i) wheels_[i].Read(read[i], stamps[i]);
  // Differential-drive dead reckoning, the chord taken at the mid-step heading.
  const double ds = 0.5 * (dl + dr);
  const double dtheta = (dr - dl) / config_.track_width_m;
  const double heading = pose_.theta + 0.5 * dtheta;
  pose_ = MakePose(pose_.x + ds * std::cos(heading), pose_.y + ds * std::sin(heading),
                   pose_.theta + dtheta);
  return Status::Ok();
}

void NxtDrive::WaitUntil(TimePoint t) {
  const Duration wait = t - clock_.Now();
  if (wait <= Duration::zero()) return;
  clock_.SleepFor(wait);
  waited_ += wait;
}

Status NxtDrive::Command(Wheel& w, int power, bool timed) {
  // Running forever (limit 0), never to a limit: its goal is cumulative (docs/nxt.md §1.4).
  // Power 0 is nxt-python's brake: the firmware holds the wheel where it is.
  const SetOutputStateRequest r{w.port, static_cast<std::int8_t>(w.direction * power), kDriveMode,
                                kRegulationMotorSpeed, 0, kRunStateRunning, 0};
  const TimePoint sent = std::max(clock_.Now(), last_stamp_);
  at_rest_ = false;
  if (auto s = brick_.SetOutputState(r, ReplyMode::kNotWanted); !s) return s;
  send_cost_ = clock_.Now() - sent;
  if (power == 0) NoteBrake(w, timed, sent);
  w.power = power;
  w.span_open = false;
  w.pending = {};
  return Status::Ok();
}

Status NxtDrive::BrakeNow() {
  // Port 0xFF: every output at once (docs/nxt.md §1.3); a third motor on port A is held too.
  const SetOutputStateRequest r{kOutputPortAll, 0, kDriveMode, kRegulationMotorSpeed, 0,
                                kRunStateRunning, 0};
  return brick_.SetOutputState(r, ReplyMode::kNotWanted);
}

void NxtDrive::NoteBrake(Wheel& w, bool timed, TimePoint sent) {
  w.phase = Phase::kBraked;
  w.readings_since_brake = 0;
  w.brake = {timed, static_cast<double>(w.state.tacho_count), SpeedDegPerS(timing_, w.power),
             w.stamp, sent};
}

Status NxtDrive::StartMotion(double left_degrees, double right_degrees, int power) {
  if (moving_) {
    if (auto braked = Brake(); !braked) return braked;
  }
  // At rest the counts cannot have changed since the readings that showed it.
  if (at_rest_) {
    start_unpolled_ = true;
  } else if (auto polled = Poll(); !polled) {
    return polled;
  }
  last_stalled_ = false;
  const double sign = config_.reversed ? -1.0 : 1.0;
  const int approach = ApproachPower(timing_, config_.approach_power);
  // Cruising needs room for the last stretch and for what the wheel runs before the first
  // poll can slow it. Paced, a move shorter than the first poll can brake is timed from its
  // start: start and brake take the same time to land, so the wheel runs for the time between.
  const double first_decision_s = ToSeconds(PollInterval(timing_) + 2 * timing_.round_trip);
  const double cruise_deg =
      ApproachDegrees(timing_, approach) + SpeedDegPerS(timing_, power) * first_decision_s;
  const double blind_deg =
      ClockPacesBrick(timing_) ? SpeedDegPerS(timing_, approach) * first_decision_s : 0.0;
  const std::array<double, 2> degrees{sign * left_degrees, sign * right_degrees};
  std::array<int, 2> start_power{};  // 0: no start (pending)
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    Wheel& w = wheels_[i];
    w.target_count = w.state.tacho_count + degrees[i];
    w.phase = std::abs(degrees[i]) < kMinMotionDeg ? Phase::kIdle : Phase::kRunning;
    if (w.phase == Phase::kIdle) continue;
    w.direction = degrees[i] > 0.0 ? 1 : -1;
    start_power[i] = std::abs(degrees[i]) > cruise_deg ? power : std::min(power, approach);
    moving_ = true;
  }
  // Starts go out at once and short moves' brakes at their times, a start waiting while
  // sending it would make a brake late (a slow link is busy with each telegram).
  std::array<std::optional<TimePoint>, 2> brake_at;
  while (start_power[0] || start_power[1] || brake_at[0] || brake_at[1]) {
    const std::size_t b = brake_at[0] && (!brake_at[1] || *brake_at[0] <= *brake_at[1]) ? 0 : 1;
    const bool starts_left = start_power[0] || start_power[1];
    if (brake_at[b] && (!starts_left || *brake_at[b] < clock_.Now() + send_cost_)) {
      WaitUntil(*brake_at[b]);
      if (auto s = Command(wheels_[b], 0, false); !s) return s;
      brake_at[b].reset();
      continue;
    }
    const std::size_t i = start_power[0] ? 0 : 1;
    const TimePoint sent = clock_.Now();
    if (auto s = Command(wheels_[i], start_power[i], false); !s) return s;
    const double distance_deg = std::abs(degrees[i]);
    const double run_s = distance_deg / SpeedDegPerS(timing_, start_power[i]) - timing_.brake_extra_s;
    if (distance_deg <= blind_deg) brake_at[i] = sent + FromSeconds(run_s);
    start_power[i] = 0;
  }
  last_progress_ = clock_.Now();
  return Status::Ok();
}

Status NxtDrive::StartRotate(double angle_rad) {
  const double degrees =
      robot::WheelDegreesForTurn(angle_rad, config_.track_width_m, config_.wheel_diameter_m);
  return StartMotion(-degrees, degrees, config_.rotate_power);
}

Status NxtDrive::StartTravel(double distance_m) {
  const double degrees = robot::WheelDegreesForDistance(distance_m, config_.wheel_diameter_m);
  return StartMotion(degrees, degrees, config_.travel_power);
}

void NxtDrive::Observe(Wheel& w) {
  if (w.phase == Phase::kBraked) {
    // At rest when two readings after the brake agree, or when the first was asked for so
    // long after the brake that the firmware's hold has stopped the wheel (a slow link:
    // the second reading would cost another round trip and tell nothing new).
    ++w.readings_since_brake;
    const bool settled =
        w.readings_since_brake == 1 &&
        w.stamp - timing_.round_trip - w.brake.sent >= drive_timing::kBrakeSettle;
    const bool agreed = w.readings_since_brake >= 2 && w.state.tacho_count == w.previous_count;
    if (!settled && !agreed) return;
    if (w.brake.timed) {
      // How much longer the wheel ran than the round trip and the wait explain.
      const double ran_deg = w.direction * (w.state.tacho_count - w.brake.count);
      const double ran_s = ran_deg / w.brake.speed_deg_per_s;
      LearnLanding(timing_, ran_s - ToSeconds(w.brake.sent - w.brake.read + timing_.round_trip));
    }
    w.phase = Phase::kIdle;
  }
  if (w.phase != Phase::kRunning) return;
  // Every reading after a power change saw the new power (telegrams are handled in order):
  // the speed is summed over the steps between the readings after the first (the counts'
  // rounding cancels), but not while the wheel goes at under half its speed (held by a
  // wall), nor in the step before that.
  const Step step{w.direction * CountDelta(w.previous_count, w.state.tacho_count),
                  w.power * ToSeconds(w.stamp - w.previous_stamp)};
  if (!w.span_open || step.deg < 0.5 * timing_.speed_per_power * step.power_s) {
    w.span_open = true;
    w.pending = {};
    return;
  }
  LearnSpeed(timing_, w.pending.deg, w.pending.power_s);
  w.pending = step;
}

NxtDrive::Action NxtDrive::Plan(const Wheel& w) const {
  const double to_go_deg = w.direction * (w.target_count - w.state.tacho_count);
  if (to_go_deg <= 0.0) return {w.stamp, 0};  // there already: brake now
  const int approach = ApproachPower(timing_, config_.approach_power);
  const bool last_stretch = w.power <= approach;
  // A command lands a round trip after it is sent, less the time since the reading's reply
  // (whichever end of the round trip the brick spends its time at), plus what the landings
  // taught: send it so that the wheel is then at the last stretch, or on its target.
  const double at_deg = last_stretch ? 0.0 : ApproachDegrees(timing_, approach);
  const double lead_s = ToSeconds(timing_.round_trip) + CommandExtraS(timing_);
  const double wait_s = (to_go_deg - at_deg) / SpeedDegPerS(timing_, w.power) - lead_s;
  return {w.stamp + FromSeconds(wait_s), last_stretch ? 0 : approach};
}

Status NxtDrive::Act() {
  // Paced: an action is due if the next poll would come too late, and then waited for.
  // Unpaced: a brake falls on the poll nearest its time, a slow-down a poll early.
  const bool paced = ClockPacesBrick(timing_);
  const Duration interval = PollInterval(timing_);
  std::array<bool, 2> acted{};
  while (true) {
    int next = -1;
    Action action;
    for (int i = 0; i < 2; ++i) {
      if (acted[i] || wheels_[i].phase != Phase::kRunning) continue;
      const Action a = Plan(wheels_[i]);
      const TimePoint horizon = paced ? clock_.Now() + interval + timing_.round_trip
                                      : wheels_[i].stamp + (a.power == 0 ? interval / 2 : interval);
      if (a.send >= horizon || (next >= 0 && a.send >= action.send)) continue;
      next = i;
      action = a;
    }
    if (next < 0) return Status::Ok();
    if (paced) WaitUntil(action.send);
    if (auto s = Command(wheels_[next], action.power, /*timed=*/true); !s) return s;
    acted[next] = true;
  }
}

Result<bool> NxtDrive::Update() {
  if (!moving_) return false;
  const std::int32_t left_before = wheels_[0].state.tacho_count;
  const std::int32_t right_before = wheels_[1].state.tacho_count;
  if (auto polled = Poll(); !polled) return polled.error();
  for (Wheel& w : wheels_) Observe(w);
  if (wheels_[0].phase == Phase::kIdle && wheels_[1].phase == Phase::kIdle) {
    moving_ = false;
    at_rest_ = true;
    return false;
  }
  const TimePoint now = clock_.Now();
  if (wheels_[0].state.tacho_count != left_before || wheels_[1].state.tacho_count != right_before) {
    last_progress_ = now;
  } else if (now - last_progress_ >= config_.stall_timeout) {
    if (auto braked = Brake(); !braked) return braked.error();
    last_stalled_ = true;
    return false;
  }
  if (auto acted = Act(); !acted) return acted.error();
  return true;
}

Status NxtDrive::Brake() {
  // One telegram for both wheels: two would land a telegram apart (the brick handles them in
  // turn) and the robot would turn as it stopped.
  const TimePoint sent = std::max(clock_.Now(), last_stamp_);
  at_rest_ = false;
  if (auto s = BrakeNow(); !s) return s;
  send_cost_ = clock_.Now() - sent;
  for (Wheel& w : wheels_) {
    w.phase = Phase::kIdle;
    w.power = 0;
    w.span_open = false;
    w.pending = {};
  }
  moving_ = false;
  return Status::Ok();
}

Status NxtDrive::Stop() {
  Status braked = Brake();
  return braked ? Poll() : braked;
}

Status NxtDrive::PollUnlessAtRest() { return at_rest_ ? Status::Ok() : Poll(); }

Result<Pose2> NxtDrive::OdometryPose() {
  if (Status polled = PollUnlessAtRest(); !polled) return polled.error();
  return pose_;
}

Result<robot::WheelCounts> NxtDrive::WheelRotationCounts() {
  if (Status polled = PollUnlessAtRest(); !polled) return polled.error();
  const std::int32_t sign = config_.reversed ? -1 : 1;
  return robot::WheelCounts{sign * wheels_[0].state.rotation_count,
                            sign * wheels_[1].state.rotation_count};
}

Status NxtDrive::SetOdometryPose(const Pose2& pose) {
  // The counts read now are the new pose's zero: poll first so that wheel motion before
  // this call is not added to the new pose.
  if (auto polled = Poll(); !polled) return polled;
  pose_ = pose;
  return Status::Ok();
}

}  // namespace nxtmap::nxt
