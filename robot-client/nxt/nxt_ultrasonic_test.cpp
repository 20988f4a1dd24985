// NxtUltrasonic against the virtual brick over a pseudo-terminal: readings match the
// world, 255 is no echo, a ping is one send and one round trip, "pending" is polled, an I2C
// error or an endless "pending" is retried, and 3 failed tries are a clear error.

#include "robot-client/nxt/nxt_ultrasonic.h"

#include <gtest/gtest.h>

#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt {
namespace {

class NxtUltrasonicTest : public testing::VirtualNxtTest {
 protected:
  std::unique_ptr<NxtUltrasonic> MakeSensor(NxtUltrasonicConfig config = {}) {
    auto sensor = NxtUltrasonic::Create(brick(), driver_clock_, config);
    EXPECT_TRUE(sensor.ok()) << sensor.error().ToString();
    return sensor.ok() ? std::move(*sensor) : nullptr;
  }
};

TEST_F(NxtUltrasonicTest, WallAtAKnownDistanceIsMeasured) {
  // Facing the wall at x = 1.6 from x = 1.25: 0.35 m.
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  for (int i = 0; i < 10; ++i) {
    auto range = sensor->Ping();
    ASSERT_TRUE(range.ok()) << range.error().ToString();
    ASSERT_TRUE(range->has_value());
    EXPECT_NEAR(**range, 0.35, 0.055);  // the sonar's +/-5 cm, whole centimetres
  }
  // The port was set up as docs/nxt.md §1.7 says: LOWSPEED_9V, RAW.
  auto values = brick().GetInputValues(3);
  ASSERT_TRUE(values.ok());
  EXPECT_EQ(values->type, kSensorLowSpeed9V);
  EXPECT_EQ(values->mode, kSensorModeRaw);
  EXPECT_TRUE(values->valid);
}

TEST_F(NxtUltrasonicTest, NothingInRangeIs255AndNoEcho) {
  // 0.8 m to every wall: beyond the seed sensor's 0.5 m reliable range.
  VirtualBrickOptions seed_sensor;
  seed_sensor.sonar = sim::SeedSonarOptions();
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"), {}, seed_sensor);
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  auto cm = sensor->ReadCentimetres();
  ASSERT_TRUE(cm.ok());
  EXPECT_EQ(*cm, 255);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok());
  EXPECT_FALSE(range->has_value());
}

TEST_F(NxtUltrasonicTest, SingleShotModeMeasuresTheWall) {
  StartBrick(testing::EmptyArena("0.8, 1.4, 1.5707963267948966"));  // 0.2 m below the top wall
  NxtUltrasonicConfig config;
  config.single_shot = true;
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.2, 0.055);
}

TEST_F(NxtUltrasonicTest, APingIsOneNoReplyLsWriteAndOneLsRead) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sensor->Ping().ok());
  // No LSGETSTATUS: LSREAD itself answers 0x20 while pending (docs/nxt.md §1.4).
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsGetStatus), 0);
  EXPECT_EQ(sensor->retries(), 0);
  // The no-reply LSWRITE left no reply behind to confuse the next exchange.
  auto mv = brick().BatteryMillivolts();
  ASSERT_TRUE(mv.ok()) << mv.error().ToString();
}

TEST_F(NxtUltrasonicTest, PendingStatusesAreRetried) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  ASSERT_TRUE(sensor->Ping().ok());
  virtual_brick().InjectStatus(kLsRead, kStatusPending, 2);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.35, 0.055);
  // 2 pending, then the data; one LSWRITE; no retry of the query.
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 1 + 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 2);
  EXPECT_EQ(sensor->retries(), 0);
}

TEST_F(NxtUltrasonicTest, PollingTheStatusFirstAsNxtPythonDoes) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.poll_status = true;
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsGetStatus, kStatusPending, 3);
  virtual_brick().InjectStatus(kLsRead, kStatusPending, 2);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.35, 0.055);
  EXPECT_EQ(virtual_brick().RequestCount(kLsGetStatus), 4);  // 3 pending, then ready
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 3);       // 2 pending, then the data
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 1);
}

TEST_F(NxtUltrasonicTest, EndlessPendingFailsAfterThreeTries) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.max_polls = 5;
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsRead, kStatusPending, 1000);
  auto range = sensor->Ping();
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().code, ErrorCode::kDevice);
  EXPECT_EQ(range.error().message,
            "ultrasonic sensor on port 4: 3 tries failed, the last: NXT LSREAD still pending "
            "(status 0x20) after 5 polls");
  // 3 tries of 5 polls, each failed try drained with one more LSREAD.
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 3 * (5 + 1));
  EXPECT_EQ(sensor->retries(), 2);
  EXPECT_EQ(sensor->failed_queries(), 1);
  virtual_brick().InjectStatus(kLsRead, kStatusPending, 0);
  EXPECT_TRUE(sensor->Ping().ok());
}

TEST_F(NxtUltrasonicTest, ABusErrorIsRetriedAfterADrainingLsRead) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsRead, kStatusBusError);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.35, 0.055);
  // The failed read, the drain, the retry's read; the retry's LSWRITE wanted a reply.
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 2);
  EXPECT_EQ(sensor->retries(), 1);
  EXPECT_EQ(sensor->failed_queries(), 0);
}

TEST_F(NxtUltrasonicTest, ErrorStatusesForGoodFailCleanlyNamingTheStatus) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsRead, kStatusBusError, 1000);
  auto bus = sensor->Ping();
  ASSERT_FALSE(bus.ok());
  EXPECT_EQ(bus.error().code, ErrorCode::kDevice);
  EXPECT_EQ(bus.error().message,
            "ultrasonic sensor on port 4: 3 tries failed, the last: NXT LSREAD failed: "
            "communication bus error (status 0xDD)");
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 3);
  virtual_brick().InjectStatus(kLsRead, kStatusBusError, 0);
  auto fine = sensor->Ping();
  ASSERT_TRUE(fine.ok()) << fine.error().ToString();
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 1000);
  auto busy = sensor->Ping();
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.error().code, ErrorCode::kDevice);
  EXPECT_EQ(busy.error().message,
            "ultrasonic sensor on port 4: 3 tries failed, the last: NXT LSWRITE failed: "
            "specified channel/connection not configured or busy (status 0xE0)");
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 0);
  // The next ping works again.
  auto again = sensor->Ping();
  ASSERT_TRUE(again.ok()) << again.error().ToString();
  EXPECT_EQ(sensor->failed_queries(), 2);
}

TEST_F(NxtUltrasonicTest, AChannelBusyTwiceIsRetried) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  // The no-reply LSWRITE refused: the LSREAD finds no byte; the retry's LSWRITE answers
  // 0xE0; the third try works.
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 2);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.35, 0.055);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 3);
  EXPECT_EQ(sensor->retries(), 2);
}

TEST_F(NxtUltrasonicTest, AfterAFailedQueryTheLsWriteIsConfirmed) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  // The injected 0xDD answers carry nothing out: the last byte stays in the buffer.
  virtual_brick().InjectStatus(kLsRead, kStatusBusError, 1000);
  ASSERT_FALSE(sensor->Ping().ok());
  virtual_brick().InjectStatus(kLsRead, kStatusBusError, 0);
  // So the next query asks for the LSWRITE's status: a refusal is seen as 0xE0, and the
  // stale byte is not taken for the answer.
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 1);
  const int writes_before = virtual_brick().RequestCount(kLsWrite);
  const int retries_before = sensor->retries();
  ASSERT_TRUE(sensor->Ping().ok());
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite) - writes_before, 2);
  EXPECT_EQ(sensor->retries() - retries_before, 1);
}

TEST_F(NxtUltrasonicTest, RandomI2cFaultsAreRetriedAway) {
  VirtualBrickOptions options;
  options.i2c_error_rate = 0.1;
  options.i2c_pending_rate = 0.1;
  options.sonar.spurious_probability = 0.0;  // every answer is the wall's, +/- 5 cm
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"), {}, options);
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  int failed = 0;
  for (int i = 0; i < 100; ++i) {
    auto range = sensor->Ping();
    if (!range.ok()) {
      ++failed;
      EXPECT_EQ(range.error().code, ErrorCode::kDevice) << range.error().ToString();
      continue;
    }
    ASSERT_TRUE(range->has_value());
    EXPECT_NEAR(**range, 0.35, 0.055);
  }
  // About 1 ping in 5 meets a fault; 3 tries leave nearly none failing.
  EXPECT_GE(sensor->retries(), 10);
  EXPECT_LE(failed, 2);
  EXPECT_EQ(failed, sensor->failed_queries());
}

TEST_F(NxtUltrasonicTest, ABrickThatStopsAnsweringFailsThePingWithoutMoreTries) {
  NxtBrickOptions link;
  link.reply_timeout = std::chrono::milliseconds(200);
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"), link);
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  virtual_brick().SetSilent(true);
  // The read times out; the draining LSREAD times out too: the link is down, no retry.
  auto range = sensor->Ping();
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().code, ErrorCode::kTimeout);
  EXPECT_EQ(range.error().message, "ultrasonic sensor on port 4: NXT on serial://" +
                                       pty_->slave_path() +
                                       "?baud=115200 did not answer LSREAD within 200 ms");
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead), 2);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 1);
  virtual_brick().SetSilent(false);
  auto back = sensor->Ping();
  ASSERT_TRUE(back.ok()) << back.error().ToString();
}

TEST_F(NxtUltrasonicTest, NoSensorOnThePortIsABusError) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.port = 0;  // the virtual brick's sensor is on port 4
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  auto range = sensor->Ping();
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().message,
            "ultrasonic sensor on port 1: 3 tries failed, the last: NXT LSREAD failed: "
            "communication bus error (status 0xDD)");
}

TEST_F(NxtUltrasonicTest, BadPortIsRefused) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.port = 4;
  auto sensor = NxtUltrasonic::Create(brick(), driver_clock_, config);
  ASSERT_FALSE(sensor.ok());
  EXPECT_EQ(sensor.error().message,
            "NXT ultrasonic config: port must be 0-3 (sensor ports 1-4)");
}

}  // namespace
}  // namespace nxtmap::nxt
