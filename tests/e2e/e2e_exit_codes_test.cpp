// End to end: the exit codes are one per kind of failure and the same in every program
// (common/exit_codes.h, docs/exit_codes.md): every program's --help lists them, a bad flag
// is 2 everywhere, and a robot (or server) that cannot be reached is 3 wherever it happens.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "common/exit_codes.h"
#include "tests/e2e/e2e_support.h"

namespace {

using namespace nxtmap::e2e;  // the programs, the data folder, Shell, FreshDir
namespace exit_code = nxtmap::exit_code;

std::vector<std::string> Programs() {
  std::vector<std::string> programs;
  std::istringstream list(NXTMAP_PROGRAMS);
  for (std::string path; std::getline(list, path, ',');) programs.push_back(path);
  return programs;
}

// The GUI programs parse their options before they open a window; the platform is set anyway.
ProcessRun RunProgram(const std::string& program, const std::string& args) {
  return Shell("QT_QPA_PLATFORM=offscreen " + program + " " + args);
}

TEST(ExitCodesTest, EveryProgramListsItsExitCodesInItsHelp) {
  const std::vector<std::string> programs = Programs();
  EXPECT_GE(programs.size(), 8u);
  for (const std::string& program : programs) {
    const ProcessRun r = RunProgram(program, "--help");
    EXPECT_EQ(r.exit_code, exit_code::kOk) << program << "\n" << r.output;
    EXPECT_NE(
        r.output.find("Exit codes (one per kind of failure, the same in every nxtmap program; "
                      "docs/exit_codes.md):\n  0 "),
        std::string::npos)
        << program << "\n"
        << r.output;
    EXPECT_NE(r.output.find("\n  2      bad command line"), std::string::npos) << program << "\n"
                                                                               << r.output;
  }
}

TEST(ExitCodesTest, AnUnknownFlagIsABadCommandLineInEveryProgram) {
  for (const std::string& program : Programs()) {
    const ProcessRun r = RunProgram(program, "--no-such-flag");
    EXPECT_EQ(r.exit_code, exit_code::kBadInput) << program << "\n" << r.output;
    // The message names the flag, or first a required option that is missing.
    EXPECT_TRUE(r.output.find("--no-such-flag") != std::string::npos ||
                r.output.find("is required") != std::string::npos)
        << program << "\n"
        << r.output;
  }
}

// The same kind, the same code: whichever transport, and whichever program.
TEST(ExitCodesTest, ARobotThatCannotBeReachedIsThreeEverywhere) {
  const ProcessRun tcp =
      Shell(kServer + " --headless --robot tcp://127.0.0.1:1 --connect-timeout 1 --out " +
            FreshDir("exit_tcp").string());
  EXPECT_EQ(tcp.exit_code, exit_code::kUnreachable) << tcp.output;
  // A serial device that is not there was exit 2, as if the command line were wrong.
  const ProcessRun serial =
      Shell(kServer + " --headless --robot serial:///dev/nxtmap-no-such-tty " +
            "--connect-timeout 1 --out " + FreshDir("exit_serial").string());
  EXPECT_EQ(serial.exit_code, exit_code::kUnreachable) << serial.output;
  EXPECT_NE(serial.output.find("cannot reach the robot at serial:///dev/nxtmap-no-such-tty"),
            std::string::npos)
      << serial.output;
#ifdef NXTMAP_CONFORMANCE_PATH
  const ProcessRun conformance =
      Shell(std::string(NXTMAP_CONFORMANCE_PATH) + " --robot tcp://127.0.0.1:1");
  EXPECT_EQ(conformance.exit_code, exit_code::kUnreachable) << conformance.output;  // was 2
#endif
#ifdef NXTMAP_ROBOT_PATH
  const ProcessRun robot = Shell(std::string(NXTMAP_ROBOT_PATH) + " --connect tcp://127.0.0.1:1");
  EXPECT_EQ(robot.exit_code, exit_code::kUnreachable) << robot.output;  // was 1
  const ProcessRun brick =
      Shell(std::string(NXTMAP_ROBOT_PATH) +
            " --listen tcp://127.0.0.1:0 --driver nxt --nxt serial:///dev/nxtmap-no-such-tty");
  EXPECT_EQ(brick.exit_code, exit_code::kUnreachable) << brick.output;
#endif
}

TEST(ExitCodesTest, BadInputIsTwoEverywhere) {
  EXPECT_EQ(Shell(kEval + " --world default --map /nonexistent/map.yaml").exit_code,
            exit_code::kBadInput);
  EXPECT_EQ(Shell(kReplay + " /nonexistent/session.log --out " + FreshDir("exit_replay").string())
                .exit_code,
            exit_code::kBadInput);
  EXPECT_EQ(Shell(kServer + " --headless --robot sim:/nonexistent/world.yaml --out " +
                  FreshDir("exit_world").string())
                .exit_code,
            exit_code::kBadInput);
#ifdef NXTMAP_ROBOT_PATH
  EXPECT_EQ(
      Shell(std::string(NXTMAP_ROBOT_PATH) + " --listen tcp://127.0.0.1:0 --world no-such-arena")
          .exit_code,
      exit_code::kBadInput);
#endif
#ifdef NXTMAP_CONFORMANCE_PATH
  EXPECT_EQ(Shell(std::string(NXTMAP_CONFORMANCE_PATH) + " --robot udp://x").exit_code,
            exit_code::kBadInput);
#endif
}

}  // namespace
