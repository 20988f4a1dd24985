// End to end: a session continued from a saved session.log (--continue). A session stopped
// part-way (--stop-after-sweeps), a continued one stopped again, and one whose log was cut as
// by a crash are continued on the same simulated world to the end: the continued session explores nodes the first did not,
// its metrics hold, the earlier folder is untouched, and nxtmap-replay of the new log gives
// its map.pgm and trajectory.csv byte for byte. A finished session continues to an immediate
// finish that says so; --config, --seed, --particles, the earlier folder and a bad log are
// refused before anything runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "common/testing/temp_files.h"
#include "protocol/messages.h"
#include "server/app/formats/session_log.h"
#include "server/app/robot/replay_robot.h"
#include "tests/e2e/e2e_support.h"

namespace {

namespace fs = std::filesystem;
namespace test_support = nxtmap::test_support;
using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir

const std::string kWorld = " --headless --robot sim:" + kData + "/small.yaml";
const std::string kSmallRun = kWorld + " --config " + kData + "/small_config.yaml --seed 3";

std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? test_support::ReadFile(e.path()) : "<dir>";
  }
  return files;
}

nlohmann::json Metrics(const fs::path& dir) {
  return nlohmann::json::parse(test_support::ReadFile(dir / "metrics.json"));
}

std::vector<bool> ExploredNodes(const nlohmann::json& metrics) {
  std::vector<bool> explored;
  for (const auto& n : metrics["nodes"]) explored.push_back(n["explored"].get<bool>());
  return explored;
}

std::vector<std::string> Lines(const fs::path& path) {
  std::istringstream in(test_support::ReadFile(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Continues `earlier` (whose session's metrics are `before`) into `out` on the same world,
// then checks what every continuation must give: the end, nodes the earlier session had not
// explored, sane metrics, the earlier folder as it was, and a new log that replays to the
// same map and trajectory.
void ContinueAndCheck(const fs::path& earlier, const nlohmann::json& before, const fs::path& out,
                      std::size_t continue_records = 1) {
  const auto earlier_files = Files(earlier);
  const ProcessRun run = Shell(kServer + kWorld + " --continue " + (earlier / "session.log").string() +
                               " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("going on with the robot"), std::string::npos) << run.output;
  EXPECT_EQ(Files(earlier), earlier_files);

  const nlohmann::json m = Metrics(out);
  EXPECT_EQ(m["end"], "finished") << m["message"];
  EXPECT_EQ(m["continued_from"], (earlier / "session.log").string());
  EXPECT_EQ(m["seed"], 3);
  EXPECT_EQ(m["maps"], 20);
  EXPECT_EQ(m["nodes_explored"], 8);  // every reachable node of the small arena
  EXPECT_GT(m["sweeps"].get<int>(), before["sweeps"].get<int>());
  EXPECT_GT(m["robot_time_s"].get<double>(), before["robot_time_s"].get<double>());
  const std::vector<bool> was = ExploredNodes(before);
  const std::vector<bool> now = ExploredNodes(m);
  ASSERT_EQ(was.size(), now.size());
  int newly = 0;
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_TRUE(now[i] || !was[i]) << "node " << i << " lost its exploration";
    if (now[i] && !was[i]) ++newly;
  }
  EXPECT_GE(newly, 1);
  // The robot went on from where it was left, so the map is still a map of the arena.
  EXPECT_GT(m["scores"]["filter"]["occupied_recall"].get<double>(), 0.7);
  EXPECT_GT(m["scores"]["filter"]["occupied_precision"].get<double>(), 0.6);
  EXPECT_LT(m["scores"]["filter"]["path_rms_m"].get<double>(), 0.08);

  const std::vector<std::string> log = Lines(out / "session.log");
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log[0].find("\"version\":2"), std::string::npos) << log[0];
  std::size_t continues = 0;
  for (const std::string& line : log) continues += line.find("\"type\":\"continue\"") != std::string::npos;
  EXPECT_EQ(continues, continue_records);
  // The live robot's first command aligns its odometry with the session's.
  const nxtmap::Result<nxtmap::app::SessionLog> parsed = nxtmap::app::ReadSessionLog((out / "session.log").string());
  ASSERT_TRUE(parsed.ok()) << parsed.error().ToString();
  ASSERT_EQ(parsed->continues.size(), continue_records);
  const nxtmap::app::ContinueRecord& record = parsed->continues.back();
  ASSERT_TRUE(record.alignment.has_value());
  const nxtmap::Result<nxtmap::app::ReplayRobot> events = nxtmap::app::ReplayRobot::FromLog(*parsed);
  ASSERT_TRUE(events.ok());
  const nxtmap::protocol::SetPose* aligned = nullptr;
  for (const auto& e : events->events()) {
    if (e.line > record.line && e.outgoing && nxtmap::protocol::IsCommand(nxtmap::protocol::TypeOf(e.message))) {
      aligned = std::get_if<nxtmap::protocol::SetPose>(&e.message);
      break;
    }
  }
  ASSERT_NE(aligned, nullptr);
  EXPECT_NEAR(aligned->pose.x, record.alignment->x, 1e-6);
  EXPECT_NEAR(aligned->pose.y, record.alignment->y, 1e-6);
  EXPECT_NEAR(aligned->pose.theta, record.alignment->theta, 1e-3);

  const fs::path replay = out.string() + "_replay";
  fs::remove_all(replay);
  const ProcessRun r = Shell(kReplay + " " + (out / "session.log").string() + " --out " + replay.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(test_support::ReadFile(out / "map.pgm").empty());
  EXPECT_TRUE(test_support::ReadFile(replay / "map.pgm") == test_support::ReadFile(out / "map.pgm"));
  EXPECT_EQ(test_support::ReadFile(replay / "trajectory.csv"), test_support::ReadFile(out / "trajectory.csv"));
  EXPECT_EQ(Metrics(replay)["nodes_explored"], 8);
  fs::remove_all(replay);
}

TEST(ContinueTest, ASessionStoppedPartWayGoesOnToTheEndAndItsLogReplays) {
  const fs::path earlier = FreshDir("continue_stopped");
  const ProcessRun first = Shell(kServer + kSmallRun + " --stop-after-sweeps 3 --out " + earlier.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const nlohmann::json m = Metrics(earlier);
  EXPECT_EQ(m["end"], "stopped");
  EXPECT_EQ(m["sweeps"], 3);
  EXPECT_LT(m["nodes_explored"].get<int>(), 8);
  EXPECT_NE(first.output.find("--continue"), std::string::npos) << first.output;
  const fs::path out = FreshDir("continue_stopped_on");
  ContinueAndCheck(earlier, m, out);
  fs::remove_all(earlier);
  fs::remove_all(out);
}

// A continued session stopped part-way is continued again: its log holds both sessions'
// records, and the third session's log replays through all three.
TEST(ContinueTest, AContinuedSessionContinuesAgain) {
  const fs::path first = FreshDir("continue_chain_1");
  ASSERT_EQ(Shell(kServer + kSmallRun + " --stop-after-sweeps 2 --out " + first.string()).exit_code, 0);
  const fs::path second = FreshDir("continue_chain_2");
  const ProcessRun r = Shell(kServer + kWorld + " --continue " + (first / "session.log").string() +
                             " --stop-after-sweeps 4 --out " + second.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = Metrics(second);
  EXPECT_EQ(m["end"], "stopped");
  EXPECT_EQ(m["sweeps"], 4);
  const fs::path third = FreshDir("continue_chain_3");
  ContinueAndCheck(second, m, third, 2);
  for (const fs::path& dir : {first, second, third}) fs::remove_all(dir);
}

// A log cut short after its second sweep's note, as a killed server leaves it: the replay
// runs out of commands there, and the robot goes on.
TEST(ContinueTest, ACrashedSessionsLogGoesOnFromWhereItIsCut) {
  const fs::path whole = FreshDir("continue_whole");
  ASSERT_EQ(Shell(kServer + kSmallRun + " --out " + whole.string()).exit_code, 0);
  const fs::path earlier = FreshDir("continue_cut");
  fs::create_directories(earlier);
  std::ofstream cut(earlier / "session.log");
  int sweeps = 0;
  for (const std::string& line : Lines(whole / "session.log")) {
    cut << line << "\n";
    if (line.find("\"type\":\"sweep\"") != std::string::npos && ++sweeps == 2) break;
  }
  cut.close();
  ASSERT_EQ(sweeps, 2);
  // What the cut session had done: its replay says (the killed server wrote no final metrics).
  const fs::path replayed = FreshDir("continue_cut_replayed");
  ASSERT_EQ(Shell(kReplay + " " + (earlier / "session.log").string() + " --out " + replayed.string()).exit_code, 0);
  const nlohmann::json before = Metrics(replayed);
  EXPECT_EQ(before["sweeps"], 2);
  const fs::path out = FreshDir("continue_cut_on");
  ContinueAndCheck(earlier, before, out);
  EXPECT_EQ(Metrics(out)["earlier_end"], "none (crashed)");
  for (const fs::path& dir : {whole, earlier, replayed, out}) fs::remove_all(dir);
}

TEST(ContinueTest, AFinishedSessionEndsAtOnceAndSaysSo) {
  const fs::path earlier = FreshDir("continue_finished");
  ASSERT_EQ(Shell(kServer + kSmallRun + " --out " + earlier.string()).exit_code, 0);
  const fs::path out = FreshDir("continue_finished_on");
  const ProcessRun r =
      Shell(kServer + kWorld + " --continue " + (earlier / "session.log").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("ended finished"), std::string::npos) << r.output;
  const nlohmann::json m = Metrics(out);
  EXPECT_EQ(m["end"], "finished");
  EXPECT_NE(m["message"].get<std::string>().find("the robot was not asked to move"), std::string::npos) << m["message"];
  EXPECT_EQ(m["sweeps"], Metrics(earlier)["sweeps"]);
  EXPECT_EQ(test_support::ReadFile(out / "map.pgm"), test_support::ReadFile(earlier / "map.pgm"));
  fs::remove_all(earlier);
  fs::remove_all(out);
}

TEST(ContinueTest, TheEarlierConfigSeedAndFolderCannotBeReplaced) {
  const fs::path earlier = FreshDir("continue_refused");
  ASSERT_EQ(Shell(kServer + kSmallRun + " --stop-after-sweeps 1 --out " + earlier.string()).exit_code, 0);
  const auto files = Files(earlier);
  const std::string log = (earlier / "session.log").string();
  const fs::path out = FreshDir("continue_refused_on");
  for (const std::string& flag : {"--config " + kData + "/small_config.yaml", std::string("--seed 4"),
                                 std::string("--particles 5")}) {
    const ProcessRun r = Shell(kServer + kWorld + " --continue " + log + " " + flag + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
    const std::string name = flag.substr(0, flag.find(' '));
    EXPECT_NE(r.output.find(name + " cannot be given with --continue"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << flag;
  }
  const ProcessRun into_earlier = Shell(kServer + kWorld + " --continue " + log + " --out " + earlier.string() + "/");
  EXPECT_EQ(into_earlier.exit_code, 2) << into_earlier.output;
  EXPECT_NE(into_earlier.output.find("is the folder of the session being continued"), std::string::npos)
      << into_earlier.output;
  EXPECT_EQ(Files(earlier), files);
  fs::remove_all(earlier);
}

TEST(ContinueTest, AMissingOrBrokenLogIsRefusedNamingTheFileAndLine) {
  const fs::path dir = FreshDir("continue_bad_log");
  fs::create_directories(dir);
  const std::string missing = (dir / "none.log").string();
  ProcessRun r = Shell(kServer + kWorld + " --continue " + missing + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(missing + ": cannot open the session log"), std::string::npos) << r.output;

  const std::string broken = (dir / "session.log").string();
  std::ofstream(broken)
      << R"({"type":"header","format":"nxtmap-session-log","version":1,"program":"p","robot":"r","started_utc":"t"})"
      << "\n"
      << R"({"type":"config","seed":1,"yaml":""})"
      << "\n{broken\n"
      << R"({"type":"end","t_ns":1,"reason":"x","message":""})" << "\n";
  r = Shell(kServer + kWorld + " --continue " + broken + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(broken + ": line 3: not JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
