#include "server/session/memory_estimate.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

constexpr std::uint64_t kGiB = 1024ull * 1024 * 1024;

TEST(MemoryEstimateTest, TheDefaultSessionOwnsEveryTileOfItsGrid) {
  // 1.6 m at 2 cm: 80 x 80 cells, 3 x 3 tiles, all within the sonar's reach of the 0.6 m
  // region (0.55 m of reach on each side covers the whole grid).
  const MemoryEstimate e = EstimateSessionMemory(SessionOptions{});
  EXPECT_EQ(e.maps, 100);
  EXPECT_EQ(e.width_cells, 80);
  EXPECT_EQ(e.height_cells, 80);
  EXPECT_EQ(e.table_tiles, 9u);
  EXPECT_EQ(e.reachable_tiles, 9u);
  // Nine 4 KiB tiles a map, plus the tables and the particles: between 36 and 40 KiB.
  EXPECT_GT(e.per_map_bytes, 9u * 4096u);
  EXPECT_LT(e.per_map_bytes, 40u * 1024u);
  EXPECT_EQ(e.total_bytes, 100u * e.per_map_bytes);
}

TEST(MemoryEstimateTest, OnlyTilesTheSonarCanReachCount) {
  // A 20 m grid at 2 cm (1000 x 1000 cells, 32 x 32 tiles) around the same 0.6 m region:
  // 1.7 m of reach is 85 cells, 3 or 4 tiles, one more on each side for pose errors.
  SessionOptions o;
  o.mapping.grid.width_m = 20.0;
  o.mapping.grid.height_m = 20.0;
  const MemoryEstimate e = EstimateSessionMemory(o);
  EXPECT_EQ(e.table_tiles, 32u * 32u);
  EXPECT_GE(e.reachable_tiles, 5u * 5u);
  EXPECT_LE(e.reachable_tiles, 6u * 6u);
  // Each map still holds its whole tile table (16 bytes a slot), twice.
  EXPECT_GT(e.per_map_bytes, e.reachable_tiles * 4096u + 2u * 1024u * 16u);
}

TEST(MemoryEstimateTest, GrowsWithTheMapsAndTheGrid) {
  SessionOptions o;
  o.mapping.map_count = 10'000'000;
  o.mapping.grid.width_m = 4.0;  // 200 x 200 cells
  o.mapping.grid.height_m = 4.0;
  const MemoryEstimate many = EstimateSessionMemory(o);
  EXPECT_EQ(many.width_cells, 200);
  EXPECT_GT(many.total_bytes, 100u * kGiB);
  o.mapping.map_count = 100;
  const MemoryEstimate few = EstimateSessionMemory(o);
  EXPECT_EQ(many.per_map_bytes, few.per_map_bytes);
  // 6 x 6 of the 7 x 7 tiles are within reach: about 150 KiB a map, 15 MiB for 100.
  EXPECT_EQ(few.reachable_tiles, 36u);
  EXPECT_LT(few.total_bytes, 16u * 1024 * 1024);
  o.mapping.grid.resolution_m = 0.01;  // four times the cells over the same reach
  EXPECT_GT(EstimateSessionMemory(o).per_map_bytes, 3u * few.per_map_bytes / 2u);
}

TEST(MemoryEstimateTest, BytesTextUsesBinaryUnits) {
  EXPECT_EQ(BytesText(512), "512 B");
  EXPECT_EQ(BytesText(4096ull * 1024 * 1024), "4.0 GiB");
  EXPECT_EQ(BytesText(static_cast<std::uint64_t>(11.9 * static_cast<double>(kGiB))), "11.9 GiB");
  EXPECT_EQ(BytesText(350ull * 1024 * 1024), "350 MiB");
  EXPECT_EQ(BytesText(1536), "1.5 KiB");
}

}  // namespace
}  // namespace nxtmap
