#pragma once
// The NXT as a differential Drive (robot-client/hardware/drive.h): two motors on
// configurable output ports, driven with SETOUTPUTSTATE (no-reply telegrams, docs/nxt.md §1.8),
// read with GETOUTPUTSTATE, and dead reckoning from the motors' TachoCount (degrees) for a
// differential drive. Speed regulation (not sync): setting up synchronised regulation
// resets TachoCount (docs/nxt.md §1.4), which would lose the odometry.
//
// Exact moves without the tacho limit. The firmware's limit goal is cumulative and it
// coasts past it (docs/nxt.md §1.4), so a move cut short would spoil the next, and every
// move overshoots. Instead each wheel runs forever (limit 0) at regulated speed toward its
// own target, is slowed to `approach_power` for the last stretch and is braked by the
// drive itself: from each poll (two GETOUTPUTSTATE round trips, 60-150 ms each over
// Bluetooth, docs/nxt.md §1.8) the drive predicts, from the wheel's speed, when a brake must
// be sent to land on the target, waits until then (at most about one poll) and sends it.
// A command lands a round trip after it is sent, less the time since the reading's reply,
// whichever end of the round trip the brick spends its time at; the speed per power and
// what a brake still rolls are learned from the runs and the landings. A move too short
// for the first poll to brake it is timed from its start, waiting in Start (start and
// brake take the same time to land). Every motion (arrived, stalled, Stop(), pre-empted by
// a new Start) ends with a brake, so nothing is carried into the next.
//
// A motion ends at rest: braked, and two readings of each wheel after the brake agree (or
// one, asked for kBrakeSettle after the brake). The
// firmware then holds the wheels, so until the next command the odometry is known without
// asking: OdometryPose() and the next start send no GETOUTPUTSTATE (on Bluetooth a poll is
// two round trips, and a sweep asks for the pose twice a reading).
//
// The drive's clock must run at a steady pace against the brick's. When it does not pace
// the brick at all (a round trip takes no time on it: a fake clock, or a simulated brick in
// another process), a wait would mean nothing: each brake then falls at the nearest poll,
// the last stretch slowed so that a poll's travel is about 2 degrees.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/result.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/nxt/direct_command.h"
#include "robot-client/nxt/nxt_brick.h"

namespace nxtmap::nxt {

struct NxtDriveConfig {
  std::uint8_t left_port = kOutputPortB;   // 0=A, 1=B, 2=C
  std::uint8_t right_port = kOutputPortC;
  double wheel_diameter_m = 0.056;  // the NXT 2.0 kit's 56 mm tyre
  double track_width_m = 0.12;      // wheel contact points, centre to centre
  int travel_power = 50;            // percent, 1..100
  int rotate_power = 30;            // percent, 1..100
  // Percent power of each wheel's last stretch before its target, where the brake is
  // timed, 1..100: at 10 (about 72 deg/s) 10 ms of timing error is under a degree. (At 15
  // a sweep is 3 s faster at 60 ms a telegram, but at 150 ms a turn on a real-time link
  // then misses its target by 3 degrees.)
  int approach_power = 10;
  // Motors mounted so that positive power drives the robot backwards.
  bool reversed = false;
  // A motion whose counts do not change for this long while it should run (a stalled
  // robot) ends: the motors are braked and Update() reports it done.
  Duration stall_timeout = std::chrono::milliseconds(1000);
};

// Ok when `config` is usable, else kInvalidArgument saying what is wrong ("left_port and
// right_port must differ").
Status ValidateNxtDriveConfig(const NxtDriveConfig& config);

// What the drive knows of its link and motors: measured by its polls, learned from the
// wheels' runs and landings. The pure functions below turn it into the drive's timing.
struct DriveTiming {
  // Of one GETOUTPUTSTATE the brick was free for (not queued behind a no-reply command).
  Duration round_trip = Duration::zero();
  Duration poll_interval = Duration::zero();  // between readings, the drive's waits left out
  // Degrees per second per percent of power: learned_deg / learned_power_s over the clean
  // steps seen, slowly forgetting. The start value: the NXT's ~720 deg/s at power 100.
  double speed_per_power = 7.2;
  double learned_deg = 0.0, learned_power_s = 0.0;
  double brake_extra_s = 0.0;  // how much longer a braked wheel ran than the model says
  int landings = 0;            // timed brakes learned from
};

namespace drive_timing {
// The last stretch is what two polls and a command's delay take at approach speed (a poll
// to see the new speed, one to time the brake), plus this for rounding and speed error.
inline constexpr double kApproachMarginDeg = 5.0;
// Unpaced, a poll's travel in the last stretch: the brake's error is at most half of it.
inline constexpr double kMaxBlindStrideDeg = 2.0;
// A round trip under this fraction of the poll interval is not the brick's time: its clock
// runs apart from ours (a simulated brick). Over a real link a round trip is 10-150 ms.
inline constexpr double kMinPacingRoundTripFraction = 0.1;
inline constexpr double kForgetting = 0.98;    // per learned step: about 50 steps' memory
inline constexpr double kLearningGain = 0.3;  // of the brake's extra time, per landing
inline constexpr double kMinSpeedDegPerS = 1.0;
// A reading asked for this long after a brake was sent sees the wheel at rest: the
// firmware's brake holds a wheel within a few milliseconds of landing.
inline constexpr Duration kBrakeSettle = std::chrono::milliseconds(100);
}  // namespace drive_timing

inline Duration PollInterval(const DriveTiming& t) {
  return std::max(t.poll_interval, 2 * t.round_trip);
}
// Whether the drive's clock is the brick's, so that waiting on it times a command.
inline bool ClockPacesBrick(const DriveTiming& t) {
  return t.round_trip > Duration::zero() &&
         ToSeconds(t.round_trip) >=
             drive_timing::kMinPacingRoundTripFraction * ToSeconds(PollInterval(t));
}
inline double SpeedDegPerS(const DriveTiming& t, int power) {
  return std::max(t.speed_per_power * power, drive_timing::kMinSpeedDegPerS);
}
// `configured` percent; unpaced, lowered until a poll's travel is at most kMaxBlindStrideDeg.
inline int ApproachPower(const DriveTiming& t, int configured) {
  const double stride_deg = SpeedDegPerS(t, configured) * ToSeconds(PollInterval(t));
  if (ClockPacesBrick(t) || stride_deg <= drive_timing::kMaxBlindStrideDeg) return configured;
  return std::max(1, static_cast<int>(configured * drive_timing::kMaxBlindStrideDeg / stride_deg));
}
// The degrees of the last stretch at `approach_power`.
inline double ApproachDegrees(const DriveTiming& t, int approach_power) {
  return SpeedDegPerS(t, approach_power) * ToSeconds(2 * PollInterval(t) + 2 * t.round_trip) +
         drive_timing::kApproachMarginDeg;
}
// How long a command lands after the reading's reply plus its own send, beyond the round
// trip. Unpaced with nothing learned: a command sent after a poll lands before the next
// poll's readings (telegrams are handled in order), so at most a poll late.
inline double CommandExtraS(const DriveTiming& t) {
  if (t.landings == 0 && !ClockPacesBrick(t)) return ToSeconds(PollInterval(t));
  return t.brake_extra_s;
}
// A clean step: `deg` turned over `power_s` (percent x seconds).
inline void LearnSpeed(DriveTiming& t, double deg, double power_s) {
  t.learned_deg = drive_timing::kForgetting * t.learned_deg + deg;
  t.learned_power_s = drive_timing::kForgetting * t.learned_power_s + power_s;
  if (t.learned_power_s > 0.0) t.speed_per_power = t.learned_deg / t.learned_power_s;
}
// A timed brake's wheel ran `extra_s` longer than the model says. Paced, that is only the
// brake's own roll (bounded by half a round trip, so one bad landing cannot spoil it);
// unpaced, the first landing is the best guess there is.
inline void LearnLanding(DriveTiming& t, double extra_s) {
  const bool paced = ClockPacesBrick(t);
  const double bound_s = ToSeconds(paced ? t.round_trip / 2 : PollInterval(t));
  const double observed_s = std::clamp(extra_s, -bound_s, bound_s);
  const bool first = t.landings++ == 0 && !paced;
  const double learned_s =
      t.brake_extra_s + drive_timing::kLearningGain * (observed_s - t.brake_extra_s);
  t.brake_extra_s = first ? observed_s : learned_s;
}

class NxtDrive final : public robot::Drive {
 public:
  // Reads both motors once: their TachoCount is the odometry's zero, and the odometry
  // pose starts at (0, 0, 0). `brick` and `clock` must outlive the drive. Errors: a bad
  // config (kInvalidArgument) or the brick's error.
  static Result<std::unique_ptr<NxtDrive>> Create(NxtBrick& brick, Clock& clock,
                                                  NxtDriveConfig config = {});

  // Start a motion (drive.h). A paced move too short for the first poll to brake it
  // returns once its brakes are sent, at most about a poll later.
  Status StartRotate(double angle_rad) override;
  Status StartTravel(double distance_m) override;
  // Polls both motors; slows or brakes a wheel when its time has come (waiting for that
  // moment up to about one poll). True until both wheels are braked and at rest.
  Result<bool> Update() override;
  Status Stop() override;
  // One brake for every motor (port 0xFF) and nothing else changed, so it is safe from
  // inside another call of the drive (the command loop's busy hook, for the watchdog); the
  // next Stop() brings the drive's state up to date.
  Status BrakeNow();
  // Polls both motors, unless the last motion ended at rest and nothing was sent since.
  Result<Pose2> OdometryPose() override;
  Status SetOdometryPose(const Pose2& pose) override;
  // Each motor's RotationCount (GETOUTPUTSTATE), with `reversed` applied: the count only
  // RESETMOTORPOSITION with relative=false resets (docs/nxt.md §1.4), which this drive
  // never sends, so it runs on across moves. Polls both motors, unless the last motion
  // ended at rest and nothing was sent since.
  Result<robot::WheelCounts> WheelRotationCounts() override;

  const NxtDriveConfig& config() const { return config_; }
  // The last TachoCount read from each motor (raw, before `reversed`).
  std::int32_t left_tacho_count() const { return wheels_[0].state.tacho_count; }
  std::int32_t right_tacho_count() const { return wheels_[1].state.tacho_count; }
  // The TachoCount the current (or last) motion aims each wheel at (raw).
  double left_target_count() const { return wheels_[0].target_count; }
  double right_target_count() const { return wheels_[1].target_count; }
  bool moving() const { return moving_; }
  // True when the last motion ended because the wheels stopped turning (stall_timeout).
  bool last_motion_stalled() const { return last_stalled_; }

 private:
  enum class Phase { kIdle, kRunning, kBraked };
  // Travel over power x time: what a stretch of readings at one power says of the speed.
  struct Step {
    double deg = 0.0, power_s = 0.0;
  };
  // A brake sent: the reading it was timed from, and when it went.
  struct BrakeRecord {
    bool timed = false;  // timed from a reading: its landing teaches the delay
    double count = 0.0, speed_deg_per_s = 0.0;
    TimePoint read, sent;
  };
  struct Wheel {
    std::uint8_t port = 0;
    OutputState state;  // the last reading
    TimePoint stamp;    // when its reply came
    std::int32_t previous_count = 0;
    TimePoint previous_stamp;
    Phase phase = Phase::kIdle;
    double target_count = 0.0;  // raw TachoCount to stop at
    int direction = 0;          // +1 or -1: the raw sense toward the target
    int power = 0;              // percent, while running
    bool span_open = false;     // a reading at the current power is known
    Step pending;               // the last clean step, learned once the next one is clean
    int readings_since_brake = 0;
    BrakeRecord brake;
    void Read(const OutputState& s, TimePoint t) {
      previous_count = state.tacho_count;
      previous_stamp = stamp;
      state = s;
      stamp = t;
    }
  };
  struct Action {
    TimePoint send;
    int power = 0;  // 0: brake
  };

  NxtDrive(NxtBrick& brick, Clock& clock, NxtDriveConfig config);
  // Reads both motors and advances the odometry by what the wheels turned since the last
  // read; measures the round trip and the interval between polls.
  Status Poll();
  // Poll(), unless the wheels are known to be at rest: the last reading is then still true.
  Status PollUnlessAtRest();
  Status StartMotion(double left_degrees, double right_degrees, int power);
  // Learns from a new reading of `wheel`: its speed per power, a brake's landing.
  void Observe(Wheel& wheel);
  // Sends the due slow-downs and brakes, each at its time.
  Status Act();
  // The next command for a running `wheel` (slow down, or brake) and when to send it.
  Action Plan(const Wheel& wheel) const;
  // Runs `wheel` forever toward its target at `power` percent, or brakes it (power 0).
  Status Command(Wheel& wheel, int power, bool timed);
  // Records a brake sent at `sent` for `wheel`: the reading it was timed from, its speed.
  void NoteBrake(Wheel& wheel, bool timed, TimePoint sent);
  // Brakes both wheels with one telegram (BrakeNow) and ends the motion.
  Status Brake();
  // Sleeps until `t` (if later), counting the wait out of the poll interval.
  void WaitUntil(TimePoint t);

  NxtBrick& brick_;
  Clock& clock_;
  NxtDriveConfig config_;
  std::array<Wheel, 2> wheels_;  // left, right
  Pose2 pose_;
  bool moving_ = false;
  bool last_stalled_ = false;
  // The last motion ended at rest and no command went out since.
  bool at_rest_ = false;
  // The motion in progress started without a poll of its own (at rest).
  bool start_unpolled_ = false;
  TimePoint last_progress_;
  TimePoint last_stamp_;
  Duration waited_ = Duration::zero();  // slept since the last poll
  Duration send_cost_ = Duration::zero();  // how long the last SETOUTPUTSTATE took to send
  DriveTiming timing_;
};

}  // namespace nxtmap::nxt
