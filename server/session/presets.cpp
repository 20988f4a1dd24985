#include "server/session/presets.h"

namespace nxtmap {

SessionOptions PresetOptions(Preset preset) {
  SessionOptions o;
  o.preset = preset;
  if (preset == Preset::kSeed) {
    // The seed's exploration (seed 3.3): breadth-first nodes in BFS order, every node swept
    // in full when reached, a blocked link removed at once, every link driven.
    o.explore = SeedExploration(o.explore);
    return o;
  }
  ParticleSetOptions& m = o.mapping;
  m.sonar_model = SonarModelKind::kBeam;
  // Calibrated against the simulated NXT's measured motion (tools/motion_harness): its
  // heading drifts by about 1 degree per metre driven, which the seed's B underrates.
  m.motion.b = 0.0175;
  m.sweep_turn_noise = 1.0;
  m.resampling.method = ResamplingMethod::kSystematic;
  m.resampling.min_effective_fraction = 0.5;
  o.synchronise_to = SynchroniseTo::kWeightedMean;
  return o;
}

const char* ToString(Preset preset) {
  switch (preset) {
    case Preset::kSeed: return "seed";
    case Preset::kDefault: return "default";
  }
  return "default";
}

std::optional<Preset> ParsePreset(const std::string& name) {
  if (name == "seed") return Preset::kSeed;
  if (name == "default") return Preset::kDefault;
  return std::nullopt;
}

}  // namespace nxtmap
