#pragma once
// What a front end shows of a session at one moment: the session's own snapshot plus what
// a map view needs beyond it (every map's grid, where the last sonar reading was taken in
// each map, N_eff). Built on the session's thread, then handed to the front end as
// shared_ptr<const ViewSnapshot> and never changed; the grids are copy-on-write copies.

#include <memory>
#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/world/world.h"
#include "server/app/host/sweep_stats.h"
#include "server/mapping/perception_model.h"
#include "server/session/session_snapshot.h"

namespace nxtmap::host {

struct ViewSnapshot {
  std::shared_ptr<const SessionSnapshot> session;  // never null
  // Every map's grid in map order; empty when only the best map's (session->best_grid) is
  // known.
  std::vector<OccupancyGrid> grids;
  // The sensor's pose of the last reading of the last sweep, in each map (map order), and
  // its range; empty before the first sweep.
  std::vector<Pose2> last_sensor_poses;
  std::optional<double> last_range_m;
  // Of the last weighted sweep (before resampling); 0 before one.
  double effective_sample_size = 0.0;
  SonarOptions sonar;
  double wall_time_s = 0.0;   // since the session started
  double robot_time_s = 0.0;  // the robot's (simulator's) clock, or wall time
  // Every sweep's figures so far, for charts (sweep_stats.h); never null.
  std::shared_ptr<const std::vector<SweepStat>> sweep_stats = std::make_shared<std::vector<SweepStat>>();
  // The best map's pose after every robot request (every move's end, every sweep's turns):
  // the estimated path through every pose the robot reported, not one vertex a sweep;
  // never null.
  std::shared_ptr<const std::vector<Pose2>> estimated_trail = std::make_shared<std::vector<Pose2>>();
  // Simulated runs: the world (for the saved picture's truth outline); else null.
  std::shared_ptr<const world::World> world;

  std::size_t map_count() const { return session->maps.size(); }
  // The grid of map `index`, or null when it is not known (only the best map's is).
  const OccupancyGrid* GridOf(std::size_t index) const {
    if (index < grids.size()) return &grids[index];
    return index == session->best_index ? &session->best_grid : nullptr;
  }
};

}  // namespace nxtmap::host
