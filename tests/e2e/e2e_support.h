#pragma once
// Test support (header-only) for the end-to-end tests of the headless programs, which run
// them as the user runs them (subprocesses): the programs' paths and the test data folder
// (from CMake), running a shell command with its output, and fresh output folders.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/testing/temp_files.h"

namespace nxtmap::e2e {

inline const std::string kServer = NXTMAP_SERVER_PATH;
inline const std::string kReplay = NXTMAP_REPLAY_PATH;
inline const std::string kEval = NXTMAP_EVAL_PATH;
inline const std::string kData = NXTMAP_E2E_DATA_DIR;

struct ProcessRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `command` through the shell, capturing both streams.
inline ProcessRun Shell(const std::string& command) {
  ProcessRun r;
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline std::filesystem::path FreshDir(const std::string& name) {
  return test_support::FreshTempDir("nxtmap_e2e", name);
}

}  // namespace nxtmap::e2e
