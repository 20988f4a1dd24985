#include "protocol/duplicate_filter.h"

#include <gtest/gtest.h>

namespace nxtmap::protocol {
namespace {

// The receiver of a command stream, as Connection runs it: tracker, then filter.
struct Receiver {
  SequenceTracker tracker;
  DuplicateFilter filter;
  bool OnReliable(std::uint8_t seq, bool retransmit) {
    return filter.ShouldDeliver(seq, retransmit, tracker.Observe(seq));
  }
  void OnBestEffort(std::uint8_t seq) { tracker.Observe(seq); }
};

TEST(DuplicateFilterTest, RetransmittedCommandIsAcknowledgedButNotDeliveredTwice) {
  Receiver r;
  EXPECT_TRUE(r.OnReliable(5, false));
  EXPECT_FALSE(r.OnReliable(5, true));  // our ack was lost: the peer resent
  EXPECT_FALSE(r.OnReliable(5, true));
  EXPECT_EQ(r.filter.duplicates(), 2u);
  EXPECT_TRUE(r.OnReliable(6, false));
}

TEST(DuplicateFilterTest, RetransmissionAfterNewerBestEffortFramesIsStillADuplicate) {
  Receiver r;
  EXPECT_TRUE(r.OnReliable(5, false));
  r.OnBestEffort(6);  // the peer's ack of something of ours, a heartbeat
  r.OnBestEffort(7);
  EXPECT_FALSE(r.OnReliable(5, true));
}

TEST(DuplicateFilterTest, LostFirstSendThenRetransmissionIsDelivered) {
  Receiver r;
  EXPECT_TRUE(r.OnReliable(5, false));
  r.OnBestEffort(6);
  // Frame 7 (a command) was lost; its retransmission arrives.
  EXPECT_TRUE(r.OnReliable(7, true));
  EXPECT_EQ(r.tracker.gaps(), 0u);
}

TEST(DuplicateFilterTest, SameSeqAfterAFullWrapIsANewCommand) {
  Receiver r;
  EXPECT_TRUE(r.OnReliable(5, false));
  for (int i = 1; i < 256; ++i) r.OnBestEffort(static_cast<std::uint8_t>(5 + i));  // idle heartbeats
  // The next command takes seq 5 again; its first send was lost, the retransmission arrives.
  EXPECT_TRUE(r.OnReliable(5, true));
  EXPECT_EQ(r.tracker.gaps(), 0u);
}

TEST(DuplicateFilterTest, ANewSessionStartingAtTheSameSeqIsDelivered) {
  Receiver r;
  EXPECT_TRUE(r.OnReliable(0, false));
  EXPECT_TRUE(r.OnReliable(0, false));  // a restarted peer: a first send, not a resend
}

}  // namespace
}  // namespace nxtmap::protocol
