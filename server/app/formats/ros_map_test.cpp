#include "server/app/formats/ros_map.h"
#include "common/testing/temp_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace nxtmap::app {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = test_support::FreshTempDir("nxtmap_app", name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(RosMapTest, ClassifiesWithNav2Thresholds) {
  const RosMap map = ClassifyProbabilities(3, 1, 0.02, {0, 0}, [](int ix, int) {
    return ix == 0 ? 0.1 : ix == 1 ? 0.5 : 0.9;
  });
  EXPECT_EQ(map.At(0, 0), CellClass::kFree);
  EXPECT_EQ(map.At(1, 0), CellClass::kUnknown);
  EXPECT_EQ(map.At(2, 0), CellClass::kOccupied);
}

TEST(RosMapTest, WritesMapSaverPgmTopRowFirst) {
  const std::string dir = TempDir("pgm");
  RosMap map(2, 2, 0.05, {-1.0, 2.0});
  map.Set(0, 0, CellClass::kOccupied);  // bottom-left
  map.Set(1, 0, CellClass::kFree);      // bottom-right
  ASSERT_TRUE(WriteRosMap(map, dir + "/map").ok());
  const std::string pgm = test_support::ReadFile(dir + "/map.pgm");
  const std::string header = "P5\n# CREATOR: nxtmap 0.050 m/pix\n2 2\n255\n";
  ASSERT_EQ(pgm.size(), header.size() + 4);
  EXPECT_EQ(pgm.substr(0, header.size()), header);
  // Top row (iy = 1) unknown, then bottom row: occupied, free.
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 0]), kPixelUnknown);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 1]), kPixelUnknown);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 2]), kPixelOccupied);
  EXPECT_EQ(static_cast<unsigned char>(pgm[header.size() + 3]), kPixelFree);
  const std::string yaml = test_support::ReadFile(dir + "/map.yaml");
  EXPECT_NE(yaml.find("image: map.pgm\n"), std::string::npos);
  EXPECT_NE(yaml.find("resolution: 0.050000\n"), std::string::npos);
  EXPECT_NE(yaml.find("origin: [-1.000000, 2.000000, 0.0]\n"), std::string::npos);
  EXPECT_NE(yaml.find("occupied_thresh: 0.650\n"), std::string::npos);
  EXPECT_NE(yaml.find("free_thresh: 0.196\n"), std::string::npos);
  EXPECT_NE(yaml.find("negate: 0\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/map.pgm.tmp"));
}

TEST(RosMapTest, ReadsBackWhatItWrote) {
  const std::string dir = TempDir("roundtrip");
  RosMap map(5, 3, 0.02, {0.1, -0.2});
  map.Set(4, 2, CellClass::kOccupied);
  map.Set(0, 1, CellClass::kFree);
  ASSERT_TRUE(WriteRosMap(map, dir + "/m").ok());
  Result<RosMap> back = ReadRosMap(dir + "/m.yaml");
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(back->width(), 5);
  EXPECT_EQ(back->height(), 3);
  EXPECT_DOUBLE_EQ(back->resolution_m(), 0.02);
  EXPECT_DOUBLE_EQ(back->origin().x, 0.1);
  EXPECT_DOUBLE_EQ(back->origin().y, -0.2);
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 5; ++ix) EXPECT_EQ(back->At(ix, iy), map.At(ix, iy)) << ix << "," << iy;
  }
}

TEST(RosMapTest, ReadsNegatedAsciiPgmWithComments) {
  const std::string dir = TempDir("ascii");
  std::ofstream(dir + "/a.pgm") << "P2\n# a comment\n2 1\n# another\n255\n0 255\n";
  std::ofstream(dir + "/a.yaml") << "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
                                    "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
  Result<RosMap> map = ReadRosMap(dir + "/a.yaml");
  ASSERT_TRUE(map.ok()) << map.error().ToString();
  EXPECT_EQ(map->At(0, 0), CellClass::kFree);      // negate: p = 0/255
  EXPECT_EQ(map->At(1, 0), CellClass::kOccupied);  // p = 1
}

TEST(RosMapTest, RefusesAMissingKeyNamingIt) {
  const std::string dir = TempDir("bad");
  std::ofstream(dir + "/b.yaml") << "image: b.pgm\norigin: [0, 0, 0]\n";
  Result<RosMap> map = ReadRosMap(dir + "/b.yaml");
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.error().message.find("resolution"), std::string::npos) << map.error().message;
}

// A map's YAML beside a 2 x 1 P5 image; `yaml_rest` follows the image line.
std::string MapWithYaml(const std::string& dir, const std::string& yaml_rest) {
  std::ofstream(dir + "/m.pgm", std::ios::binary) << "P5\n2 1\n255\n" << std::string("\xfe\x00", 2);
  std::ofstream(dir + "/m.yaml") << "image: m.pgm\n" << yaml_rest;
  return dir + "/m.yaml";
}

TEST(RosMapTest, RefusesAResolutionNearZeroOrNotFinite) {
  const std::string dir = TempDir("resolution");
  for (const char* resolution : {"1e-9", "0", "-0.05", ".inf", ".nan", "1000"}) {
    const Result<RosMap> map = ReadRosMap(
        MapWithYaml(dir, std::string("resolution: ") + resolution + "\norigin: [0, 0, 0]\n"));
    ASSERT_FALSE(map.ok()) << resolution;
    EXPECT_EQ(map.error().code, ErrorCode::kInvalidArgument);
    EXPECT_NE(map.error().message.find("resolution: "), std::string::npos) << map.error().message;
  }
  const Result<RosMap> low = ReadRosMap(MapWithYaml(dir, "resolution: 1e-9\norigin: [0, 0, 0]\n"));
  EXPECT_NE(low.error().message.find("resolution: must be in [0.001, 100], got '1e-9'"),
            std::string::npos)
      << low.error().message;
  const Result<RosMap> origin =
      ReadRosMap(MapWithYaml(dir, "resolution: 0.05\norigin: [.inf, 0, 0]\n"));
  ASSERT_FALSE(origin.ok());
  EXPECT_NE(origin.error().message.find("origin: must be three finite numbers"), std::string::npos)
      << origin.error().message;
  EXPECT_TRUE(ReadRosMap(MapWithYaml(dir, "resolution: 0.001\norigin: [0, 0, 0]\n")).ok());
}

TEST(RosMapTest, RefusesAHugeOrInconsistentPgmHeaderBeforeAllocating) {
  const std::string dir = TempDir("huge");
  const auto read = [&](const std::string& pgm) {
    std::ofstream(dir + "/h.pgm", std::ios::binary) << pgm;
    std::ofstream(dir + "/h.yaml") << "image: h.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
    return ReadRosMap(dir + "/h.yaml");
  };
  const Result<RosMap> huge = read("P5\n100000 100000\n255\n" + std::string(100, '\0'));
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(
      huge.error().message.find("an image of 100000 x 100000 pixels; a map may have 1 to 20000 a "
                                "side and at most 100000000 in all"),
      std::string::npos)
      << huge.error().message;
  // Within the bounds, but more than the file holds: refused from the file's size.
  const Result<RosMap> short_p5 = read("P5\n10000 10000\n255\n" + std::string(100, '\0'));
  ASSERT_FALSE(short_p5.ok());
  EXPECT_NE(
      short_p5.error().message.find("PGM data is truncated: the header says 10000 x 10000 pixels, "
                                    "the file holds 100 bytes after it"),
      std::string::npos)
      << short_p5.error().message;
  const Result<RosMap> short_p2 = read("P2\n3 1\n255\n0 1\n");
  ASSERT_FALSE(short_p2.ok());
  EXPECT_NE(short_p2.error().message.find("truncated"), std::string::npos)
      << short_p2.error().message;
  EXPECT_FALSE(read("P5\n0 1\n255\n").ok());
  EXPECT_FALSE(read("P5\n-3 1\n255\nabc").ok());
  EXPECT_TRUE(read("P5\n3 1\n255\n" + std::string(3, '\xfe')).ok());
  EXPECT_TRUE(read("P2\n3 1\n255\n0 1 2").ok());
}

TEST(RosMapTest, WorldToCellUsesTheLowerLeftCorner) {
  const RosMap map(10, 10, 0.1, {1.0, 2.0});
  int ix = -1, iy = -1;
  ASSERT_TRUE(map.WorldToCell({1.05, 2.95}, ix, iy));
  EXPECT_EQ(ix, 0);
  EXPECT_EQ(iy, 9);
  EXPECT_FALSE(map.WorldToCell({0.99, 2.5}, ix, iy));
  EXPECT_DOUBLE_EQ(map.CellCentre(0, 0).x, 1.05);
}

}  // namespace
}  // namespace nxtmap::app
