// nxtmap-virtual-nxt as a user runs it: started as a process, its device path or port read
// from its first line of output, driven by the NXT driver over the pty or TCP, stopped
// with SIGTERM.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/fake_clock.h"
#include "protocol/transport/serial_stream.h"
#include "protocol/transport/tcp_stream.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/nxt/nxt_ultrasonic.h"

namespace nxtmap::nxt {
namespace {

// The program, started with `args`; its first stdout line is kept (with `with_stderr`, the
// first line of stdout and stderr together).
class Program {
 public:
  explicit Program(std::vector<std::string> args, bool with_stderr = false) {
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      if (with_stderr) ::dup2(out[1], STDERR_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      std::vector<char*> argv;
      std::string path = NXTMAP_VIRTUAL_NXT_PATH;
      argv.push_back(path.data());
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(path.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = ::fdopen(out[0], "r");
    char line[256] = {};
    if (out_ != nullptr && std::fgets(line, sizeof line, out_) != nullptr) {
      first_line_ = line;
      while (!first_line_.empty() && first_line_.back() == '\n') first_line_.pop_back();
    }
  }
  ~Program() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ != nullptr) std::fclose(out_);
  }
  const std::string& first_line() const { return first_line_; }
  // SIGTERM, then the exit status.
  int Terminate() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
  std::string first_line_;
  bool waited_ = false;
};

void DriveAndPing(ByteStream& stream) {
  NxtBrick brick(stream);
  auto fw = brick.GetFirmwareVersion();
  ASSERT_TRUE(fw.ok()) << fw.error().ToString();
  EXPECT_EQ(fw->firmware_major, 1);
  FakeClock clock;
  auto drive = NxtDrive::Create(brick, clock);
  ASSERT_TRUE(drive.ok()) << drive.error().ToString();
  ASSERT_TRUE((*drive)->StartRotate(DegToRad(90.0)).ok());
  for (int i = 0; i < 500; ++i) {
    auto moving = (*drive)->Update();
    ASSERT_TRUE(moving.ok()) << moving.error().ToString();
    if (!*moving) break;
  }
  EXPECT_EQ((*drive)->right_tacho_count(), 193);
  auto sonar = NxtUltrasonic::Create(brick, clock);
  ASSERT_TRUE(sonar.ok()) << sonar.error().ToString();
  auto range = (*sonar)->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
}

TEST(VirtualNxtProgramTest, ServesOnAPseudoTerminalAndPrintsItsPath) {
  Program program({"--world", "default", "--seed", "3"});
  ASSERT_EQ(program.first_line().rfind("/dev/pts/", 0), 0u) << program.first_line();
  auto stream = transport::OpenSerial(program.first_line(), 115200);
  ASSERT_TRUE(stream.ok()) << stream.error().ToString();
  DriveAndPing(**stream);
  (*stream)->Close();
  EXPECT_EQ(program.Terminate(), 0);
}

TEST(VirtualNxtProgramTest, ServesOnATcpPortAndPrintsIt) {
  Program program({"--tcp", "0", "--world", "two-boxes"});
  const int port = std::atoi(program.first_line().c_str());
  ASSERT_GT(port, 0) << program.first_line();
  for (int client = 0; client < 2; ++client) {  // one client after another
    auto stream = transport::ConnectTcp("127.0.0.1", static_cast<std::uint16_t>(port),
                                        std::chrono::seconds(2));
    ASSERT_TRUE(stream.ok()) << stream.error().ToString();
    NxtBrick brick(**stream);
    auto mv = brick.BatteryMillivolts();
    ASSERT_TRUE(mv.ok()) << mv.error().ToString();
    EXPECT_EQ(*mv, 8100);
    (*stream)->Close();
  }
  EXPECT_EQ(program.Terminate(), 0);
}

TEST(VirtualNxtProgramTest, RealClockHasBluetoothLatencyByDefault) {
  // docs/nxt.md §1.8: 60 ms a telegram, 30 ms more for the reply's turnaround.
  Program program({"--tcp", "0", "--clock", "real"});
  const int port = std::atoi(program.first_line().c_str());
  ASSERT_GT(port, 0) << program.first_line();
  auto stream = transport::ConnectTcp("127.0.0.1", static_cast<std::uint16_t>(port),
                                      std::chrono::seconds(2));
  ASSERT_TRUE(stream.ok()) << stream.error().ToString();
  NxtBrick brick(**stream);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(brick.BatteryMillivolts().ok());
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(90));
  (*stream)->Close();
  EXPECT_EQ(program.Terminate(), 0);
}

TEST(VirtualNxtProgramTest, RefusesABadFaultRateNamingTheFlag) {
  Program program({"--i2c-error-rate", "1.5"}, /*with_stderr=*/true);
  EXPECT_EQ(program.first_line(), "nxtmap-virtual-nxt: --i2c-error-rate must be in [0, 1]");
  EXPECT_NE(program.Terminate(), 0);
  Program pending({"--i2c-pending-rate", "-0.5"}, /*with_stderr=*/true);
  EXPECT_EQ(pending.first_line(), "nxtmap-virtual-nxt: --i2c-pending-rate must be in [0, 1]");
  EXPECT_NE(pending.Terminate(), 0);
}

TEST(VirtualNxtProgramTest, ServesWithInjectedI2cFaults) {
  Program program({"--tcp", "0", "--world", "two-boxes", "--i2c-error-rate", "0.1",
                   "--i2c-pending-rate", "0.1"});
  const int port = std::atoi(program.first_line().c_str());
  ASSERT_GT(port, 0) << program.first_line();
  auto stream = transport::ConnectTcp("127.0.0.1", static_cast<std::uint16_t>(port),
                                      std::chrono::seconds(2));
  ASSERT_TRUE(stream.ok()) << stream.error().ToString();
  NxtBrick brick(**stream);
  FakeClock clock;
  auto sonar = NxtUltrasonic::Create(brick, clock);
  ASSERT_TRUE(sonar.ok()) << sonar.error().ToString();
  int failed = 0;
  for (int i = 0; i < 40; ++i) failed += (*sonar)->Ping().ok() ? 0 : 1;
  EXPECT_GT((*sonar)->retries(), 0);
  EXPECT_LE(failed, 2);
  (*stream)->Close();
  EXPECT_EQ(program.Terminate(), 0);
}

}  // namespace
}  // namespace nxtmap::nxt
