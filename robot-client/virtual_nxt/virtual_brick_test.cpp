// VirtualBrick on its own, telegram by telegram on a FakeClock: the link's latency and the
// reply turnaround as brick time (docs/nxt.md §1.8), and the injected I2C faults at their
// rates, from the seeded generator (docs/nxt.md §1.3-1.4).

#include "robot-client/virtual_nxt/virtual_brick.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "common/fake_clock.h"
#include "common/rng.h"
#include "common/world/arenas.h"
#include "common/world/world.h"
#include "robot-client/nxt/requests.h"

namespace nxtmap::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;
using std::chrono::milliseconds;

constexpr std::uint8_t kSonarPort = 3;

class VirtualBrickTest : public ::testing::Test {
 protected:
  void Make(VirtualBrickOptions options = {}, std::uint64_t seed = 7) {
    auto world = world::BuiltInArena("default");
    ASSERT_TRUE(world.ok()) << world.error().ToString();
    world_ = std::make_unique<world::World>(*world);
    robot_ = std::make_unique<sim::SimRobot>(*world_, sim::SimRobotOptions{}, body_rng_);
    rng_ = std::make_unique<Rng>(seed);
    brick_ = std::make_unique<VirtualBrick>(*robot_, clock_, *rng_, options);
  }
  // The brick time `telegram` took.
  Duration Cost(const Bytes& telegram) {
    const TimePoint before = clock_.Now();
    brick_->Handle(telegram);
    return clock_.Now() - before;
  }
  std::uint8_t StatusOf(const Bytes& telegram) {
    auto reply = brick_->Handle(telegram);
    EXPECT_TRUE(reply.has_value());
    return reply && reply->size() > 2 ? (*reply)[2] : 0xFF;
  }
  // The sonar's port set up, its data valid.
  void SetUpSonar() {
    brick_->Handle(EncodeSetInputMode({kSonarPort, kSensorLowSpeed9V, kSensorModeRaw},
                                      ReplyMode::kWanted));
  }

  FakeClock clock_;
  Rng body_rng_{1};
  std::unique_ptr<Rng> rng_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<sim::SimRobot> robot_;
  std::unique_ptr<VirtualBrick> brick_;
};

const LsWriteRequest kReadDistance{kSonarPort, {0x02, 0x42}, 1};

TEST_F(VirtualBrickTest, AReplyCostsTheTelegramAndTheTurnaroundANoReplyTheTelegramOnly) {
  Make();  // the defaults: 60 ms a telegram, 30 ms more for a reply
  EXPECT_EQ(Cost(EncodeGetBatteryLevel()), milliseconds(90));                    // 0x00
  EXPECT_EQ(Cost(EncodeKeepAlive(ReplyMode::kNotWanted)), milliseconds(60));      // 0x80
  EXPECT_EQ(Cost(EncodeGetFirmwareVersion()), milliseconds(90));                 // 0x01
  EXPECT_EQ(Cost(Bytes{kSystemCommand | kNoReplyBit, kGetFirmwareVersion}), milliseconds(60));
  EXPECT_EQ(Cost(EncodeLsWrite(kReadDistance, ReplyMode::kNotWanted)), milliseconds(60));
  EXPECT_EQ(Cost(EncodeLsWrite(kReadDistance, ReplyMode::kWanted)), milliseconds(90));
  // A reply telegram (0x02) is not handled and costs nothing.
  EXPECT_EQ(Cost(Bytes{kReplyTelegram, kGetBatteryLevel, 0x00}), Duration::zero());

  VirtualBrickOptions options;
  options.telegram_duration = milliseconds(10);
  options.reply_penalty = milliseconds(0);
  Make(options);
  EXPECT_EQ(Cost(EncodeGetBatteryLevel()), milliseconds(10));
  EXPECT_EQ(Cost(EncodeKeepAlive(ReplyMode::kNotWanted)), milliseconds(10));
}

TEST_F(VirtualBrickTest, TheTurnaroundComesAfterTheTelegramIsHandled) {
  VirtualBrickOptions options;
  options.telegram_duration = milliseconds(10);
  Make(options);
  // SETINPUTMODE handled at 10 ms: the data is valid from 30 ms; the reply leaves at 40 ms,
  // so the next telegram (handled at 50 ms) finds it valid.
  brick_->Handle(EncodeSetInputMode({kSonarPort, kSensorLowSpeed9V, kSensorModeRaw},
                                    ReplyMode::kWanted));
  EXPECT_EQ(clock_.Now(), TimePoint{} + milliseconds(40));
  EXPECT_EQ(StatusOf(EncodeLsWrite(kReadDistance, ReplyMode::kWanted)), kStatusSuccess);
}

TEST_F(VirtualBrickTest, OptionsAreValidated) {
  VirtualBrickOptions o;
  EXPECT_TRUE(ValidateVirtualBrickOptions(o).ok());
  o.reply_penalty = milliseconds(-1);
  EXPECT_EQ(ValidateVirtualBrickOptions(o).error().message, "reply_penalty must be >= 0");
  o = {};
  o.i2c_error_rate = 1.5;
  EXPECT_EQ(ValidateVirtualBrickOptions(o).error().message, "i2c_error_rate must be in [0, 1]");
  o.i2c_error_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ValidateVirtualBrickOptions(o).error().code, ErrorCode::kInvalidArgument);
  o = {};
  o.i2c_pending_rate = -0.1;
  EXPECT_EQ(ValidateVirtualBrickOptions(o).error().message, "i2c_pending_rate must be in [0, 1]");
  o.i2c_pending_rate = 1.0;
  o.i2c_error_rate = 0.0;
  EXPECT_TRUE(ValidateVirtualBrickOptions(o).ok());
}

// Counts over LSWRITE / LSGETSTATUS / LSREAD cycles.
struct FaultCounts {
  int writes_refused = 0;   // LSWRITE 0xE0
  int started = 0;
  int status_errors = 0;    // LSGETSTATUS 0xDD
  int read_errors = 0;      // LSREAD 0xDD after an LSGETSTATUS of 0x00
  int read_lost = 0;        // LSREAD 0xDD after an LSGETSTATUS of 0xDD
};

TEST_F(VirtualBrickTest, InjectedI2cErrorsAppearAtTheirRate) {
  VirtualBrickOptions options;
  options.i2c_error_rate = 0.05;
  Make(options);
  SetUpSonar();
  constexpr int kQueries = 4000;
  FaultCounts n;
  int reads_after_ok = 0;
  for (int i = 0; i < kQueries; ++i) {
    const std::uint8_t write = StatusOf(EncodeLsWrite(kReadDistance, ReplyMode::kWanted));
    if (write == kStatusChannelBusy) ++n.writes_refused;
    if (write != kStatusSuccess) continue;
    ++n.started;
    const std::uint8_t status = StatusOf(EncodeLsGetStatus(kSonarPort));
    const std::uint8_t read = StatusOf(EncodeLsRead(kSonarPort));
    if (status == kStatusBusError) {
      ++n.status_errors;
      if (read == kStatusBusError) ++n.read_lost;
    } else if (status == kStatusSuccess) {
      ++reads_after_ok;
      if (read == kStatusBusError) ++n.read_errors;
    }
  }
  // 5 % each, within about 3 standard deviations (0.34 % for 4000 draws).
  EXPECT_NEAR(n.writes_refused / double(kQueries), 0.05, 0.011);
  // Nothing else refused: after a bus error the next LSWRITE starts afresh.
  EXPECT_EQ(n.writes_refused + n.started, kQueries);
  EXPECT_NEAR(n.status_errors / double(n.started), 0.05, 0.011);
  EXPECT_NEAR(n.read_errors / double(reads_after_ok), 0.05, 0.011);
  // A bus error ends the transaction: its byte is lost, the LSREAD answers 0xDD too.
  EXPECT_EQ(n.read_lost, n.status_errors);
}

TEST_F(VirtualBrickTest, InjectedPendingStatusesAppearAtTheirRateAndLoseNothing) {
  VirtualBrickOptions options;
  options.i2c_pending_rate = 0.2;
  Make(options);
  SetUpSonar();
  constexpr int kQueries = 2000;
  int pending = 0;
  for (int i = 0; i < kQueries; ++i) {
    ASSERT_EQ(StatusOf(EncodeLsWrite(kReadDistance, ReplyMode::kWanted)), kStatusSuccess);
    int tries = 0;
    std::optional<std::vector<std::uint8_t>> reply;
    do {
      reply = brick_->Handle(EncodeLsRead(kSonarPort));
      ASSERT_TRUE(reply.has_value());
      if ((*reply)[2] == kStatusPending) ++pending;
    } while ((*reply)[2] == kStatusPending && ++tries < 50);
    ASSERT_EQ((*reply)[2], kStatusSuccess);
    EXPECT_EQ((*reply)[3], 1);  // the byte was kept
  }
  // Geometric: 0.2 / 0.8 = 0.25 pending answers per query; about +/- 0.035 at 3 sigma.
  EXPECT_NEAR(pending / double(kQueries), 0.25, 0.04);
}

TEST_F(VirtualBrickTest, TheSameSeedGivesTheSameFaults) {
  VirtualBrickOptions options;
  options.i2c_error_rate = 0.2;
  options.i2c_pending_rate = 0.2;
  const auto run = [&](std::uint64_t seed) {
    Make(options, seed);
    SetUpSonar();
    Bytes statuses;
    for (int i = 0; i < 200; ++i) {
      statuses.push_back(StatusOf(EncodeLsWrite(kReadDistance, ReplyMode::kWanted)));
      statuses.push_back(StatusOf(EncodeLsRead(kSonarPort)));
    }
    return statuses;
  };
  const Bytes first = run(11);
  EXPECT_EQ(run(11), first);
  EXPECT_NE(run(12), first);
}

TEST_F(VirtualBrickTest, NoFaultsAtRateZero) {
  Make();
  SetUpSonar();
  for (int i = 0; i < 500; ++i) {
    ASSERT_EQ(StatusOf(EncodeLsWrite(kReadDistance, ReplyMode::kWanted)), kStatusSuccess);
    ASSERT_EQ(StatusOf(EncodeLsGetStatus(kSonarPort)), kStatusSuccess);
    ASSERT_EQ(StatusOf(EncodeLsRead(kSonarPort)), kStatusSuccess);
  }
}

}  // namespace
}  // namespace nxtmap::nxt
