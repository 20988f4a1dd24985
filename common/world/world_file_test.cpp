#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/world/arenas.h"
#include "common/world/world.h"
#include "common/world/world_file.h"

namespace nxtmap::world {
namespace {

// The example world of common/world/README.md.
constexpr const char* kExample = R"(name: two-boxes
size: [1.6, 1.6]            # width, height
walls: true                 # walls along the four edges (default true)
start: [0.8, 0.8, 0.0]      # x, y, theta of the robot at the start
obstacles:
  - {box: [0.30, 0.40, 0.20, 0.10]}
  - {circle: [1.20, 1.10, 0.05]}
  - {polygon: [[0.2, 1.2], [0.4, 1.4], [0.3, 1.5]]}
  - {segment: [[1.0, 0.2], [1.4, 0.5]], material: smooth}
)";

// The error message of parsing `text`, which must fail.
std::string ErrorOf(const std::string& text) {
  const auto w = ParseWorld(text, "test.yaml");
  EXPECT_FALSE(w.ok()) << "parsed:\n" << text;
  if (w.ok()) return {};
  EXPECT_EQ(w.error().code, ErrorCode::kInvalidArgument);
  return w.error().message;
}

TEST(WorldFileTest, ParsesTheIssueExample) {
  const auto w = ParseWorld(kExample, "example");
  ASSERT_TRUE(w.ok()) << w.error().ToString();
  EXPECT_EQ(w->name, "two-boxes");
  EXPECT_DOUBLE_EQ(w->width_m, 1.6);
  EXPECT_DOUBLE_EQ(w->height_m, 1.6);
  EXPECT_TRUE(w->walls);
  EXPECT_EQ(w->start, MakePose(0.8, 0.8, 0.0));
  ASSERT_EQ(w->obstacles.size(), 4u);
  EXPECT_EQ(w->obstacles[0], (Obstacle{Box{{0.30, 0.40}, 0.20, 0.10}, Material::kNormal}));
  EXPECT_EQ(w->obstacles[1], (Obstacle{Circle{{1.20, 1.10}, 0.05}, Material::kNormal}));
  EXPECT_EQ(w->obstacles[2],
            (Obstacle{Polygon{{{0.2, 1.2}, {0.4, 1.4}, {0.3, 1.5}}}, Material::kNormal}));
  EXPECT_EQ(w->obstacles[3], (Obstacle{Segment{{1.0, 0.2}, {1.4, 0.5}}, Material::kSmooth}));
}

TEST(WorldFileTest, DefaultsAreWallsOnStartAtTheCentreAndNormalMaterial) {
  const auto w = ParseWorld("size: [2.0, 1.0]\nobstacles:\n  - {circle: [0.5, 0.5, 0.1]}\n", "t");
  ASSERT_TRUE(w.ok()) << w.error().ToString();
  EXPECT_TRUE(w->walls);
  EXPECT_EQ(w->start, MakePose(1.0, 0.5, 0.0));
  EXPECT_EQ(w->obstacles[0].material, Material::kNormal);
  EXPECT_EQ(Surfaces(*w).size(), 5u);  // the circle and four walls
}

TEST(WorldFileTest, WallsFalseAddsNoWalls) {
  const auto w = ParseWorld(
      "size: [1, 1]\nwalls: false\nobstacles:\n  - {circle: [0.2, 0.2, 0.1], material: soft}\n",
      "t");
  ASSERT_TRUE(w.ok()) << w.error().ToString();
  EXPECT_FALSE(w->walls);
  ASSERT_EQ(Surfaces(*w).size(), 1u);
  EXPECT_EQ(Surfaces(*w)[0].material, Material::kSoft);
}

TEST(WorldFileTest, ThetaIsNormalised) {
  const auto w = ParseWorld("size: [1, 1]\nstart: [0.5, 0.5, 7.0]\n", "t");
  ASSERT_TRUE(w.ok());
  EXPECT_NEAR(w->start.theta, 7.0 - 2.0 * kPi, 1e-12);
}

// Asserts that `message` contains every one of `parts`.
void ExpectContains(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(WorldFileTest, UnknownTopLevelKeyNamesKeyAndLine) {
  ExpectContains(ErrorOf("name: x\nsize: [1.6, 1.6]\ncolour: red\n"),
                 {"test.yaml", "colour", "unknown key", "line 3"});
}

TEST(WorldFileTest, UnknownShapeNamesObstacleAndLine) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {box: [0.1, 0.1, 0.1, 0.1]}\n"
                         "  - {triangle: [0.1, 0.1, 0.2]}\n"),
                 {"obstacles[1]", "unknown key 'triangle'", "line 4"});
}

TEST(WorldFileTest, WrongListLengthNamesShapeAndLine) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n\n  - {circle: [1.2, 1.1]}\n"),
                 {"obstacles[0].circle", "expected 3 numbers [x, y, radius]", "a list of 2",
                  "line 4"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nstart: [0.8, 0.8]\n"),
                 {"start", "expected a list of 3 numbers", "line 2"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - box: [0.1, 0.1, 0.2]\n"),
                 {"obstacles[0].box", "expected 4 numbers", "line 3"});
}

TEST(WorldFileTest, BadNumberNamesItsLine) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {circle: [1.2, abc, 0.1]}\n"),
                 {"obstacles[0].circle", "'abc'", "line 3"});
}

TEST(WorldFileTest, BadValuesAreRefused) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {circle: [1.2, 1.1, -0.1]}\n"),
                 {"radius must be > 0", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {box: [0.1, 0.1, 0.0, 0.1]}\n"),
                 {"width and height must be > 0", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 0]\n"), {"size", "> 0", "line 1"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nstart: [2.0, 0.8, 0.0]\n"),
                 {"start", "inside the area", "line 2"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nwalls: maybe\n"), {"walls", "boolean", "line 2"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nstart: [0.8, 0.8, 0]\nobstacles:\n"
                         "  - {circle: [0.1, 0.1, 0.05]}\n  - {box: [0.7, 0.7, 0.2, 0.2]}\n"),
                 {"start", "inside obstacles[1]", "line 2"});
}

TEST(WorldFileTest, BadPolygonAndSegmentAreRefused) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {polygon: [[0.2, 1.2], [0.4, 1.4]]}\n"),
                 {"obstacles[0].polygon", "at least 3 points", "line 3"});
  ExpectContains(
      ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {polygon: [[0, 0], [1, 1], [2, 2]]}\n"),
      {"no area", "line 3"});
  ExpectContains(
      ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {polygon: [[0.2, 1.2], [0.4], [0.3, 1.5]]}\n"),
      {"obstacles[0].polygon[1]", "expected 2 numbers [x, y]", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {segment: [[1.0, 0.2]]}\n"),
                 {"obstacles[0].segment", "expected 2 points", "line 3"});
  ExpectContains(
      ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {segment: [[1.0, 0.2], [1.0, 0.2]]}\n"),
      {"the two ends must differ"});
}

TEST(WorldFileTest, ObstacleNeedsExactlyOneShapeAndAKnownMaterial) {
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - {material: soft}\n"),
                 {"obstacles[0]", "no shape", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n"
                         "  - {box: [0.1, 0.1, 0.1, 0.1], circle: [1, 1, 0.1]}\n"),
                 {"more than one shape", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n"
                         "  - {box: [0.1, 0.1, 0.1, 0.1], material: glass}\n"),
                 {"obstacles[0].material", "normal, smooth or soft", "'glass'", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles:\n  - [0.1, 0.1]\n"),
                 {"obstacles[0]", "expected a mapping", "line 3"});
  ExpectContains(ErrorOf("size: [1.6, 1.6]\nobstacles: {box: [0, 0, 1, 1]}\n"),
                 {"obstacles", "expected a list", "line 2"});
}

TEST(WorldFileTest, MissingSizeAndSyntaxErrorsAreRefused) {
  ExpectContains(ErrorOf("name: x\n"), {"size", "required"});
  ExpectContains(ErrorOf("size: [1.6, 1.6\nname: x\n"), {"test.yaml", "line"});
  ExpectContains(ErrorOf(""), {"empty world file"});
  ExpectContains(ErrorOf("- 1\n- 2\n"), {"expected a mapping"});
}

TEST(WorldFileTest, LoadsFromAPathAndReportsAMissingFile) {
  const std::string path = ::testing::TempDir() + "world_file_test.yaml";
  {
    std::ofstream out(path);
    out << kExample;
  }
  const auto w = LoadWorldFile(path);
  ASSERT_TRUE(w.ok()) << w.error().ToString();
  EXPECT_EQ(*w, *ParseWorld(kExample, "example"));
  std::remove(path.c_str());

  const auto missing = LoadWorldFile(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kNotFound);
  EXPECT_NE(missing.error().message.find(path), std::string::npos);
}

TEST(WorldFileTest, MaterialNames) {
  EXPECT_STREQ(ToString(Material::kNormal), "normal");
  EXPECT_STREQ(ToString(Material::kSmooth), "smooth");
  EXPECT_STREQ(ToString(Material::kSoft), "soft");
}

}  // namespace
}  // namespace nxtmap::world
