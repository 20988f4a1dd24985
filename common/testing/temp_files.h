#pragma once
// Test support (header-only): fresh folders under the system's temp folder and whole-file
// reads, for tests that run programs or write output files and compare them.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace nxtmap::test_support {

// temp/<prefix>_<name>_<pid>, removed if it exists and not created: one per process, since
// ctest runs the tests of one file in parallel processes.
inline std::filesystem::path FreshTempDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (prefix + "_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// The file's bytes; "" when it cannot be read.
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace nxtmap::test_support
