#include "tests/fault_proxy/fault_plan.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <set>
#include <vector>

namespace nxtmap::fault_proxy {
namespace {

using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;

std::vector<Bytes> Chunks(std::size_t count, std::size_t size) {
  std::vector<Bytes> chunks;
  for (std::size_t i = 0; i < count; ++i) {
    Bytes chunk(size);
    for (std::size_t j = 0; j < size; ++j) chunk[j] = static_cast<std::uint8_t>(1 + (i + j) % 255);
    chunks.push_back(chunk);
  }
  return chunks;
}

struct Outcome {
  std::vector<ChunkFate> fates;
  std::vector<Bytes> bytes;
};

Outcome ApplyAll(const FaultRates& rates, std::uint64_t seed, std::vector<Bytes> chunks) {
  FaultPlan plan(rates, seed);
  Outcome out;
  for (Bytes& chunk : chunks) out.fates.push_back(plan.Apply(chunk));
  out.bytes = std::move(chunks);
  return out;
}

bool SameFates(const Outcome& a, const Outcome& b) {
  if (a.fates.size() != b.fates.size() || a.bytes != b.bytes) return false;
  for (std::size_t i = 0; i < a.fates.size(); ++i) {
    if (a.fates[i].dropped != b.fates[i].dropped || a.fates[i].delay != b.fates[i].delay ||
        a.fates[i].corrupted_bytes != b.fates[i].corrupted_bytes) {
      return false;
    }
  }
  return true;
}

TEST(FaultPlanTest, SameSeedGivesTheSameFatesAndAnotherSeedOthers) {
  const FaultRates rates{
      .corrupt_byte_probability = 0.02, .drop_frame_probability = 0.3, .jitter = 20ms};
  const Outcome a = ApplyAll(rates, 42, Chunks(300, 40));
  const Outcome b = ApplyAll(rates, 42, Chunks(300, 40));
  const Outcome c = ApplyAll(rates, 43, Chunks(300, 40));
  EXPECT_TRUE(SameFates(a, b));
  EXPECT_FALSE(SameFates(a, c));
}

TEST(FaultPlanTest, DropProbabilityOneDropsEveryChunkAndZeroNone) {
  for (const ChunkFate& fate :
       ApplyAll({.drop_frame_probability = 1.0}, 1, Chunks(500, 10)).fates) {
    EXPECT_TRUE(fate.dropped);
  }
  for (const ChunkFate& fate :
       ApplyAll({.drop_frame_probability = 0.0}, 1, Chunks(500, 10)).fates) {
    EXPECT_FALSE(fate.dropped);
  }
}

TEST(FaultPlanTest, DropsAboutTheGivenFraction) {
  int dropped = 0;
  for (const ChunkFate& fate :
       ApplyAll({.drop_frame_probability = 0.25}, 5, Chunks(4000, 4)).fates) {
    dropped += fate.dropped ? 1 : 0;
  }
  // 1000 expected, standard deviation 27: five of them either side.
  EXPECT_NEAR(dropped, 1000, 137);
}

TEST(FaultPlanTest, CorruptsAboutTheGivenFractionOfBytesEachChanged) {
  const std::vector<Bytes> clean = Chunks(100, 200);
  const Outcome out = ApplyAll({.corrupt_byte_probability = 0.1}, 9, clean);
  std::size_t changed = 0;
  std::size_t reported = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    for (std::size_t j = 0; j < clean[i].size(); ++j) changed += clean[i][j] != out.bytes[i][j];
    reported += out.fates[i].corrupted_bytes;
  }
  EXPECT_EQ(changed, reported);  // a XOR with a non-zero byte always changes the byte
  // 20000 bytes at 0.1: 2000 expected, standard deviation 42; five of them either side.
  EXPECT_NEAR(static_cast<double>(changed), 2000.0, 212.0);
}

TEST(FaultPlanTest, DelaysSpreadUniformlyOverTheJitter) {
  const Outcome out = ApplyAll({.jitter = 10ms}, 3, Chunks(2000, 1));
  Duration sum = Duration::zero();
  Duration longest = Duration::zero();
  for (const ChunkFate& fate : out.fates) {
    EXPECT_GE(fate.delay, Duration::zero());
    EXPECT_LT(fate.delay, 10ms);
    sum += fate.delay;
    longest = std::max(longest, fate.delay);
  }
  // The mean of 2000 uniform delays on [0, 10 ms): 5 ms, standard deviation 0.065 ms.
  EXPECT_NEAR(ToSeconds(sum) / 2000.0, 0.005, 0.0003);
  EXPECT_GT(longest, 9900us);
}

TEST(FaultPlanTest, DroppingDoesNotShiftTheCorruptionOfLaterChunks) {
  const std::vector<Bytes> clean = Chunks(200, 30);
  const Outcome kept = ApplyAll({.corrupt_byte_probability = 0.05}, 11, clean);
  const Outcome some_dropped =
      ApplyAll({.corrupt_byte_probability = 0.05, .drop_frame_probability = 0.5}, 11, clean);
  int compared = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    if (some_dropped.fates[i].dropped) continue;
    EXPECT_EQ(some_dropped.bytes[i], kept.bytes[i]) << "chunk " << i;
    ++compared;
  }
  EXPECT_GT(compared, 50);
}

TEST(FaultPlanTest, DirectionSeedsDifferForEveryDirectionAndConnection) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t connection = 0; connection < 1000; ++connection) {
    seeds.insert(DirectionSeed(1, Direction::kClientToUpstream, connection));
    seeds.insert(DirectionSeed(1, Direction::kUpstreamToClient, connection));
  }
  EXPECT_EQ(seeds.size(), 2000u);
  EXPECT_NE(DirectionSeed(1, Direction::kClientToUpstream, 0),
            DirectionSeed(2, Direction::kClientToUpstream, 0));
  EXPECT_EQ(DirectionSeed(1, Direction::kUpstreamToClient, 5),
            DirectionSeed(1, Direction::kUpstreamToClient, 5));
}

}  // namespace
}  // namespace nxtmap::fault_proxy
