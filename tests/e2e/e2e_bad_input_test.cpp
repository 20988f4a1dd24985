// End to end: bad input to the programs (an unknown flag, missing files, malformed config
// values, an unreachable robot, no --headless) ends with the documented exit code and a
// message naming what was wrong; --help names every flag.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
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

// Sizes that crashed (bad_alloc) or ran for minutes: refused at once, exit 2, with the key,
// the value and the limit, and no output folder made.
double SecondsOf(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(BadInputTest, AHugeMapSetIsRefusedWithItsMemoryEstimate) {
  for (const char* particles : {"1000000000", "10000000"}) {
    const fs::path out = FreshDir("huge_particles");
    ProcessRun r;
    const double took = SecondsOf([&] {
      r = Shell(kServer + " --headless --particles " + particles + " --out " + out.string());
    });
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string("mapping.maps x mapping.grid: needs about ")),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(std::string(" for ") + particles + " maps of 80 x 80 cells"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("the limit is 4.0 GiB (app.memory_limit_mb: 4096)"), std::string::npos)
        << r.output;
    EXPECT_LT(took, 5.0);
    EXPECT_FALSE(fs::exists(out));
  }
  // The limit is the user's: the default 100 maps (3.6 MiB) are refused under 1 MiB.
  const ProcessRun low =
      Shell(kServer + " --headless --memory-limit-mb 1 --out " + FreshDir("low_limit").string());
  EXPECT_EQ(low.exit_code, 2) << low.output;
  EXPECT_NE(low.output.find("the limit is 1.0 MiB (app.memory_limit_mb: 1)"), std::string::npos)
      << low.output;
}

TEST(BadInputTest, AGridTooFineOrTooLargeIsRefusedNamingTheKey) {
  const fs::path dir = FreshDir("big_grid");
  fs::create_directories(dir);
  const struct {
    const char* yaml;
    const char* says;
  } cases[] = {
      {"mapping:\n  grid: {cell_m: 0.0001, width_m: 100}\n",
       "mapping.grid.cell_m: must be in [0.005, 1], got '0.0001' (line 2)"},
      {"mapping:\n  grid: {cell_m: 0.005, width_m: 100, height_m: 100}\n",
       "mapping.grid.width_m: 100 m at cell_m 0.005 m is 20000 cells; at most 10000 per side"},
  };
  for (const auto& c : cases) {
    std::ofstream(dir / "config.yaml") << c.yaml;
    ProcessRun r;
    const double took = SecondsOf([&] {
      r = Shell(kServer + " --headless --config " + (dir / "config.yaml").string() + " --out " +
                (dir / "out").string());
    });
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_LT(took, 5.0);
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  fs::remove_all(dir);
}

TEST(BadInputTest, ANodeSpacingTooSmallIsRefusedNamingTheKey) {
  const fs::path dir = FreshDir("spacing");
  fs::create_directories(dir);
  std::ofstream(dir / "config.yaml") << "explore:\n  spacing_m: 0.0001\n";
  ProcessRun r;
  const double took = SecondsOf([&] {
    r = Shell(kServer + " --headless --config " + (dir / "config.yaml").string() + " --out " +
              (dir / "out").string());
  });
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("explore.spacing_m: must be in [0.05, 100], got '0.0001' (line 2)"),
            std::string::npos)
      << r.output;
  EXPECT_LT(took, 5.0);
  fs::remove_all(dir);
}

TEST(BadInputTest, EvalRefusesAResolutionNearZeroAndAHugePgmHeader) {
  const fs::path dir = FreshDir("eval_bounds");
  fs::create_directories(dir);
  std::ofstream(dir / "small.pgm", std::ios::binary) << "P5\n2 2\n255\n" << std::string(4, '\xfe');
  std::ofstream(dir / "tiny.yaml") << "image: small.pgm\nresolution: 1e-9\norigin: [0, 0, 0]\n";
  std::ofstream(dir / "huge.pgm", std::ios::binary) << "P5\n100000 100000\n255\n"
                                                    << std::string(100, '\0');
  std::ofstream(dir / "huge.yaml") << "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  ProcessRun tiny, huge;
  const double took = SecondsOf([&] {
    tiny = Shell(kEval + " --world default --map " + (dir / "tiny.yaml").string() + " --json " +
                 (dir / "s.json").string());
    huge = Shell(kEval + " --world default --map " + (dir / "huge.yaml").string() + " --json " +
                 (dir / "s.json").string());
  });
  EXPECT_EQ(tiny.exit_code, 2) << tiny.output;
  EXPECT_NE(tiny.output.find("resolution: must be in [0.001, 100], got '1e-9'"), std::string::npos)
      << tiny.output;
  EXPECT_EQ(huge.exit_code, 2) << huge.output;
  EXPECT_NE(huge.output.find(
                "huge.pgm: an image of 100000 x 100000 pixels; a map may have 1 to 20000 a side"),
            std::string::npos)
      << huge.output;
  EXPECT_LT(took, 5.0);
  EXPECT_FALSE(fs::exists(dir / "s.json"));
  fs::remove_all(dir);
}

TEST(BadInputTest, MalformedSimValueNamesTheKey) {
  const ProcessRun r = Shell(kServer + " --headless --robot sim:default --config " + kData +
                             "/bad_sim_value.yaml --out " + FreshDir("badsim").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sim.sonar.spurious_probability: must be in [0, 1], got '2' (line 3)"),
            std::string::npos) << r.output;
}

}  // namespace
