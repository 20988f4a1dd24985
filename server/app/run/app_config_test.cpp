#include "server/app/run/app_config.h"

#include <gtest/gtest.h>

#include <string>

#include "common/angle.h"
#include "common/testing/error_of.h"

namespace nxtmap::app {
namespace {

using test_support::ErrorOf;

TEST(AppConfigTest, ReadsTheSimSection) {
  const AppConfig c = ParseAppConfigText(
      "app:\n  connect_timeout_s: 2\n"
      "sim:\n"
      "  radius_m: 0.09\n"
      "  motion_noise: {rotation_sigma_rad_per_rad: 0.1, heading_drift_sigma_rad_per_m: 0.05}\n"
      "  drive: {angular_speed_deg_per_s: 45}\n"
      "  sonar: {max_range_m: 1.0, rays: 11, spurious_probability: 0}\n",
      "config.yaml");
  sim::SimOptions expected;
  expected.robot.radius_m = 0.09;
  expected.robot.noise.rotation_sigma = 0.1;
  expected.robot.noise.heading_drift_sigma_rad_per_m = 0.05;
  expected.drive.angular_speed_radps = DegToRad(45.0);
  expected.sonar.max_range_m = 1.0;
  expected.sonar.rays = 11;
  expected.sonar.spurious_probability = 0.0;
  EXPECT_EQ(c.sim, expected);
  EXPECT_EQ(c.connect_timeout, std::chrono::seconds(2));
}

TEST(AppConfigTest, NoSimSectionKeepsTheSimulatorsDefaults) {
  EXPECT_EQ(ParseAppConfigText("app:\n  reply_timeout_s: 3\n", "config.yaml").sim,
            sim::SimOptions{});
  EXPECT_EQ(ParseAppConfigText("", "config.yaml").sim, sim::SimOptions{});
}

TEST(AppConfigTest, BadSimValueNamesTheKeyPathAndLine) {
  std::string e = ErrorOf([] {
    (void)ParseAppConfigText("sim:\n  drive:\n    max_step_m: 0\n", "config.yaml");
  });
  EXPECT_NE(e.find("config.yaml: sim.drive.max_step_m: must be > 0, got '0' (line 3)"),
            std::string::npos) << e;
  e = ErrorOf([] { (void)ParseAppConfigText("sim:\n  sonar:\n    beams: 3\n", "config.yaml"); });
  EXPECT_NE(e.find("config.yaml: sim.sonar.beams: unknown key (line 3)"), std::string::npos) << e;
  e = ErrorOf([] { (void)ParseAppConfigText("simulator:\n  radius_m: 1\n", "config.yaml"); });
  EXPECT_NE(e.find("simulator: unknown key (line 1); known keys: app, explore, mapping, "
                   "preset, session, sim"),
            std::string::npos) << e;
}

TEST(AppConfigTest, WrittenYamlReadsBackExactly) {
  AppConfig c;
  c.reconnect_for = std::chrono::seconds(7);
  c.sim.robot.noise.distance_sigma = 0.04;
  c.sim.robot.noise.rotation_bias = -0.01;
  c.sim.drive.max_step_rad = DegToRad(0.25);
  c.sim.sonar.half_angle_rad = DegToRad(15.0);
  c.sim.sonar.soft_echo_probability = 1.0 / 3.0;
  c.sim.ping_duration_s = 0.05;
  const std::string yaml = AppConfigToYaml(c);
  const AppConfig back = ParseAppConfigText(yaml, "effective config");
  EXPECT_EQ(back.sim, c.sim);
  EXPECT_EQ(back.reconnect_for, c.reconnect_for);
  EXPECT_EQ(AppConfigToYaml(back), yaml);
  EXPECT_NE(yaml.find("\nsim:\n  radius_m: 0.08\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("    half_angle_deg: 15\n"), std::string::npos) << yaml;
  // The defaults too: a session without a sim section records (and re-runs on) them.
  EXPECT_EQ(ParseAppConfigText(AppConfigToYaml(AppConfig{}), "effective config").sim,
            sim::SimOptions{});
}

TEST(AppConfigTest, TimesAndTheMemoryLimitAreBounded) {
  std::string e =
      ErrorOf([] { (void)ParseAppConfigText("app:\n  connect_timeout_s: 1e300\n", "c.yaml"); });
  EXPECT_NE(e.find("c.yaml: app.connect_timeout_s: must be in (0, 86400], got '1e300' (line 2)"),
            std::string::npos)
      << e;
  e = ErrorOf([] { (void)ParseAppConfigText("app:\n  reconnect_for_s: -1\n", "c.yaml"); });
  EXPECT_NE(e.find("app.reconnect_for_s: must be in [0, 86400]"), std::string::npos) << e;
  e = ErrorOf([] { (void)ParseAppConfigText("app:\n  memory_limit_mb: 0\n", "c.yaml"); });
  EXPECT_NE(e.find("app.memory_limit_mb: must be in [1, 16777216], got '0'"), std::string::npos)
      << e;
  EXPECT_EQ(ParseAppConfigText("app:\n  memory_limit_mb: 512\n", "c.yaml").memory_limit_mb, 512);
  EXPECT_EQ(AppConfig{}.memory_limit_mb, 4096);
}

TEST(AppConfigTest, AMapSetOverTheMemoryLimitIsRefusedWithItsEstimate) {
  AppConfig c;
  EXPECT_TRUE(CheckMemory(c).ok());
  c.session.mapping.map_count = 10'000'000;
  c.session.mapping.grid.width_m = 4.0;
  c.session.mapping.grid.height_m = 4.0;
  const Status s = CheckMemory(c);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kInvalidArgument);
  const std::string& m = s.error().message;
  EXPECT_NE(m.find("mapping.maps x mapping.grid: needs about "), std::string::npos) << m;
  EXPECT_NE(m.find(" for 10000000 maps of 200 x 200 cells"), std::string::npos) << m;
  EXPECT_NE(m.find("the limit is 4.0 GiB (app.memory_limit_mb: 4096)"), std::string::npos) << m;
  // The limit decides: 100,000 default maps (3.5 GiB) pass under 4 GiB, not under 1 GiB.
  AppConfig d;
  d.session.mapping.map_count = 100'000;
  EXPECT_TRUE(CheckMemory(d).ok());
  d.memory_limit_mb = 1024;
  EXPECT_FALSE(CheckMemory(d).ok());
}

TEST(AppConfigTest, TheMemoryLimitIsWrittenAndReadBack) {
  AppConfig c;
  c.memory_limit_mb = 1234;
  const std::string yaml = AppConfigToYaml(c);
  EXPECT_NE(yaml.find("  memory_limit_mb: 1234\n"), std::string::npos) << yaml;
  EXPECT_EQ(ParseAppConfigText(yaml, "effective config").memory_limit_mb, 1234);
}

}  // namespace
}  // namespace nxtmap::app
