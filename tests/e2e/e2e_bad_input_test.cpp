// End to end: bad input to the programs (an unknown flag, missing files, malformed config
// values, an unreachable robot, no --headless) ends with the documented exit code and a
// message naming what was wrong; --help names every flag.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "tests/e2e/e2e_support.h"

namespace {

namespace fs = std::filesystem;
using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir

TEST(BadInputTest, UnknownFlag) {
  const ProcessRun r = Shell(kServer + " --headless --bogus-flag");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--bogus-flag"), std::string::npos) << r.output;
}

TEST(BadInputTest, ANegativeSeedOrAnEmptyOutIsRefused) {
  const ProcessRun seed = Shell(kServer + " --headless --seed -1 --out " + FreshDir("seed").string());
  EXPECT_EQ(seed.exit_code, 2);
  EXPECT_NE(seed.output.find("--seed: must be a non-negative integer, got '-1'"), std::string::npos)
      << seed.output;
  const ProcessRun out = Shell(kServer + " --headless --out ''");
  EXPECT_EQ(out.exit_code, 2);
  EXPECT_NE(out.output.find("--out: must name a folder"), std::string::npos) << out.output;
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

TEST(BadInputTest, MalformedSimValueNamesTheKey) {
  const ProcessRun r = Shell(kServer + " --headless --robot sim:default --config " + kData +
                             "/bad_sim_value.yaml --out " + FreshDir("badsim").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sim.sonar.spurious_probability: must be in [0, 1], got '2' (line 3)"),
            std::string::npos) << r.output;
}

}  // namespace
