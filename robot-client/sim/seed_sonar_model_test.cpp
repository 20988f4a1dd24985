// The seed model reproduces the simulator's outputs from before the NXT model, draw for
// draw: the readings below were recorded from that code (the same poses, seed and options).
#include "robot-client/sim/seed_sonar_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/world/arenas.h"
#include "robot-client/sim/sim_sonar.h"

namespace nxtmap::sim {
namespace {

// Whole centimetres, -1 for no echo; then the generator's next draw after the 120 pings.
struct Recorded {
  const char* arena;
  std::vector<int> cm;
  std::uint64_t next_draw;
};

const Recorded kRecorded[] = {
    {"cluttered",
     {4,  -1, 21, 1,  35, 37, -1, -1, 24, -1, 45, 26, 7,  44, 44, 8,  47, -1, 17, 36,
      -1, 37, 14, 21, 39, 40, 52, 40, 48, -1, 37, 44, -1, -1, 18, -1, 11, 20, 39, -1,
      -1, 44, 33, -1, 15, 44, -1, -1, 49, 36, -1, 47, 28, 28, 13, -1, 35, 10, 15, 35,
      7,  48, 48, -1, -1, 46, 1,  33, -1, 4,  -1, 40, 8,  -1, -1, 1,  34, 22, 47, 48,
      -1, 31, 47, 6,  27, 47, 4,  -1, 30, 5,  37, 30, 2,  34, -1, 5,  25, 22, 9,  26,
      31, 2,  23, -1, -1, 28, 45, 35, 25, 18, -1, 20, 15, -1, 29, -1, -1, 28, 34, -1},
     3128984549434720458ULL},
    {"smooth-walls",
     {-1, -1, 25, 21, 41, -1, 4,  -1, -1, 3,  -1, 43, 40, 42, 45, 44, 44, -1, 1,  19,
      -1, 38, -1, -1, 41, -1, 1,  21, -1, -1, -1, -1, -1, -1, 33, -1, -1, 26, -1, 20,
      -1, 8,  19, -1, 11, 49, -1, -1, 47, -1, -1, 48, 34, -1, 22, -1, -1, 21, -1, -1,
      -1, -1, 47, -1, -1, 47, -1, 38, -1, 49, -1, 36, -1, -1, -1, -1, -1, -1, -1, -1,
      -1, 1,  48, 44, 9,  42, 42, 3,  -1, 34, -1, -1, 37, -1, 21, -1, -1, -1, 47, 6,
      32, -1, 13, 46, -1, 16, 49, 28, -1, -1, -1, -1, 16, -1, -1, 15, 2,  39, -1, 2},
     3430202120427996108ULL},
};

TEST(SeedSonarModelTest, ReproducesTheRecordedReadingsBitForBit) {
  for (const Recorded& rec : kRecorded) {
    const auto w = world::BuiltInArena(rec.arena);
    ASSERT_TRUE(w.ok());
    Rng rng(20261222);
    for (int i = 0; i < 120; ++i) {
      const double x = 0.3 + 0.01 * (i % 100), y = 0.3 + 0.009 * ((i * 37) % 110);
      const auto r = SimulatePing(*w, MakePose(x, y, DegToRad(13.0 * i)), SeedSonarOptions(), rng);
      const int cm = rec.cm[static_cast<std::size_t>(i)];
      if (cm < 0) {
        EXPECT_FALSE(r.has_value()) << rec.arena << " ping " << i;
      } else {
        ASSERT_TRUE(r.has_value()) << rec.arena << " ping " << i;
        // Bit for bit: the seed's quantiser gives round(x / 0.01) x 0.01.
        EXPECT_EQ(*r, static_cast<double>(cm) * 0.01) << rec.arena << " ping " << i;
      }
    }
    EXPECT_EQ(rng(), rec.next_draw) << rec.arena << ": a different number of draws";
  }
}

TEST(SeedSonarModelTest, GivesAtMostOneEcho) {
  const auto w = world::BuiltInArena("cluttered");
  ASSERT_TRUE(w.ok());
  Rng rng(5);
  const auto surfaces = world::Surfaces(*w);
  for (int i = 0; i < 200; ++i) {
    EXPECT_LE(SimulateEchoes(surfaces, MakePose(0.8, 0.8, 0.1 * i), SeedSonarOptions(), rng).size(),
              1u);
  }
}

TEST(SeedSonarModelTest, QuantisesToWholeStepsOfAtLeastOne) {
  EXPECT_EQ(QuantiseRange(0.234, 0.01), std::round(23.4) * 0.01);
  EXPECT_EQ(QuantiseRange(0.001, 0.01), 0.01);
  EXPECT_EQ(QuantiseRange(0.234, 0.0), 0.234);
  EXPECT_EQ(QuantiseRange(-0.1, 0.0), 0.0);
}

}  // namespace
}  // namespace nxtmap::sim
