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
};

struct ExploreOptions {
  // The mapped area (seed 3.3: "simply defined by the width and height of a rectangle").
  AreaRect area;
  // Minimum distance between a search node and the edge of `area` (seed 3.3, Figure 3.7a):
  // the exploration region is `area` shrunk by this on every side (1.6 - 2 * 0.5 = 0.6 m).
  double border_m = 0.5;
  // Distance between neighbouring search nodes. The seed does not print its value; 0.3 m
  // is the move its motion harness sampled (seed 3.2, Figure 3.4) and gives the 3 x 3
  // grid that covers the 0.6 m region edge to edge.
  double spacing_m = 0.3;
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

// Ok when `options` can place nodes; otherwise kInvalidArgument saying what is wrong
// ("spacing_m must be > 0").
// The config loader reports it with the key path; SearchNodes checks it.
Status ValidateExploreOptions(const ExploreOptions& options);

}  // namespace nxtmap
