// The `seed` preset with the seed's simulated sensor is the seed report's system exactly as
// nxtmap ran it before the beam model: its map, its odometry-only map and its trajectory
// are byte for byte those recorded then (tests/e2e/data/seed_outputs/, written by the
// server of that time from the same worlds, seeds and configs).
#include <gtest/gtest.h>

#include <string>

#include "common/testing/temp_files.h"
#include "tests/e2e/e2e_support.h"

namespace {

using namespace nxtmap::e2e;

void ExpectRecordedOutputs(const std::string& out, const std::string& recorded) {
  for (const char* file : {"map.pgm", "odometry_map.pgm", "trajectory.csv"}) {
    const std::string want = nxtmap::test_support::ReadFile(kData + "/seed_outputs/" + recorded + "/" + file);
    ASSERT_FALSE(want.empty()) << file;
    EXPECT_TRUE(nxtmap::test_support::ReadFile(out + "/" + file) == want) << recorded << "/" << file;
  }
}

TEST(SeedPresetTest, TheDefaultArenaGivesTheRecordedOutputs) {
  const std::string out = FreshDir("seed_preset_default").string();
  const ProcessRun r = Shell(kServer + " --headless --robot sim:default --seed 4 --config " + kData +
                             "/seed_preset.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectRecordedOutputs(out, "default");
}

TEST(SeedPresetTest, TheSmallWorldGivesTheRecordedOutputs) {
  const std::string out = FreshDir("seed_preset_small").string();
  const ProcessRun r = Shell(kServer + " --headless --robot sim:" + kData + "/small.yaml --seed 3 --config " +
                             kData + "/small_seed_preset.yaml --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ExpectRecordedOutputs(out, "small");
}

}  // namespace
