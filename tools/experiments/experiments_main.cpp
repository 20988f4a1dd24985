// nxtmap-experiments: runs headless simulated sessions (server/app/run/session_runner.h) on
// the built-in arenas over several seeds and tabulates, per arena and overall, the mean and
// standard deviation of the path errors (filter versus odometry alone), the map scores
// (filter map versus odometry-only map) and the time per sweep. Every run's outputs are
// kept in --out/ARENA-seedN/; the table goes to stdout, --out/results.md and results.json.
// Exit codes (common/exit_codes.h, docs/exit_codes.md): 0 every run finished; 2 bad command
// line or config (or an earlier run's folder without --overwrite); 3 a session's robot could
// not be started; 5 a run did not finish, or its outputs could not be written.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "common/exit_codes.h"
#include "common/world/arenas.h"
#include "common/world/world.h"
#include "server/app/run/session_runner.h"
#include "server/session/unexplored_counts.h"
#include "tools/experiments/reachable_nodes.h"

namespace {

// The simulated robot's body (sim.radius_m's default, server/app/README.md).
constexpr double kRobotRadiusM = 0.08;

// Adds to `m` how many of its search nodes a disc of `radius_m` can reach in `world` from
// the start (reachable_nodes.h), how many of those the robot explored, and how many more the
// frontier left "known without a visit" (its map knows their surroundings: a sweep there
// would add nothing; metrics.json nodes[].left).
void AddReachable(const nxtmap::world::World& world, double radius_m, nlohmann::json& m) {
  std::vector<nxtmap::Vec2> positions;
  std::vector<bool> explored;
  std::vector<bool> known;
  for (const auto& n : m.value("nodes", nlohmann::json::array())) {
    positions.push_back({n.at("x").get<double>(), n.at("y").get<double>()});
    explored.push_back(n.at("explored").get<bool>());
    known.push_back(n.value("left", "") == nxtmap::ToString(nxtmap::NodeLeft::kKnownUnvisited));
  }
  // The grid's spacing: the least distance between two nodes.
  double spacing = 0.0;
  for (std::size_t i = 1; i < positions.size(); ++i) {
    const double d = nxtmap::Norm(positions[i] - positions[0]);
    if (d > 1e-9 && (spacing == 0.0 || d < spacing)) spacing = d;
  }
  const std::vector<bool> reachable =
      nxtmap::experiments::ReachableNodes(world, positions, spacing, radius_m);
  int count = 0, both = 0, seen = 0;
  for (std::size_t i = 0; i < reachable.size(); ++i) {
    count += reachable[i] ? 1 : 0;
    both += reachable[i] && explored[i] ? 1 : 0;
    seen += reachable[i] && known[i] ? 1 : 0;
  }
  m["nodes_reachable"] = count;
  m["reachable_explored"] = both;
  m["reachable_known"] = seen;
}

struct Stat {
  std::vector<double> v;
  void Add(double x) { v.push_back(x); }
  double Mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  double Sd() const {  // sample standard deviation
    if (v.size() < 2) return 0.0;
    const double m = Mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  }
  std::string Format(const char* fmt = "%.3f") const {
    char a[32], b[32];
    std::snprintf(a, sizeof a, fmt, Mean());
    std::snprintf(b, sizeof b, fmt, Sd());
    return std::string(a) + " ± " + b;
  }
};

// The columns of the table, read from each run's metrics.json.
const std::vector<std::pair<std::string, std::string>> kColumns = {
    {"filter path RMS m", "/scores/filter/path_rms_m"},
    {"odometry path RMS m", "/scores/odometry_only/path_rms_m"},
    {"filter heading RMS rad", "/scores/filter/heading_rms_rad"},
    {"odometry heading RMS rad", "/scores/odometry_only/heading_rms_rad"},
    {"filter occ. precision", "/scores/filter/occupied_precision"},
    {"odometry occ. precision", "/scores/odometry_only/occupied_precision"},
    {"filter occ. recall", "/scores/filter/occupied_recall"},
    {"odometry occ. recall", "/scores/odometry_only/occupied_recall"},
    {"filter free accuracy", "/scores/filter/free_accuracy"},
    {"odometry free accuracy", "/scores/odometry_only/free_accuracy"},
    {"filter coverage", "/scores/filter/coverage"},
    {"odometry coverage", "/scores/odometry_only/coverage"},
    {"filter occupied cells", "/scores/filter/occupied_cells"},
    {"filter free cells", "/scores/filter/free_cells"},
    {"nodes explored", "/nodes_explored"},
    {"nodes reachable", "/nodes_reachable"},
    {"reachable explored", "/reachable_explored"},
    {"reachable known without a visit", "/reachable_known"},
    {"sweeps", "/sweeps"},
    {"revisit sweeps", "/revisit_sweeps"},
    {"partial sweeps", "/partial_sweeps"},
    {"skipped sweeps", "/skipped_sweeps"},
    {"blocked moves", "/blocked_moves"},
    {"robot time s", "/robot_time_s"},
    {"robot s sweeps", "/robot_time_by_kind_s/sweeps"},
    {"robot s revisit sweeps", "/robot_time_by_kind_s/revisit_sweeps"},
    {"robot s moves", "/robot_time_by_kind_s/moves"},
    {"robot s blocked moves", "/robot_time_by_kind_s/blocked_moves"},
    {"robot s back-offs", "/robot_time_by_kind_s/back_offs"},
    {"wall s / sweep", "/wall_time_per_sweep_s"},
    {"CPU s / sweep", "/cpu_time_per_sweep_s"},
};

const std::string kDifference = "filter - odometry path RMS m";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> arenas = nxtmap::world::BuiltInArenaNames();
  int seeds = 5;
  int particles = 0;
  double radius = kRobotRadiusM;
  std::string config, out = "out/experiments";
  CLI::App app{
      "nxtmap-experiments: simulated sessions on the built-in arenas over several seeds; "
      "a table of the filter's path error and map scores beside odometry alone's "
      "(mean ± sample standard deviation).\n\n" +
      nxtmap::exit_code::ExitCodesHelp(
          {{"0", "every run finished"},
           {"2",
            "bad command line or config, or a run's folder holds an earlier session "
            "(give --overwrite); nothing ran from there on"},
           {"3", "a session's simulated robot could not be started"},
           {"5",
            "a run did not finish (the table counts it), or a session's outputs could not "
            "be written"},
           {"128+N", "killed by signal N"}})};
  app.add_option("--arenas", arenas, "Arenas (built-in names or world files)")
      ->capture_default_str();
  app.add_option("--seeds", seeds, "Seeds 1..N per arena")->capture_default_str();
  app.add_option("--particles", particles, "Maps per session (default: the config's, 100)");
  app.add_option("--radius", radius,
                 "The robot's body radius (m) for counting the reachable nodes (sim.radius_m)")
      ->capture_default_str();
  app.add_option("--config", config, "Session config for every run (default: built-in defaults)");
  bool overwrite = false;
  app.add_option("--out", out, "Output folder")->capture_default_str();
  app.add_flag("--overwrite", overwrite,
               "Replace the sessions of an earlier run in --out (each session's folder is "
               "refused otherwise)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "nxtmap-experiments: " << e.what() << "\n(see nxtmap-experiments --help)\n";
    return nxtmap::exit_code::kBadInput;
  }

  std::map<std::string, std::map<std::string, Stat>> per_arena;
  std::map<std::string, Stat> overall;
  nlohmann::json runs = nlohmann::json::array();
  int failures = 0;
  int filter_better = 0;
  for (const std::string& arena : arenas) {
    for (int seed = 1; seed <= seeds; ++seed) {
      nxtmap::app::RunOptions o;
      o.robot = "sim:" + arena;
      o.config_path = config;
      o.seed = static_cast<std::uint64_t>(seed);
      if (particles > 0) o.particles = particles;
      const std::string name = std::filesystem::path(arena).stem().string();
      o.out_dir = out + "/" + name + "-seed" + std::to_string(seed);
      o.overwrite = overwrite;
      nxtmap::app::SessionRunner runner(o);
      nxtmap::Result<nxtmap::app::RunSummary> r = runner.Run();
      if (!r.ok()) {
        std::cerr << "nxtmap-experiments: " << arena << " seed " << seed << ": "
                  << r.error().message << "\n";
        return nxtmap::app::ExitCodeFor(runner.start_failure());
      }
      nlohmann::json m = r->metrics;
      if (const nxtmap::Result<nxtmap::world::World> w = nxtmap::world::LoadWorld(arena); w.ok()) {
        AddReachable(*w, radius, m);
      }
      const bool finished = r->end == nxtmap::app::RunEnd::kFinished;
      failures += finished ? 0 : 1;
      std::fprintf(
          stderr,
          "%-14s seed %d: %-8s nodes %d/%d (reachable %d, of them explored %d) sweeps %d robot "
          "%.0f s  path RMS filter %.3f odometry %.3f\n",
          name.c_str(), seed, nxtmap::app::ToString(r->end), r->counters.nodes_explored,
          r->counters.nodes_total, m.value("nodes_reachable", 0), m.value("reachable_explored", 0),
          r->counters.sweeps, r->robot_time_s,
          m.value(nlohmann::json::json_pointer("/scores/filter/path_rms_m"), 0.0),
          m.value(nlohmann::json::json_pointer("/scores/odometry_only/path_rms_m"), 0.0));
      nlohmann::json row = {
          {"arena", name}, {"seed", seed}, {"end", nxtmap::app::ToString(r->end)}};
      // The paired difference: the same arena, seed and route, with and without the filter.
      const nlohmann::json::json_pointer filter_rms("/scores/filter/path_rms_m");
      const nlohmann::json::json_pointer odometry_rms("/scores/odometry_only/path_rms_m");
      if (m.contains(filter_rms) && m.contains(odometry_rms)) {
        const double d = m.at(filter_rms).get<double>() - m.at(odometry_rms).get<double>();
        row[kDifference] = d;
        per_arena[name][kDifference].Add(d);
        overall[kDifference].Add(d);
        filter_better += d < 0 ? 1 : 0;
      }
      for (const auto& [label, pointer] : kColumns) {
        const nlohmann::json::json_pointer p(pointer);
        if (!m.contains(p)) continue;
        const double v = m.at(p).get<double>();
        row[label] = v;
        per_arena[name][label].Add(v);
        overall[label].Add(v);
      }
      runs.push_back(row);
    }
  }

  std::ostringstream md;
  md << "| arena | runs finished | " << kDifference << " |";
  for (const auto& [label, pointer] : kColumns) md << " " << label << " |";
  md << "\n|---|---|---|";
  for (std::size_t i = 0; i < kColumns.size(); ++i) md << "---|";
  md << "\n";
  const auto row = [&](const std::string& name, std::map<std::string, Stat>& stats, int finished,
                       int total) {
    md << "| " << name << " | " << finished << "/" << total << " | "
       << stats[kDifference].Format("%.4f") << " |";
    for (const auto& [label, pointer] : kColumns) md << " " << stats[label].Format() << " |";
    md << "\n";
  };
  int total_finished = 0;
  for (const auto& [name, stats] : per_arena) {
    int finished = 0, total = 0;
    for (const auto& r : runs) {
      if (r["arena"] == name) {
        ++total;
        finished += r["end"] == "finished" ? 1 : 0;
      }
    }
    total_finished += finished;
    row(name, per_arena[name], finished, total);
  }
  row("all", overall, total_finished, static_cast<int>(runs.size()));
  std::filesystem::create_directories(out);
  std::ofstream(out + "/results.md") << md.str();
  std::ofstream(out + "/results.json") << nlohmann::json{{"runs", runs}}.dump(2) << "\n";
  std::cout << md.str();
  std::printf(
      "\nfilter path RMS %s m vs odometry %s m over %zu runs (paired difference %s m; the "
      "filter better in %d runs); %d not finished\n",
      overall["filter path RMS m"].Format("%.4f").c_str(),
      overall["odometry path RMS m"].Format("%.4f").c_str(), runs.size(),
      overall[kDifference].Format("%.4f").c_str(), filter_better, failures);
  return failures == 0 ? nxtmap::exit_code::kOk : nxtmap::exit_code::kFailed;
}
