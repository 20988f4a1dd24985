#pragma once
// One short simulated session (the default arena, 4 maps, seed 11) run headless into
// `out_dir`, for tests that replay its session.log; stopped after `sweeps` sweeps when
// given, for tests that continue it.

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "server/app/run/session_runner.h"

namespace nxtmap::app::testing {

inline void RecordShortSimSession(const std::string& out_dir, std::optional<int> sweeps = std::nullopt) {
  RunOptions o;
  o.robot = "sim:default";
  o.particles = 4;
  o.seed = 11;
  o.out_dir = out_dir;
  o.stop_after_sweeps = sweeps;
  SessionRunner runner(o);
  Result<RunSummary> run = runner.Run();
  ASSERT_TRUE(run.ok());
  ASSERT_EQ(run->end, sweeps ? RunEnd::kStopped : RunEnd::kFinished) << run->message;
}

}  // namespace nxtmap::app::testing
