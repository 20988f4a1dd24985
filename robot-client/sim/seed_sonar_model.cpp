// The seed's sonar; parameters from seed 3.2 (docs/algorithms.md, "Perception model":
// R = 0.5 m, beta = 20 degrees, e = +/-0.05 m).
#include "robot-client/sim/seed_sonar_model.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "robot-client/sim/sonar_cone.h"

namespace nxtmap::sim {
namespace {

// The hits of the rays across the cone that could answer, nearest first. Smooth surfaces
// met at steep incidence reflect the sound away (seed 3.2) and are left out here; soft ones
// are decided per ping by the caller.
std::vector<world::RayHit> ConeHits(const std::vector<world::Obstacle>& surfaces,
                                    const Pose2& sensor, const SimSonarOptions& o) {
  std::vector<world::RayHit> hits;
  for (const ConeRayHit& h : CastCone(surfaces, sensor, o.half_angle_rad, o.rays, o.max_range_m)) {
    if (h.hit.material == world::Material::kSmooth && h.incidence_rad > o.smooth_max_incidence_rad) {
      continue;
    }
    hits.push_back(h.hit);
  }
  std::sort(hits.begin(), hits.end(),
            [](const world::RayHit& a, const world::RayHit& b) { return a.range_m < b.range_m; });
  return hits;
}

}  // namespace

double QuantiseRange(double range_m, double resolution_m) {
  if (resolution_m <= 0.0) return std::max(range_m, 0.0);
  return std::max(std::round(range_m / resolution_m) * resolution_m, resolution_m);
}

std::optional<double> SimulateSeedPing(const std::vector<world::Obstacle>& surfaces,
                                       const Pose2& sensor_pose, const SimSonarOptions& options,
                                       Rng& rng) {
  // A rare spurious reading (cross-talk, a stray echo), anywhere in range.
  if (rng.Bernoulli(options.spurious_probability)) {
    return QuantiseRange(rng.Uniform(0.0, options.max_range_m), options.resolution_m);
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
    return QuantiseRange(hit.range_m + error, options.resolution_m);
  }
  return std::nullopt;
}

}  // namespace nxtmap::sim
