// End-to-end tests of the headless programs, run as the user runs them (subprocesses):
// a short simulated session on the small arena (outputs exist, parse, every reachable node
// explored), its replay (map.pgm byte for byte), scoring, a stopped session, and bad input
// (exit code and message). The programs' paths come from CMake.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "robot-client/sim/geometry.h"
#include "robot-client/sim/world.h"
#include "common/testing/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace test_support = nxtmap::test_support;

const std::string kServer = NXTMAP_SERVER_PATH;
const std::string kReplay = NXTMAP_REPLAY_PATH;
const std::string kEval = NXTMAP_EVAL_PATH;
const std::string kData = NXTMAP_E2E_DATA_DIR;

struct ProcessRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` through the shell, capturing both streams.
ProcessRun Shell(const std::string& command) {
  ProcessRun r;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

fs::path FreshDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_e2e", name);
}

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
  EXPECT_GE(m["blocked_moves"].get<int>(), 1);
  for (const char* which : {"filter", "odometry_only"}) {
    for (const char* key :
         {"occupied_precision", "occupied_recall", "free_accuracy", "coverage", "path_rms_m"}) {
      EXPECT_TRUE(m["scores"][which].contains(key)) << which << "." << key;
    }
  }
  // Reachable: the robot's sonar stops a move 0.15 m short of an obstacle, so a node with
  // a clear 0.2 m around it can be reached along the open 4-connections of this arena.
  const auto world = nxtmap::sim::LoadWorldFile(kData + "/small.yaml");
  ASSERT_TRUE(world.ok());
  int reachable = 0;
  for (const auto& node : m["nodes"]) {
    const nxtmap::Vec2 p{node["x"].get<double>(), node["y"].get<double>()};
    const bool clear = nxtmap::sim::DistanceToNearestSurface(*world, p) > 0.2 &&
                       !nxtmap::sim::PointInsideObstacle(*world, p);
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

// A world whose robot starts turned by 30 degrees: the maps start at the world's heading,
// so the map and the estimated path are in the world's frame and score as well as on the
// unturned arena (a map left at heading 0 would lie turned against the world: recall about
// 0.6, path RMS about 0.14 m).
TEST(TurnedStartTest, MapComesOutInTheWorldsFrame) {
  const std::string out = FreshDir("turned").string();
  const ProcessRun r = Shell(kServer + " --headless --robot sim:" + kData +
                             "/small_turned.yaml --config " + kData + "/small_config.yaml --seed 3 --out " +
                             out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(test_support::ReadFile(out + "/metrics.json"));
  EXPECT_EQ(m["nodes_explored"], 8);
  EXPECT_GT(m["scores"]["filter"]["occupied_recall"].get<double>(), 0.75);
  EXPECT_GT(m["scores"]["filter"]["occupied_precision"].get<double>(), 0.55);
  EXPECT_LT(m["scores"]["filter"]["path_rms_m"].get<double>(), 0.08);
  // The effective config the log records says so (a replay starts the same way).
  EXPECT_NE(test_support::ReadFile(out + "/session.log").find("start_heading_deg: 30"), std::string::npos);
  const std::string replay_out = FreshDir("turned_replay").string();
  const ProcessRun replay = Shell(kReplay + " " + out + "/session.log --out " + replay_out);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_EQ(test_support::ReadFile(replay_out + "/map.pgm"), test_support::ReadFile(out + "/map.pgm"));
  fs::remove_all(out);
  fs::remove_all(replay_out);
}

TEST(StoppedSessionTest, SigintStopsTheRobotSavesEverythingAndReplays) {
  const std::string out = FreshDir("stopped").string();
  const std::string log = out + ".txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    const std::string world = "sim:" + kData + "/small.yaml";
    const std::string config = kData + "/small_config.yaml";
    execl(kServer.c_str(), kServer.c_str(), "--headless", "--realtime", "--robot", world.c_str(),
          "--config", config.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the session log shows the robot answering (the handshake is done).
  for (int i = 0; i < 100 && test_support::ReadFile(out + "/session.log").find("\"connect\"") == std::string::npos;
       ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << test_support::ReadFile(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << test_support::ReadFile(log);
  const auto m = nlohmann::json::parse(test_support::ReadFile(out + "/metrics.json"));
  EXPECT_EQ(m["end"], "stopped");
  EXPECT_TRUE(fs::exists(out + "/map.pgm"));
  const std::string session_log = test_support::ReadFile(out + "/session.log");
  EXPECT_NE(session_log.find("\"reason\":\"stopped\""), std::string::npos);
  const std::string replay_out = FreshDir("stopped_replay").string();
  const ProcessRun r = Shell(kReplay + " " + out + "/session.log --out " + replay_out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test_support::ReadFile(replay_out + "/map.pgm"), test_support::ReadFile(out + "/map.pgm"));
}

TEST(BadInputTest, UnknownFlag) {
  const ProcessRun r = Shell(kServer + " --headless --bogus-flag");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--bogus-flag"), std::string::npos) << r.output;
}

TEST(BadInputTest, MissingWorldFile) {
  const ProcessRun r = Shell(kServer + " --headless --robot sim:/nonexistent/world.yaml --out " +
                             FreshDir("noworld").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/world.yaml"), std::string::npos) << r.output;
}

TEST(BadInputTest, MalformedConfigValueNamesTheKey) {
  const ProcessRun r = Shell(kServer + " --headless --robot sim:default --config " + kData +
                             "/bad_value.yaml --out " + FreshDir("badconfig").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("mapping.maps"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("many"), std::string::npos) << r.output;
}

TEST(BadInputTest, UnreachableRobotWithinTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const ProcessRun r =
      Shell(kServer + " --headless --robot tcp://127.0.0.1:1 --connect-timeout 2 --out " +
            FreshDir("unreachable").string());
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("tcp://127.0.0.1:1"), std::string::npos) << r.output;
  EXPECT_LT(took, 10.0);
}

#if NXTMAP_E2E_WITH_GUI
TEST(BadInputTest, WithoutHeadlessTheWindowOpensAndStaysOpen) {
  // The window waits for the user: still running after 3 s, ended by timeout (exit 124),
  // and it wrote nothing to an output folder since no session was started.
  const fs::path out = FreshDir("gui_opens");
  const ProcessRun r = Shell("QT_QPA_PLATFORM=offscreen timeout 3 " + kServer +
                             " --robot sim:default --out " + out.string());
  EXPECT_EQ(r.exit_code, 124) << r.output;
  EXPECT_FALSE(fs::exists(out / "map.pgm"));
}
#else
TEST(BadInputTest, WithoutHeadlessSaysTheGuiIsNotBuilt) {
  const ProcessRun r = Shell(kServer + " --robot sim:default");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("GUI"), std::string::npos) << r.output;
}
#endif

TEST(BadInputTest, HelpNamesEveryFlagAndDefault) {
  const ProcessRun r = Shell(kServer + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--headless", "--robot", "--config", "--seed", "--particles", "--out",
                           "sim:default", "Exit codes"}) {
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag;
  }
}

TEST(BadInputTest, ReplayOfAMissingLog) {
  const ProcessRun r =
      Shell(kReplay + " /nonexistent/session.log --out " + FreshDir("noreplay").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/session.log"), std::string::npos) << r.output;
}

TEST(BadInputTest, EvalOfAMissingMap) {
  const ProcessRun r = Shell(kEval + " --world default --map /nonexistent/map.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/map.yaml"), std::string::npos) << r.output;
}

// The config's sim section reaches the in-process simulator: a much noisier configured
// motion takes the odometry further from the truth than the default on the same seed; the
// log records the section, so its replay reproduces the map and a re-run from the logged
// config reproduces the session.
TEST(SimSectionTest, NoisierConfiguredMotionDriftsFurtherAndIsLogged) {
  const std::string plain = FreshDir("sim_plain").string();
  const std::string noisy = FreshDir("sim_noisy").string();
  const std::string world = " --headless --robot sim:" + kData + "/small.yaml --seed 3 --out ";
  ProcessRun r = Shell(kServer + world + plain + " --config " + kData + "/small_config.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = Shell(kServer + world + noisy + " --config " + kData + "/noisy_sim_config.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto odometry_rms = [](const std::string& out) {
    const auto m = nlohmann::json::parse(test_support::ReadFile(out + "/metrics.json"));
    return m["scores"]["odometry_only"]["path_rms_m"].get<double>();
  };
  // Measured: 0.0076 m by default, 0.032 m noisy.
  EXPECT_GT(odometry_rms(noisy), 2.0 * odometry_rms(plain));

  std::string logged_yaml;
  std::istringstream log(test_support::ReadFile(noisy + "/session.log"));
  for (std::string line; std::getline(log, line);) {
    const auto record = nlohmann::json::parse(line);
    if (record["type"] == "config") logged_yaml = record["yaml"].get<std::string>();
  }
  EXPECT_NE(logged_yaml.find("sim:\n  radius_m: 0.08\n  motion_noise:\n"
                             "    rotation_sigma_rad_per_rad: 0.08\n"),
            std::string::npos) << logged_yaml;

  const std::string replay_out = FreshDir("sim_noisy_replay").string();
  r = Shell(kReplay + " " + noisy + "/session.log --out " + replay_out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test_support::ReadFile(replay_out + "/map.pgm"), test_support::ReadFile(noisy + "/map.pgm"));

  const std::string rerun = FreshDir("sim_noisy_rerun").string();
  const std::string logged_config = rerun + "_config.yaml";
  std::ofstream(logged_config) << logged_yaml;
  r = Shell(kServer + world + rerun + " --config " + logged_config);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test_support::ReadFile(rerun + "/trajectory.csv"), test_support::ReadFile(noisy + "/trajectory.csv"));
  EXPECT_EQ(test_support::ReadFile(rerun + "/map.pgm"), test_support::ReadFile(noisy + "/map.pgm"));
  for (const std::string& dir : {plain, noisy, replay_out, rerun, logged_config}) {
    fs::remove_all(dir);
  }
}

TEST(BadInputTest, MalformedSimValueNamesTheKey) {
  const ProcessRun r = Shell(kServer + " --headless --robot sim:default --config " + kData +
                             "/bad_sim_value.yaml --out " + FreshDir("badsim").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sim.sonar.spurious_probability: must be in [0, 1], got '2' (line 3)"),
            std::string::npos) << r.output;
}

// "A whole flat instead of a 1.6 m box" (issue 3): the flat of tools/experiments/flat
// (5 m x 4 m, four rooms, 99 search nodes) with the default 100 maps. The session ends with
// every node it could reach explored; the filter's path stays far nearer the truth than
// odometry alone (seed 1: 0.30 m against 1.21 m) and the map covers most of the flat.
TEST(FlatTest, AWholeFlatIsExploredAndMapped) {
  const std::string flat = std::string(NXTMAP_SOURCE_DIR) + "/tools/experiments/flat";
  const std::string out = FreshDir("flat").string();
  const ProcessRun r = Shell(kServer + " --headless --robot sim:" + flat + "/flat.yaml --config " +
                             flat + "/config.yaml --seed 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = nlohmann::json::parse(test_support::ReadFile(out + "/metrics.json"));
  EXPECT_EQ(m["end"], "finished");
  EXPECT_EQ(m["nodes_total"], 99);
  EXPECT_GE(m["nodes_explored"].get<int>(), 60);
  const auto& filter = m["scores"]["filter"];
  const auto& odometry = m["scores"]["odometry_only"];
  EXPECT_LT(filter["path_rms_m"].get<double>(), 0.45);
  EXPECT_LT(filter["path_rms_m"].get<double>(), 0.5 * odometry["path_rms_m"].get<double>());
  EXPECT_GT(filter["coverage"].get<double>(), 0.8);
  EXPECT_GT(filter["free_accuracy"].get<double>(), 0.9);
  fs::remove_all(out);
}

}  // namespace
