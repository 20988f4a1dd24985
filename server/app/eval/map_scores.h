#pragma once
// Scores of a trinary map against a simulated world's truth (nxtmap-eval, metrics.json).
// Definitions (also in nxtmap-eval --help and server/app/README.md, "Scoring"); tolerance
// tau = the sonar's error margin (0.05 m), R = the sonar's reliable range (0.5 m):
// - viewpoints: the true positions of the path (trajectory.csv's true_x, true_y); when
//   the path has no truth, every cell of the map counts as seen and every surface inside
//   the map's area as visible.
// - seen cells: cells whose centre lies within R of a viewpoint with a clear line of sight
//   (no surface in between): what a sweep could have measured.
// - visible surface points: points every half cell along every surface boundary (walls
//   included) within R of a viewpoint with a clear line of sight, inside the map's area.
// - occupied precision: occupied cells whose centre lies within tau of a surface or inside
//   a solid obstacle / all occupied cells.
// - occupied recall: visible surface points with an occupied cell centre within tau /
//   all visible surface points.
// - free accuracy: free cells whose centre is in free space (inside the walled area, not
//   inside a solid obstacle, more than half a cell from any surface) / all free cells.
// - coverage: seen cells that the map knows (free or occupied) / all seen cells.
// - path RMS: sqrt(mean |p - p_true|^2) over the rows with truth, of the estimated and of
//   the odometry positions (and the same for headings, in radians).

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

#include "common/world/world.h"
#include "server/app/formats/ros_map.h"
#include "server/app/formats/trajectory_csv.h"

namespace nxtmap::app {

struct ScoreOptions {
  double tolerance_m = 0.05;   // tau: the sonar's error margin (seed 3.2)
  double sonar_range_m = 0.5;  // R: the sonar's reliable range (seed 3.2)
};

struct MapScores {
  double occupied_precision = 0.0;
  double occupied_recall = 0.0;
  double free_accuracy = 0.0;
  double coverage = 0.0;
  int occupied_cells = 0;
  int free_cells = 0;
  int seen_cells = 0;
  int visible_surface_points = 0;
};

struct PathScores {
  int rows_with_truth = 0;
  double estimate_rms_m = 0.0;
  double odometry_rms_m = 0.0;
  double estimate_heading_rms_rad = 0.0;
  double odometry_heading_rms_rad = 0.0;
};

// The true positions of the rows that have truth.
std::vector<Vec2> Viewpoints(const std::vector<TrajectoryRow>& rows);

MapScores ScoreMap(const world::World& world, const RosMap& map, const std::vector<Vec2>& viewpoints,
                   const ScoreOptions& options = {});

// nullopt when no row has truth.
std::optional<PathScores> ScorePath(const std::vector<TrajectoryRow>& rows);

// The scores as metrics.json and nxtmap-eval write them (server/app/README.md).
nlohmann::json ToJson(const MapScores& scores);

}  // namespace nxtmap::app
