#pragma once
// One short simulated session (the default arena, 4 maps, seed 11) run headless into
// `out_dir`, for tests that replay its session.log.

#include <gtest/gtest.h>

#include <string>

#include "server/app/run/session_runner.h"

namespace nxtmap::app::testing {

inline void RecordShortSimSession(const std::string& out_dir) {
  RunOptions o;
  o.robot = "sim:default";
  o.particles = 4;
  o.seed = 11;
  o.out_dir = out_dir;
  SessionRunner runner(o);
  ASSERT_TRUE(runner.Run().ok());
}

}  // namespace nxtmap::app::testing
