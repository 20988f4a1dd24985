#pragma once
// Test support (header-only): the message of the ConfigError that `f` throws, or "" when it
// throws none, so a test can assert what a refused config value is told
// (EXPECT_NE(ErrorOf(...).find("mapping.particles"), npos)).

#include <functional>
#include <string>

#include "common/config.h"

namespace nxtmap::test_support {

inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace nxtmap::test_support
