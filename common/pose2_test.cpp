#include "common/pose2.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

void ExpectPoseNear(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(AngleDiff(a.theta, b.theta), 0.0, 1e-12);
}

TEST(Pose2Test, ComposeMovesInHeadingFrame) {
  const Pose2 a = MakePose(1.0, 2.0, kPi / 2);
  ExpectPoseNear(Compose(a, MakePose(0.5, 0.0, 0.0)), MakePose(1.0, 2.5, kPi / 2));
  ExpectPoseNear(Compose(a, MakePose(0.0, 0.5, kPi / 2)), MakePose(0.5, 2.0, kPi));
}

TEST(Pose2Test, BetweenInvertsCompose) {
  const Pose2 from = MakePose(0.3, -0.2, 2.5);
  const Pose2 to = MakePose(-1.1, 0.7, -2.9);
  ExpectPoseNear(Compose(from, Between(from, to)), to);
  ExpectPoseNear(Compose(from, Inverse(from)), Pose2{});
}

TEST(Pose2Test, TransformPointRotatesThenTranslates) {
  const Vec2 p = TransformPoint(MakePose(1.0, 1.0, kPi / 2), {1.0, 0.0});
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
}

}  // namespace
}  // namespace nxtmap
