// Saving a view's maps (map_files.h): the file names of a ROS map, the check before
// replacing files, a map whose grid is not known, and the copy of a session log. That a
// saved map is byte for byte the headless map.pgm is in session_host_test.cpp.

#include "server/app/host/map_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "common/testing/temp_files.h"
#include "server/app/host/testing/test_snapshot.h"

namespace nxtmap::host {
namespace {

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir = test_support::FreshTempDir("nxtmap_map_files", name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Two maps of a 1 m x 1 m grid, of which only the best one's (map 0) grid is known.
ViewSnapshot OnlyTheBestGridKnown() {
  const GridGeometry geometry({0.0, 0.0}, 0.1, 10, 10);
  OccupancyGrid grid(geometry);
  grid.SetLogOdds({2, 3}, 5.0);
  ViewSnapshot v;
  v.session = testing::MakeTestSessionSnapshot(
      {{Pose2{0.5, 0.5, 0.0}, 0.6}, {Pose2{0.5, 0.5, 0.0}, 0.4}}, 0, grid);
  return v;
}

TEST(MapFilesTest, ARosMapIsAPgmAndAYamlOfOneStem) {
  EXPECT_EQ(RosMapStem("out/map.yaml"), "out/map");
  EXPECT_EQ(RosMapStem("out/map.pgm"), "out/map");
  EXPECT_EQ(RosMapStem("out/map"), "out/map");
  EXPECT_EQ(RosMapFiles("out/map"), (std::vector<std::string>{"out/map.pgm", "out/map.yaml"}));
}

TEST(MapFilesTest, SavingTheBestMapWritesBothFilesAndAnUnknownGridIsNotFound) {
  const std::string dir = TempDir("save");
  const ViewSnapshot v = OnlyTheBestGridKnown();
  const std::string stem = dir + "/best";
  EXPECT_TRUE(ExistingFiles(RosMapFiles(stem)).empty());
  ASSERT_TRUE(SaveRosMap(v, 0, stem).ok());
  EXPECT_EQ(ExistingFiles(RosMapFiles(stem)), RosMapFiles(stem));  // what "save as" asks about
  const Status unknown = SaveRosMap(v, 1, dir + "/other");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
  EXPECT_TRUE(ExistingFiles(RosMapFiles(dir + "/other")).empty());
  ASSERT_TRUE(SaveMapPicture(v, 0, dir + "/best.png").ok());
  EXPECT_FALSE(test_support::ReadFile(dir + "/best.png").empty());
  std::filesystem::remove_all(dir);
}

TEST(MapFilesTest, CopyWholeFileReplacesTheTargetAndReportsAMissingSource) {
  const std::string dir = TempDir("copy");
  std::ofstream(dir + "/from.log") << "new";
  std::ofstream(dir + "/to.log") << "old, longer";
  ASSERT_TRUE(CopyWholeFile(dir + "/from.log", dir + "/to.log").ok());
  EXPECT_EQ(test_support::ReadFile(dir + "/to.log"), "new");
  EXPECT_FALSE(CopyWholeFile(dir + "/missing.log", dir + "/to.log").ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nxtmap::host
