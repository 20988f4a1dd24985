// The simulated NXT ultrasonic sensor; parameters from seed 3.2 (docs/algorithms.md,
// "Perception model": R = 0.5 m, beta = 20 degrees, e = +/-0.05 m).
#include "robot-client/sim/sim_sonar.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "common/check.h"
#include "common/world/geometry.h"

namespace nxtmap::sim {
namespace {

// The hits of the rays across the cone that could answer, nearest first. The rays are
// spread evenly from edge to edge, plus one toward every surface feature inside the cone
// (geometry.h FeatureHeadings), so the nearest surface point in the cone is found exactly.
// Smooth surfaces met at steep incidence reflect the sound away (seed 3.2) and are left
// out here; soft ones are decided per ping by the caller.
std::vector<world::RayHit> ConeHits(const std::vector<world::Obstacle>& surfaces, const Pose2& sensor,
                             const SimSonarOptions& o) {
  std::vector<double> offsets;
  const int n = std::max(o.rays, 1);
  for (int i = 0; i < n; ++i) {
    offsets.push_back(n == 1 ? 0.0 : -o.half_angle_rad + 2.0 * o.half_angle_rad * i / (n - 1));
  }
  for (double heading : world::FeatureHeadings(surfaces, sensor.Position())) {
    const double offset = AngleDiff(heading, sensor.theta);
    if (std::abs(offset) <= o.half_angle_rad) offsets.push_back(offset);
  }
  std::vector<world::RayHit> hits;
  for (double offset : offsets) {
    const double heading = sensor.theta + offset;
    const auto hit = world::CastRay(surfaces, sensor.Position(), heading, o.max_range_m);
    if (!hit) continue;
    if (hit->material == world::Material::kSmooth &&
        world::IncidenceAngle(heading, *hit) > o.smooth_max_incidence_rad) {
      continue;
    }
    hits.push_back(*hit);
  }
  std::sort(hits.begin(), hits.end(),
            [](const world::RayHit& a, const world::RayHit& b) { return a.range_m < b.range_m; });
  return hits;
}

double Quantise(double range_m, double resolution_m) {
  if (resolution_m <= 0.0) return std::max(range_m, 0.0);
  return std::max(std::round(range_m / resolution_m) * resolution_m, resolution_m);
}

}  // namespace

std::optional<double> SimulatePing(const std::vector<world::Obstacle>& surfaces,
                                   const Pose2& sensor_pose, const SimSonarOptions& options,
                                   Rng& rng) {
  // A rare spurious reading (cross-talk, a stray echo), anywhere in range.
  if (rng.Bernoulli(options.spurious_probability)) {
    return Quantise(rng.Uniform(0.0, options.max_range_m), options.resolution_m);
  }
  std::map<std::size_t, bool> soft_answers;  // one draw per soft surface per ping
  for (const world::RayHit& hit : ConeHits(surfaces, sensor_pose, options)) {
    if (hit.material == world::Material::kSoft) {
      auto it = soft_answers.find(hit.surface);
      if (it == soft_answers.end()) {
        it = soft_answers.emplace(hit.surface, rng.Bernoulli(options.soft_echo_probability)).first;
      }
      if (!it->second) continue;
    }
    const double error = std::clamp(rng.Gaussian(options.noise_sigma_m), -options.max_error_m,
                                    options.max_error_m);
    return Quantise(hit.range_m + error, options.resolution_m);
  }
  return std::nullopt;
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
  NXTMAP_CHECK(options_.max_range_m > 0.0 && options_.half_angle_rad >= 0.0,
               "SimSonarOptions: range must be > 0 and the half-angle >= 0");
}

Result<std::optional<double>> SimSonar::Ping() {
  if (clock_ != nullptr && ping_duration_s_ > 0.0) clock_->SleepFor(FromSeconds(ping_duration_s_));
  return SimulatePing(robot_.surfaces(), Compose(robot_.true_pose(), mount_), options_, rng_);
}

}  // namespace nxtmap::sim
