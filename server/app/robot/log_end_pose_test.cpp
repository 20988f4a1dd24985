#include "server/app/robot/log_end_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace nxtmap::app {
namespace {

using Event = ReplayRobot::Event;

Event Out(protocol::Message m, int line) { return {true, std::move(m), line}; }
Event In(protocol::Message m, int line) { return {false, std::move(m), line}; }

void ExpectNear(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(a.theta, b.theta, 1e-9);
}

// A sweep noted with its truth, then the synchronisation (which renames the odometry's frame
// but moves nothing), a move of 0.3 m ahead and a STOP: the truth at the end is the noted
// truth 0.3 m further along its own heading; the odometry is the STOP's report.
TEST(LogEndPoseTest, TheNotedTruthIsCarriedOnByTheMotionsAfterItNotBySetPose) {
  const double quarter = std::numbers::pi / 2;
  std::vector<Event> events;
  events.push_back(Out(protocol::SweepRequest{2, 0.1, 1}, 10));
  protocol::SweepReadings readings{0, 2, {}, 1};
  readings.readings.push_back({0.0, 0.5, {1.0, 1.0, 0.0}});
  readings.readings.push_back({0.0, 0.5, {1.0, 1.0, 0.1}});
  events.push_back(In(readings, 11));
  // The note is line 12.
  events.push_back(Out(protocol::GetPose{2}, 13));
  events.push_back(In(protocol::PoseReport{{1.0, 1.0, 0.1}, 2}, 14));
  events.push_back(Out(protocol::SetPose{{5.0, 5.0, quarter}, 3}, 15));
  events.push_back(In(protocol::PoseReport{{5.0, 5.0, quarter}, 3}, 16));
  events.push_back(Out(protocol::MoveTo{{5.0, 5.3, quarter}, 4}, 17));
  events.push_back(In(protocol::MoveResult{protocol::MoveOutcome::kArrived, {5.0, 5.3, quarter}, 4}, 18));
  events.push_back(Out(protocol::Stop{5}, 19));
  events.push_back(In(protocol::PoseReport{{5.0, 5.3, quarter}, 5}, 20));
  std::vector<SweepNote> notes{{0, 0, 1.0, Pose2{2.0, 3.0, 0.1}, 12}, {0, 1, 0.5, std::nullopt, 30}};

  const LogEndPose end = FindLogEndPose(events, notes);
  ASSERT_TRUE(end.odometry.has_value());
  ExpectNear(*end.odometry, {5.0, 5.3, quarter});
  ASSERT_TRUE(end.truth.has_value());
  ExpectNear(*end.truth, {2.0 + 0.3 * std::cos(0.1), 3.0 + 0.3 * std::sin(0.1), 0.1});
}

TEST(LogEndPoseTest, WithoutTruthOnlyTheOdometryIsKnown) {
  std::vector<Event> events{Out(protocol::SetPose{{0.2, 0.4, 0.0}, 1}, 3),
                            In(protocol::PoseReport{{0.2, 0.4, 0.0}, 1}, 4)};
  const LogEndPose end = FindLogEndPose(events, {{0, 0, 1.0, std::nullopt, 5}});
  ASSERT_TRUE(end.odometry.has_value());
  ExpectNear(*end.odometry, {0.2, 0.4, 0.0});
  EXPECT_FALSE(end.truth.has_value());
  EXPECT_FALSE(FindLogEndPose({}, {}).odometry.has_value());
}

// A log cut right after a sweep's note: the truth is the note's.
TEST(LogEndPoseTest, ANoteAfterTheLastEventGivesItsTruth) {
  std::vector<Event> events{Out(protocol::SetPose{{0.2, 0.4, 0.0}, 1}, 3),
                            In(protocol::PoseReport{{0.2, 0.4, 0.0}, 1}, 4)};
  const LogEndPose end = FindLogEndPose(events, {{0, 0, 1.0, Pose2{1.0, 2.0, 0.5}, 9}});
  ASSERT_TRUE(end.truth.has_value());
  ExpectNear(*end.truth, {1.0, 2.0, 0.5});
}

}  // namespace
}  // namespace nxtmap::app
