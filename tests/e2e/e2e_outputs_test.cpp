// End to end: a session's outputs are never lost. An earlier session's folder is refused
// unless --overwrite; a run that cannot reach its robot leaves that folder byte for byte as
// it was, with --overwrite too; metrics.json is complete from the start, also after kill -9.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "common/testing/temp_files.h"
#include "tests/e2e/e2e_support.h"

namespace {

namespace fs = std::filesystem;
namespace test_support = nxtmap::test_support;
using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir

const std::string kSmallRun =
    " --headless --robot sim:" + kData + "/small.yaml --config " + kData + "/small_config.yaml";

// Every file of a folder with its bytes.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? test_support::ReadFile(e.path()) : "<dir>";
  }
  return files;
}

// A finished session in a fresh folder.
fs::path EarlierSession(const std::string& name) {
  const fs::path out = FreshDir(name);
  const ProcessRun r = Shell(kServer + kSmallRun + " --seed 3 --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

TEST(OutputsTest, AnEarlierSessionsFolderIsRefusedWithoutOverwrite) {
  const fs::path out = EarlierSession("earlier");
  const auto before = Files(out);
  ASSERT_EQ(before.count("session.log"), 1u);
  const ProcessRun r = Shell(kServer + kSmallRun + " --seed 4 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--out " + out.string() + " holds an earlier session"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--overwrite"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("connecting"), std::string::npos) << r.output;  // refused before any work
  EXPECT_EQ(Files(out), before);
  fs::remove_all(out);
}

TEST(OutputsTest, AnUnreachableRobotLeavesAnEarlierSessionByteForByte) {
  const fs::path out = EarlierSession("unreached");
  const auto before = Files(out);
  for (const char* overwrite : {"", " --overwrite"}) {
    const ProcessRun r =
        Shell(kServer + " --headless --robot tcp://127.0.0.1:1 --connect-timeout 1 --out " +
              out.string() + overwrite);
    if (*overwrite == '\0') {  // refused before the robot is tried
      EXPECT_EQ(r.exit_code, 2) << r.output;
      EXPECT_NE(r.output.find("holds an earlier session"), std::string::npos) << r.output;
    } else {
      EXPECT_EQ(r.exit_code, 3) << r.output;
      EXPECT_NE(r.output.find("cannot reach the robot at tcp://127.0.0.1:1"), std::string::npos)
          << r.output;
    }
    EXPECT_EQ(Files(out), before) << overwrite;  // every file's bytes, and no file more
  }
  fs::remove_all(out);
}

TEST(OutputsTest, OverwriteReplacesTheEarlierSessionOnceTheRobotAnswered) {
  const fs::path out = EarlierSession("overwrite");
  std::ofstream(out / "notes.txt") << "kept\n";
  const ProcessRun r = Shell(kServer + kSmallRun + " --seed 4 --overwrite --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(test_support::ReadFile(out / "session.log").find("\"seed\":4"), std::string::npos);
  EXPECT_EQ(test_support::ReadFile(out / "session.log").find("\"seed\":3"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(test_support::ReadFile(out / "metrics.json"))["seed"], 4);
  EXPECT_EQ(test_support::ReadFile(out / "notes.txt"), "kept\n");
  // The same outputs as a run of seed 4 into a new folder.
  const fs::path fresh = FreshDir("overwrite_fresh");
  ASSERT_EQ(Shell(kServer + kSmallRun + " --seed 4 --out " + fresh.string()).exit_code, 0);
  EXPECT_EQ(test_support::ReadFile(out / "trajectory.csv"),
            test_support::ReadFile(fresh / "trajectory.csv"));
  EXPECT_EQ(test_support::ReadFile(out / "map.pgm"), test_support::ReadFile(fresh / "map.pgm"));
  fs::remove_all(out);
  fs::remove_all(fresh);
}

TEST(OutputsTest, AReplayIntoALiveSessionsFolderIsRefused) {
  const fs::path out = EarlierSession("replay_into_live");
  const auto before = Files(out);
  const ProcessRun r =
      Shell(kReplay + " " + (out / "session.log").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("holds a live session (session.log)"), std::string::npos) << r.output;
  EXPECT_EQ(Files(out), before);
  fs::remove_all(out);
}

TEST(OutputsTest, AnUnreachableRobotLeavesNoFolderBehind) {
  const fs::path root = FreshDir("no_folder");
  const ProcessRun r =
      Shell(kServer + " --headless --robot tcp://127.0.0.1:1 --connect-timeout 1 --out " +
            (root / "a" / "b").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(fs::exists(root)) << r.output;
}

// kill -9 after the first sweep: metrics.json is there, complete, and says how far it got.
TEST(OutputsTest, MetricsJsonIsCompleteAfterKillNine) {
  const fs::path out = FreshDir("kill9");
  const std::string log = out.string() + ".txt";
  // Six readings a sweep: the first sweep ends about a second into the run in real time.
  const std::string config = out.string() + "_config.yaml";
  std::ofstream(config) << test_support::ReadFile(kData + "/small_config.yaml")
                        << "session:\n  sweep: {count: 6, step_deg: 15}\n";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(log.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    const std::string world = "sim:" + kData + "/small.yaml";
    execl(kServer.c_str(), kServer.c_str(), "--headless", "--realtime", "--robot", world.c_str(),
          "--config", config.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto sweeps_written = [&] {
    const auto m =
        nlohmann::json::parse(test_support::ReadFile(out / "metrics.json"), nullptr, false);
    return m.is_discarded() ? -1 : m.value("sweeps", -1);
  };
  bool parsed_from_the_start = true;
  for (int i = 0; i < 400 && sweeps_written() < 1; ++i) {
    // Once the log is there, so is metrics.json (written right after it): complete at every read.
    if (fs::exists(out / "session.log") && fs::exists(out / "metrics.json") &&
        sweeps_written() < 0) {
      parsed_from_the_start = false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << test_support::ReadFile(log);
  EXPECT_TRUE(parsed_from_the_start);
  const auto m = nlohmann::json::parse(test_support::ReadFile(out / "metrics.json"));
  EXPECT_EQ(m["end"], "running");
  EXPECT_GE(m["sweeps"].get<int>(), 1);
  EXPECT_GT(m["link"]["frames_sent"].get<int>(), 0);
  EXPECT_EQ(m["maps"], 20);
  fs::remove_all(out);
  fs::remove(log);
  fs::remove(config);
}

}  // namespace
