// The NXT ultrasonic sensor model. The figures come from public characterisations of the
// sensor, each named in robot-client/sim/README.md ("The NXT sonar model: figures and
// sources"); where a source gives no number the README says what was chosen and why.
#include "robot-client/sim/nxt_sonar_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <variant>

#include "robot-client/sim/seed_sonar_model.h"

namespace nxtmap::sim {
namespace {

// Nearer than the minimum range: one forum measurement (the leJOS forum thread on readings
// at 2-5 cm) saw the right reading about one time in five, and 255 or a far-off value
// (67 cm for a board at 2 cm) otherwise. The odd readings are drawn uniformly up to 1 m.
constexpr double kCloseRightProbability = 0.2;
constexpr double kCloseLostProbability = 0.4;  // the rest give an odd reading
constexpr double kOddReadingMaxM = 1.0;
// The fraction of a target's cone in which it answers fully.
constexpr double kFullConeFraction = 0.6;
// A surface's echo comes from the nearest of its rays that is at least this fraction as
// likely to answer as its best one: the first part of the surface that echoes strongly.
constexpr double kEchoRayFraction = 0.5;

double Ramp(double x, double full_up_to, double zero_at) {
  if (x <= full_up_to) return 1.0;
  if (x >= zero_at) return 0.0;
  return (zero_at - x) / (zero_at - full_up_to);
}

double Length(Vec2 v) { return std::hypot(v.x, v.y); }

struct SurfaceEcho {
  std::size_t surface = 0;
  double probability = 0.0;  // the best ray's
  double range_m = 0.0;      // the nearest strong ray's
};

// Per surface in the cone: its chance of answering and its echo's true range, nearest first.
std::vector<SurfaceEcho> SurfaceEchoes(const std::vector<world::Obstacle>& surfaces,
                                       const Pose2& sensor, const SimSonarOptions& o) {
  std::map<std::size_t, std::vector<std::pair<double, double>>> rays;  // surface: (p, range)
  for (const ConeRayHit& ray : CastCone(surfaces, sensor, o.half_angle_rad, o.rays, o.max_range_m)) {
    const double strength =
        TargetStrength(TargetExtent(surfaces[ray.hit.surface]), ray.hit.material, o);
    const double p = RayAnswerProbability(ray, strength, o);
    if (p > 0.0) rays[ray.hit.surface].emplace_back(p, ray.hit.range_m);
  }
  std::vector<SurfaceEcho> echoes;
  for (const auto& [surface, list] : rays) {
    SurfaceEcho e{surface, 0.0, 0.0};
    for (const auto& [p, range] : list) e.probability = std::max(e.probability, p);
    bool first = true;
    for (const auto& [p, range] : list) {
      if (p < kEchoRayFraction * e.probability) continue;
      if (first || range < e.range_m) e.range_m = range;
      first = false;
    }
    echoes.push_back(e);
  }
  std::sort(echoes.begin(), echoes.end(), [](const SurfaceEcho& a, const SurfaceEcho& b) {
    return a.range_m != b.range_m ? a.range_m < b.range_m : a.surface < b.surface;
  });
  return echoes;
}

}  // namespace

double TargetExtent(const world::Obstacle& obstacle) {
  return std::visit(
      [](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, world::Circle>) {
          return 2.0 * s.radius_m;
        } else if constexpr (std::is_same_v<T, world::Segment>) {
          return Length(s.b - s.a);
        } else if constexpr (std::is_same_v<T, world::Box>) {
          return std::max(s.width_m, s.height_m);
        } else {
          double lo_x = s.vertices.front().x, hi_x = lo_x, lo_y = s.vertices.front().y, hi_y = lo_y;
          for (const Vec2& v : s.vertices) {
            lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x);
            lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
          }
          return std::max(hi_x - lo_x, hi_y - lo_y);
        }
      },
      obstacle.shape);
}

double TargetStrength(double extent_m, world::Material material, const SimSonarOptions& o) {
  double strength = std::clamp(extent_m / o.large_target_m, kMinSizeStrength, 1.0);
  if (material == world::Material::kSoft) strength *= o.soft_echo_probability;
  return strength;
}

double RayAnswerProbability(const ConeRayHit& ray, double strength, const SimSonarOptions& o) {
  const double cone_rad = o.half_angle_rad * (0.4 + 0.6 * strength);
  const double axis = Ramp(std::abs(ray.offset_rad), kFullConeFraction * cone_rad, cone_rad);
  const double incidence =
      ray.hit.material == world::Material::kSmooth
          ? (ray.incidence_rad <= o.smooth_max_incidence_rad ? 1.0 : 0.0)
          : Ramp(ray.incidence_rad, o.oblique_full_rad, o.oblique_zero_rad);
  const double k = 0.3 + 0.7 * strength;
  const double range = Ramp(ray.hit.range_m, o.reliable_range_m * k, o.max_range_m * k);
  const double soft = ray.hit.material == world::Material::kSoft ? o.soft_echo_probability : 1.0;
  return axis * incidence * range * soft;
}

double BiasedRange(double true_range_m, const SimSonarOptions& o) {
  return o.bias_scale * true_range_m + o.bias_offset_m;
}

std::vector<double> SimulateNxtPing(const std::vector<world::Obstacle>& surfaces,
                                    const Pose2& sensor_pose, const SimSonarOptions& o, Rng& rng) {
  std::vector<double> readings;
  // A false echo (cross-talk, a multipath return) anywhere the sensor can answer.
  if (rng.Bernoulli(o.spurious_probability)) {
    readings.push_back(QuantiseRange(rng.Uniform(o.min_range_m, o.max_range_m), o.resolution_m));
  }
  for (const SurfaceEcho& e : SurfaceEchoes(surfaces, sensor_pose, o)) {
    if (!rng.Bernoulli(e.probability)) continue;
    if (e.range_m < o.min_range_m) {
      const double u = rng.Uniform();
      if (u >= kCloseRightProbability && u < kCloseRightProbability + kCloseLostProbability) continue;
      if (u >= kCloseRightProbability) {
        readings.push_back(QuantiseRange(rng.Uniform(o.min_range_m, kOddReadingMaxM), o.resolution_m));
        continue;
      }
    }
    const double error = std::clamp(rng.Gaussian(o.noise_sigma_m), -o.max_error_m, o.max_error_m);
    const double reading = QuantiseRange(BiasedRange(e.range_m, o) + error, o.resolution_m);
    if (reading <= o.max_range_m + 1e-9) readings.push_back(reading);
  }
  std::sort(readings.begin(), readings.end());
  std::vector<double> echoes;
  for (double r : readings) {
    if (!echoes.empty() && (r <= echoes.back() || r - echoes.back() < o.min_echo_separation_m)) {
      continue;  // one echo: the sensor cannot part returns this close
    }
    if (static_cast<int>(echoes.size()) == o.max_echoes) break;
    echoes.push_back(r);
  }
  return echoes;
}

}  // namespace nxtmap::sim
