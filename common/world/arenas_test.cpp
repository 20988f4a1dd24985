#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/world/arenas.h"
#include "common/world/geometry.h"
#include "common/world/world.h"
#include "common/world/world_file.h"

namespace nxtmap::world {
namespace {

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ArenasTest, DefaultAndAtLeastTwoMoreAreBuiltIn) {
  const auto names = BuiltInArenaNames();
  EXPECT_GE(names.size(), 3u);
  EXPECT_NE(std::find(names.begin(), names.end(), "default"), names.end());
}

// Like the seed report's evaluation ("Lego Robot Remote Mapping", section 5): a 1.6 m x 1.6 m walled area, the robot at
// the centre of the 0.6 m x 0.6 m explored area, some obstacles reaching into it.
TEST(ArenasTest, EveryArenaLoadsAndResemblesTheSeedsEvaluation) {
  for (const auto& name : BuiltInArenaNames()) {
    SCOPED_TRACE(name);
    const auto w = BuiltInArena(name);
    ASSERT_TRUE(w.ok()) << w.error().ToString();
    EXPECT_EQ(w->name, name);
    EXPECT_DOUBLE_EQ(w->width_m, 1.6);
    EXPECT_DOUBLE_EQ(w->height_m, 1.6);
    EXPECT_EQ(w->start, MakePose(0.8, 0.8, 0.0));
    EXPECT_GE(w->obstacles.size(), 3u);
    // Enclosed: a ray in any direction from the start meets a surface within the area.
    const auto surfaces = Surfaces(*w);
    for (int deg = 0; deg < 360; deg += 5) {
      EXPECT_TRUE(CastRay(surfaces, w->start.Position(), DegToRad(deg), 1.2).has_value()) << deg;
    }
    // At least one obstacle lies within a robot radius of the explored area [0.5, 1.1]^2.
    bool near_explored = false;
    for (double x = 0.5; x <= 1.1 + 1e-9; x += 0.02) {
      for (double y = 0.5; y <= 1.1 + 1e-9; y += 0.02) {
        if (DistanceToNearestSurface(*w, {x, y}) < 0.08 || PointInsideObstacle(*w, {x, y})) {
          near_explored = true;
        }
      }
    }
    EXPECT_TRUE(near_explored);
  }
}

TEST(ArenasTest, EveryShippedFileIsBuiltInWithTheSameText) {
  const std::filesystem::path dir = NXTMAP_WORLD_ARENA_DIR;
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const auto embedded = BuiltInArenaText(name);
    ASSERT_TRUE(embedded.ok()) << "arenas/" << name << ".yaml is not compiled in";
    EXPECT_EQ(*embedded, ReadFile(entry.path()));
    const auto from_file = LoadWorldFile(entry.path().string());
    ASSERT_TRUE(from_file.ok()) << from_file.error().ToString();
    EXPECT_EQ(*from_file, *BuiltInArena(name));
  }
  EXPECT_EQ(files, BuiltInArenaNames().size());
}

TEST(ArenasTest, WorldSpecs) {
  const auto by_uri = LoadWorld("sim:default");
  ASSERT_TRUE(by_uri.ok()) << by_uri.error().ToString();
  EXPECT_EQ(*by_uri, *BuiltInArena("default"));
  const auto bare = LoadWorld("two-boxes");
  ASSERT_TRUE(bare.ok());
  EXPECT_EQ(bare->name, "two-boxes");

  const std::string path = std::string(NXTMAP_WORLD_ARENA_DIR) + "/cluttered.yaml";
  const auto file = LoadWorld("sim:" + path);
  ASSERT_TRUE(file.ok()) << file.error().ToString();
  EXPECT_EQ(file->name, "cluttered");

  const auto unknown = LoadWorld("sim:no-such-arena");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
  EXPECT_NE(unknown.error().message.find("default"), std::string::npos);  // lists the names
  const auto text = BuiltInArenaText("nope");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().code, ErrorCode::kNotFound);
}

}  // namespace
}  // namespace nxtmap::world
