#pragma once
// Test fixture: the virtual brick in-process, on the driver's own FakeClock, behind a
// LoopbackBrickStream. Brick and driver share one time, as a real robot and its brick do:
// a telegram costs the brick's `telegram_duration` (and a reply its `reply_penalty`) on
// that clock while the driver waits, and a driver that waits for a moment to brake waits
// on the brick's time too (the pty fixture, virtual_nxt_fixture.h, gives the brick a clock
// of its own).

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "common/world/world_file.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/virtual_nxt/loopback_brick_stream.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::nxt::testing {

class LoopbackBrickTest : public ::testing::Test {
 protected:
  // Starts the brick in `world_text` ("name: ...\nsize: ..."), each telegram costing
  // `telegram_duration` (and a reply the brick's default turnaround on top).
  void StartBrick(const std::string& world_text, Duration telegram_duration) {
    auto world = world::ParseWorld(world_text, "test world");
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    world_ = std::make_unique<world::World>(*world);
    robot_ = std::make_unique<sim::SimRobot>(*world_, sim::SimRobotOptions{}, body_rng_);
    VirtualBrickOptions options;
    options.telegram_duration = telegram_duration;
    virtual_brick_ = std::make_unique<VirtualBrick>(*robot_, clock_, sonar_rng_, options);
    stream_ = std::make_unique<LoopbackBrickStream>(*virtual_brick_);
    brick_ = std::make_unique<NxtBrick>(*stream_);
  }

  NxtBrick& brick() { return *brick_; }
  VirtualBrick& virtual_brick() { return *virtual_brick_; }

  Rng body_rng_{20261213};
  Rng sonar_rng_{4};
  FakeClock clock_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<sim::SimRobot> robot_;
  std::unique_ptr<VirtualBrick> virtual_brick_;
  std::unique_ptr<LoopbackBrickStream> stream_;
  std::unique_ptr<NxtBrick> brick_;
};

}  // namespace nxtmap::nxt::testing
