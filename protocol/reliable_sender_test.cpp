#include "protocol/reliable_sender.h"

#include <gtest/gtest.h>

namespace nxtmap::protocol {
namespace {

using std::chrono::milliseconds;

TimePoint At(int ms) { return TimePoint{} + milliseconds(ms); }

TEST(ReliableSenderTest, AckOfTheFrameInFlightCompletesIt) {
  ReliableSender s;
  s.Start(7, At(0));
  EXPECT_FALSE(s.OnAck(6, At(10)));
  EXPECT_TRUE(s.in_flight());
  EXPECT_TRUE(s.OnAck(7, At(40)));
  EXPECT_FALSE(s.in_flight());
  EXPECT_EQ(s.smoothed_rtt(), milliseconds(40));
  EXPECT_FALSE(s.OnAck(7, At(50)));  // a late second ack changes nothing
}

TEST(ReliableSenderTest, RetransmitsWithBackoffThenGivesUpWithinMaxTriesTimesMaxRto) {
  RetransmitOptions o;
  o.initial_rto = std::chrono::milliseconds(300);  // 300 ms initial, ..1000, 5 tries
  o.max_tries = 5;
  ReliableSender s(o);
  s.Start(1, At(0));
  std::vector<int> sends = {0};
  int now = 0;
  for (;;) {
    now = static_cast<int>(std::chrono::duration_cast<milliseconds>(s.deadline() - TimePoint{}).count());
    EXPECT_EQ(s.Check(At(now - 1)), ReliableSender::Action::kWait);
    const ReliableSender::Action a = s.Check(At(now));
    if (a == ReliableSender::Action::kGiveUp) break;
    ASSERT_EQ(a, ReliableSender::Action::kRetransmit);
    s.OnRetransmitted(At(now));
    sends.push_back(now);
  }
  EXPECT_EQ(sends, (std::vector<int>{0, 300, 900, 1900, 2900}));
  EXPECT_EQ(now, 3900);
  EXPECT_LE(now, o.max_tries * 1000);
  EXPECT_FALSE(s.in_flight());
}

TEST(ReliableSenderTest, WithoutATryLimitKeepsResendingAtMaxRto) {
  RetransmitOptions o;  // max_tries 0: the Connection decides when the link is lost
  o.initial_rto = std::chrono::milliseconds(300);
  ReliableSender s(o);
  s.Start(1, At(0));
  std::vector<int> sends = {0};
  for (int i = 0; i < 12; ++i) {
    const int now = static_cast<int>(
        std::chrono::duration_cast<milliseconds>(s.deadline() - TimePoint{}).count());
    ASSERT_EQ(s.Check(At(now)), ReliableSender::Action::kRetransmit) << "send " << i + 2;
    s.OnRetransmitted(At(now));
    sends.push_back(now);
  }
  EXPECT_EQ(sends[1], 300);
  EXPECT_EQ(sends[2], 900);
  EXPECT_EQ(sends[12] - sends[11], 1000);  // backed off to max_rto, never given up
  EXPECT_TRUE(s.in_flight());
  s.Abandon();  // its answer came instead of its ack
  EXPECT_FALSE(s.in_flight());
  EXPECT_EQ(s.Check(At(100000)), ReliableSender::Action::kWait);
  EXPECT_FALSE(s.smoothed_rtt().has_value());
}

TEST(ReliableSenderTest, RtoIsThreeSmoothedRttsClamped) {
  ReliableSender s({std::chrono::milliseconds(300), std::chrono::milliseconds(10),
                    std::chrono::milliseconds(1000), 0});
  EXPECT_EQ(s.rto(), milliseconds(300));
  s.Start(1, At(0));
  s.OnAck(1, At(100));
  EXPECT_EQ(s.rto(), milliseconds(300));
  s.Start(2, At(1000));
  s.OnAck(2, At(1020));  // srtt = (7 x 100 + 20) / 8 = 90
  EXPECT_EQ(s.smoothed_rtt(), milliseconds(90));
  EXPECT_EQ(s.rto(), milliseconds(270));
  for (int i = 0; i < 50; ++i) {
    s.Start(static_cast<std::uint8_t>(3 + i), At(2000 + 100 * i));
    s.OnAck(static_cast<std::uint8_t>(3 + i), At(2000 + 100 * i + 2));
  }
  EXPECT_EQ(s.rto(), milliseconds(10));  // 3 x ~2 ms, clamped up
  s.Start(99, At(10000));
  s.OnAck(99, At(15000));
  s.Start(100, At(20000));
  s.OnAck(100, At(25000));
  EXPECT_EQ(s.rto(), milliseconds(1000));  // clamped down
}

TEST(ReliableSenderTest, KarnIgnoresAcksOfResentFrames) {
  ReliableSender s;
  s.Start(1, At(0));
  ASSERT_EQ(s.Check(At(300)), ReliableSender::Action::kRetransmit);
  s.OnRetransmitted(At(300));
  EXPECT_TRUE(s.OnAck(1, At(310)));
  EXPECT_FALSE(s.smoothed_rtt().has_value());
}

}  // namespace
}  // namespace nxtmap::protocol
