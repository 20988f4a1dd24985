// NxtUltrasonic against the virtual brick over a pseudo-terminal: readings match the
// world, 255 is no echo, "pending" is retried, error statuses are clear errors.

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
  // 0.8 m to every wall: beyond the 0.5 m reliable range.
  StartBrick(testing::EmptyArena("0.8, 0.8, 0.0"));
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

TEST_F(NxtUltrasonicTest, PendingStatusesAreRetried) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  // The first ping after SETINPUTMODE: the brick's data is valid 20 ms after it, so
  // the first LSWRITE (10 ms of brick time later) answers 0xE0 and is tried again.
  ASSERT_TRUE(sensor->Ping().ok());
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 2);
  const int status_before = virtual_brick().RequestCount(kLsGetStatus);
  const int read_before = virtual_brick().RequestCount(kLsRead);
  virtual_brick().InjectStatus(kLsGetStatus, kStatusPending, 3);
  virtual_brick().InjectStatus(kLsRead, kStatusPending, 2);
  auto range = sensor->Ping();
  ASSERT_TRUE(range.ok()) << range.error().ToString();
  ASSERT_TRUE(range->has_value());
  EXPECT_NEAR(**range, 0.35, 0.055);
  // 3 pending, then ready; 2 pending, then the data; one LSWRITE.
  EXPECT_EQ(virtual_brick().RequestCount(kLsGetStatus) - status_before, 4);
  EXPECT_EQ(virtual_brick().RequestCount(kLsRead) - read_before, 3);
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite), 3);
}

TEST_F(NxtUltrasonicTest, EndlessPendingGivesUpWithAClearError) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.max_polls = 5;
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsGetStatus, kStatusPending, 100);
  auto range = sensor->Ping();
  ASSERT_FALSE(range.ok());
  EXPECT_EQ(range.error().code, ErrorCode::kTimeout);
  EXPECT_EQ(range.error().message,
            "ultrasonic sensor on port 4: no data after 5 LSGETSTATUS polls");
}

TEST_F(NxtUltrasonicTest, ErrorStatusesAreClearErrors) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  virtual_brick().InjectStatus(kLsRead, kStatusBusError);
  auto bus = sensor->Ping();
  ASSERT_FALSE(bus.ok());
  EXPECT_EQ(bus.error().code, ErrorCode::kDevice);
  EXPECT_EQ(bus.error().message,
            "ultrasonic sensor on port 4: NXT LSREAD failed: communication bus error "
            "(status 0xDD)");
  // A channel busy for a while is retried; busy for good is a clear error.
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 2);
  auto retried = sensor->Ping();
  ASSERT_TRUE(retried.ok()) << retried.error().ToString();
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 1000);
  auto busy = sensor->Ping();
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.error().code, ErrorCode::kDevice);
  EXPECT_EQ(busy.error().message,
            "ultrasonic sensor on port 4: NXT LSWRITE failed: specified channel/connection not "
            "configured or busy (status 0xE0) after 30 tries");
  virtual_brick().InjectStatus(kLsWrite, kStatusChannelBusy, 0);
  // The next ping works again.
  auto fine = sensor->Ping();
  ASSERT_TRUE(fine.ok()) << fine.error().ToString();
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
            "ultrasonic sensor on port 1: NXT LSGETSTATUS failed: communication bus error "
            "(status 0xDD)");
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
