#include "server/session/options_yaml.h"
#include "server/session/presets.h"

#include <gtest/gtest.h>

#include "common/testing/error_of.h"

namespace nxtmap {
namespace {

using test_support::ErrorOf;

SessionOptions Load(const std::string& text) {
  return LoadSessionOptions(ParseYamlText(text, "t.yaml"), "t.yaml");
}

std::string LoadError(const std::string& text) {
  return ErrorOf([&] { (void)Load(text); });
}

// Every field, exactly.
void ExpectSame(const SessionOptions& a, const SessionOptions& b) {
  EXPECT_EQ(a.preset, b.preset);
  EXPECT_EQ(a.mapping.sonar_model, b.mapping.sonar_model);
  EXPECT_EQ(a.mapping.beam, b.mapping.beam);
  EXPECT_EQ(a.mapping.likelihood, b.mapping.likelihood);
  EXPECT_EQ(a.mapping.scan_match, b.mapping.scan_match);
  EXPECT_EQ(a.mapping.sweep_turn_noise, b.mapping.sweep_turn_noise);
  EXPECT_EQ(a.mapping.map_count, b.mapping.map_count);
  EXPECT_EQ(a.mapping.thread_count, b.mapping.thread_count);
  EXPECT_EQ(a.mapping.grid.resolution_m, b.mapping.grid.resolution_m);
  EXPECT_EQ(a.mapping.grid.width_m, b.mapping.grid.width_m);
  EXPECT_EQ(a.mapping.grid.height_m, b.mapping.grid.height_m);
  EXPECT_EQ(a.mapping.motion.a, b.mapping.motion.a);
  EXPECT_EQ(a.mapping.motion.b, b.mapping.motion.b);
  EXPECT_EQ(a.mapping.motion.c, b.mapping.motion.c);
  EXPECT_EQ(a.mapping.motion.d, b.mapping.motion.d);
  EXPECT_EQ(a.mapping.sonar.range_m, b.mapping.sonar.range_m);
  EXPECT_EQ(a.mapping.sonar.half_angle_rad, b.mapping.sonar.half_angle_rad);
  EXPECT_EQ(a.mapping.sonar.error_m, b.mapping.sonar.error_m);
  EXPECT_EQ(a.mapping.sonar.p_max, b.mapping.sonar.p_max);
  EXPECT_EQ(a.mapping.weighting.sigma_m, b.mapping.weighting.sigma_m);
  EXPECT_EQ(a.mapping.resampling.method, b.mapping.resampling.method);
  EXPECT_EQ(a.mapping.resampling.threshold, b.mapping.resampling.threshold);
  EXPECT_EQ(a.mapping.resampling.min_effective_fraction, b.mapping.resampling.min_effective_fraction);
  EXPECT_EQ(a.explore.area.centre, b.explore.area.centre);
  EXPECT_EQ(a.explore.area.width_m, b.explore.area.width_m);
  EXPECT_EQ(a.explore.area.height_m, b.explore.area.height_m);
  EXPECT_EQ(a.explore.border_m, b.explore.border_m);
  EXPECT_EQ(a.explore.spacing_m, b.explore.spacing_m);
  EXPECT_EQ(a.explore.auto_area, b.explore.auto_area);
  EXPECT_EQ(a.explore.strategy, b.explore.strategy);
  EXPECT_EQ(a.explore.route_order, b.explore.route_order);
  EXPECT_EQ(a.explore.sweeps, b.explore.sweeps);
  EXPECT_EQ(a.explore.min_reading_gain_m2, b.explore.min_reading_gain_m2);
  EXPECT_EQ(a.explore.turn_cost_m_per_rad, b.explore.turn_cost_m_per_rad);
  EXPECT_EQ(a.explore.clearance_m, b.explore.clearance_m);
  EXPECT_EQ(a.explore.link_tries, b.explore.link_tries);
  EXPECT_EQ(a.explore.retry_min_nodes, b.explore.retry_min_nodes);
  EXPECT_EQ(a.explore.arrive_within_m, b.explore.arrive_within_m);
  EXPECT_TRUE(a.explore == b.explore);  // and any field added later
  EXPECT_EQ(a.sweep.count, b.sweep.count);
  EXPECT_EQ(a.sweep.step_rad, b.sweep.step_rad);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.max_back_off_attempts, b.max_back_off_attempts);
  EXPECT_EQ(a.synchronise_to, b.synchronise_to);
  EXPECT_EQ(a.start_heading_rad, b.start_heading_rad);
}

TEST(OptionsYamlTest, EmptyDocumentGivesDefaults) {
  const SessionOptions preset = PresetOptions(Preset::kDefault);
  ExpectSame(Load(""), preset);
  ExpectSame(Load("mapping: {}\nexplore:\nsession: {}\n"), preset);
  EXPECT_EQ(Load("").preset, Preset::kDefault);
  EXPECT_EQ(Load("").mapping.sonar_model, SonarModelKind::kBeam);
}

TEST(OptionsYamlTest, TheSeedPresetIsTheSeedsAlgorithmsAndKeysApplyOnTop) {
  const SessionOptions seed = Load("preset: seed\n");
  ExpectSame(seed, PresetOptions(Preset::kSeed));
  EXPECT_EQ(seed.explore.strategy, ExploreStrategy::kSeedBfs);
  EXPECT_EQ(seed.explore.route_order, RouteOrder::kBfs);
  EXPECT_EQ(seed.explore.sweeps, SweepPolicy::kFull);
  EXPECT_EQ(seed.explore.link_tries, 1);        // a blocked link is removed at once
  EXPECT_EQ(seed.explore.arrive_within_m, 0.0);  // any stop short is a blocked move
  EXPECT_EQ(seed.preset, Preset::kSeed);
  EXPECT_EQ(seed.mapping.sonar_model, SonarModelKind::kSeedCone);
  EXPECT_EQ(seed.mapping.sweep_turn_noise, 0.0);
  const SessionOptions tuned = Load("preset: seed\nmapping:\n  model: beam\n  beam: {band_sigmas: 1.5}\n");
  EXPECT_EQ(tuned.mapping.sonar_model, SonarModelKind::kBeam);
  EXPECT_EQ(tuned.mapping.beam.band_sigmas, 1.5);
  EXPECT_EQ(tuned.synchronise_to, SynchroniseTo::kBestMap);  // still the seed's
  // Written and read back: the same options, the preset named.
  const SessionOptions again = Load(SessionOptionsToYaml(tuned));
  ExpectSame(again, tuned);
  EXPECT_EQ(again.preset, Preset::kSeed);
  EXPECT_EQ(again.mapping.beam, tuned.mapping.beam);
  EXPECT_EQ(again.mapping.likelihood, tuned.mapping.likelihood);
  EXPECT_EQ(again.mapping.scan_match, tuned.mapping.scan_match);
}

TEST(OptionsYamlTest, BadPresetAndBeamValuesNameTheKey) {
  EXPECT_NE(LoadError("preset: fancy\n").find("preset: must be seed or default, got 'fancy'"), std::string::npos);
  EXPECT_NE(LoadError("mapping: {model: sonar}\n").find("mapping.model: must be seed_cone or beam"), std::string::npos);
  EXPECT_NE(LoadError("mapping: {beam: {reliable_range_m: 3}}\n").find("mapping.beam.reliable_range_m: must not exceed max_range_m"), std::string::npos);
  EXPECT_NE(LoadError("mapping: {likelihood: {temper: -1}}\n").find("mapping.likelihood.temper"), std::string::npos);
  EXPECT_NE(LoadError("mapping: {scan_match: {enabled: maybe}}\n").find("mapping.scan_match.enabled"), std::string::npos);
}

TEST(OptionsYamlTest, DefaultConfigFileGivesTheDefaults) {
  const std::string path = std::string(NXTMAP_SESSION_SOURCE_DIR) + "/default_config.yaml";
  const YAML::Node root = LoadYamlFile(path);
  ExpectSame(LoadSessionOptions(root, path), PresetOptions(Preset::kDefault));
  EXPECT_EQ(LoadSessionOptions(root, path).mapping.beam, BeamModelOptions{});
  // And it names every key the writer writes: the same key set, recursively.
  const YAML::Node written = ParseYamlText(SessionOptionsToYaml(PresetOptions(Preset::kDefault)), "written");
  std::function<void(const YAML::Node&, const YAML::Node&, const std::string&)> same_keys =
      [&](const YAML::Node& a, const YAML::Node& b, const std::string& path) {
        if (!a.IsMap()) return;
        ASSERT_TRUE(b.IsMap()) << path;
        EXPECT_EQ(a.size(), b.size()) << path;
        for (const auto& kv : a) {
          const std::string key = kv.first.Scalar();
          ASSERT_TRUE(b[key].IsDefined()) << path << "." << key;
          same_keys(kv.second, b[key], path + "." + key);
        }
      };
  same_keys(root, written, "");
}

TEST(OptionsYamlTest, ReadsEveryKey) {
  const SessionOptions o = Load(R"(
mapping:
  maps: 50
  threads: 2
  grid: {cell_m: 0.05, width_m: 10, height_m: 8}
  motion_noise: {a_rad_per_rad: 0.1, b_rad_per_m: 0.2, c_m_per_m: 0.3, d_m_per_rad: 0.4}
  sonar: {range_m: 1.0, half_angle_deg: 15, error_m: 0.02, p_max: 0.9}
  weighting: {sigma_m: 0.1}
  resampling: {method: systematic, threshold: 0.5, min_effective_fraction: 0.25}
explore:
  area: {centre_m: [1.5, -2], width_m: 6, height_m: 4}
  border_m: 0.75
  spacing_m: 0.5
session:
  seed: 18446744073709551615
  sweep: {count: 12, step_deg: 30}
  max_back_off_attempts: 5
  synchronise_to: weighted_mean
  start_heading_deg: -90
)");
  EXPECT_EQ(o.mapping.map_count, 50);
  EXPECT_EQ(o.mapping.thread_count, 2);
  EXPECT_EQ(o.mapping.grid.resolution_m, 0.05);
  EXPECT_EQ(o.mapping.grid.width_m, 10.0);
  EXPECT_EQ(o.mapping.grid.height_m, 8.0);
  EXPECT_EQ(o.mapping.motion.a, 0.1);
  EXPECT_EQ(o.mapping.motion.d, 0.4);
  EXPECT_EQ(o.mapping.sonar.range_m, 1.0);
  EXPECT_EQ(o.mapping.sonar.half_angle_rad, DegToRad(15.0));
  EXPECT_EQ(o.mapping.sonar.p_max, 0.9);
  EXPECT_EQ(o.mapping.weighting.sigma_m, 0.1);
  EXPECT_EQ(o.mapping.resampling.method, ResamplingMethod::kSystematic);
  EXPECT_EQ(o.mapping.resampling.threshold, 0.5);
  EXPECT_EQ(o.mapping.resampling.min_effective_fraction, 0.25);
  EXPECT_EQ(o.explore.area.centre, (Vec2{1.5, -2.0}));
  EXPECT_EQ(o.explore.area.width_m, 6.0);
  EXPECT_EQ(o.explore.border_m, 0.75);
  EXPECT_EQ(o.explore.spacing_m, 0.5);
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  EXPECT_EQ(o.sweep.count, 12);
  EXPECT_EQ(o.sweep.step_rad, DegToRad(30.0));
  EXPECT_EQ(o.max_back_off_attempts, 5);
  EXPECT_EQ(o.synchronise_to, SynchroniseTo::kWeightedMean);
  EXPECT_EQ(o.start_heading_rad, DegToRad(-90.0));
}

TEST(OptionsYamlTest, WrittenOptionsLoadBackExactly) {
  ExpectSame(Load(SessionOptionsToYaml(SessionOptions{})), SessionOptions{});
  SessionOptions o;
  o.mapping.map_count = 7;
  o.mapping.grid.resolution_m = 0.1 + 0.2;  // 0.30000000000000004
  o.mapping.sonar.half_angle_rad = DegToRad(17.3);  // as read from a file
  o.mapping.motion.b = 1.0 / 3.0;
  o.mapping.resampling.method = ResamplingMethod::kSystematic;
  o.explore.area.centre = {-0.25, 1e-3};
  o.sweep.step_rad = DegToRad(7.5);
  o.seed = 1234567890123ull;
  o.synchronise_to = SynchroniseTo::kWeightedMean;
  o.start_heading_rad = DegToRad(33.3);
  ExpectSame(Load(SessionOptionsToYaml(o)), o);
  // An angle no degree value maps to exactly (0.3 rad) comes back to within an ulp.
  o.mapping.sonar.half_angle_rad = 0.3;
  EXPECT_NEAR(Load(SessionOptionsToYaml(o)).mapping.sonar.half_angle_rad, 0.3, 1e-16);
  // Round numbers stay round.
  const std::string text = SessionOptionsToYaml(SessionOptions{});
  EXPECT_NE(text.find("half_angle_deg: 20\n"), std::string::npos) << text;
  EXPECT_NE(text.find("step_deg: 15\n"), std::string::npos) << text;
  EXPECT_NE(text.find("cell_m: 0.02\n"), std::string::npos) << text;
  EXPECT_NE(text.find("method: seed_threshold\n"), std::string::npos) << text;
}

TEST(OptionsYamlTest, BadValuesNameTheKeyPath) {
  struct Case {
    const char* yaml;
    const char* expected;  // a substring of the message
  };
  const Case cases[] = {
      {"mapping:\n  maps: 0\n", "t.yaml: mapping.maps: must be > 0, got '0' (line 2)"},
      {"mapping:\n  maps: lots\n", "mapping.maps: expected an integer, got 'lots'"},
      {"mapping:\n  threads: -1\n", "mapping.threads: must be in [1, 256], got '-1'"},
      {"mapping:\n  grid:\n    cell_m: -0.02\n",
       "mapping.grid.cell_m: must be in [0.005, 1], got '-0.02' (line 3)"},
      {"mapping:\n  grid:\n    cell_m: 1\n    width_m: 0.5\n",
       "mapping.grid.cell_m: must not exceed width_m and height_m"},
      {"mapping:\n  grid:\n    width_m: .inf\n", "mapping.grid.width_m: must be a finite number"},
      {"mapping:\n  grid:\n    height_m: .nan\n", "mapping.grid.height_m: must be a finite number"},
      {"mapping:\n  motion_noise:\n    c_m_per_m: -0.1\n",
       "mapping.motion_noise.c_m_per_m: must be >= 0"},
      {"mapping:\n  sonar:\n    half_angle_deg: 95\n",
       "mapping.sonar.half_angle_deg: must be in (0, 90), got '95'"},
      {"mapping:\n  sonar:\n    p_max: 1\n", "mapping.sonar.p_max: must be in (0.5, 1)"},
      {"mapping:\n  sonar:\n    range_m: 0\n", "mapping.sonar.range_m: must be > 0"},
      {"mapping:\n  weighting:\n    sigma_m: 0\n", "mapping.weighting.sigma_m: must be > 0"},
      {"mapping:\n  resampling:\n    method: best\n",
       "mapping.resampling.method: must be seed_threshold or systematic, got 'best'"},
      {"mapping:\n  resampling:\n    threshold: 1.5\n",
       "mapping.resampling.threshold: must be in [0, 1]"},
      {"mapping:\n  resampling:\n    min_effective_fraction: 0\n",
       "mapping.resampling.min_effective_fraction: must be in (0, 1]"},
      {"explore:\n  area:\n    centre_m: [1]\n",
       "explore.area.centre_m: expected a list of 2 numbers"},
      {"explore:\n  area:\n    width_m: 0\n", "explore.area.width_m: must be > 0"},
      {"explore:\n  spacing_m: 0\n", "explore.spacing_m: must be in [0.05, 100], got '0'"},
      {"explore:\n  border_m: 0.9\n", "explore.border_m: leaves no exploration region"},
      {"explore:\n  area: {width_m: 4, height_m: 4}\n", "explore.area: the exploration region"},
      {"session:\n  seed: -1\n", "session.seed: expected a non-negative integer, got '-1'"},
      {"session:\n  sweep:\n    count: 0\n", "session.sweep.count: must be in [1, 255]"},
      {"session:\n  sweep:\n    count: 1000\n",
       "session.sweep.count: must be in [1, 255], got '1000'"},
      {"mapping:\n  maps: 10\n  maps: 20\n",
       "t.yaml: line 3: duplicate key 'mapping.maps' (first at line 2)"},
      {"session:\n  sweep:\n    step_deg: 400\n", "session.sweep.step_deg: must be in (0, 360]"},
      {"session:\n  max_back_off_attempts: 0\n",
       "session.max_back_off_attempts: must be in [1, 100]"},
      {"session:\n  synchronise_to: median\n",
       "session.synchronise_to: expected best or weighted_mean, got 'median'"},
      {"session:\n  start_heading_deg: 400\n",
       "session.start_heading_deg: must be in [-360, 360], got '400'"},
      {"mapping: 3\n", "mapping: expected a mapping of keys to values"},
      {"explore:\n  link_tries: 0\n", "explore.link_tries: must be in [1, "},
      {"explore:\n  retry_min_nodes: -1\n", "explore.retry_min_nodes: must be in [0, "},
      {"explore:\n  arrive_within_m: -0.1\n", "explore.arrive_within_m: must be"},
      {"explore:\n  clearance_m: .nan\n", "explore.clearance_m: must be"},
  };
  for (const Case& c : cases) {
    const std::string e = LoadError(c.yaml);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "message: " << e;
  }
}

// The bounds of option_bounds.h: each refusal names the key, the value and the range.
TEST(OptionsYamlTest, PathologicalSizesAreRefusedBeforeAnythingIsAllocated) {
  struct Case {
    const char* yaml;
    const char* expected;
  };
  const Case cases[] = {
      {"mapping:\n  grid: {cell_m: 0.0001, width_m: 100}\n",
       "t.yaml: mapping.grid.cell_m: must be in [0.005, 1], got '0.0001' (line 2)"},
      {"mapping:\n  grid: {cell_m: 2}\n", "mapping.grid.cell_m: must be in [0.005, 1], got '2'"},
      {"mapping:\n  grid: {cell_m: 0.005, width_m: 100}\n",
       "mapping.grid.width_m: 100 m at cell_m 0.005 m is 20000 cells; at most 10000 per side"},
      {"mapping:\n  grid: {cell_m: 0.01, width_m: 1.6, height_m: 100.5}\n",
       "mapping.grid.height_m: 100.5 m at cell_m 0.01 m is 10050 cells; at most 10000 per side"},
      {"mapping:\n  grid: {cell_m: 0.02, width_m: 150, height_m: 150}\n",
       "mapping.grid.width_m: 7500 x 7500 cells is 56250000 cells; at most 25000000 in all"},
      {"mapping:\n  grid: {width_m: 1e300}\n",
       "mapping.grid.width_m: 1e+300 m at cell_m 0.02 m is"},
      {"mapping:\n  threads: 100000\n", "mapping.threads: must be in [1, 256], got '100000'"},
      {"explore:\n  spacing_m: 0.0001\n",
       "explore.spacing_m: must be in [0.05, 100], got '0.0001' (line 2)"},
      {"explore:\n  spacing_m: 1000\n", "explore.spacing_m: must be in [0.05, 100], got '1000'"},
      {"mapping:\n  grid: {width_m: 40, height_m: 40}\nexplore:\n  area: {width_m: 40, height_m: "
       "40}\n"
       "  border_m: 0\n  spacing_m: 0.3\n",
       "explore.spacing_m: a 40 m x 40 m region (area less border_m) at 0.3 m gives 17689 search "
       "nodes; at most 10000"},
      {"session:\n  max_back_off_attempts: 1000000000\n",
       "session.max_back_off_attempts: must be in [1, 100], got '1000000000'"},
      {"session:\n  seed: 18446744073709551616\n", "session.seed: expected a non-negative integer"},
      {"session:\n  seed: 1.5\n", "session.seed: expected a non-negative integer, got '1.5'"},
  };
  for (const Case& c : cases) {
    const std::string e = LoadError(c.yaml);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "yaml:\n" << c.yaml << "message: " << e;
  }
  // The largest grid and node set still load: 100 m x 100 m at 2 cm, 99 x 99 nodes.
  const SessionOptions big = Load(
      "mapping:\n  grid: {cell_m: 0.02, width_m: 100, height_m: 100}\n"
      "explore:\n  area: {width_m: 30, height_m: 30}\n  border_m: 0.3\n  spacing_m: 0.3\n"
      "session:\n  seed: 18446744073709551615\n");
  EXPECT_EQ(SearchNodeCount(big.explore), 99.0 * 99.0);
  EXPECT_EQ(big.seed, 18446744073709551615ull);
}

TEST(OptionsYamlTest, UnknownKeysAreRefusedWithTheirPath) {
  EXPECT_NE(LoadError("mapping:\n  particles: 50\n").find("t.yaml: mapping.particles: unknown key (line 2)"),
            std::string::npos);
  EXPECT_NE(LoadError("mapping:\n  sonar:\n    half_angle: 20\n").find("mapping.sonar.half_angle: unknown key"),
            std::string::npos);
  EXPECT_NE(LoadError("explore:\n  area:\n    centre: [0, 0]\n").find("explore.area.centre: unknown key"),
            std::string::npos);
  EXPECT_NE(LoadError("session:\n  sweep:\n    step_rad: 0.2\n").find("session.sweep.step_rad: unknown key"),
            std::string::npos);
  EXPECT_NE(LoadError("gui: {}\n").find("gui: unknown key"), std::string::npos);
  // ReadSessionOptions leaves other root sections to the program that owns them.
  const ConfigReader root(ParseYamlText("gui: {zoom: 2}\nsession: {seed: 9}\n", "t"), "", "t");
  EXPECT_EQ(ReadSessionOptions(root).seed, 9u);
}

// The exploration's keys (docs/algorithms.md "Exploration strategies"): what the writer
// writes back, and a bad value refused naming the key.
TEST(OptionsYamlTest, ExplorationKeysLoadAndWriteBack) {
  const SessionOptions seed = Load(
      "explore: {strategy: seed_bfs, route_order: bfs, sweeps: full, link_tries: 3,\n"
      "          min_reading_gain_m2: 0.02, turn_cost_m_per_rad: 0.3, clearance_m: 0}\n");
  EXPECT_EQ(seed.explore.strategy, ExploreStrategy::kSeedBfs);
  EXPECT_EQ(seed.explore.link_tries, 3);
  ExpectSame(Load(SessionOptionsToYaml(seed)), seed);
  // area: auto is the mapping grid, centred where the robot starts; it survives a write.
  SessionOptions grown = Load("mapping: {grid: {width_m: 4, height_m: 3}}\nexplore: {area: auto}\n");
  EXPECT_TRUE(grown.explore.auto_area);
  EXPECT_EQ(grown.explore.area.width_m, 4.0);
  EXPECT_EQ(grown.explore.area.height_m, 3.0);
  grown.explore.area.centre = {1.5, -2.0};  // a simulated world's start
  ExpectSame(Load(SessionOptionsToYaml(grown)), grown);
}

TEST(OptionsYamlTest, BadExplorationValuesNameTheKey) {
  EXPECT_NE(LoadError("explore: {strategy: wander}\n")
                .find("explore.strategy: expected seed_bfs or frontier, got 'wander'"),
            std::string::npos);
  EXPECT_NE(LoadError("explore: {route_order: dfs}\n").find("explore.route_order"), std::string::npos);
  EXPECT_NE(LoadError("explore: {sweeps: some}\n").find("explore.sweeps"), std::string::npos);
  EXPECT_NE(LoadError("explore: {link_tries: 0}\n").find("explore.link_tries"), std::string::npos);
  EXPECT_NE(LoadError("explore: {min_reading_gain_m2: -1}\n").find("explore.min_reading_gain_m2"),
            std::string::npos);
  EXPECT_NE(LoadError("explore: {area: everywhere}\n").find("explore.area: expected auto"),
            std::string::npos);
  EXPECT_NE(LoadError("explore: {area: auto, strategy: seed_bfs}\n")
                .find("explore.area: auto needs explore.strategy: frontier"),
            std::string::npos);
  EXPECT_NE(LoadError("explore: {area: {auto: true, width_m: 2}}\n").find("explore.area.auto"),
            std::string::npos);
}

}  // namespace
}  // namespace nxtmap
