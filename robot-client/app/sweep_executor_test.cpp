#include "robot-client/app/sweep_executor.h"

#include <gtest/gtest.h>

#include "common/angle.h"
#include "robot-client/app/fake_hardware.h"

namespace nxtmap::robot {
namespace {

using testing::FakeDrive;
using testing::FakeRoomSonar;

TEST(SweepExecutorTest, TakesCountReadingsStepApartFromTheStartHeading) {
  FakeDrive drive({0.8, 0.8, 0.1});
  FakeRoomSonar sonar(drive, 1.6, 1.6, /*max_range_m=*/2.0);
  SonarReader reader(sonar, drive, SonarReaderOptions{});
  SweepExecutor sweep(drive, reader);
  ASSERT_TRUE(sweep.Start(protocol::SweepRequest{23, DegToRad(15.0)}).ok());
  for (int i = 0; i < 10000 && sweep.active(); ++i) ASSERT_TRUE(sweep.Step().ok());
  ASSERT_FALSE(sweep.active());
  ASSERT_EQ(sweep.readings().size(), 23u);
  for (int i = 0; i < 23; ++i) {
    const SonarReading& r = sweep.readings()[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.bearing_rad, 0.0);
    EXPECT_NEAR(AngleDiff(r.odom_pose.theta, 0.1 + i * DegToRad(15.0)), 0.0, 1e-9) << i;
    EXPECT_NEAR(r.odom_pose.x, 0.8, 1e-12);
    ASSERT_TRUE(r.range_m.has_value());
  }
  // Reading 0 faces (nearly) +x: the wall 0.8 m away along a 0.1 rad ray.
  EXPECT_NEAR(*sweep.readings()[0].range_m, 0.8 / std::cos(0.1), 1e-9);
  EXPECT_EQ(drive.rotations(), 22);  // no turn after the last reading
  EXPECT_EQ(sonar.pings(), 23 * SonarFilterOptions{}.pings);
}

TEST(SweepExecutorTest, AbortKeepsTheReadingsTakenAndStopsTheMotors) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar sonar(drive, 1.6, 1.6);
  SonarReader reader(sonar, drive, SonarReaderOptions{});
  SweepExecutor sweep(drive, reader);
  ASSERT_TRUE(sweep.Start(protocol::SweepRequest{23, DegToRad(15.0)}).ok());
  while (sweep.readings().size() < 3) ASSERT_TRUE(sweep.Step().ok());
  ASSERT_TRUE(sweep.Abort().ok());
  EXPECT_FALSE(sweep.active());
  EXPECT_FALSE(drive.moving());
  EXPECT_EQ(sweep.readings().size(), 3u);
}

// Every ping: the room's wall, then an echo 0.5 m and 0.9 m beyond it.
class TripleEchoSonar final : public RangeSensor {
 public:
  explicit TripleEchoSonar(FakeRoomSonar& room) : room_(room) {}
  Result<Echoes> PingEchoes() override {
    Result<std::optional<double>> first = room_.FirstEcho();
    if (!first) return first.error();
    if (!first->has_value()) return Echoes{};
    return Echoes{**first, **first + 0.5, **first + 0.9};
  }

 private:
  FakeRoomSonar& room_;
};

TEST(SweepExecutorTest, ReadingsCarryTheLaterEchoesOfTheirPing) {
  FakeDrive drive({0.8, 0.8, 0.0});
  FakeRoomSonar room(drive, 1.6, 1.6, /*max_range_m=*/2.0);
  TripleEchoSonar sonar(room);
  SonarReader reader(sonar, drive, SonarReaderOptions{});
  SweepExecutor sweep(drive, reader);
  ASSERT_TRUE(sweep.Start(protocol::SweepRequest{4, DegToRad(90.0)}).ok());
  for (int i = 0; i < 10000 && sweep.active(); ++i) ASSERT_TRUE(sweep.Step().ok());
  ASSERT_EQ(sweep.readings().size(), 4u);
  for (const SonarReading& r : sweep.readings()) {
    ASSERT_TRUE(r.range_m.has_value());
    EXPECT_NEAR(*r.range_m, 0.8, 1e-9);
    ASSERT_EQ(r.more_echoes_m.size(), 2u);
    EXPECT_NEAR(r.more_echoes_m[0], 1.3, 1e-9);
    EXPECT_NEAR(r.more_echoes_m[1], 1.7, 1e-9);
  }
  // The seed's sensor, one echo a ping: none more.
  FakeRoomSonar one(drive, 1.6, 1.6);
  SonarReader plain(one, drive, SonarReaderOptions{});
  const Result<SonarReading> single = plain.Take();
  ASSERT_TRUE(single.ok());
  EXPECT_TRUE(single->more_echoes_m.empty());
}

}  // namespace
}  // namespace nxtmap::robot
