#pragma once
// Options of the exploration (docs/algorithms.md "Search nodes and routes"; seed 3.3). The
// defaults are the seed's evaluation (seed 5): a 1.6 m x 1.6 m mapped area whose central
// 0.6 m x 0.6 m is explored, so sonar readings (0.5 m reliable range) stay inside the map.

#include "common/result.h"
#include "common/vec2.h"

namespace nxtmap {

// An axis-aligned rectangle given by its centre and size, in the map frame.
struct AreaRect {
  Vec2 centre;           // metres; the centre node sits here and the robot starts here
  double width_m = 1.6;  // along x
  double height_m = 1.6; // along y

  double MinX() const { return centre.x - 0.5 * width_m; }
  double MaxX() const { return centre.x + 0.5 * width_m; }
  double MinY() const { return centre.y - 0.5 * height_m; }
  double MaxY() const { return centre.y + 0.5 * height_m; }

  friend bool operator==(const AreaRect&, const AreaRect&) = default;
};

// Which nodes are targets (docs/algorithms.md "Exploration strategies"): kSeedBfs, every
// search node in turn (seed 3.3); kFrontier, only nodes the map shows free whose sweep would
// still see unknown space, as explore_lite goes to frontiers between known free and unknown.
enum class ExploreStrategy { kSeedBfs, kFrontier };
// How the next target is chosen (docs/algorithms.md "Route order"): kBfs, the fewest hops
// (seed Algorithm 6); kNearest, the least travel and turning (nearest_route.h).
enum class RouteOrder { kBfs, kNearest };
// kFull sweeps every node reached in full (seed 4.3); kInformative sweeps only the readings
// whose expected gain reaches min_reading_gain_m2, or none (docs/algorithms.md
// "Informative sweeps").
enum class SweepPolicy { kFull, kInformative };

struct ExploreOptions {
  // The mapped area (seed 3.3: "simply defined by the width and height of a rectangle").
  // With `auto_area` (explore.area: auto) the area is the whole mapping grid and the
  // nodes the sensor finds free become targets (kFrontier); the loader sets `area`.
  AreaRect area;
  bool auto_area = false;
  // Not the seed's: measured on the built-in arenas and the flat (tools/experiments/README.md
  // "Exploration"), half the robot time for maps as good. The seed's are kSeedBfs, kBfs, kFull.
  ExploreStrategy strategy = ExploreStrategy::kFrontier;
  RouteOrder route_order = RouteOrder::kNearest;
  SweepPolicy sweeps = SweepPolicy::kInformative;
  // kInformative: a reading is taken when the unknown area its cone would see reaches this
  // (m^2; a whole cone out to 0.5 m is 0.087 m^2).
  double min_reading_gain_m2 = 0.005;
  // kNearest: metres of driving a radian of turning costs (the NXT turns 60 deg/s and
  // drives 0.1 m/s: 1 rad is 0.95 s, as long as 0.095 m takes).
  double turn_cost_m_per_rad = 0.1;
  // Except with the seed's routes: how far from a node the map must show no occupied cell
  // for the node to be a target or a waypoint. Less than the body (0.08 m), as the sonar's
  // surface band puts occupied cells in front of a wall the body still clears; more than
  // 0.04 m, which let the flat's sessions drive at nodes 0.075 m from a wall and be blocked
  // (tools/experiments/README.md "Exploration").
  double clearance_m = 0.06;
  // How often a link may be found blocked before it is removed for good (docs/algorithms.md
  // "Reaching every node"). 1 is the seed's (seed 3.3 "Route Traversal"); with more, a
  // blocked link is set aside while the robot can reach a target without it (another
  // neighbour of the node it led to, say) and tried again when nothing else is left: a
  // doorway the robot grazed on its way back out of a room does not end the session there.
  // A link the robot drove before is rescued as often again once gone for good, each time
  // after a sweep where the robot stands.
  int link_tries = 2;
  // With link_tries above 1: the links set aside are tried again only when they lead on to
  // at least this many unexplored nodes a route could not reach without them (a room behind
  // a doorway, not a node in a corner).
  int retry_min_nodes = 3;
  // A move the robot's sonar stopped this close (m) to its node counts as arriving there:
  // the robot's body is over the node, and the obstacle it stopped for lies beyond it. The
  // robot's radius (0.08 m). 0, the seed's: any stop short is a blocked move.
  double arrive_within_m = 0.08;
  // Minimum distance between a search node and the edge of `area` (seed 3.3, Figure 3.7a):
  // the exploration region is `area` shrunk by this on every side (1.6 - 2 * 0.5 = 0.6 m).
  double border_m = 0.5;
  // Distance between neighbouring search nodes. The seed does not print its value; 0.3 m
  // is the move its motion harness sampled (seed 3.2, Figure 3.4) and gives the 3 x 3
  // grid that covers the 0.6 m region edge to edge.
  double spacing_m = 0.3;

  friend bool operator==(const ExploreOptions&, const ExploreOptions&) = default;
};

// `options.area` shrunk by `options.border_m` on every side; may have a negative size
// when the border is too wide (ValidateExploreOptions refuses that).
AreaRect ExplorationRegion(const ExploreOptions& options);

// How many whole spacings fit between the centre and the edge of a region of half width
// `half_extent_m` (SearchNodes places that many nodes on each side of the centre). The
// small slack keeps a node that sits exactly on the edge despite rounding. A double, so
// that any spacing gives a finite count.
double NodesPerHalfSide(double half_extent_m, double spacing_m);
// How many search nodes `options` places (SearchNodes), without placing them.
double SearchNodeCount(const ExploreOptions& options);

// The seed's exploration (seed 3.3, Algorithm 6, 4.3): every node in breadth-first order,
// a full sweep wherever the robot arrives, a blocked link removed at once.
inline ExploreOptions SeedExploration(ExploreOptions o) {
  o.strategy = ExploreStrategy::kSeedBfs;
  o.route_order = RouteOrder::kBfs;
  o.sweeps = SweepPolicy::kFull;
  o.link_tries = 1;
  o.arrive_within_m = 0.0;
  return o;
}

const char* ToString(ExploreStrategy strategy);
const char* ToString(RouteOrder order);
const char* ToString(SweepPolicy policy);

// Ok when `options` can place nodes; otherwise kInvalidArgument saying what is wrong
// ("spacing_m must be > 0").
// The config loader reports it with the key path; SearchNodes checks it.
Status ValidateExploreOptions(const ExploreOptions& options);

}  // namespace nxtmap
