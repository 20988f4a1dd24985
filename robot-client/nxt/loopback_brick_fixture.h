#pragma once
// Test fixture: the virtual brick in-process, on the driver's own FakeClock, behind a
// ByteStream that hands each written frame straight to VirtualBrick::Handle. Brick and
// driver share one time, as a real robot and its brick do: a telegram costs the brick's
// `telegram_duration` (and a reply its `reply_penalty`) on that clock while the driver
// waits, and a driver that waits for a moment to brake waits on the brick's time too.
// Single-threaded and deterministic: no serving thread races the clock (the pty fixture,
// virtual_nxt_fixture.h, gives the brick a clock of its own for that reason).

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/world.h"
#include "common/world/world_file.h"
#include "robot-client/nxt/bluetooth_frame.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::nxt::testing {

// Frames written are handled by `brick` at once; its replies wait to be read.
class LoopbackBrickStream final : public ByteStream {
 public:
  explicit LoopbackBrickStream(VirtualBrick& brick) : brick_(brick) {}
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration) override {
    const std::size_t n = std::min(out.size(), replies_.size());
    std::copy_n(replies_.begin(), n, out.begin());
    replies_.erase(replies_.begin(), replies_.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration) override {
    parser_.Feed(bytes);
    while (auto telegram = parser_.Next()) {
      if (auto reply = brick_.Handle(*telegram)) {
        const auto frame = FrameBluetooth(*reply);
        replies_.insert(replies_.end(), frame.begin(), frame.end());
      }
    }
    return Status::Ok();
  }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "loopback virtual brick"; }

 private:
  VirtualBrick& brick_;
  BluetoothFrameParser parser_;
  std::vector<std::uint8_t> replies_;
};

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
