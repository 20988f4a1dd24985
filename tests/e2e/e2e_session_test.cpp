// End to end: sessions run for one test each, under one condition: a robot that starts
// turned, a session stopped by SIGINT, a configured sim section, and a whole flat. Each is
// replayed or re-run where that shows the outputs are complete.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "common/testing/temp_files.h"
#include "tests/e2e/e2e_support.h"

namespace {

namespace fs = std::filesystem;
namespace test_support = nxtmap::test_support;
using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir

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

// The config's sim section reaches the in-process simulator: a much noisier configured
// motion takes the odometry further from the truth than the default on the same seed; the
// log records the section, so its replay reproduces the map and a re-run from the logged
// config reproduces the session.
TEST(SimSectionTest, NoisierConfiguredMotionDriftsFurtherAndIsLogged) {
  const std::string plain = FreshDir("sim_plain").string();
  const std::string noisy = FreshDir("sim_noisy").string();
  const std::string world = " --headless --robot sim:" + kData + "/small.yaml --seed 3 --out ";
  ProcessRun r = Shell(kServer + world + plain + " --config " + kData + "/small_seed_config.yaml");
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

// A whole flat, not only a 1.6 m box, is explored and mapped: the flat of
// tools/experiments/flat (5 m x 4 m, four rooms, 99 search nodes) with the default 100 maps. The session ends with
// every node it could reach explored; the filter's path stays far nearer the truth than
// odometry alone (seed 1: 0.30 m against 1.21 m) and the map covers most of the flat.
TEST(FlatTest, AWholeFlatIsExploredAndMapped) {
  const std::string flat = std::string(NXTMAP_SOURCE_DIR) + "/tools/experiments/flat";
  const std::string out = FreshDir("flat").string();
  // Pinned to the seed (preset: seed, its exploration, sim.sonar.model: seed), whose figures
  // these are; the default's are in tools/experiments/README.md.
  const std::string config = out + "_config.yaml";
  std::ofstream(config) << test_support::ReadFile(flat + "/seed.yaml")
                        << "preset: seed\nsim:\n  sonar:\n    model: seed\n";
  const ProcessRun r = Shell(kServer + " --headless --robot sim:" + flat + "/flat.yaml --config " +
                             config + " --seed 1 --out " + out);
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
  fs::remove(config);
}

}  // namespace
