#include "protocol/sequence_tracker.h"

#include <gtest/gtest.h>

namespace nxtmap::protocol {
namespace {

TEST(SequenceTrackerTest, WrapAroundIsNoLoss) {
  SequenceTracker t;
  std::uint8_t seq = 200;
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(t.Observe(seq++), SeqOrder::kNew);
  EXPECT_EQ(t.gaps(), 0u);
}

TEST(SequenceTrackerTest, CountsGapsAcrossTheWrap) {
  SequenceTracker t;
  t.Observe(253);
  EXPECT_EQ(t.Observe(1), SeqOrder::kNew);  // 254, 255, 0 lost
  EXPECT_EQ(t.gaps(), 3u);
  EXPECT_EQ(t.newest(), 1);
}

TEST(SequenceTrackerTest, RepeatsAndLateFramesAreNotNew) {
  SequenceTracker t;
  t.Observe(10);
  t.Observe(11);
  EXPECT_EQ(t.Observe(11), SeqOrder::kRepeat);
  EXPECT_EQ(t.Observe(10), SeqOrder::kOld);
  EXPECT_EQ(t.Observe(12), SeqOrder::kNew);
  EXPECT_EQ(t.gaps(), 0u);
  t.Observe(0);  // 12 -> 0 is 244 back, i.e. old
  EXPECT_EQ(t.newest(), 12);
}

}  // namespace
}  // namespace nxtmap::protocol
