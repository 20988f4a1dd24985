#include "robot-client/sim/sim_sonar.h"

#include <string>

#include "common/check.h"
#include "robot-client/sim/nxt_sonar_model.h"
#include "robot-client/sim/seed_sonar_model.h"

namespace nxtmap::sim {

const char* ToString(SonarModel model) {
  return model == SonarModel::kSeed ? "seed" : "nxt";
}

SimSonarOptions SeedSonarOptions() {
  SimSonarOptions o;
  o.model = SonarModel::kSeed;
  o.max_range_m = 0.5;
  o.half_angle_rad = DegToRad(20.0);
  o.rays = 41;
  o.noise_sigma_m = 0.02;
  o.max_error_m = 0.05;
  o.resolution_m = 0.01;
  o.smooth_max_incidence_rad = DegToRad(25.0);
  o.soft_echo_probability = 0.3;
  o.spurious_probability = 0.01;
  return o;
}

std::string SimSonarOptionsError(const SimSonarOptions& o) {
  if (!(o.max_range_m > 0.0)) return "max_range_m must be > 0";
  if (!(o.half_angle_rad >= 0.0 && o.half_angle_rad < kPi / 2)) {
    return "half_angle_deg must be in [0, 90)";
  }
  if (o.rays < 1) return "rays must be >= 1";
  if (o.model == SonarModel::kSeed) return {};
  if (!(o.min_range_m >= 0.0 && o.min_range_m < o.max_range_m)) {
    return "min_range_m must be in [0, max_range_m)";
  }
  if (!(o.reliable_range_m > 0.0)) return "reliable_range_m must be > 0";
  if (!(o.oblique_full_rad < o.oblique_zero_rad)) {
    return "oblique_full_deg must be below oblique_zero_deg";
  }
  if (o.max_echoes < 1 || o.max_echoes > 8) return "max_echoes must be in [1, 8]";
  return {};
}

std::vector<double> SimulateEchoes(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng) {
  if (options.model == SonarModel::kSeed) {
    const std::optional<double> echo = SimulateSeedPing(surfaces, sensor_pose, options, rng);
    return echo ? std::vector<double>{*echo} : std::vector<double>{};
  }
  return SimulateNxtPing(surfaces, sensor_pose, options, rng);
}

std::optional<double> SimulatePing(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng) {
  const std::vector<double> echoes = SimulateEchoes(surfaces, sensor_pose, options, rng);
  if (echoes.empty()) return std::nullopt;
  return echoes.front();
}

std::optional<double> SimulatePing(const world::World& world, const Pose2& sensor_pose,
                                   const SimSonarOptions& options, Rng& rng) {
  return SimulatePing(world::Surfaces(world), sensor_pose, options, rng);
}

SimSonar::SimSonar(const SimRobot& robot, SimSonarOptions options, Rng& rng, Pose2 mount,
                   Clock* clock, double ping_duration_s)
    : robot_(robot),
      options_(options),
      rng_(rng),
      mount_(mount),
      clock_(clock),
      ping_duration_s_(ping_duration_s) {
  NXTMAP_CHECK(SimSonarOptionsError(options_).empty(), "invalid SimSonarOptions");
}

Result<robot::Echoes> SimSonar::PingEchoes() {
  if (clock_ != nullptr && ping_duration_s_ > 0.0) clock_->SleepFor(FromSeconds(ping_duration_s_));
  return SimulateEchoes(robot_.surfaces(), Compose(robot_.true_pose(), mount_), options_, rng_);
}

}  // namespace nxtmap::sim
