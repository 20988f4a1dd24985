#include "server/app/eval/map_scores.h"

#include <gtest/gtest.h>

namespace nxtmap::app {
namespace {

// A 1 m x 1 m walled world with one 0.2 m box, and maps of 0.02 m cells drawn by hand.
class MapScoresTest : public ::testing::Test {
 protected:
  MapScoresTest() {
    world_.name = "t";
    world_.width_m = 1.0;
    world_.height_m = 1.0;
    world_.start = {0.5, 0.5, 0.0};
    world_.obstacles.push_back({world::Box{{0.6, 0.6}, 0.2, 0.2}, world::Material::kNormal});
  }
  // Occupied where the truth has a surface, free elsewhere inside the walls.
  RosMap PerfectMap() const {
    RosMap map(50, 50, 0.02, {0.0, 0.0});
    for (int iy = 0; iy < 50; ++iy) {
      for (int ix = 0; ix < 50; ++ix) {
        const Vec2 c = map.CellCentre(ix, iy);
        const bool near_box = c.x > 0.58 && c.x < 0.82 && c.y > 0.58 && c.y < 0.82 &&
                              !(c.x > 0.62 && c.x < 0.78 && c.y > 0.62 && c.y < 0.78);
        const bool near_wall = c.x < 0.02 || c.y < 0.02 || c.x > 0.98 || c.y > 0.98;
        const bool inside_box = c.x > 0.6 && c.x < 0.8 && c.y > 0.6 && c.y < 0.8;
        map.Set(ix, iy,
                near_box || near_wall ? CellClass::kOccupied
                : inside_box          ? CellClass::kUnknown
                                      : CellClass::kFree);
      }
    }
    return map;
  }
  world::World world_;
};

TEST_F(MapScoresTest, PerfectMapScoresOne) {
  const MapScores s = ScoreMap(world_, PerfectMap(), {});
  EXPECT_DOUBLE_EQ(s.occupied_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.occupied_recall, 1.0);
  EXPECT_DOUBLE_EQ(s.free_accuracy, 1.0);
  EXPECT_GT(s.coverage, 0.95);  // only the box's inside is unknown
}

TEST_F(MapScoresTest, PhantomObstacleLowersPrecisionAndFreeInObstacleLowersAccuracy) {
  RosMap map = PerfectMap();
  const int occupied = ScoreMap(world_, map, {}).occupied_cells;
  for (int ix = 10; ix < 15; ++ix) map.Set(ix, 10, CellClass::kOccupied);  // (0.2, 0.2): open floor
  map.Set(35, 35, CellClass::kFree);  // (0.71, 0.71): inside the box
  const MapScores s = ScoreMap(world_, map, {});
  EXPECT_NEAR(s.occupied_precision, static_cast<double>(occupied) / (occupied + 5), 1e-12);
  EXPECT_LT(s.free_accuracy, 1.0);
}

TEST_F(MapScoresTest, OnlyWhatTheSonarCouldSeeCounts) {
  RosMap map(50, 50, 0.02, {0.0, 0.0}, CellClass::kUnknown);
  // From (0.2, 0.2) with R = 0.5 the box (0.6 m away at its nearest corner... 0.57) is out
  // of reach; the walls at x = 0 and y = 0 are visible, and they alone are mapped.
  for (int i = 0; i < 50; ++i) {
    map.Set(0, i, CellClass::kOccupied);
    map.Set(i, 0, CellClass::kOccupied);
  }
  const std::vector<Vec2> viewpoints = {{0.2, 0.2}};
  const MapScores s = ScoreMap(world_, map, viewpoints);
  EXPECT_DOUBLE_EQ(s.occupied_precision, 1.0);
  EXPECT_DOUBLE_EQ(s.occupied_recall, 1.0);
  EXPECT_EQ(s.free_cells, 0);
  int seen_occupied = 0;  // every mapped cell within R is in sight
  for (int iy = 0; iy < 50; ++iy) {
    for (int ix = 0; ix < 50; ++ix) {
      if (map.At(ix, iy) == CellClass::kOccupied &&
          Distance(map.CellCentre(ix, iy), {0.2, 0.2}) <= 0.5) {
        ++seen_occupied;
      }
    }
  }
  EXPECT_DOUBLE_EQ(s.coverage, static_cast<double>(seen_occupied) / s.seen_cells);
  const MapScores all = ScoreMap(world_, map, {});
  EXPECT_NEAR(all.occupied_recall, 2.0 / 4.8, 0.02);  // no viewpoints: every surface counts
}

TEST(PathScoresTest, RmsOfEstimateAndOdometryAgainstTruth) {
  std::vector<TrajectoryRow> rows = {
      {0.0, {0.0, 0.0, 0.0}, {0.0, 0.1, 0.0}, Pose2{0.0, 0.0, 0.0}},
      {1.0, {1.0, 0.0, 0.1}, {1.0, 0.3, 0.0}, Pose2{1.0, 0.0, 0.0}},
      {2.0, {5.0, 5.0, 0.0}, {5.0, 5.0, 0.0}, std::nullopt},  // no truth: not counted
  };
  const auto p = ScorePath(rows);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->rows_with_truth, 2);
  EXPECT_DOUBLE_EQ(p->estimate_rms_m, 0.0);
  EXPECT_NEAR(p->odometry_rms_m, std::sqrt((0.01 + 0.09) / 2), 1e-12);
  EXPECT_NEAR(p->estimate_heading_rms_rad, std::sqrt(0.01 / 2), 1e-12);
  rows.resize(0);
  EXPECT_FALSE(ScorePath(rows).has_value());
}

}  // namespace
}  // namespace nxtmap::app
