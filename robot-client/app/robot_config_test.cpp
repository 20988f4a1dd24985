#include "robot-client/app/robot_config.h"

#include <gtest/gtest.h>

#include <string>

#include "common/config.h"
#include "common/testing/error_of.h"
#include "robot-client/sim/sim_options_yaml.h"

namespace nxtmap::robot {
namespace {

using test_support::ErrorOf;

sim::SimOptions Read(const std::string& text) {
  return ReadRobotConfig(ParseYamlText(text, "robot.yaml"), "robot.yaml");
}

TEST(RobotConfigTest, ReadsTheSimSectionOfTheServersFile) {
  const sim::SimOptions o = Read(
      "mapping:\n  maps: 20\nexplore:\n  border_m: 0.3\nsession:\n  seed: 4\n"
      "app:\n  connect_timeout_s: 2\n"
      "sim:\n  radius_m: 0.1\n  motion_noise:\n    distance_sigma_m_per_m: 0.05\n");
  sim::SimOptions expected;
  expected.robot.radius_m = 0.1;
  expected.robot.noise.distance_sigma = 0.05;
  EXPECT_EQ(o, expected);
}

TEST(RobotConfigTest, DefaultsWithoutASimSection) {
  EXPECT_EQ(Read(""), sim::SimOptions{});
  EXPECT_EQ(Read("mapping:\n  maps: 20\n"), sim::SimOptions{});
}

TEST(RobotConfigTest, TheServersWrittenSectionReadsBack) {
  sim::SimOptions o;
  o.sonar.rays = 11;
  o.drive.angular_speed_radps = 1.25;
  EXPECT_EQ(Read("app:\n  move_timeout_s: 60\n" + sim::SimOptionsToYaml(o)), o);
}

TEST(RobotConfigTest, BadValuesAndUnknownKeysNameTheKey) {
  std::string e = ErrorOf([] { (void)Read("simm:\n  radius_m: 0.1\n"); });
  EXPECT_NE(e.find("robot.yaml: simm: unknown key (line 1)"), std::string::npos) << e;
  e = ErrorOf([] { (void)Read("sim:\n  sonar:\n    soft_echo_probability: -0.5\n"); });
  EXPECT_NE(e.find("robot.yaml: sim.sonar.soft_echo_probability: must be in [0, 1]"),
            std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  e = ErrorOf([] { (void)LoadRobotConfigFile("/nonexistent/robot.yaml"); });
  EXPECT_NE(e.find("/nonexistent/robot.yaml: cannot open file"), std::string::npos) << e;
}

}  // namespace
}  // namespace nxtmap::robot
