#include "server/session/exploration_memory.h"

#include <algorithm>

#include "server/explore/nearest_route.h"
#include "server/session/occupied_near.h"
#include "server/session/informative_sweep.h"

namespace nxtmap {

ExplorationMemory::ExplorationMemory(int node_count)
    : swept_(static_cast<std::size_t>(node_count), false),
      unknown_after_sweep_m2_(static_cast<std::size_t>(node_count), 0.0) {}

SweepSpec ExplorationMemory::SweepAt(NodeId node, const SearchNodes& nodes,
                                     const OccupancyGrid& best, const Pose2& pose,
                                     const SweepSpec& full, const SonarOptions& sonar,
                                     const ExploreOptions& explore) const {
  if (explore.sweeps == SweepPolicy::kFull) return full;  // seed Figure 4.2
  const std::size_t i = static_cast<std::size_t>(node);
  // A node is swept again only when the map there has lost what its last sweep gave it
  // (the best map is now another, say).
  if (swept_[i] && UnknownAround(best, nodes.node(node).position, full, sonar) <=
                       unknown_after_sweep_m2_[i] + explore.min_reading_gain_m2) {
    return {0, full.step_rad};
  }
  return InformativeSweep(best, pose, full, sonar, explore.min_reading_gain_m2);
}

void ExplorationMemory::NoteSwept(NodeId node, const SearchNodes& nodes, const OccupancyGrid& best,
                                  const SweepSpec& full, const SonarOptions& sonar,
                                  const ExploreOptions& explore) {
  const std::size_t i = static_cast<std::size_t>(node);
  swept_[i] = true;
  if (explore.sweeps == SweepPolicy::kInformative) {
    unknown_after_sweep_m2_[i] = UnknownAround(best, nodes.node(node).position, full, sonar);
  }
}

void ExplorationMemory::NoteBlocked(NodeId a, NodeId b, int link_tries) {
  const std::pair<NodeId, NodeId> link = std::minmax(a, b);
  if (++link_blocks_[link] < link_tries) set_aside_.push_back(link);
}

void ExplorationMemory::NoteDriven(NodeId a, NodeId b) { driven_.insert(std::minmax(a, b)); }

namespace {

using Link = std::pair<NodeId, NodeId>;  // (lower id, higher id)

// How many unexplored nodes the map shows free a route over free or explored nodes could
// reach from plan.current. Unknown ground does not count: beyond an outer wall everything
// is unknown, and that is not a room worth a second try.
int OpenUnexplored(const SearchNodes& nodes, const PlanInputs& plan,
                   const std::vector<NodeGround>& ground) {
  std::vector<bool> passable(static_cast<std::size_t>(nodes.size()));
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    passable[i] = nodes.IsExplored(id) || ground[i] == NodeGround::kFree;
  }
  const std::vector<bool> reached = ReachableNodes(nodes, plan.current, passable);
  int count = 0;
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    count += reached[i] && passable[i] && !nodes.IsExplored(id) ? 1 : 0;
  }
  return count;
}

struct Retry {
  std::vector<NodeId> route;
  std::vector<Link> kept;  // of the links tried, those the route drives: left restored
  std::vector<Link> left;  // the others, removed again
};

// The links of `links` that the map shows no wall across (a node beyond an outer wall the
// sonar's missed echoes made look free is not tried again; a doorway grazed at a jamb is)
// are restored and a route is asked for if they open at least explore.retry_min_nodes free
// unexplored nodes more than `open_before`; of them only those the route drives stay
// restored, so that a retry costs one trip, not a tour of every link blocked.
Retry TryLinks(SearchNodes& nodes, const PlanInputs& plan, const std::vector<NodeGround>& ground,
               int open_before, const std::vector<Link>& links) {
  for (const auto& [a, b] : links) {
    if (!OccupiedNear(plan.map, nodes.node(a).position, nodes.node(b).position,
                      plan.explore.clearance_m)) {
      nodes.RestoreConnection(a, b);
    }
  }
  Retry retry;
  if (OpenUnexplored(nodes, plan, ground) - open_before >= plan.explore.retry_min_nodes) {
    retry.route = NextRoute(plan);
  }
  std::vector<Link> on_route;
  NodeId from = plan.current;
  for (NodeId to : retry.route) {
    on_route.push_back(std::minmax(from, to));
    from = to;
  }
  for (const Link& link : links) {
    if (std::find(on_route.begin(), on_route.end(), link) != on_route.end()) {
      retry.kept.push_back(link);
    } else {
      nodes.RemoveConnection(link.first, link.second);
      retry.left.push_back(link);
    }
  }
  return retry;
}

}  // namespace

// docs/algorithms.md "Reaching every node".
PlannedRoute ExplorationMemory::Route(SearchNodes& nodes, const PlanInputs& plan) {
  std::vector<NodeId> route = NextRoute(plan);
  const bool rescues = plan.explore.link_tries > 1 && !driven_.empty();
  if (!route.empty() || (set_aside_.empty() && !rescues)) return {route};
  const std::vector<NodeGround> ground = GroundAtNodes(nodes, plan.map, plan.explore.clearance_m);
  const int open_before = OpenUnexplored(nodes, plan, ground);
  // Nothing is left to reach without the links set aside: they are tried again when they
  // lead on to a part of the area the map shows free (a room behind a doorway), not to a
  // node or two in a corner.
  if (!set_aside_.empty()) {
    Retry aside = TryLinks(nodes, plan, ground, open_before, set_aside_);
    set_aside_ = std::move(aside.left);
    if (!aside.route.empty() || !rescues) return {aside.route};
  }
  // Then the links the robot drove before and were removed for good since: a doorway it
  // came through is a known route, and blocks there mean the robot's pose had drifted (a
  // retry from the same pose is blocked the same way), so the robot sweeps where it stands
  // before it sets out again. Each is rescued link_tries times at most.
  std::vector<Link> rescuable;
  for (const Link& link : driven_) {
    const auto rescued = rescues_.find(link);
    const int times = rescued == rescues_.end() ? 0 : rescued->second;
    if (!nodes.Connected(link.first, link.second) && times < plan.explore.link_tries) {
      rescuable.push_back(link);
    }
  }
  if (rescuable.empty()) return {route};
  Retry rescue = TryLinks(nodes, plan, ground, open_before, rescuable);
  for (const Link& link : rescue.kept) ++rescues_[link];
  const bool relocalise = !rescue.route.empty();
  return {std::move(rescue.route), relocalise};
}

}  // namespace nxtmap
