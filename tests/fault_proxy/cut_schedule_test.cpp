#include "tests/fault_proxy/cut_schedule.h"

#include <gtest/gtest.h>

#include <vector>

namespace nxtmap::fault_proxy {
namespace {

TEST(CutScheduleTest, CutsWhenTheTotalReachesEachCount) {
  CutSchedule schedule({3, 7});
  std::vector<int> cut_at;
  for (int chunk = 1; chunk <= 12; ++chunk) {
    if (schedule.CountChunk()) cut_at.push_back(chunk);
  }
  EXPECT_EQ(cut_at, (std::vector<int>{3, 7}));
  EXPECT_EQ(schedule.cuts_done(), 2u);
  EXPECT_EQ(schedule.chunks(), 12u);
}

TEST(CutScheduleTest, NoCutsNeverCuts) {
  CutSchedule schedule({});
  for (int chunk = 0; chunk < 100; ++chunk) EXPECT_FALSE(schedule.CountChunk());
}

TEST(CutScheduleTest, ValidateRefusesZeroAndCountsThatDoNotIncrease) {
  EXPECT_TRUE(ValidateCuts(std::vector<std::uint64_t>{1, 2, 50}).ok());
  EXPECT_TRUE(ValidateCuts(std::vector<std::uint64_t>{}).ok());
  const Status zero = ValidateCuts(std::vector<std::uint64_t>{0, 4});
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().code, ErrorCode::kInvalidArgument);
  const Status down = ValidateCuts(std::vector<std::uint64_t>{5, 3});
  ASSERT_FALSE(down.ok());
  EXPECT_EQ(down.error().message, "cut counts must increase, got 3 after 5");
  EXPECT_FALSE(ValidateCuts(std::vector<std::uint64_t>{5, 5}).ok());
}

}  // namespace
}  // namespace nxtmap::fault_proxy
