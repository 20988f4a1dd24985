#include "server/session/exploration_plan.h"

#include "server/explore/nearest_route.h"
#include "server/explore/route_planner.h"
#include "server/session/informative_sweep.h"
#include "server/session/occupied_near.h"

namespace nxtmap {
namespace {

NodeGround GroundAt(const OccupancyGrid& map, Vec2 p, double clearance_m) {
  const GridGeometry& g = map.geometry();
  const CellIndex centre = g.WorldToCell(p);
  if (!g.Contains(centre)) return NodeGround::kUnknown;
  // clearance_m 0: the map is not asked whether the node is inside an obstacle.
  if (clearance_m > 0.0 && OccupiedNear(map, p, p, clearance_m)) return NodeGround::kOccupied;
  return map.LogOdds(centre) < -kKnownLogOdds ? NodeGround::kFree : NodeGround::kUnknown;
}

// Whether a full sweep at `id` would still see unknown space worth a reading.
bool Informative(const PlanInputs& in, NodeId id) {
  const Vec2 p = in.nodes.node(id).position;
  return InformativeSweep(in.map, MakePose(p.x, p.y, 0.0), in.sweep, in.sonar,
                          in.explore.min_reading_gain_m2)
             .count > 0;
}

// Per node: a target of the strategy, and a node a route may pass through.
struct Masks {
  std::vector<bool> target;
  std::vector<bool> passable;
};

Masks MasksFor(const PlanInputs& in, const std::vector<NodeGround>& ground) {
  const std::size_t n = static_cast<std::size_t>(in.nodes.size());
  Masks m{std::vector<bool>(n, false), std::vector<bool>(n, false)};
  for (NodeId id = 0; id < in.nodes.size(); ++id) {
    const std::size_t i = static_cast<std::size_t>(id);
    const bool explored = in.nodes.IsExplored(id);
    if (in.explore.strategy == ExploreStrategy::kFrontier) {
      // Through any node the map does not show occupied: known free ground between nodes
      // 0.4 m apart runs diagonally as often as not; a blocked link is found and removed.
      m.passable[i] = explored || ground[i] != NodeGround::kOccupied;
      // A node not yet seen free is a target too when it neighbours a node the robot has
      // been at: the frontier lies between them (a doorway the sonar has not looked through).
      bool beside_explored = false;
      for (NodeId n : in.nodes.ConnectedNodes(id)) beside_explored |= in.nodes.IsExplored(n);
      m.target[i] = !explored && ground[i] != NodeGround::kOccupied &&
                    (ground[i] == NodeGround::kFree || beside_explored) && Informative(in, id);
    } else {
      // Every node in turn: a route may pass anywhere the links allow (a map whose pose went
      // wrong shows walls where there are none, and would cut rooms off).
      m.passable[i] = true;
      m.target[i] = !explored && ground[i] != NodeGround::kOccupied;
    }
  }
  return m;
}

bool SeedRoutes(const ExploreOptions& o) {
  return o.strategy == ExploreStrategy::kSeedBfs && o.route_order == RouteOrder::kBfs;
}

}  // namespace

std::vector<NodeGround> GroundAtNodes(const SearchNodes& nodes, const OccupancyGrid& map,
                                      double clearance_m) {
  std::vector<NodeGround> out;
  out.reserve(static_cast<std::size_t>(nodes.size()));
  for (const SearchNode& n : nodes.nodes()) out.push_back(GroundAt(map, n.position, clearance_m));
  return out;
}

std::vector<NodeId> NextRoute(const PlanInputs& in) {
  if (SeedRoutes(in.explore)) return PlanRoute(in.nodes, in.current);  // seed Algorithm 6
  const Masks m = MasksFor(in, GroundAtNodes(in.nodes, in.map, in.explore.clearance_m));
  RouteRequest request{in.current, in.heading_rad, 0.0, m.target, m.passable};
  // bfs order: every step costs the same and turning nothing, so the fewest hops win.
  if (in.explore.route_order == RouteOrder::kNearest) {
    request.turn_cost_m_per_rad = in.explore.turn_cost_m_per_rad;
  }
  return PlanNearestRoute(in.nodes, request);
}

UnexploredCounts CountUnexplored(const PlanInputs& in) {
  const std::vector<NodeGround> ground = GroundAtNodes(in.nodes, in.map, in.explore.clearance_m);
  const bool seed = SeedRoutes(in.explore);
  const bool frontier = in.explore.strategy == ExploreStrategy::kFrontier;
  // The seed's routes pass through explored nodes only; the others through passable ones.
  std::vector<bool> passable(static_cast<std::size_t>(in.nodes.size()), false);
  if (seed) {
    for (NodeId id = 0; id < in.nodes.size(); ++id) passable[static_cast<std::size_t>(id)] = in.nodes.IsExplored(id);
  } else {
    passable = MasksFor(in, ground).passable;
  }
  const std::vector<bool> reached = ReachableNodes(in.nodes, in.current, passable);
  UnexploredCounts c;
  c.per_node.assign(static_cast<std::size_t>(in.nodes.size()), NodeLeft::kExplored);
  for (NodeId id = 0; id < in.nodes.size(); ++id) {
    if (in.nodes.IsExplored(id) || id == in.current) continue;
    const std::size_t i = static_cast<std::size_t>(id);
    NodeLeft& left = c.per_node[i];
    if (!seed && ground[i] == NodeGround::kOccupied) {
      left = NodeLeft::kInsideObstacle;
    } else if (in.nodes.ConnectedNodes(id).empty()) {
      left = NodeLeft::kEveryLinkBlocked;
    } else if (frontier && ground[i] == NodeGround::kUnknown) {
      left = NodeLeft::kNeverSeen;
    } else if (frontier && reached[i]) {
      left = NodeLeft::kKnownUnvisited;
    } else {
      left = NodeLeft::kCutOff;
    }
  }
  return c;
}

}  // namespace nxtmap
