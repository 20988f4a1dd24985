#include "server/session/robot_time.h"

#include <gtest/gtest.h>

#include <string>

namespace nxtmap {
namespace {

TEST(RobotTimeByKindTest, EachKindAddsToItsOwnTotal) {
  RobotTimeByKind t;
  t.Add(RequestKind::kSweep, 9.0);
  t.Add(RequestKind::kSweep, 4.5);
  t.Add(RequestKind::kRevisitSweep, 9.0);
  t.Add(RequestKind::kMove, 3.0);
  t.Add(RequestKind::kBlockedMove, 2.0);
  t.Add(RequestKind::kBackOff, 1.5);
  t.Add(RequestKind::kPose, 0.25);
  t.Add(RequestKind::kNone, 100.0);  // no request: counted nowhere
  EXPECT_DOUBLE_EQ(t.sweeps_s, 13.5);
  EXPECT_DOUBLE_EQ(t.revisit_sweeps_s, 9.0);
  EXPECT_DOUBLE_EQ(t.moves_s, 3.0);
  EXPECT_DOUBLE_EQ(t.blocked_moves_s, 2.0);
  EXPECT_DOUBLE_EQ(t.back_offs_s, 1.5);
  EXPECT_DOUBLE_EQ(t.pose_s, 0.25);
  EXPECT_DOUBLE_EQ(t.Total(), 29.25);
}

TEST(RobotTimeByKindTest, KindNamesAreTheMetricsKeys) {
  EXPECT_EQ(std::string(ToString(RequestKind::kRevisitSweep)), "revisit_sweep");
  EXPECT_EQ(std::string(ToString(RequestKind::kBackOff)), "back_off");
  EXPECT_EQ(std::string(ToString(RequestKind::kBlockedMove)), "blocked_move");
}

}  // namespace
}  // namespace nxtmap
