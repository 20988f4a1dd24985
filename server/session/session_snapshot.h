#pragma once
// What a session looks like after a step, for observers (a GUI, a logger): an immutable
// value published as shared_ptr<const SessionSnapshot>, so it can be handed to another
// thread and kept as long as wanted while the session goes on. The best map's grid is a
// copy-on-write copy: taking it copies tile pointers, not cells.

#include <cstddef>
#include <optional>
#include <vector>

#include "common/pose2.h"
#include "common/result.h"
#include "common/sonar_reading.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/occupancy_grid.h"
#include "server/session/robot_time.h"
#include "server/session/unexplored_counts.h"

namespace nxtmap {

// Where the session is: the robot request the next Step() makes, or the end.
enum class SessionPhase {
  kSetStartPose,      // SetPose(start): the robot's odometry agrees with the maps' frame
  kFirstSweep,        // Sweep at the start node, applied with no weighting
  kPoseAfterSweep,    // GetPose: where the sweep's turning left the robot
  kSynchronise,       // SetPose to the best map's pose
  kMoveToNode,        // MoveTo the next node of the route
  kBackOff,           // MoveTo the previous node after a blocked move
  kSweep,             // Sweep; weight, apply, resample
  kFinished,          // every reachable node explored
  kFailed,            // the robot returned an error (kept in SessionSnapshot::error)
};

const char* ToString(SessionPhase phase);

struct MapSummary {
  Pose2 pose;
  double weight = 0.0;
};

struct SessionCounters {
  int requests = 0;        // robot requests made (one per Step)
  int sweeps = 0;          // including the first
  int blocked_moves = 0;   // moves to a node stopped by an obstacle (not back-offs)
  int nodes_explored = 0;
  int nodes_total = 0;
  int failed_readings = 0;  // sweep readings the sensor gave nothing for, left out of the maps
  int revisit_sweeps = 0;   // sweeps at a node swept before (included in sweeps)
  int partial_sweeps = 0;   // sweeps of fewer readings than session.sweep (informative sweeps)
  int skipped_sweeps = 0;   // nodes reached whose sweep would have added nothing
  int back_offs = 0;        // moves back to the previous node after a blocked move
  UnexploredCounts unexplored;  // at the end, why the nodes left unexplored were left
};

struct SessionSnapshot {
  SessionPhase phase = SessionPhase::kSetStartPose;
  std::size_t best_index = 0;
  std::vector<MapSummary> maps;  // every map's pose and weight, in map order
  OccupancyGrid best_grid;       // the best map's grid (copy-on-write copy)
  SearchNodes nodes;             // explored flags and remaining connections
  NodeId current_node = 0;       // the node the robot is at, or last left
  // The unexplored node the current route leads to; none between routes and while backing
  // off a blocked move.
  std::optional<NodeId> target_node;
  std::vector<NodeId> route;          // the rest of the route, next node first
  // The best map's pose at every synchronisation (one point per sweep): the estimate.
  std::vector<Pose2> estimated_path;
  // Odometry alone, dead-reckoned from the start pose through every move and sweep with
  // no synchronisation: what the robot would believe without the maps.
  std::vector<Pose2> odometry_path;
  std::vector<SonarReading> last_readings;  // the most recent sweep
  SessionCounters counters;
  std::optional<Error> error;  // set in kFailed
  // The kind of the request the last Step() made (robot_time.h): what its robot time was for.
  RequestKind last_request = RequestKind::kNone;
};

}  // namespace nxtmap
