#include "common/world/arenas.h"
#include "robot-client/app/sim_driver.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>

namespace nxtmap::robot {
namespace {

// The sonar's generator is seeded apart from the motion's, so changing how often the
// sonar pings does not change the motion noise of a run.
constexpr std::uint64_t kSonarSeedOffset = 0x9E3779B97F4A7C15ull;

}  // namespace

SimDriver::SimDriver(world::World world, const DriverOptions& options)
    : world_(std::move(world)),
      truth_log_path_(options.truth_log),
      motion_rng_(options.seed),
      sonar_rng_(options.seed + kSonarSeedOffset),
      scaled_(options.speed > 0.0 ? options.speed : 1.0),
      clock_(options.realtime      ? static_cast<Clock*>(&steady_)
             : options.speed > 0.0 ? static_cast<Clock*>(&scaled_)
                                   : &fake_),
      sonar_options_(options.sim.sonar),
      body_(world_, options.sim.robot, motion_rng_),
      drive_(body_, *clock_, options.sim.drive),
      sonar_(body_, sonar_options_, sonar_rng_, Pose2{}, clock_, options.sim.ping_duration_s) {}

RobotHardware SimDriver::hardware() {
  // The simulated robot's six AA cells stay as fresh as the virtual brick's default.
  return {drive_, sonar_, *clock_, {}, {}, [] { return Result<int>(kSimBatteryMillivolts); }, {}, {}};
}

void SimDriver::Describe(protocol::Capabilities& capabilities) const {
  // The HELLO_ACK's range is the reliable one: the NXT model's walls answer every ping to
  // reliable_range_m and less often beyond; the seed's sensor answers to max_range_m.
  capabilities.sonar_range_m = sonar_options_.model == sim::SonarModel::kSeed
                                   ? sonar_options_.max_range_m
                                   : std::min(sonar_options_.reliable_range_m,
                                              sonar_options_.max_range_m);
  capabilities.sonar_half_angle_rad = sonar_options_.half_angle_rad;
  capabilities.sonar_error_m = sonar_options_.max_error_m;
  // The wheels its TACHO_REPORT counts are turned from.
  capabilities.wheel_diameter_m = drive_.options().wheel_diameter_m;
  capabilities.track_width_m = drive_.options().track_width_m;
}

Status SimDriver::Finish() {
  (void)drive_.Stop();
  if (truth_log_path_.empty()) return Status::Ok();
  return drive_.truth_log().WriteCsvFile(truth_log_path_);
}

Result<std::unique_ptr<RobotDriver>> MakeSimDriver(const DriverOptions& options) {
  Result<world::World> world = world::LoadWorld(options.world);
  if (!world) return MakeError(world.error().code, "--world: " + world.error().message);
  return std::unique_ptr<RobotDriver>(
      std::make_unique<SimDriver>(std::move(world).value(), options));
}

}  // namespace nxtmap::robot
