// The robot's sonar path end to end under I2C faults: FilteredRangeSensor (seed 4.1) over
// NxtUltrasonic over a pseudo-terminal to a virtual brick that injects I2C errors and
// pending statuses. The driver's retries absorb nearly all of them; a ping they cannot
// save is left out of its reading; a reading fails only when all its pings failed.

#include <gtest/gtest.h>

#include <iostream>

#include "robot-client/hardware/sonar_filter.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt {
namespace {

class FilteredSonarFaultsTest : public testing::VirtualNxtTest {
 protected:
  std::unique_ptr<NxtUltrasonic> MakeSensor(NxtUltrasonicConfig config = {}) {
    auto sensor = NxtUltrasonic::Create(brick(), driver_clock_, config);
    EXPECT_TRUE(sensor.ok()) << sensor.error().ToString();
    return sensor.ok() ? std::move(*sensor) : nullptr;
  }
};

TEST_F(FilteredSonarFaultsTest, TwoHundredReadingsAtFivePercentI2cErrors) {
  VirtualBrickOptions options;
  options.i2c_error_rate = 0.05;
  options.i2c_pending_rate = 0.05;
  options.sonar.spurious_probability = 0.0;  // every answer is the wall's, +/- 5 cm
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"), {}, options);  // the wall 0.35 m ahead
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  robot::FilteredRangeSensor filtered(*sensor, robot::SonarFilterOptions{});
  constexpr int kReadings = 200;
  int failed_readings = 0;
  int failed_pings = 0;
  for (int i = 0; i < kReadings; ++i) {
    auto reading = filtered.Ping();
    failed_pings += filtered.last_failed_pings();
    if (!reading.ok()) {
      ++failed_readings;
      EXPECT_EQ(reading.error().code, ErrorCode::kDevice) << reading.error().ToString();
      continue;
    }
    ASSERT_TRUE(reading->has_value()) << "reading " << i;
    EXPECT_NEAR(**reading, 0.35, 0.055) << "reading " << i;
  }
  std::cout << kReadings << " readings of 5 pings at 5 % I2C errors and 5 % pending: "
            << failed_readings << " readings failed, " << failed_pings << " pings failed, "
            << sensor->retries() << " queries retried\n";
  RecordProperty("failed_readings", failed_readings);
  RecordProperty("failed_pings", failed_pings);
  RecordProperty("retries", sensor->retries());
  // A ping meets a fault about 1 time in 6; 3 tries leave about 1 ping in 500 failing,
  // and a reading fails only if all 5 of its pings do.
  EXPECT_GE(sensor->retries(), 50);
  EXPECT_LE(failed_pings, 10);
  EXPECT_EQ(failed_pings, sensor->failed_queries());
  EXPECT_LE(failed_readings, 1);
}

TEST_F(FilteredSonarFaultsTest, AReadingWhosePingsAllFailIsAnErrorNamingTheStatus) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  NxtUltrasonicConfig config;
  config.port = 0;  // nothing plugged in: every transaction is a bus error
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  robot::SonarFilterOptions filter;
  filter.pings = 3;
  robot::FilteredRangeSensor filtered(*sensor, filter);
  auto reading = filtered.Ping();
  ASSERT_FALSE(reading.ok());
  EXPECT_EQ(reading.error().code, ErrorCode::kDevice);
  EXPECT_EQ(reading.error().message,
            "all 3 pings of the reading failed, the last: ultrasonic sensor on port 1: 3 tries "
            "failed, the last: NXT LSREAD failed: communication bus error (status 0xDD)");
  EXPECT_EQ(filtered.last_failed_pings(), 3);
}

TEST_F(FilteredSonarFaultsTest, APingThatFailsEveryTryIsLeftOutOfItsReading) {
  StartBrick(testing::EmptyArena("1.25, 0.8, 0.0"));
  auto sensor = MakeSensor();
  ASSERT_NE(sensor, nullptr);
  robot::FilteredRangeSensor filtered(*sensor, robot::SonarFilterOptions{});
  // The first ping's 3 tries and the draining reads between them meet a bus error; the
  // last draining read empties the buffer.
  virtual_brick().InjectStatus(kLsRead, kStatusBusError, 5);
  auto reading = filtered.Ping();
  ASSERT_TRUE(reading.ok()) << reading.error().ToString();
  ASSERT_TRUE(reading->has_value());
  EXPECT_NEAR(**reading, 0.35, 0.055);
  EXPECT_EQ(filtered.last_failed_pings(), 1);
  EXPECT_EQ(sensor->failed_queries(), 1);
}

}  // namespace
}  // namespace nxtmap::nxt
