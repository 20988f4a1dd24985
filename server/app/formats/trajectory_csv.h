#pragma once
// trajectory.csv: one row per sweep, with the header
//   t,est_x,est_y,est_theta,odom_x,odom_y,odom_theta,true_x,true_y,true_theta
// t is the robot's time in seconds since the session started; est is the weighted-mean
// pose of the map set after the sweep, odom the odometry-only pose (the robot's odometry
// increments chained from the start, ignoring every re-synchronisation), true the
// simulator's truth (empty on a real robot). Metres and radians.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"

namespace nxtmap::app {

inline constexpr const char* kTrajectoryHeader =
    "t,est_x,est_y,est_theta,odom_x,odom_y,odom_theta,true_x,true_y,true_theta";

struct TrajectoryRow {
  double t_s = 0.0;
  Pose2 estimate;
  Pose2 odometry;
  std::optional<Pose2> truth;
  friend bool operator==(const TrajectoryRow&, const TrajectoryRow&) = default;
};

// Appends rows as they come, each flushed at once (a crash loses nothing written).
class TrajectoryWriter {
 public:
  static Result<std::unique_ptr<TrajectoryWriter>> Open(const std::string& path);
  ~TrajectoryWriter();
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  Status Append(const TrajectoryRow& row);

 private:
  explicit TrajectoryWriter(std::FILE* file, std::string path);
  std::FILE* file_;
  std::string path_;
};

// The text of one row (no newline), as the writer prints it.
std::string FormatTrajectoryRow(const TrajectoryRow& row);

// Reads a trajectory.csv; the header must match; a malformed row is an error naming its line.
Result<std::vector<TrajectoryRow>> ReadTrajectory(const std::string& path);

}  // namespace nxtmap::app
