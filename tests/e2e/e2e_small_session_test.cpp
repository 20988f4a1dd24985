// End to end: one short simulated session on the small arena, shared by the tests that read
// its outputs (they exist, parse, and every reachable node was explored), its replay (the
// map byte for byte) and its scoring by nxtmap-eval.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/testing/temp_files.h"
#include "common/world/geometry.h"
#include "common/world/world.h"
#include "common/world/world_file.h"
#include "tests/e2e/e2e_support.h"

namespace {

namespace fs = std::filesystem;
namespace test_support = nxtmap::test_support;
using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir

// One small session shared by the tests that read its outputs.
class SmallSessionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = FreshDir("small").string();
    run_ = Shell(kServer + " --headless --robot sim:" + kData + "/small.yaml --config " + kData +
                 "/small_config.yaml --seed 3 --out " + out_);
  }
  static std::string out_;
  static ProcessRun run_;
};
std::string SmallSessionTest::out_;
ProcessRun SmallSessionTest::run_;

TEST_F(SmallSessionTest, FinishesAndSaysWhereTheMapIs) {
  EXPECT_EQ(run_.exit_code, 0) << run_.output;
  EXPECT_NE(run_.output.find("session finished"), std::string::npos) << run_.output;
  EXPECT_NE(run_.output.find("picture: " + out_ + "/map.png"), std::string::npos) << run_.output;
  for (const char* f : {"map.pgm", "map.yaml", "map.png", "odometry_map.pgm", "odometry_map.yaml",
                        "trajectory.csv", "session.log", "metrics.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(out_) / f)) << f;
  }
}

TEST_F(SmallSessionTest, MapIsRosMapServerFormatInTheWorldFrame) {
  const YAML::Node yaml = YAML::LoadFile(out_ + "/map.yaml");
  EXPECT_EQ(yaml["image"].as<std::string>(), "map.pgm");
  EXPECT_DOUBLE_EQ(yaml["resolution"].as<double>(), 0.02);
  ASSERT_EQ(yaml["origin"].size(), 3u);
  EXPECT_NEAR(yaml["origin"][0].as<double>(), 0.0, 1e-9);  // the grid is centred on the start
  EXPECT_NEAR(yaml["origin"][1].as<double>(), 0.0, 1e-9);
  EXPECT_EQ(yaml["negate"].as<int>(), 0);
  EXPECT_DOUBLE_EQ(yaml["occupied_thresh"].as<double>(), 0.65);
  EXPECT_DOUBLE_EQ(yaml["free_thresh"].as<double>(), 0.196);

  const std::string pgm = test_support::ReadFile(out_ + "/map.pgm");
  std::istringstream in(pgm);
  std::string magic, comment;
  int w = 0, h = 0, maxval = 0;
  in >> magic;
  in.get();
  std::getline(in, comment);
  in >> w >> h >> maxval;
  in.get();
  EXPECT_EQ(magic, "P5");
  EXPECT_EQ(comment.rfind("# CREATOR", 0), 0u);
  EXPECT_EQ(w, 60);
  EXPECT_EQ(h, 60);
  EXPECT_EQ(maxval, 255);
  const std::size_t header = static_cast<std::size_t>(in.tellg());
  ASSERT_EQ(pgm.size(), header + 60u * 60u);
  int counts[256] = {};
  for (std::size_t i = header; i < pgm.size(); ++i) ++counts[static_cast<unsigned char>(pgm[i])];
  EXPECT_EQ(counts[0] + counts[205] + counts[254], 3600);  // trinary only
  EXPECT_GT(counts[254], 1000);                            // much free space was seen...
  EXPECT_GT(counts[0], 50);                                // ...and walls
}

TEST_F(SmallSessionTest, TrajectoryHasOneRowPerSweepWithTruth) {
  std::ifstream in(out_ + "/trajectory.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,est_x,est_y,est_theta,odom_x,odom_y,odom_theta,true_x,true_y,true_theta");
  int rows = 0;
  double last_t = -1;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 10u) << line;
    EXPECT_GE(v[0], last_t);
    last_t = v[0];
    EXPECT_NEAR(v[1], v[7], 0.25) << line;  // the estimate stays near the truth
    EXPECT_NEAR(v[2], v[8], 0.25) << line;
  }
  const auto metrics = nlohmann::json::parse(test_support::ReadFile(out_ + "/metrics.json"));
  EXPECT_EQ(rows, metrics["sweeps"].get<int>());
  EXPECT_GE(rows, 8);
}

TEST_F(SmallSessionTest, MetricsHaveEveryKeyAndEveryReachableNodeWasExplored) {
  const auto m = nlohmann::json::parse(test_support::ReadFile(out_ + "/metrics.json"));
  for (const char* key : {"end", "nodes_explored", "nodes_total", "blocked_moves", "sweeps",
                          "robot_time_s", "wall_time_s", "cpu_time_s", "scores", "nodes", "link"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["end"], "finished");
  EXPECT_EQ(m["nodes_total"], 9);
  EXPECT_GT(m["robot_time_s"].get<double>(), 10.0);
  // The boxed node is left: driven at and blocked (the seed's exploration), or never driven
  // at because the map showed it occupied (the default's, docs/algorithms.md "Reaching
  // every node").
  EXPECT_GE(m["blocked_moves"].get<int>() + m["nodes_unreachable"]["inside_obstacle"].get<int>(), 1);
  EXPECT_TRUE(m["robot_time_by_kind_s"].contains("sweeps"));
  for (const char* which : {"filter", "odometry_only"}) {
    for (const char* key :
         {"occupied_precision", "occupied_recall", "free_accuracy", "coverage", "path_rms_m"}) {
      EXPECT_TRUE(m["scores"][which].contains(key)) << which << "." << key;
    }
  }
  // Reachable: the robot's sonar stops a move 0.15 m short of an obstacle, so a node with
  // a clear 0.2 m around it can be reached along the open 4-connections of this arena.
  const auto world = nxtmap::world::LoadWorldFile(kData + "/small.yaml");
  ASSERT_TRUE(world.ok());
  int reachable = 0;
  for (const auto& node : m["nodes"]) {
    const nxtmap::Vec2 p{node["x"].get<double>(), node["y"].get<double>()};
    const bool clear = nxtmap::world::DistanceToNearestSurface(*world, p) > 0.2 &&
                       !nxtmap::world::PointInsideObstacle(*world, p);
    EXPECT_EQ(node["explored"].get<bool>(), clear) << p.x << ", " << p.y;
    reachable += clear ? 1 : 0;
  }
  EXPECT_EQ(reachable, 8);
  EXPECT_EQ(m["nodes_explored"], 8);
}

TEST_F(SmallSessionTest, ReplayReproducesTheMapByteForByte) {
  const std::string replay_out = FreshDir("small_replay").string();
  const ProcessRun r = Shell(kReplay + " " + out_ + "/session.log --out " + replay_out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string live = test_support::ReadFile(out_ + "/map.pgm");
  ASSERT_FALSE(live.empty());
  EXPECT_EQ(test_support::ReadFile(replay_out + "/map.pgm"), live);
  EXPECT_EQ(test_support::ReadFile(replay_out + "/map.yaml"), test_support::ReadFile(out_ + "/map.yaml"));
  EXPECT_EQ(test_support::ReadFile(replay_out + "/odometry_map.pgm"), test_support::ReadFile(out_ + "/odometry_map.pgm"));
  EXPECT_EQ(test_support::ReadFile(replay_out + "/trajectory.csv"), test_support::ReadFile(out_ + "/trajectory.csv"));
}

TEST_F(SmallSessionTest, EvalScoresTheMapAndWritesJson) {
  const std::string json = out_ + "/eval.json";
  const ProcessRun r = Shell(kEval + " --world " + kData + "/small.yaml --map " + out_ +
                             "/map.yaml --trajectory " + out_ + "/trajectory.csv --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("occupied precision"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(test_support::ReadFile(json));
  const auto m = nlohmann::json::parse(test_support::ReadFile(out_ + "/metrics.json"));
  // The same definitions as metrics.json's.
  EXPECT_DOUBLE_EQ(j["occupied_precision"].get<double>(),
                   m["scores"]["filter"]["occupied_precision"].get<double>());
  EXPECT_NEAR(j["path"]["estimate_rms_m"].get<double>(),  // from the CSV's 6 decimals
              m["scores"]["filter"]["path_rms_m"].get<double>(), 1e-5);
  EXPECT_GT(j["occupied_recall"].get<double>(), 0.5);
  EXPECT_GT(j["free_accuracy"].get<double>(), 0.9);
  EXPECT_GT(j["coverage"].get<double>(), 0.5);
}

}  // namespace
