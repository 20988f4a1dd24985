// nxtmap-fault-proxy as a program: its help, its refusals (exit 2), and a run that forwards,
// then prints its counters and exits 0 on SIGTERM.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "tests/fault_proxy/fault_proxy_fixture.h"

namespace nxtmap::fault_proxy {
namespace {

using namespace std::chrono_literals;
using testing::Bytes;

// nxtmap-fault-proxy run with `args`, its standard output and error read through one pipe.
class Program {
 public:
  explicit Program(std::vector<std::string> args) {
    args.insert(args.begin(), NXTMAP_FAULT_PROXY_BIN);
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      dup2(out[1], STDERR_FILENO);
      close(out[0]);
      close(out[1]);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(out[1]);
    fd_ = out[0];
  }
  ~Program() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // The rest of the first line of output that starts with `prefix`, within `timeout`.
  std::optional<std::string> WaitForLine(const std::string& prefix,
                                         std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::size_t line_start = 0;
    for (;;) {
      for (std::size_t nl; (nl = output_.find('\n', line_start)) != std::string::npos;) {
        const std::string line = output_.substr(line_start, nl - line_start);
        line_start = nl + 1;
        if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
      }
      if (!ReadUntil(deadline)) return std::nullopt;
    }
  }

  void Signal(int signal) { kill(pid_, signal); }

  // Reads to the end of output and returns the exit status (-1 if killed or too slow).
  int WaitForExit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (ReadUntil(deadline)) {
    }
    if (std::chrono::steady_clock::now() >= deadline) kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    exited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  const std::string& output() const { return output_; }

 private:
  // Appends what comes before `deadline`; false at the end of output or the deadline.
  bool ReadUntil(std::chrono::steady_clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char chunk[4096];
    const ssize_t n = read(fd_, chunk, sizeof chunk);
    if (n <= 0) return false;
    output_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  std::string output_;
};

TEST(FaultProxyProgramTest, HelpListsTheFlagsAndTheExitCodes) {
  Program program({"--help"});
  EXPECT_EQ(program.WaitForExit(10s), 0);
  for (const char* word : {"--upstream", "--listen-port", "--seed", "--corrupt", "--drop",
                           "--jitter-ms", "--cut-after", "--max-connections", "Exit codes"}) {
    EXPECT_NE(program.output().find(word), std::string::npos) << word;
  }
}

TEST(FaultProxyProgramTest, BadFlagsExitTwoNamingTheFlag) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "--upstream"},
      {{"--upstream", "localhost"}, "--upstream: want HOST:PORT"},
      {{"--upstream", "127.0.0.1:0"}, "--upstream: port must be 1..65535"},
      {{"--upstream", "::1:80"}, "in brackets"},
      {{"--upstream", "127.0.0.1:9", "--corrupt", "1.5"}, "--corrupt"},
      {{"--upstream", "127.0.0.1:9", "--drop", "x"}, "--drop"},
      {{"--upstream", "127.0.0.1:9", "--jitter-ms", "-1"}, "--jitter-ms"},
      {{"--upstream", "127.0.0.1:9", "--seed", "-1"}, "--seed: must be a non-negative"},
      {{"--upstream", "127.0.0.1:9", "--cut-after", "5,3"},
       "--cut-after: cut counts must increase"},
      {{"--upstream", "127.0.0.1:9", "--cut-after", "5,,9"}, "--cut-after: want positive"},
      {{"--upstream", "127.0.0.1:9", "--listen-port", "70000"}, "--listen-port"},
      {{"--upstream", "127.0.0.1:9", "--frobnicate"}, "--frobnicate"},
  };
  for (const auto& [args, message] : cases) {
    Program program(args);
    EXPECT_EQ(program.WaitForExit(10s), 2) << message;
    EXPECT_NE(program.output().find(message), std::string::npos) << program.output();
  }
}

TEST(FaultProxyProgramTest, ForwardsThenPrintsItsCountersOnSigterm) {
  testing::TestUpstream echo(testing::TestUpstream::Mode::kEcho);
  Program program({"--upstream", "127.0.0.1:" + std::to_string(echo.port()), "--seed", "3"});
  const auto port = program.WaitForLine("listening on 127.0.0.1:", 10s);
  ASSERT_TRUE(port.has_value()) << program.output();
  ASSERT_TRUE(!port->empty() && port->find_first_not_of("0123456789") == std::string::npos)
      << *port;

  const Bytes frames = testing::Join(testing::Frames(10, 8));
  {
    testing::TestClient client(static_cast<std::uint16_t>(std::stoi(*port)));
    ASSERT_TRUE(client.Transfer(frames, frames.size(), 10s));
    EXPECT_TRUE(client.received() == frames);
  }
  program.Signal(SIGTERM);
  EXPECT_EQ(program.WaitForExit(10s), 0);
  EXPECT_NE(program.output().find("stopped by SIGTERM"), std::string::npos) << program.output();
  EXPECT_NE(program.output().find("connections: 1 accepted"), std::string::npos)
      << program.output();
  EXPECT_NE(program.output().find("client->upstream: 10 chunks"), std::string::npos)
      << program.output();
}

}  // namespace
}  // namespace nxtmap::fault_proxy
