#include "server/session/options_yaml.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/angle.h"
#include "common/sweep_spec.h"
#include "common/config_values.h"
#include "server/session/option_bounds.h"
#include "server/session/presets.h"

namespace nxtmap {
namespace {

const char* MethodName(ResamplingMethod method) {
  switch (method) {
    case ResamplingMethod::kSeedThreshold: return "seed_threshold";
    case ResamplingMethod::kSystematic: return "systematic";
  }
  return "seed_threshold";
}

// A count as a whole number ("15000", not "1.5e+04"), for counts that fit one.
std::string CountText(double count) {
  return count < 1e18 ? std::to_string(static_cast<long long>(count)) : NumberText(count);
}

// Cells covering `length_m` as GridGeometry::Centred counts them (rounded up), as a double
// so that no length overflows.
double CellsCovering(double length_m, double cell_m) { return std::ceil(length_m / cell_m - 1e-9); }

// The grid's cells per side and in all (option_bounds.h), refused on the key that is too
// long: "mapping.grid.width_m: 300 m at cell_m 0.02 m is 15000 cells; at most 10000 per
// side".
void CheckGridCells(const ConfigReader& grid, const GridOptions& g) {
  const double width = CellsCovering(g.width_m, g.resolution_m);
  const double height = CellsCovering(g.height_m, g.resolution_m);
  const auto per_side = [&](const char* key, double length_m, double cells) {
    if (cells <= kMaxGridCellsPerSide) return;
    std::ostringstream why;
    why << NumberText(length_m) << " m at cell_m " << NumberText(g.resolution_m) << " m is "
        << CountText(cells) << " cells; at most " << kMaxGridCellsPerSide
        << " per side (a larger cell_m or a smaller grid)";
    grid.Fail(key, why.str());
  };
  per_side("width_m", g.width_m, width);
  per_side("height_m", g.height_m, height);
  if (width * height > static_cast<double>(kMaxGridCells)) {
    std::ostringstream why;
    why << CountText(width) << " x " << CountText(height) << " cells is "
        << CountText(width * height) << " cells; at most " << kMaxGridCells
        << " in all (a larger cell_m or a smaller grid)";
    grid.Fail("width_m", why.str());
  }
}

const char* ModelName(SonarModelKind model) {
  return model == SonarModelKind::kBeam ? "beam" : "seed_cone";
}

void ReadBeamOptions(const ConfigReader& b, BeamModelOptions& o) {
  b.RejectUnknownKeys({"max_range_m", "reliable_range_m", "half_angle_deg", "min_range_m",
                       "range_scale", "range_offset_m", "sigma_m", "sigma_per_m", "band_sigmas", "arc_sharpness", "arc_edge_weight", "arc_spread_cells", "free_log_odds",
                       "occupied_log_odds", "no_echo_free_fraction", "later_echo_fraction"});
  o.max_range_m = b.Get<double>("max_range_m", o.max_range_m, PositiveFinite());
  o.reliable_range_m = b.Get<double>("reliable_range_m", o.reliable_range_m, PositiveFinite());
  if (o.reliable_range_m > o.max_range_m) b.Fail("reliable_range_m", "must not exceed max_range_m");
  o.half_angle_rad = GetDegreesAsRadians(b, "half_angle_deg", o.half_angle_rad,
                                         FiniteBetween(0.0, false, 90.0, false));
  o.min_range_m = b.Get<double>("min_range_m", o.min_range_m, NonNegativeFinite());
  if (o.min_range_m >= o.reliable_range_m) b.Fail("min_range_m", "must be below reliable_range_m");
  o.range_scale = b.Get<double>("range_scale", o.range_scale, FiniteBetween(0.5, true, 2.0, true));
  o.range_offset_m = b.Get<double>("range_offset_m", o.range_offset_m, FiniteBetween(-0.5, true, 0.5, true));
  o.sigma_m = b.Get<double>("sigma_m", o.sigma_m, PositiveFinite());
  o.sigma_per_m = b.Get<double>("sigma_per_m", o.sigma_per_m, NonNegativeFinite());
  o.band_sigmas = b.Get<double>("band_sigmas", o.band_sigmas, FiniteBetween(0.5, true, 5.0, true));
  o.arc_sharpness = b.Get<double>("arc_sharpness", o.arc_sharpness, FiniteBetween(0.0, true, 10.0, true));
  o.arc_spread_cells = b.Get<double>("arc_spread_cells", o.arc_spread_cells, FiniteBetween(0.0, true, 10000.0, true));
  o.arc_edge_weight = b.Get<double>("arc_edge_weight", o.arc_edge_weight, FiniteBetween(0.0, true, 1.0, true));
  o.free_log_odds = b.Get<double>("free_log_odds", o.free_log_odds, FiniteBetween(-kLogOddsBound, true, 0.0, true));
  o.occupied_log_odds = b.Get<double>("occupied_log_odds", o.occupied_log_odds, FiniteBetween(0.0, true, kLogOddsBound, true));
  o.no_echo_free_fraction = b.Get<double>("no_echo_free_fraction", o.no_echo_free_fraction, FiniteBetween(0.0, true, 1.0, true));
  o.later_echo_fraction = b.Get<double>("later_echo_fraction", o.later_echo_fraction, FiniteBetween(0.0, true, 1.0, true));
}

}  // namespace

ParticleSetOptions ReadMappingOptions(const ConfigReader& r, const ParticleSetOptions& base) {
  r.RejectUnknownKeys({"maps", "threads", "grid", "motion_noise", "model", "sonar", "weighting",
                       "beam", "likelihood", "scan_match", "sweep_turn_noise", "resampling"});
  ParticleSetOptions o = base;
  o.map_count = r.Get<int>("maps", o.map_count, Positive<int>());
  o.thread_count = r.Get<int>("threads", o.thread_count, InRange<int>(1, kMaxThreads));

  const ConfigReader grid = r.Section("grid");
  grid.RejectUnknownKeys({"cell_m", "width_m", "height_m"});
  o.grid.resolution_m = grid.Get<double>("cell_m", o.grid.resolution_m,
                                         FiniteBetween(kMinCellM, true, kMaxCellM, true));
  o.grid.width_m = grid.Get<double>("width_m", o.grid.width_m, PositiveFinite());
  o.grid.height_m = grid.Get<double>("height_m", o.grid.height_m, PositiveFinite());
  if (o.grid.resolution_m > o.grid.width_m || o.grid.resolution_m > o.grid.height_m) {
    grid.Fail("cell_m", "must not exceed width_m and height_m");
  }
  CheckGridCells(grid, o.grid);

  const ConfigReader noise = r.Section("motion_noise");
  noise.RejectUnknownKeys({"a_rad_per_rad", "b_rad_per_m", "c_m_per_m", "d_m_per_rad"});
  o.motion.a = noise.Get<double>("a_rad_per_rad", o.motion.a, NonNegativeFinite());
  o.motion.b = noise.Get<double>("b_rad_per_m", o.motion.b, NonNegativeFinite());
  o.motion.c = noise.Get<double>("c_m_per_m", o.motion.c, NonNegativeFinite());
  o.motion.d = noise.Get<double>("d_m_per_rad", o.motion.d, NonNegativeFinite());

  if (r.Has("model")) {
    const std::string model = r.Require<std::string>("model");
    if (model == "seed_cone") {
      o.sonar_model = SonarModelKind::kSeedCone;
    } else if (model == "beam") {
      o.sonar_model = SonarModelKind::kBeam;
    } else {
      r.Fail("model", "must be seed_cone or beam, got '" + model + "'");
    }
  }
  o.sweep_turn_noise = r.Get<double>("sweep_turn_noise", o.sweep_turn_noise, FiniteBetween(0.0, true, 10.0, true));
  ReadBeamOptions(r.Section("beam"), o.beam);

  const ConfigReader likelihood = r.Section("likelihood");
  likelihood.RejectUnknownKeys({"arc_floor", "free_floor", "temper"});
  o.likelihood.arc_floor = likelihood.Get<double>("arc_floor", o.likelihood.arc_floor, FiniteBetween(0.0, false, 1.0, true));
  o.likelihood.free_floor = likelihood.Get<double>("free_floor", o.likelihood.free_floor, FiniteBetween(0.0, false, 1.0, true));
  o.likelihood.temper = likelihood.Get<double>("temper", o.likelihood.temper, FiniteBetween(0.0, true, 10.0, true));

  const ConfigReader match = r.Section("scan_match");
  match.RejectUnknownKeys({"enabled", "step_m", "step_deg", "halvings", "max_evaluations",
                           "max_shift_m", "max_turn_deg"});
  o.scan_match.enabled = match.Get<bool>("enabled", o.scan_match.enabled);
  o.scan_match.step_m = match.Get<double>("step_m", o.scan_match.step_m, FiniteBetween(0.0, false, 1.0, true));
  o.scan_match.step_rad = GetDegreesAsRadians(match, "step_deg", o.scan_match.step_rad, FiniteBetween(0.0, false, 45.0, true));
  o.scan_match.halvings = match.Get<int>("halvings", o.scan_match.halvings, InRange<int>(0, 10));
  o.scan_match.max_evaluations = match.Get<int>("max_evaluations", o.scan_match.max_evaluations, InRange<int>(1, 1000));
  o.scan_match.max_shift_m = match.Get<double>("max_shift_m", o.scan_match.max_shift_m, FiniteBetween(0.0, true, 2.0, true));
  o.scan_match.max_turn_rad = GetDegreesAsRadians(match, "max_turn_deg", o.scan_match.max_turn_rad, FiniteBetween(0.0, true, 90.0, true));

  const ConfigReader sonar = r.Section("sonar");
  sonar.RejectUnknownKeys({"range_m", "half_angle_deg", "error_m", "p_max"});
  o.sonar.range_m = sonar.Get<double>("range_m", o.sonar.range_m, PositiveFinite());
  o.sonar.half_angle_rad = GetDegreesAsRadians(sonar, "half_angle_deg", o.sonar.half_angle_rad,
                                               FiniteBetween(0.0, false, 90.0, false));
  o.sonar.error_m = sonar.Get<double>("error_m", o.sonar.error_m, NonNegativeFinite());
  o.sonar.p_max = sonar.Get<double>("p_max", o.sonar.p_max, FiniteBetween(0.5, false, 1.0, false));

  const ConfigReader weighting = r.Section("weighting");
  weighting.RejectUnknownKeys({"sigma_m"});
  o.weighting.sigma_m = weighting.Get<double>("sigma_m", o.weighting.sigma_m, PositiveFinite());

  const ConfigReader resampling = r.Section("resampling");
  resampling.RejectUnknownKeys({"method", "threshold", "min_effective_fraction"});
  if (resampling.Has("method")) {
    const std::string method = resampling.Require<std::string>("method");
    if (method == "seed_threshold") {
      o.resampling.method = ResamplingMethod::kSeedThreshold;
    } else if (method == "systematic") {
      o.resampling.method = ResamplingMethod::kSystematic;
    } else {
      resampling.Fail("method", "must be seed_threshold or systematic, got '" + method + "'");
    }
  }
  o.resampling.threshold =
      resampling.Get<double>("threshold", o.resampling.threshold, FiniteBetween(0.0, true, 1.0, true));
  o.resampling.min_effective_fraction =
      resampling.Get<double>("min_effective_fraction", o.resampling.min_effective_fraction,
                             FiniteBetween(0.0, false, 1.0, true));
  return o;
}

// One of `names` (the enum's ToString texts, in enum order) at `key`, else `fallback`.
template <typename E>
E GetChoice(const ConfigReader& r, const char* key, E fallback, std::initializer_list<E> values) {
  if (!r.Has(key)) return fallback;
  const std::string text = r.Require<std::string>(key);
  std::string expected;
  for (E v : values) {
    if (text == ToString(v)) return v;
    expected += std::string(expected.empty() ? "" : " or ") + ToString(v);
  }
  r.Fail(key, "expected " + expected + ", got '" + text + "'");
}

ExploreOptions ReadExploreOptions(const ConfigReader& r, const ExploreOptions& base) {
  r.RejectUnknownKeys({"area", "border_m", "spacing_m", "strategy", "route_order", "sweeps",
                       "min_reading_gain_m2", "turn_cost_m_per_rad", "clearance_m", "link_tries",
                       "retry_min_nodes", "arrive_within_m"});
  ExploreOptions o = base;
  if (r.Has("area") && r.node()["area"].IsScalar()) {
    // explore.area: auto, short for {auto: true}: the whole mapping grid (ReadSessionOptions
    // sizes it), centred where the robot starts.
    if (r.Require<std::string>("area") != "auto") {
      r.Fail("area", "expected auto or a map {centre_m, width_m, height_m}");
    }
    o.auto_area = true;
  } else {
    const ConfigReader area = r.Section("area");
    area.RejectUnknownKeys({"centre_m", "width_m", "height_m", "auto"});
    o.auto_area = area.Get<bool>("auto", false);
    if (o.auto_area && (area.Has("width_m") || area.Has("height_m"))) {
      area.Fail("auto", "the area's size is the mapping grid's: give no width_m or height_m");
    }
    if (const auto centre = area.GetNumbers("centre_m", 2)) {
      if (!std::isfinite((*centre)[0]) || !std::isfinite((*centre)[1])) {
        area.Fail("centre_m", "must be two finite numbers [x, y]");
      }
      o.area.centre = {(*centre)[0], (*centre)[1]};
    }
    o.area.width_m = area.Get<double>("width_m", o.area.width_m, PositiveFinite());
    o.area.height_m = area.Get<double>("height_m", o.area.height_m, PositiveFinite());
  }
  o.strategy = GetChoice(r, "strategy", o.strategy,
                         {ExploreStrategy::kSeedBfs, ExploreStrategy::kFrontier});
  o.route_order = GetChoice(r, "route_order", o.route_order, {RouteOrder::kBfs, RouteOrder::kNearest});
  o.sweeps = GetChoice(r, "sweeps", o.sweeps, {SweepPolicy::kFull, SweepPolicy::kInformative});
  o.min_reading_gain_m2 =
      r.Get<double>("min_reading_gain_m2", o.min_reading_gain_m2, NonNegativeFinite());
  o.turn_cost_m_per_rad =
      r.Get<double>("turn_cost_m_per_rad", o.turn_cost_m_per_rad, NonNegativeFinite());
  o.clearance_m = r.Get<double>("clearance_m", o.clearance_m, NonNegativeFinite());
  o.link_tries = r.Get<int>("link_tries", o.link_tries, InRange<int>(1, kMaxLinkTries));
  o.retry_min_nodes = r.Get<int>("retry_min_nodes", o.retry_min_nodes, InRange<int>(0, kMaxSearchNodes));
  o.arrive_within_m = r.Get<double>("arrive_within_m", o.arrive_within_m, NonNegativeFinite());
  if (o.auto_area && o.strategy != ExploreStrategy::kFrontier) {
    // Every node of the whole grid in turn would drive the robot at every wall.
    r.Fail("area", "auto needs explore.strategy: frontier (the nodes the sensor finds free)");
  }
  o.border_m = r.Get<double>("border_m", o.border_m, NonNegativeFinite());
  o.spacing_m = r.Get<double>("spacing_m", o.spacing_m,
                              FiniteBetween(kMinSpacingM, true, kMaxSpacingM, true));
  if (const Status valid = ValidateExploreOptions(o); !valid.ok()) {
    r.Fail("border_m", valid.error().message);
  }
  if (const double nodes = SearchNodeCount(o); nodes > kMaxSearchNodes) {
    const AreaRect region = ExplorationRegion(o);
    std::ostringstream why;
    why << "a " << NumberText(region.width_m) << " m x " << NumberText(region.height_m)
        << " m region (area less border_m) at " << NumberText(o.spacing_m) << " m gives "
        << CountText(nodes) << " search nodes; at most " << kMaxSearchNodes
        << " (a larger spacing_m or a smaller area)";
    r.Fail("spacing_m", why.str());
  }
  return o;
}

SessionOptions ReadSessionOptions(const ConfigReader& root) {
  Preset preset = Preset::kDefault;
  if (root.Has(kPresetKey)) {
    const std::string name = root.Require<std::string>(kPresetKey);
    const std::optional<Preset> parsed = ParsePreset(name);
    if (!parsed) root.Fail(kPresetKey, "must be seed or default, got '" + name + "'");
    preset = *parsed;
  }
  SessionOptions o = PresetOptions(preset);
  o.mapping = ReadMappingOptions(root.Section(kMappingSection), o.mapping);
  o.explore = ReadExploreOptions(root.Section(kExploreSection), o.explore);
  if (o.explore.auto_area) {
    o.explore.area.width_m = o.mapping.grid.width_m;
    o.explore.area.height_m = o.mapping.grid.height_m;
  }

  const ConfigReader s = root.Section(kSessionSection);
  s.RejectUnknownKeys({"seed", "sweep", "max_back_off_attempts", "synchronise_to", "start_heading_deg"});
  const std::string sync = s.Get<std::string>(
      "synchronise_to", o.synchronise_to == SynchroniseTo::kWeightedMean ? "weighted_mean" : "best");
  if (sync == "best") {
    o.synchronise_to = SynchroniseTo::kBestMap;
  } else if (sync == "weighted_mean") {
    o.synchronise_to = SynchroniseTo::kWeightedMean;
  } else {
    s.Fail("synchronise_to", "expected best or weighted_mean, got '" + sync + "'");
  }
  o.seed = s.Get<unsigned long>("seed", o.seed);
  o.max_back_off_attempts = s.Get<int>("max_back_off_attempts", o.max_back_off_attempts,
                                       InRange<int>(1, kMaxBackOffAttempts));
  o.start_heading_rad = GetDegreesAsRadians(s, "start_heading_deg", o.start_heading_rad,
                                            FiniteBetween(-360.0, true, 360.0, true));
  const ConfigReader sweep = s.Section("sweep");
  sweep.RejectUnknownKeys({"count", "step_deg"});
  // Checked here, not after connecting: no robot can take more than the wire carries.
  o.sweep.count = sweep.Get<int>("count", o.sweep.count, InRange<int>(1, kMaxSweepReadings));
  o.sweep.step_rad = GetDegreesAsRadians(sweep, "step_deg", o.sweep.step_rad,
                                         FiniteBetween(0.0, false, 360.0, true));

  // The nodes must lie on the grid: the region (area shrunk by the border) inside the
  // grid of mapping.grid centred on the area's centre.
  const AreaRect region = ExplorationRegion(o.explore);
  constexpr double kSlack_m = 1e-9;
  if (region.width_m > o.mapping.grid.width_m + kSlack_m ||
      region.height_m > o.mapping.grid.height_m + kSlack_m) {
    root.Section(kExploreSection)
        .Fail("area", "the exploration region (area less border_m on every side) must fit in "
                      "mapping.grid (width_m x height_m)");
  }
  return o;
}

SessionOptions LoadSessionOptions(const YAML::Node& root, const std::string& source_name) {
  const ConfigReader reader(root, "", source_name);
  reader.RejectUnknownKeys({kPresetKey, kMappingSection, kExploreSection, kSessionSection});
  return ReadSessionOptions(reader);
}

std::string SessionOptionsToYaml(const SessionOptions& o) {
  std::ostringstream y;
  const ParticleSetOptions& m = o.mapping;
  const BeamModelOptions& b = m.beam;
  y << kPresetKey << ": " << ToString(o.preset) << "\n"
    << "mapping:\n"
    << "  maps: " << m.map_count << "\n"
    << "  threads: " << m.thread_count << "\n"
    << "  grid:\n"
    << "    cell_m: " << NumberText(m.grid.resolution_m) << "\n"
    << "    width_m: " << NumberText(m.grid.width_m) << "\n"
    << "    height_m: " << NumberText(m.grid.height_m) << "\n"
    << "  motion_noise:\n"
    << "    a_rad_per_rad: " << NumberText(m.motion.a) << "\n"
    << "    b_rad_per_m: " << NumberText(m.motion.b) << "\n"
    << "    c_m_per_m: " << NumberText(m.motion.c) << "\n"
    << "    d_m_per_rad: " << NumberText(m.motion.d) << "\n"
    << "  model: " << ModelName(m.sonar_model) << "\n"
    << "  sweep_turn_noise: " << NumberText(m.sweep_turn_noise) << "\n"
    << "  beam:\n"
    << "    max_range_m: " << NumberText(b.max_range_m) << "\n"
    << "    reliable_range_m: " << NumberText(b.reliable_range_m) << "\n"
    << "    half_angle_deg: " << DegreesText(b.half_angle_rad) << "\n"
    << "    min_range_m: " << NumberText(b.min_range_m) << "\n"
    << "    range_scale: " << NumberText(b.range_scale) << "\n"
    << "    range_offset_m: " << NumberText(b.range_offset_m) << "\n"
    << "    sigma_m: " << NumberText(b.sigma_m) << "\n"
    << "    sigma_per_m: " << NumberText(b.sigma_per_m) << "\n"
    << "    band_sigmas: " << NumberText(b.band_sigmas) << "\n"
    << "    arc_sharpness: " << NumberText(b.arc_sharpness) << "\n"
    << "    arc_edge_weight: " << NumberText(b.arc_edge_weight) << "\n"
    << "    arc_spread_cells: " << NumberText(b.arc_spread_cells) << "\n"
    << "    free_log_odds: " << NumberText(b.free_log_odds) << "\n"
    << "    occupied_log_odds: " << NumberText(b.occupied_log_odds) << "\n"
    << "    no_echo_free_fraction: " << NumberText(b.no_echo_free_fraction) << "\n"
    << "    later_echo_fraction: " << NumberText(b.later_echo_fraction) << "\n"
    << "  likelihood:\n"
    << "    arc_floor: " << NumberText(m.likelihood.arc_floor) << "\n"
    << "    free_floor: " << NumberText(m.likelihood.free_floor) << "\n"
    << "    temper: " << NumberText(m.likelihood.temper) << "\n"
    << "  scan_match:\n"
    << "    enabled: " << (m.scan_match.enabled ? "true" : "false") << "\n"
    << "    step_m: " << NumberText(m.scan_match.step_m) << "\n"
    << "    step_deg: " << DegreesText(m.scan_match.step_rad) << "\n"
    << "    halvings: " << m.scan_match.halvings << "\n"
    << "    max_evaluations: " << m.scan_match.max_evaluations << "\n"
    << "    max_shift_m: " << NumberText(m.scan_match.max_shift_m) << "\n"
    << "    max_turn_deg: " << DegreesText(m.scan_match.max_turn_rad) << "\n"
    << "  sonar:\n"
    << "    range_m: " << NumberText(m.sonar.range_m) << "\n"
    << "    half_angle_deg: " << DegreesText(m.sonar.half_angle_rad) << "\n"
    << "    error_m: " << NumberText(m.sonar.error_m) << "\n"
    << "    p_max: " << NumberText(m.sonar.p_max) << "\n"
    << "  weighting:\n"
    << "    sigma_m: " << NumberText(m.weighting.sigma_m) << "\n"
    << "  resampling:\n"
    << "    method: " << MethodName(m.resampling.method) << "\n"
    << "    threshold: " << NumberText(m.resampling.threshold) << "\n"
    << "    min_effective_fraction: " << NumberText(m.resampling.min_effective_fraction) << "\n";
  const ExploreOptions& e = o.explore;
  y << "explore:\n";
  y << "  area:\n"
    << "    centre_m: [" << NumberText(e.area.centre.x) << ", " << NumberText(e.area.centre.y) << "]\n";
  if (e.auto_area) {
    y << "    auto: true\n";
  } else {
    y << "    width_m: " << NumberText(e.area.width_m) << "\n"
      << "    height_m: " << NumberText(e.area.height_m) << "\n";
  }
  y << "  border_m: " << NumberText(e.border_m) << "\n"
    << "  spacing_m: " << NumberText(e.spacing_m) << "\n"
    << "  strategy: " << ToString(e.strategy) << "\n"
    << "  route_order: " << ToString(e.route_order) << "\n"
    << "  sweeps: " << ToString(e.sweeps) << "\n"
    << "  min_reading_gain_m2: " << NumberText(e.min_reading_gain_m2) << "\n"
    << "  turn_cost_m_per_rad: " << NumberText(e.turn_cost_m_per_rad) << "\n"
    << "  clearance_m: " << NumberText(e.clearance_m) << "\n"
    << "  link_tries: " << e.link_tries << "\n"
    << "  retry_min_nodes: " << e.retry_min_nodes << "\n"
    << "  arrive_within_m: " << NumberText(e.arrive_within_m) << "\n";
  y << "session:\n"
    << "  seed: " << o.seed << "\n"
    << "  sweep:\n"
    << "    count: " << o.sweep.count << "\n"
    << "    step_deg: " << DegreesText(o.sweep.step_rad) << "\n"
    << "  max_back_off_attempts: " << o.max_back_off_attempts << "\n"
    << "  synchronise_to: "
    << (o.synchronise_to == SynchroniseTo::kWeightedMean ? "weighted_mean" : "best") << "\n"
    << "  start_heading_deg: " << DegreesText(o.start_heading_rad) << "\n";
  return y.str();
}

}  // namespace nxtmap
