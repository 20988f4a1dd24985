// NxtUltrasonic's single-shot echoes against the virtual brick: one 8-byte read of
// 0x42-0x49 a ping, up to 8 echoes nearest first; and the measurement bytes to echoes.

#include <gtest/gtest.h>

#include "common/units.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "robot-client/virtual_nxt/virtual_nxt_fixture.h"

namespace nxtmap::nxt {
namespace {

class NxtUltrasonicSingleShotTest : public testing::VirtualNxtTest {
 protected:
  std::unique_ptr<NxtUltrasonic> MakeSensor(NxtUltrasonicConfig config = {}) {
    auto sensor = NxtUltrasonic::Create(brick(), driver_clock_, config);
    EXPECT_TRUE(sensor.ok()) << sensor.error().ToString();
    return sensor.ok() ? std::move(*sensor) : nullptr;
  }
};

// Single shot, against the NXT model's echoes: a can 0.3 m ahead, the wall 0.75 m ahead.
TEST_F(NxtUltrasonicSingleShotTest, ReadsEveryEchoInOneQuery) {
  StartBrick(testing::EmptyArena("0.85, 0.8, 0.0") +
             "obstacles:\n  - {circle: [1.18, 0.8, 0.03]}\n");
  NxtUltrasonicConfig config;
  config.single_shot = true;
  auto sensor = MakeSensor(config);
  ASSERT_NE(sensor, nullptr);
  const int writes = virtual_brick().RequestCount(kLsWrite);
  const int reads = virtual_brick().RequestCount(kLsRead);
  int two = 0;
  for (int i = 0; i < 20; ++i) {
    auto echoes = sensor->PingEchoes();
    ASSERT_TRUE(echoes.ok()) << echoes.error().ToString();
    ASSERT_FALSE(echoes->empty());
    EXPECT_NEAR(echoes->front(), 0.976 * 0.30 + 0.019, 0.036);
    for (std::size_t j = 1; j < echoes->size(); ++j) EXPECT_GT((*echoes)[j], (*echoes)[j - 1]);
    if (echoes->size() >= 2) {
      ++two;
      EXPECT_NEAR((*echoes)[1], 0.976 * 0.75 + 0.019, 0.036);
    }
  }
  EXPECT_GE(two, 18);  // the wall behind the can answers nearly every ping
  // Per ping: the single-shot command, then one 8-byte read of 0x42-0x49 (whose 11 ms on
  // the bus can take one "pending" poll more than a 1-byte read).
  EXPECT_EQ(virtual_brick().RequestCount(kLsWrite) - writes, 2 * 20);
  EXPECT_GE(virtual_brick().RequestCount(kLsRead) - reads, 2 * 20);
  EXPECT_LE(virtual_brick().RequestCount(kLsRead) - reads, 3 * 20);
  EXPECT_EQ(sensor->retries(), 0);
  // Continuous mode answers the first echo alone.
  auto continuous = MakeSensor();
  ASSERT_NE(continuous, nullptr);
  auto one = continuous->PingEchoes();
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->size(), 1u);
}

// Metres as the driver makes them from whole centimetres.
robot::Echoes Metres(std::initializer_list<int> cm) {
  robot::Echoes m;
  for (int c : cm) m.push_back(c * units::kMetresPerCentimetre);
  return m;
}

TEST(NxtUltrasonicBytesTest, EchoesEndAtThe255OrAtAByteNotBeyondTheLast) {
  EXPECT_EQ(EchoesFromMeasurementBytes({30, 75, 255, 255, 255, 255, 255, 255}), Metres({30, 75}));
  EXPECT_EQ(EchoesFromMeasurementBytes({30, 75, 0, 0, 0, 0, 0, 0}), Metres({30, 75}));
  EXPECT_EQ(EchoesFromMeasurementBytes({30, 30, 90}), Metres({30}));
  EXPECT_EQ(EchoesFromMeasurementBytes({255, 40}), robot::Echoes{});
  EXPECT_EQ(EchoesFromMeasurementBytes({12}), Metres({12}));
}

}  // namespace
}  // namespace nxtmap::nxt
