#include "robot-client/sim/sim_options_yaml.h"

#include <sstream>

#include "common/config_values.h"

namespace nxtmap::sim {
namespace {

// A systematic error factor: 1 + bias must stay positive (a bias of -1 stops the motion).
Validator<double> Bias() { return FiniteBetween(-1.0, false, 1.0, false); }
Validator<double> Probability() { return FiniteBetween(0.0, true, 1.0, true); }

void ReadMotionNoise(const ConfigReader& r, MotionNoiseOptions& o) {
  r.RejectUnknownKeys({"rotation_sigma_rad_per_rad", "distance_sigma_m_per_m",
                       "heading_drift_sigma_rad_per_m", "rotation_bias_rad_per_rad",
                       "distance_bias_m_per_m"});
  o.rotation_sigma = r.Get<double>("rotation_sigma_rad_per_rad", o.rotation_sigma,
                                   NonNegativeFinite());
  o.distance_sigma = r.Get<double>("distance_sigma_m_per_m", o.distance_sigma,
                                   NonNegativeFinite());
  o.heading_drift_sigma_rad_per_m = r.Get<double>(
      "heading_drift_sigma_rad_per_m", o.heading_drift_sigma_rad_per_m, NonNegativeFinite());
  o.rotation_bias = r.Get<double>("rotation_bias_rad_per_rad", o.rotation_bias, Bias());
  o.distance_bias = r.Get<double>("distance_bias_m_per_m", o.distance_bias, Bias());
}

void ReadDrive(const ConfigReader& r, SimDriveOptions& o) {
  r.RejectUnknownKeys({"linear_speed_m_per_s", "angular_speed_deg_per_s", "max_step_m",
                       "max_step_deg"});
  o.linear_speed_mps = r.Get<double>("linear_speed_m_per_s", o.linear_speed_mps, PositiveFinite());
  o.angular_speed_radps = GetDegreesAsRadians(r, "angular_speed_deg_per_s",
                                              o.angular_speed_radps, PositiveFinite());
  o.max_step_m = r.Get<double>("max_step_m", o.max_step_m, PositiveFinite());
  o.max_step_rad = GetDegreesAsRadians(r, "max_step_deg", o.max_step_rad,
                                       FiniteBetween(0.0, false, 90.0, true));
}

// The NXT model's own keys: refused with model: seed, which has no use for them.
constexpr const char* kNxtOnlyKeys[] = {
    "reliable_range_m", "bias_scale", "bias_offset_m", "min_range_m", "oblique_full_deg",
    "oblique_zero_deg", "large_target_m", "max_echoes", "min_echo_separation_m"};

SonarModel ReadModel(const ConfigReader& r) {
  const std::string model = r.Get<std::string>("model", ToString(SonarModel::kNxt));
  if (model == "nxt") return SonarModel::kNxt;
  if (model == "seed") return SonarModel::kSeed;
  r.Fail("model", "expected nxt or seed, got '" + model + "'");
}

void ReadSonar(const ConfigReader& r, SimSonarOptions& o, double& ping_duration_s) {
  r.RejectUnknownKeys({"model", "max_range_m", "half_angle_deg", "rays", "noise_sigma_m",
                       "max_error_m", "resolution_m", "smooth_max_incidence_deg",
                       "soft_echo_probability", "spurious_probability", "ping_duration_s",
                       "reliable_range_m", "bias_scale", "bias_offset_m", "min_range_m",
                       "oblique_full_deg", "oblique_zero_deg", "large_target_m", "max_echoes",
                       "min_echo_separation_m"});
  // The model first: its defaults are what the other keys override.
  if (ReadModel(r) == SonarModel::kSeed) {
    o = SeedSonarOptions();
    for (const char* key : kNxtOnlyKeys) {
      if (r.Has(key)) r.Fail(key, "applies to model nxt only (model is seed)");
    }
  }
  o.max_range_m = r.Get<double>("max_range_m", o.max_range_m, PositiveFinite());
  o.half_angle_rad = GetDegreesAsRadians(r, "half_angle_deg", o.half_angle_rad,
                                         FiniteBetween(0.0, false, 90.0, false));
  o.rays = r.Get<int>("rays", o.rays, Positive<int>());
  o.noise_sigma_m = r.Get<double>("noise_sigma_m", o.noise_sigma_m, NonNegativeFinite());
  o.max_error_m = r.Get<double>("max_error_m", o.max_error_m, NonNegativeFinite());
  o.resolution_m = r.Get<double>("resolution_m", o.resolution_m, NonNegativeFinite());
  o.smooth_max_incidence_rad =
      GetDegreesAsRadians(r, "smooth_max_incidence_deg", o.smooth_max_incidence_rad,
                          FiniteBetween(0.0, true, 90.0, true));
  o.soft_echo_probability =
      r.Get<double>("soft_echo_probability", o.soft_echo_probability, Probability());
  o.spurious_probability =
      r.Get<double>("spurious_probability", o.spurious_probability, Probability());
  ping_duration_s = r.Get<double>("ping_duration_s", ping_duration_s, NonNegativeFinite());
  if (o.model == SonarModel::kSeed) return;
  o.reliable_range_m = r.Get<double>("reliable_range_m", o.reliable_range_m, PositiveFinite());
  o.bias_scale = r.Get<double>("bias_scale", o.bias_scale, PositiveFinite());
  o.bias_offset_m = r.Get<double>("bias_offset_m", o.bias_offset_m, FiniteValue());
  o.min_range_m = r.Get<double>("min_range_m", o.min_range_m, NonNegativeFinite());
  if (o.min_range_m >= o.max_range_m) {
    r.Fail(r.Has("min_range_m") ? "min_range_m" : "max_range_m",
           "min_range_m must be below max_range_m (" + NumberText(o.min_range_m) + " >= " +
               NumberText(o.max_range_m) + ")");
  }
  o.oblique_full_rad = GetDegreesAsRadians(r, "oblique_full_deg", o.oblique_full_rad,
                                           FiniteBetween(0.0, true, 90.0, true));
  o.oblique_zero_rad = GetDegreesAsRadians(r, "oblique_zero_deg", o.oblique_zero_rad,
                                           FiniteBetween(0.0, true, 90.0, true));
  if (o.oblique_full_rad >= o.oblique_zero_rad) {
    r.Fail(r.Has("oblique_full_deg") ? "oblique_full_deg" : "oblique_zero_deg",
           "oblique_full_deg must be below oblique_zero_deg");
  }
  o.large_target_m = r.Get<double>("large_target_m", o.large_target_m, PositiveFinite());
  o.max_echoes = r.Get<int>("max_echoes", o.max_echoes, InRange<int>(1, 8));
  o.min_echo_separation_m =
      r.Get<double>("min_echo_separation_m", o.min_echo_separation_m, NonNegativeFinite());
}

}  // namespace

SimOptions ReadSimOptions(const ConfigReader& sim) {
  sim.RejectUnknownKeys({"radius_m", "motion_noise", "drive", "sonar"});
  SimOptions o;
  o.robot.radius_m = sim.Get<double>("radius_m", o.robot.radius_m, PositiveFinite());
  ReadMotionNoise(sim.Section("motion_noise"), o.robot.noise);
  ReadDrive(sim.Section("drive"), o.drive);
  ReadSonar(sim.Section("sonar"), o.sonar, o.ping_duration_s);
  return o;
}

std::string SimOptionsToYaml(const SimOptions& o) {
  const MotionNoiseOptions& n = o.robot.noise;
  const SimDriveOptions& d = o.drive;
  const SimSonarOptions& s = o.sonar;
  std::ostringstream y;
  y << kSimSection << ":\n"
    << "  radius_m: " << NumberText(o.robot.radius_m) << "\n"
    << "  motion_noise:\n"
    << "    rotation_sigma_rad_per_rad: " << NumberText(n.rotation_sigma) << "\n"
    << "    distance_sigma_m_per_m: " << NumberText(n.distance_sigma) << "\n"
    << "    heading_drift_sigma_rad_per_m: " << NumberText(n.heading_drift_sigma_rad_per_m) << "\n"
    << "    rotation_bias_rad_per_rad: " << NumberText(n.rotation_bias) << "\n"
    << "    distance_bias_m_per_m: " << NumberText(n.distance_bias) << "\n"
    << "  drive:\n"
    << "    linear_speed_m_per_s: " << NumberText(d.linear_speed_mps) << "\n"
    << "    angular_speed_deg_per_s: " << DegreesText(d.angular_speed_radps) << "\n"
    << "    max_step_m: " << NumberText(d.max_step_m) << "\n"
    << "    max_step_deg: " << DegreesText(d.max_step_rad) << "\n"
    << "  sonar:\n"
    << "    model: " << ToString(s.model) << "\n"
    << "    max_range_m: " << NumberText(s.max_range_m) << "\n"
    << "    half_angle_deg: " << DegreesText(s.half_angle_rad) << "\n"
    << "    rays: " << s.rays << "\n"
    << "    noise_sigma_m: " << NumberText(s.noise_sigma_m) << "\n"
    << "    max_error_m: " << NumberText(s.max_error_m) << "\n"
    << "    resolution_m: " << NumberText(s.resolution_m) << "\n"
    << "    smooth_max_incidence_deg: " << DegreesText(s.smooth_max_incidence_rad) << "\n"
    << "    soft_echo_probability: " << NumberText(s.soft_echo_probability) << "\n"
    << "    spurious_probability: " << NumberText(s.spurious_probability) << "\n"
    << "    ping_duration_s: " << NumberText(o.ping_duration_s) << "\n";
  if (s.model == SonarModel::kSeed) return y.str();
  y << "    reliable_range_m: " << NumberText(s.reliable_range_m) << "\n"
    << "    bias_scale: " << NumberText(s.bias_scale) << "\n"
    << "    bias_offset_m: " << NumberText(s.bias_offset_m) << "\n"
    << "    min_range_m: " << NumberText(s.min_range_m) << "\n"
    << "    oblique_full_deg: " << DegreesText(s.oblique_full_rad) << "\n"
    << "    oblique_zero_deg: " << DegreesText(s.oblique_zero_rad) << "\n"
    << "    large_target_m: " << NumberText(s.large_target_m) << "\n"
    << "    max_echoes: " << s.max_echoes << "\n"
    << "    min_echo_separation_m: " << NumberText(s.min_echo_separation_m) << "\n";
  return y.str();
}

}  // namespace nxtmap::sim
