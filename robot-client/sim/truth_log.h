#pragma once
// The truth log of a simulated run: (robot time, true pose, odometry pose) entries, kept
// in memory, written as CSV (the headless server's trajectory.csv).

#include <iosfwd>
#include <string>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"

namespace nxtmap::sim {

struct TruthEntry {
  double time_s = 0.0;  // robot time since the simulation started
  Pose2 true_pose;
  Pose2 odometry_pose;
  friend bool operator==(const TruthEntry&, const TruthEntry&) = default;
};

class TruthLog {
 public:
  void Append(const TruthEntry& entry) { entries_.push_back(entry); }
  const std::vector<TruthEntry>& entries() const { return entries_; }
  void Clear() { entries_.clear(); }

  // Header "time_s,true_x_m,true_y_m,true_theta_rad,odom_x_m,odom_y_m,odom_theta_rad",
  // then one line per entry.
  void WriteCsv(std::ostream& out) const;
  Status WriteCsvFile(const std::string& path) const;

 private:
  std::vector<TruthEntry> entries_;
};

}  // namespace nxtmap::sim
