#pragma once
// Test doubles of the robot's hardware for the command loop's tests: a drive that moves
// exactly as commanded, a fixed step per Update(), its wheels (56 mm, 0.12 m apart, the
// default capabilities) counting what it moved, and a sonar that measures the distance
// to the walls of an empty rectangular room along the heading. Header-only, test use only.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "common/pose2.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/hardware/range_sensor.h"
#include "robot-client/hardware/wheel_degrees.h"

namespace nxtmap::robot::testing {

class FakeDrive final : public Drive {
 public:
  explicit FakeDrive(Pose2 start = {}, double step_m = 0.01, double step_rad = 0.05)
      : pose_(start), step_m_(step_m), step_rad_(step_rad) {}

  Status StartRotate(double angle_rad) override {
    ++rotations_;
    remaining_ = angle_rad;
    rotating_ = true;
    moving_ = true;
    return Status::Ok();
  }
  Status StartTravel(double distance_m) override {
    ++travels_;
    remaining_ = distance_m;
    rotating_ = false;
    moving_ = true;
    return Status::Ok();
  }
  Result<bool> Update() override {
    ++updates_;
    if (!moving_) return false;
    const double step = rotating_ ? step_rad_ : step_m_;
    const double d = std::clamp(remaining_, -step, step);
    if (rotating_) {
      pose_ = MakePose(pose_.x, pose_.y, pose_.theta + d);
      left_deg_ -= WheelDegreesForTurn(d, kTrackWidthM, kWheelDiameterM);
      right_deg_ += WheelDegreesForTurn(d, kTrackWidthM, kWheelDiameterM);
    } else {
      left_deg_ += WheelDegreesForDistance(d, kWheelDiameterM);
      right_deg_ += WheelDegreesForDistance(d, kWheelDiameterM);
      pose_ = MakePose(pose_.x + d * std::cos(pose_.theta), pose_.y + d * std::sin(pose_.theta),
                       pose_.theta);
    }
    remaining_ -= d;
    if (std::abs(remaining_) < 1e-12) moving_ = false;
    return moving_;
  }
  Status Stop() override {
    ++stops_;
    moving_ = false;
    return Status::Ok();
  }
  Result<Pose2> OdometryPose() override { return pose_; }
  Status SetOdometryPose(const Pose2& pose) override {
    pose_ = pose;
    return Status::Ok();
  }
  Result<WheelCounts> WheelRotationCounts() override {
    ++count_reads_;
    if (!counts_supported_) return Drive::WheelRotationCounts();
    if (count_failures_ > 0) {
      --count_failures_;
      return MakeError(ErrorCode::kIo, "fake drive: the counts could not be read");
    }
    return WheelCounts{static_cast<std::int32_t>(std::lround(left_deg_)),
                       static_cast<std::int32_t>(std::lround(right_deg_))};
  }
  // A drive without wheel counts (kUnsupported, as Drive's default).
  void set_counts_supported(bool supported) { counts_supported_ = supported; }
  // The next `n` reads of the counts fail for now (kIo), as a brick that did not answer.
  void fail_count_reads(int n) { count_failures_ = n; }
  int count_reads() const { return count_reads_; }

  bool moving() const { return moving_; }
  const Pose2& pose() const { return pose_; }
  int stops() const { return stops_; }
  int travels() const { return travels_; }
  int rotations() const { return rotations_; }
  int updates() const { return updates_; }

 private:
  Pose2 pose_;
  double step_m_, step_rad_;
  double remaining_ = 0.0;
  bool rotating_ = false;
  bool moving_ = false;
  int stops_ = 0, travels_ = 0, rotations_ = 0, updates_ = 0;
  static constexpr double kWheelDiameterM = 0.056, kTrackWidthM = 0.12;
  double left_deg_ = 0.0, right_deg_ = 0.0;
  bool counts_supported_ = true;
  int count_failures_ = 0;
  int count_reads_ = 0;
};

// The distance from the drive's pose along its heading to the walls of the room
// [0, width] x [0, height]; no echo beyond `max_range_m`.
class FakeRoomSonar final : public RangeSensor {
 public:
  FakeRoomSonar(const FakeDrive& drive, double width_m, double height_m, double max_range_m = 0.5)
      : drive_(drive), width_m_(width_m), height_m_(height_m), max_range_m_(max_range_m) {}

  Result<Echoes> PingEchoes() override { return EchoesOf(FirstEcho()); }
  Result<std::optional<double>> FirstEcho() {
    ++pings_;
    const Pose2& p = drive_.pose();
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    double range = std::numeric_limits<double>::infinity();
    if (c > 1e-9) range = std::min(range, (width_m_ - p.x) / c);
    if (c < -1e-9) range = std::min(range, -p.x / c);
    if (s > 1e-9) range = std::min(range, (height_m_ - p.y) / s);
    if (s < -1e-9) range = std::min(range, -p.y / s);
    if (range > max_range_m_) return std::optional<double>();
    return std::optional<double>(range);
  }
  int pings() const { return pings_; }

 private:
  const FakeDrive& drive_;
  double width_m_, height_m_, max_range_m_;
  int pings_ = 0;
};

}  // namespace nxtmap::robot::testing
