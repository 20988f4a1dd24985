#pragma once
// Test fixture: a virtual brick in a small world, served on a pseudo-terminal, and the
// driver's NxtBrick on the pty's slave opened as a serial device, as a real client opens
// /dev/rfcommN. The brick runs on a FakeClock of its own, each telegram costing 10 ms of
// brick time (the link's latency), so motions take simulated seconds and real
// milliseconds. The driver side has its own FakeClock for its waits.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/world_file.h"
#include "protocol/transport/serial_stream.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/virtual_nxt/pseudo_terminal.h"
#include "robot-client/virtual_nxt/virtual_brick.h"
#include "robot-client/virtual_nxt/virtual_brick_server.h"
#include "robot-client/sim/sim_robot.h"
#include "common/world/world.h"

namespace nxtmap::nxt::testing {

// A 1.6 m x 1.6 m walled area, no obstacles, the robot at `start` "x, y, theta".
inline std::string EmptyArena(const std::string& start) {
  return "name: empty\nsize: [1.6, 1.6]\nwalls: true\nstart: [" + start + "]\n";
}

class VirtualNxtTest : public ::testing::Test {
 protected:
  static constexpr auto kTelegramDuration = std::chrono::milliseconds(10);

  // Starts the brick in `world_text`; call once per test before using brick().
  void StartBrick(const std::string& world_text, NxtBrickOptions brick_options = {},
                  VirtualBrickOptions options = {}) {
    auto world = world::ParseWorld(world_text, "test world");
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    world_ = std::make_unique<world::World>(*world);
    sim::SimRobotOptions body;
    robot_ = std::make_unique<sim::SimRobot>(*world_, body, body_rng_);
    options.telegram_duration = kTelegramDuration;
    virtual_brick_ = std::make_unique<VirtualBrick>(*robot_, brick_clock_, sonar_rng_, options);
    auto pty = PseudoTerminal::Open();
    ASSERT_TRUE(pty.ok()) << pty.error().ToString();
    pty_ = std::move(*pty);
    server_ = std::make_unique<VirtualBrickServer>(*virtual_brick_, pty_->master());
    auto client = transport::OpenSerial(pty_->slave_path(), 115200);
    ASSERT_TRUE(client.ok()) << client.error().ToString();
    client_ = std::move(*client);
    brick_ = std::make_unique<NxtBrick>(ClientStream(), brick_options);
  }

  // The stream the driver talks on; a test may wrap the raw client stream.
  virtual ByteStream& ClientStream() { return *client_; }

  void TearDown() override {
    brick_.reset();
    if (client_) client_->Close();
    server_.reset();
    pty_.reset();
  }

  NxtBrick& brick() { return *brick_; }
  VirtualBrick& virtual_brick() { return *virtual_brick_; }

  Rng body_rng_{20261213};
  Rng sonar_rng_{4};
  FakeClock brick_clock_;
  FakeClock driver_clock_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<sim::SimRobot> robot_;
  std::unique_ptr<VirtualBrick> virtual_brick_;
  std::unique_ptr<PseudoTerminal> pty_;
  std::unique_ptr<VirtualBrickServer> server_;
  std::unique_ptr<ByteStream> client_;
  std::unique_ptr<NxtBrick> brick_;
};

}  // namespace nxtmap::nxt::testing
