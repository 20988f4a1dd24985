#include "common/result.h"

#include <gtest/gtest.h>

namespace nxtmap {
namespace {

Result<int> Half(int v) {
  if (v % 2) return MakeError(ErrorCode::kInvalidArgument, std::to_string(v) + " is odd");
  return v / 2;
}

TEST(ResultTest, HoldsValueOrError) {
  const auto ok = Half(4);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, 2);
  const auto bad = Half(3);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(bad.error().ToString(), "invalid argument: 3 is odd");
}

TEST(ResultTest, StatusDefaultsToOk) {
  Status s;
  EXPECT_TRUE(s.ok());
  Status t = MakeError(ErrorCode::kTimeout, "no reply");
  EXPECT_FALSE(t.ok());
  EXPECT_EQ(t.error().code, ErrorCode::kTimeout);
}

TEST(ResultDeathTest, ValueOfErrorAborts) {
  EXPECT_DEATH((void)Half(3).value(), "check failed");
}

}  // namespace
}  // namespace nxtmap
