#include "robot-client/sim/truth_log.h"

#include <cstdio>
#include <fstream>
#include <ostream>

namespace nxtmap::sim {

void TruthLog::WriteCsv(std::ostream& out) const {
  out << "time_s,true_x_m,true_y_m,true_theta_rad,odom_x_m,odom_y_m,odom_theta_rad\n";
  char line[256];
  for (const auto& e : entries_) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", e.time_s,
                  e.true_pose.x, e.true_pose.y, e.true_pose.theta, e.odometry_pose.x,
                  e.odometry_pose.y, e.odometry_pose.theta);
    out << line;
  }
}

Status TruthLog::WriteCsvFile(const std::string& path) const {
  std::ofstream out(path);
  if (!out) return MakeError(ErrorCode::kIo, path + ": cannot open for writing");
  WriteCsv(out);
  out.flush();
  if (!out) return MakeError(ErrorCode::kIo, path + ": write failed");
  return Status::Ok();
}

}  // namespace nxtmap::sim
