// nxtmap-eval: scores any ROS map_server map against a simulated world (server/app/
// map_scores.h has the definitions; --help repeats them). Prints the scores and writes
// them as JSON. Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 scored; 2 bad
// command line or unreadable input (a map outside ros_map.h's bounds included); 5 the scores
// could not be written.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/exit_codes.h"
#include "common/world/arenas.h"
#include "common/world/world.h"
#include "server/app/eval/map_scores.h"
#include "server/app/formats/ros_map.h"
#include "server/app/formats/trajectory_csv.h"

namespace {

constexpr const char* kDefinitions =
    "Definitions (tau = --tolerance, the sonar's error margin; R = --range, its reliable range):\n"
    "  viewpoints       the true positions of the trajectory's rows (true_x, true_y); without a\n"
    "                   trajectory, or without truth in it, every map cell counts as seen and\n"
    "                   every surface inside the map's area as visible.\n"
    "  seen cells       cells whose centre is within R of a viewpoint with a clear line of\n"
    "                   sight (no surface in between): what a sweep could have measured.\n"
    "  visible surface  points every half cell along every surface boundary (walls included),\n"
    "                   inside the map's area, within R of a viewpoint with a clear line of "
    "sight.\n"
    "  occupied precision  occupied cells whose centre is within tau of a surface, or inside a\n"
    "                   solid obstacle or outside the walls, / all occupied cells.\n"
    "  occupied recall  visible surface points with an occupied cell centre within tau / all\n"
    "                   visible surface points.\n"
    "  free accuracy    free cells whose centre is in free space (inside the walls, not inside\n"
    "                   an obstacle, more than half a cell from any surface) / all free cells.\n"
    "  coverage         seen cells the map knows (free or occupied) / all seen cells.\n"
    "  path RMS         sqrt(mean squared distance) between the estimated (est_x, est_y) and\n"
    "                   the true positions, and between the odometry (odom_x, odom_y) and the\n"
    "                   true positions, over the rows with truth; the same for headings (rad).\n"
    "The map is read as map_server does (trinary, its YAML's thresholds and negate); its frame\n"
    "must be the world's (nxtmap-server's simulated runs write it so).";

}  // namespace

int main(int argc, char** argv) {
  std::string world_spec, map_path, trajectory_path, json_path;
  nxtmap::app::ScoreOptions options;
  CLI::App app{std::string("nxtmap-eval: scores a ROS map_server map (ours or anyone's) against "
                           "a simulated world, and the estimated and odometry paths of a "
                           "trajectory.csv against its truth.\n\n") +
               kDefinitions + "\n\n" +
               nxtmap::exit_code::ExitCodesHelp(
                   {{"0", "scored"},
                    {"2",
                     "bad command line, or an unreadable world, map or trajectory (a map's "
                     "resolution outside [0.001, 100] m, an image over 20000 pixels a side "
                     "or 100000000 in all, or larger than its file)"},
                    {"5", "the scores could not be written"}})};
  app.add_option("--world", world_spec,
                 "The world: a built-in arena name, sim:NAME, or a world file")
      ->required();
  app.add_option("--map", map_path, "The map's YAML (map_server format)")->required();
  app.add_option("--trajectory", trajectory_path,
                 "trajectory.csv of the session (viewpoints and path errors); optional");
  app.add_option("--json", json_path,
                 "Where to write the scores as JSON (default: scores.json beside the map)");
  app.add_option("--tolerance", options.tolerance_m, "tau, metres")->capture_default_str();
  app.add_option("--range", options.sonar_range_m, "R, metres")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-eval: " << e.what() << "\n(see nxtmap-eval --help)\n";
    return nxtmap::exit_code::kBadInput;
  }
  if (!(options.tolerance_m > 0) || !(options.sonar_range_m > 0)) {
    std::cerr << "nxtmap-eval: --tolerance and --range must be > 0\n";
    return nxtmap::exit_code::kBadInput;
  }
  nxtmap::Result<nxtmap::world::World> world = nxtmap::world::LoadWorld(world_spec);
  if (!world.ok()) {
    std::cerr << "nxtmap-eval: --world: " << world.error().message << "\n";
    return nxtmap::exit_code::kBadInput;
  }
  nxtmap::Result<nxtmap::app::RosMap> map = nxtmap::app::ReadRosMap(map_path);
  if (!map.ok()) {
    std::cerr << "nxtmap-eval: --map: " << map.error().message << "\n";
    return nxtmap::exit_code::kBadInput;
  }
  std::vector<nxtmap::app::TrajectoryRow> rows;
  if (!trajectory_path.empty()) {
    auto read = nxtmap::app::ReadTrajectory(trajectory_path);
    if (!read.ok()) {
      std::cerr << "nxtmap-eval: --trajectory: " << read.error().message << "\n";
      return nxtmap::exit_code::kBadInput;
    }
    rows = std::move(read).value();
  }
  const nxtmap::app::MapScores s =
      nxtmap::app::ScoreMap(*world, *map, nxtmap::app::Viewpoints(rows), options);
  nlohmann::json j = nxtmap::app::ToJson(s);
  j["world"] = world->name;
  j["map"] = map_path;
  j["tolerance_m"] = options.tolerance_m;
  j["range_m"] = options.sonar_range_m;
  j["viewpoints"] = nxtmap::app::Viewpoints(rows).size();
  std::printf("world %s, map %s (%dx%d cells of %.3f m)\n", world->name.c_str(), map_path.c_str(),
              map->width(), map->height(), map->resolution_m());
  std::printf("occupied precision %.3f  (%d occupied cells)\n", s.occupied_precision,
              s.occupied_cells);
  std::printf("occupied recall    %.3f  (%d visible surface points)\n", s.occupied_recall,
              s.visible_surface_points);
  std::printf("free accuracy      %.3f  (%d free cells)\n", s.free_accuracy, s.free_cells);
  std::printf("coverage           %.3f  (%d seen cells)\n", s.coverage, s.seen_cells);
  if (const auto path = nxtmap::app::ScorePath(rows)) {
    j["path"] = {{"rows_with_truth", path->rows_with_truth},
                 {"estimate_rms_m", path->estimate_rms_m},
                 {"odometry_rms_m", path->odometry_rms_m},
                 {"estimate_heading_rms_rad", path->estimate_heading_rms_rad},
                 {"odometry_heading_rms_rad", path->odometry_heading_rms_rad}};
    std::printf("path RMS: estimate %.4f m, odometry %.4f m (headings %.4f, %.4f rad; %d rows)\n",
                path->estimate_rms_m, path->odometry_rms_m, path->estimate_heading_rms_rad,
                path->odometry_heading_rms_rad, path->rows_with_truth);
  } else {
    j["path"] = nullptr;
  }
  if (json_path.empty()) {
    const auto slash = map_path.find_last_of('/');
    json_path = (slash == std::string::npos ? std::string() : map_path.substr(0, slash + 1)) +
                "scores.json";
  }
  std::ofstream out(json_path);
  out << j.dump(2) << "\n";
  if (!out) {
    std::cerr << "nxtmap-eval: cannot write " << json_path << "\n";
    return nxtmap::exit_code::kFailed;
  }
  std::printf("scores written to %s\n", json_path.c_str());
  return nxtmap::exit_code::kOk;
}
