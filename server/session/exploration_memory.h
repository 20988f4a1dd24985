#pragma once
// What an exploration remembers between its requests (docs/algorithms.md "Informative
// sweeps", "Reaching every node"): which nodes were swept and how much the map left unknown
// around them right after, which links the robot drove and which it found blocked and how
// often. The session asks it for the sweep to take at a node and for the next route.

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "common/sweep_spec.h"
#include "server/explore/explore_options.h"
#include "server/explore/search_nodes.h"
#include "server/mapping/occupancy_grid.h"
#include "server/mapping/perception_model.h"
#include "server/session/exploration_plan.h"

namespace nxtmap {

// A route and whether the robot is to take a full sweep where it stands before it sets out.
struct PlannedRoute {
  std::vector<NodeId> nodes;
  bool relocalise_first = false;
};

class ExplorationMemory {
 public:
  explicit ExplorationMemory(int node_count);

  bool Swept(NodeId node) const { return swept_[static_cast<std::size_t>(node)]; }

  // The sweep to take at `node` from `pose` on `best` (the best map): `full` with
  // SweepPolicy::kFull; with kInformative only the readings worth taking (InformativeSweep),
  // and none at a node swept before unless the map there now leaves more unknown than right
  // after that sweep (by more than min_reading_gain_m2).
  SweepSpec SweepAt(NodeId node, const SearchNodes& nodes, const OccupancyGrid& best,
                    const Pose2& pose, const SweepSpec& full, const SonarOptions& sonar,
                    const ExploreOptions& explore) const;
  // `node` was swept; `best` is the best map after the sweep.
  void NoteSwept(NodeId node, const SearchNodes& nodes, const OccupancyGrid& best,
                 const SweepSpec& full, const SonarOptions& sonar, const ExploreOptions& explore);

  // The link a-b was found blocked (and removed from the nodes): set aside to be tried again
  // while it has been blocked fewer than explore.link_tries times.
  void NoteBlocked(NodeId a, NodeId b, int link_tries);
  // The robot drove the link a-b to its end.
  void NoteDriven(NodeId a, NodeId b);
  // NextRoute(plan); when it is empty and explore.link_tries is above 1, the links set aside
  // that the map shows no wall across are restored in `nodes` (the nodes `plan` reads) and
  // it is asked again if they open at least explore.retry_min_nodes free unexplored nodes;
  // of them only the links the new route drives stay restored. When that is empty too, the
  // same with the links the robot drove before and were removed for good since, each at
  // most link_tries times; a route over one of them asks for a relocalising sweep first.
  PlannedRoute Route(SearchNodes& nodes, const PlanInputs& plan);

 private:
  std::vector<bool> swept_;
  std::vector<double> unknown_after_sweep_m2_;
  std::map<std::pair<NodeId, NodeId>, int> link_blocks_;  // (lower id, higher id): blocks
  std::vector<std::pair<NodeId, NodeId>> set_aside_;
  std::set<std::pair<NodeId, NodeId>> driven_;
  std::map<std::pair<NodeId, NodeId>, int> rescues_;
};

}  // namespace nxtmap
