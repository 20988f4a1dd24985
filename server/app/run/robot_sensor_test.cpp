#include "server/app/run/robot_sensor.h"

#include <gtest/gtest.h>

#include "common/angle.h"
#include "server/app/run/app_config.h"
#include "server/session/options_yaml.h"
#include "server/session/presets.h"

namespace nxtmap::app {
namespace {

protocol::Capabilities Robot(double range_m, double half_angle_deg) {
  protocol::Capabilities c;
  c.sonar_range_m = range_m;
  c.sonar_half_angle_rad = DegToRad(half_angle_deg);
  return c;
}

TEST(RobotSensorTest, TheRobotsDescriptionSetsTheBeamModelsDefaults) {
  SessionOptions o = PresetOptions(Preset::kDefault);
  const SonarSettings s = ApplyRobotSensor(o, {}, Robot(1.2, 12.5));
  EXPECT_DOUBLE_EQ(o.mapping.beam.reliable_range_m, 1.2);
  EXPECT_DOUBLE_EQ(o.mapping.beam.half_angle_rad, DegToRad(12.5));
  EXPECT_EQ(s.range.key, "mapping.beam.reliable_range_m");
  EXPECT_EQ(s.range.source, SettingSource::kRobot);
  EXPECT_DOUBLE_EQ(s.half_angle.value, 12.5);
  EXPECT_EQ(s.Describe(o), "sonar (beam model, preset default): range 1.2 m (robot), half-angle 12.5 deg (robot)");
  EXPECT_EQ(s.ToJson()["mapping.beam.half_angle_deg"]["source"], "robot");
}

TEST(RobotSensorTest, AConfigKeyWinsAndTheRangeIsCappedAtTheMaximum) {
  SessionOptions o = PresetOptions(Preset::kDefault);
  o.mapping.beam.half_angle_rad = DegToRad(10.0);
  const SonarSettings s = ApplyRobotSensor(o, {false, true}, Robot(3.0, 20.0));
  EXPECT_DOUBLE_EQ(o.mapping.beam.reliable_range_m, o.mapping.beam.max_range_m);
  EXPECT_DOUBLE_EQ(o.mapping.beam.half_angle_rad, DegToRad(10.0));
  EXPECT_EQ(s.half_angle.source, SettingSource::kConfig);
}

TEST(RobotSensorTest, TheSeedPresetKeepsTheSeedsSensor) {
  SessionOptions o = PresetOptions(Preset::kSeed);
  const SessionOptions before = o;
  const SonarSettings s = ApplyRobotSensor(o, {}, Robot(1.6, 15.0));
  EXPECT_EQ(o.mapping.sonar.range_m, before.mapping.sonar.range_m);
  EXPECT_EQ(o.mapping.sonar.half_angle_rad, before.mapping.sonar.half_angle_rad);
  EXPECT_EQ(s.range.key, "mapping.sonar.range_m");
  EXPECT_EQ(s.range.source, SettingSource::kPreset);
}

TEST(RobotSensorTest, ANonsenseDescriptionIsIgnored) {
  SessionOptions o = PresetOptions(Preset::kDefault);
  const SonarSettings s = ApplyRobotSensor(o, {}, Robot(0.0, 95.0));
  EXPECT_DOUBLE_EQ(o.mapping.beam.reliable_range_m, BeamModelOptions{}.reliable_range_m);
  EXPECT_EQ(s.range.source, SettingSource::kModel);
  // A range inside the beam model's minimum range would make the config invalid: ignored too.
  ApplyRobotSensor(o, {}, Robot(0.05, 15.0));
  EXPECT_DOUBLE_EQ(o.mapping.beam.reliable_range_m, BeamModelOptions{}.reliable_range_m);
  EXPECT_NO_THROW((void)ParseAppConfigText(SessionOptionsToYaml(o), "t.yaml"));
}

TEST(RobotSensorTest, TheConfigFileSaysWhichKeysItSet) {
  const AppConfig c = ParseAppConfigText("mapping:\n  beam:\n    half_angle_deg: 12\n", "t.yaml");
  EXPECT_EQ(c.sonar_keys, (SonarKeysSet{false, true}));
  EXPECT_EQ(ParseAppConfigText("preset: seed\nmapping:\n  sonar:\n    range_m: 0.4\n", "t.yaml").sonar_keys,
            (SonarKeysSet{true, false}));
  EXPECT_EQ(ParseAppConfigText("", "t.yaml").session.preset, Preset::kDefault);
}

}  // namespace
}  // namespace nxtmap::app
