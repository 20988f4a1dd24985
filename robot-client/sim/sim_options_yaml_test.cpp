#include "robot-client/sim/sim_options_yaml.h"

#include <gtest/gtest.h>

#include <string>

#include "common/angle.h"
#include "common/testing/error_of.h"

namespace nxtmap::sim {
namespace {

using test_support::ErrorOf;

SimOptions Read(const std::string& text) {
  const ConfigReader root(ParseYamlText(text, "t.yaml"), "", "t.yaml");
  return ReadSimOptions(root.Section(kSimSection));
}

constexpr const char* kEveryKey = R"(sim:
  radius_m: 0.1
  motion_noise:
    rotation_sigma_rad_per_rad: 0.05
    distance_sigma_m_per_m: 0.03
    heading_drift_sigma_rad_per_m: 0.04
    rotation_bias_rad_per_rad: -0.02
    distance_bias_m_per_m: 0.01
  drive:
    linear_speed_m_per_s: 0.2
    angular_speed_deg_per_s: 90
    max_step_m: 0.002
    max_step_deg: 0.5
  sonar:
    max_range_m: 1.5
    half_angle_deg: 12.5
    rays: 21
    noise_sigma_m: 0.03
    max_error_m: 0.08
    resolution_m: 0
    smooth_max_incidence_deg: 40
    soft_echo_probability: 0.6
    spurious_probability: 0.05
    ping_duration_s: 0.075
)";

TEST(SimOptionsYamlTest, ReadsEveryKey) {
  const SimOptions o = Read(kEveryKey);
  EXPECT_EQ(o.robot.radius_m, 0.1);
  EXPECT_EQ(o.robot.noise.rotation_sigma, 0.05);
  EXPECT_EQ(o.robot.noise.distance_sigma, 0.03);
  EXPECT_EQ(o.robot.noise.heading_drift_sigma_rad_per_m, 0.04);
  EXPECT_EQ(o.robot.noise.rotation_bias, -0.02);
  EXPECT_EQ(o.robot.noise.distance_bias, 0.01);
  EXPECT_EQ(o.drive.linear_speed_mps, 0.2);
  EXPECT_EQ(o.drive.angular_speed_radps, DegToRad(90.0));
  EXPECT_EQ(o.drive.max_step_m, 0.002);
  EXPECT_EQ(o.drive.max_step_rad, DegToRad(0.5));
  EXPECT_EQ(o.sonar.max_range_m, 1.5);
  EXPECT_EQ(o.sonar.half_angle_rad, DegToRad(12.5));
  EXPECT_EQ(o.sonar.rays, 21);
  EXPECT_EQ(o.sonar.noise_sigma_m, 0.03);
  EXPECT_EQ(o.sonar.max_error_m, 0.08);
  EXPECT_EQ(o.sonar.resolution_m, 0.0);
  EXPECT_EQ(o.sonar.smooth_max_incidence_rad, DegToRad(40.0));
  EXPECT_EQ(o.sonar.soft_echo_probability, 0.6);
  EXPECT_EQ(o.sonar.spurious_probability, 0.05);
  EXPECT_EQ(o.ping_duration_s, 0.075);
}

TEST(SimOptionsYamlTest, AbsentKeysKeepTheCompiledInDefaults) {
  EXPECT_EQ(Read(""), SimOptions{});
  EXPECT_EQ(Read("sim:\n"), SimOptions{});
  EXPECT_EQ(Read("sim:\n  sonar: {}\n"), SimOptions{});
  SimOptions one_key;
  one_key.sonar.rays = 7;
  EXPECT_EQ(Read("sim:\n  sonar:\n    rays: 7\n"), one_key);
  // The documented defaults are the structs' (the NXT's calibration).
  const SimOptions d;
  EXPECT_EQ(d.robot.radius_m, 0.08);
  EXPECT_EQ(d.robot.noise.rotation_sigma, 0.018);
  EXPECT_EQ(d.drive.angular_speed_radps, DegToRad(60.0));
  EXPECT_EQ(d.sonar.model, SonarModel::kNxt);
  EXPECT_EQ(d.sonar.max_range_m, 2.54);
  EXPECT_EQ(d.sonar.half_angle_rad, DegToRad(15.0));
  EXPECT_EQ(d.ping_duration_s, 0.03);
}

TEST(SimOptionsYamlTest, BadValueNamesTheKeyPathAndLine) {
  std::string e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    rays: 0\n"); });
  EXPECT_NE(e.find("t.yaml: sim.sonar.rays: must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim:\n  motion_noise:\n    rotation_sigma_rad_per_rad: lots\n"); });
  EXPECT_NE(e.find("sim.motion_noise.rotation_sigma_rad_per_rad: expected a number, got 'lots'"),
            std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    spurious_probability: 1.5\n"); });
  EXPECT_NE(e.find("sim.sonar.spurious_probability: must be in [0, 1]"), std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim:\n  drive:\n    linear_speed_m_per_s: .inf\n"); });
  EXPECT_NE(e.find("sim.drive.linear_speed_m_per_s: must be a finite number"), std::string::npos)
      << e;

  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    half_angle_deg: 90\n"); });
  EXPECT_NE(e.find("sim.sonar.half_angle_deg: must be in (0, 90)"), std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim:\n  motion_noise:\n    distance_bias_m_per_m: -1\n"); });
  EXPECT_NE(e.find("sim.motion_noise.distance_bias_m_per_m: must be in (-1, 1)"),
            std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim:\n  radius_m: -0.1\n"); });
  EXPECT_NE(e.find("sim.radius_m: must be > 0"), std::string::npos) << e;

  e = ErrorOf([] { (void)Read("sim: 3\n"); });
  EXPECT_NE(e.find("sim: expected a mapping"), std::string::npos) << e;
}

TEST(SimOptionsYamlTest, UnknownKeysAreRefused) {
  std::string e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    rayz: 3\n"); });
  EXPECT_NE(e.find("sim.sonar.rayz: unknown key (line 3)"), std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  turn_noise: 0.1\n"); });
  EXPECT_NE(e.find("sim.turn_noise: unknown key (line 2)"), std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  motion_noise:\n    rotation_sigma: 0.1\n"); });
  EXPECT_NE(e.find("sim.motion_noise.rotation_sigma: unknown key"), std::string::npos) << e;
}

TEST(SimOptionsYamlTest, WrittenYamlReadsBackExactly) {
  EXPECT_EQ(Read(SimOptionsToYaml(SimOptions{})), SimOptions{});
  const SimOptions every = Read(kEveryKey);
  EXPECT_EQ(Read(SimOptionsToYaml(every)), every);
  // Values no file would hold: to the last bit anyway (angles within an ulp are written
  // so that DegToRad gives them back).
  SimOptions odd;
  odd.robot.radius_m = 0.1 + 0.2;
  odd.robot.noise.heading_drift_sigma_rad_per_m = 1.0 / 3.0;
  odd.drive.angular_speed_radps = DegToRad(33.3);
  odd.sonar.half_angle_rad = DegToRad(17.123456789);
  odd.sonar.smooth_max_incidence_rad = DegToRad(0.1);
  odd.ping_duration_s = 1e-7;
  EXPECT_EQ(Read(SimOptionsToYaml(odd)), odd);
  const std::string text = SimOptionsToYaml(SimOptions{});
  EXPECT_EQ(text.rfind("sim:\n  radius_m: 0.08\n", 0), 0u) << text;
  EXPECT_NE(text.find("    angular_speed_deg_per_s: 60\n"), std::string::npos) << text;
  EXPECT_NE(text.find("    model: nxt\n    max_range_m: 2.54\n    half_angle_deg: 15\n"),
            std::string::npos) << text;
}

TEST(SimOptionsYamlTest, ModelSeedSelectsTheSeedsSensorAndItsDefaults) {
  SimOptions seed;
  seed.sonar = SeedSonarOptions();
  EXPECT_EQ(Read("sim:\n  sonar:\n    model: seed\n"), seed);
  EXPECT_EQ(seed.sonar.max_range_m, 0.5);
  EXPECT_EQ(seed.sonar.half_angle_rad, DegToRad(20.0));
  // The other keys override the seed's values, wherever they stand in the section.
  seed.sonar.rays = 9;
  EXPECT_EQ(Read("sim:\n  sonar:\n    rays: 9\n    model: seed\n"), seed);
  EXPECT_EQ(Read(SimOptionsToYaml(seed)), seed);
  EXPECT_EQ(SimOptionsToYaml(seed).find("reliable_range_m"), std::string::npos);
  EXPECT_EQ(Read("sim:\n  sonar:\n    model: nxt\n"), SimOptions{});
}

TEST(SimOptionsYamlTest, ReadsTheNxtModelsKeys) {
  const SimOptions o = Read(
      "sim:\n  sonar:\n    reliable_range_m: 1.4\n    bias_scale: 1\n    bias_offset_m: -0.01\n"
      "    min_range_m: 0.05\n    oblique_full_deg: 20\n    oblique_zero_deg: 70\n"
      "    large_target_m: 0.5\n    max_echoes: 1\n    min_echo_separation_m: 0.1\n");
  EXPECT_EQ(o.sonar.reliable_range_m, 1.4);
  EXPECT_EQ(o.sonar.bias_scale, 1.0);
  EXPECT_EQ(o.sonar.bias_offset_m, -0.01);
  EXPECT_EQ(o.sonar.min_range_m, 0.05);
  EXPECT_EQ(o.sonar.oblique_full_rad, DegToRad(20.0));
  EXPECT_EQ(o.sonar.oblique_zero_rad, DegToRad(70.0));
  EXPECT_EQ(o.sonar.large_target_m, 0.5);
  EXPECT_EQ(o.sonar.max_echoes, 1);
  EXPECT_EQ(o.sonar.min_echo_separation_m, 0.1);
  EXPECT_EQ(Read(SimOptionsToYaml(o)), o);
}

TEST(SimOptionsYamlTest, BadSonarModelKeysNameTheKey) {
  std::string e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    model: lego\n"); });
  EXPECT_NE(e.find("t.yaml: sim.sonar.model: expected nxt or seed, got 'lego'"), std::string::npos)
      << e;
  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    model: seed\n    max_echoes: 8\n"); });
  EXPECT_NE(e.find("sim.sonar.max_echoes: applies to model nxt only (model is seed)"),
            std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    max_echoes: 9\n"); });
  EXPECT_NE(e.find("sim.sonar.max_echoes: must be in [1, 8]"), std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    min_range_m: 3\n"); });
  EXPECT_NE(e.find("sim.sonar.min_range_m: min_range_m must be below max_range_m"),
            std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    oblique_full_deg: 85\n"); });
  EXPECT_NE(e.find("sim.sonar.oblique_full_deg: oblique_full_deg must be below oblique_zero_deg"),
            std::string::npos) << e;
}

}  // namespace
}  // namespace nxtmap::sim
