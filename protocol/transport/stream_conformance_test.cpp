// The same behaviour checked on every kind of real byte stream: TCP on loopback (port 0),
// a pseudo-terminal opened as a serial port, and an AF_UNIX socket pair. Each case has a
// "near" end under test and a "far" end playing the peer.

#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <functional>
#include <thread>

#include "protocol/transport/descriptor_stream.h"
#include "protocol/transport/serial_stream.h"
#include "protocol/transport/socket_pair.h"
#include "protocol/transport/testing/stream_test_support.h"
#include "protocol/transport/tcp_listener.h"
#include "protocol/transport/tcp_stream.h"

namespace nxtmap::transport {
namespace {

using std::chrono::milliseconds;
using testing::Pattern;
using testing::ReadExactly;
using testing::Stopwatch;

constexpr milliseconds kTimeout{300};
constexpr milliseconds kBound = 2 * kTimeout;  // "within the timeout", with scheduling slack
constexpr milliseconds kLong{5000};             // for calls that must end early on their own

struct Ends {
  std::unique_ptr<ByteStream> near, far;
};

Ends TcpEnds() {
  auto listener = TcpListener::Bind("127.0.0.1", 0);
  EXPECT_TRUE(listener.ok());
  auto client = ConnectTcp("127.0.0.1", (*listener)->LocalPort(), kLong);
  EXPECT_TRUE(client.ok()) << client.error().ToString();
  auto server = (*listener)->Accept(kLong);
  EXPECT_TRUE(server.ok()) << server.error().ToString();
  return {std::move(*client), std::move(*server)};
}

// The serial side is "near"; the pty master (the "line") is "far" (docs/protocol.md 2.5).
Ends PtyEnds() {
  int master = -1, slave = -1;
  char name[256] = {};
  EXPECT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  auto serial = OpenSerial(name, 115200);
  EXPECT_TRUE(serial.ok()) << serial.error().ToString();
  ::close(slave);
  auto line = AdoptDescriptor(master, std::string("pty-master:") + name);
  EXPECT_TRUE(line.ok());
  return {std::move(*serial), std::move(*line)};
}

Ends SocketPairEnds() {
  auto pair = MakeSocketStreamPair("pair");
  EXPECT_TRUE(pair.ok());
  return {std::move(pair->first), std::move(pair->second)};
}

struct Kind {
  const char* name;
  Ends (*make)();
};
void PrintTo(const Kind& kind, std::ostream* os) { *os << kind.name; }

class StreamConformanceTest : public ::testing::TestWithParam<Kind> {
 protected:
  void SetUp() override {
    ends_ = GetParam().make();
    ASSERT_TRUE(ends_.near && ends_.far);
    ASSERT_TRUE(ends_.near->IsOpen());
    ASSERT_TRUE(ends_.far->IsOpen());
  }
  ByteStream& near() { return *ends_.near; }
  ByteStream& far() { return *ends_.far; }
  Ends ends_;
};

TEST_P(StreamConformanceTest, ExchangesEveryByteValueBothWays) {
  const auto out = Pattern(1000);
  ASSERT_TRUE(near().WriteAll(out, kLong).ok());
  EXPECT_EQ(ReadExactly(far(), out.size(), kLong), out);
  const auto back = Pattern(777);
  ASSERT_TRUE(far().WriteAll(back, kLong).ok());
  EXPECT_EQ(ReadExactly(near(), back.size(), kLong), back);
}

TEST_P(StreamConformanceTest, CarriesMoreThanTheKernelBuffersInOrder) {
  const auto bulk = Pattern(512 * 1024);
  Status written;
  std::thread writer([&] { written = far().WriteAll(bulk, kLong); });
  const auto got = ReadExactly(near(), bulk.size(), kLong);
  writer.join();
  EXPECT_TRUE(written.ok());
  EXPECT_EQ(got.size(), bulk.size());
  EXPECT_TRUE(got == bulk);
}

TEST_P(StreamConformanceTest, SilentPeerReadReturnsNothingAfterTheTimeout) {
  std::uint8_t buffer[16];
  const Stopwatch watch;
  auto r = near().ReadSome(buffer, kTimeout);
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_EQ(*r, 0u);
  EXPECT_GE(watch.Elapsed(), kTimeout - milliseconds(5));
  EXPECT_LT(watch.Elapsed(), kBound);
  EXPECT_TRUE(near().IsOpen());
  // The stream is still usable after a timed-out read.
  ASSERT_TRUE(far().WriteAll(Pattern(3), kLong).ok());
  EXPECT_EQ(ReadExactly(near(), 3, kLong), Pattern(3));
}

TEST_P(StreamConformanceTest, ZeroTimeoutPollsWithoutWaiting) {
  std::uint8_t buffer[16];
  const Stopwatch watch;
  auto r = near().ReadSome(buffer, Duration::zero());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, 0u);
  EXPECT_LT(watch.Elapsed(), milliseconds(50));
  ASSERT_TRUE(far().WriteAll(Pattern(5), kLong).ok());
  // A pty hands bytes over through a kernel work queue, so poll until they show up.
  std::size_t got = 0;
  for (int i = 0; i < 400 && got == 0; ++i) {
    auto polled = near().ReadSome(buffer, Duration::zero());
    ASSERT_TRUE(polled.ok());
    got = *polled;
    if (got == 0) std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_GT(got, 0u);
}

TEST_P(StreamConformanceTest, PeerClosingEndsAWaitingReadAsDisconnected) {
  std::thread closer([&] {
    std::this_thread::sleep_for(milliseconds(50));
    far().Close();
  });
  std::uint8_t buffer[16];
  const Stopwatch watch;
  auto r = near().ReadSome(buffer, kLong);
  closer.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected) << r.error().ToString();
  EXPECT_LT(watch.Elapsed(), kBound);
  EXPECT_FALSE(near().IsOpen());
  // Later calls repeat why, at once.
  auto again = near().ReadSome(buffer, kLong);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(near().WriteAll(Pattern(1), kLong).error().code, ErrorCode::kDisconnected);
}

TEST_P(StreamConformanceTest, WritingToAClosedPeerIsDisconnectedNotSigpipe) {
  far().Close();
  // The first write may still land in a kernel buffer; the peer's reset shows on a later one.
  Status status;
  const Stopwatch watch;
  for (int i = 0; i < 50 && status.ok(); ++i) {
    status = near().WriteAll(Pattern(1024), kTimeout);
    if (status.ok()) std::this_thread::sleep_for(milliseconds(2));
  }
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kDisconnected) << status.error().ToString();
  EXPECT_LT(watch.Elapsed(), kBound);
}

TEST_P(StreamConformanceTest, PeerThatNeverReadsEndsAWriteInTimeout) {
  // Far more than any socket or pty buffer holds (loopback TCP: 4 MiB send + 6 MiB receive).
  const std::vector<std::uint8_t> flood(32 * 1024 * 1024, 0x55);
  const Stopwatch watch;
  const Status status = near().WriteAll(flood, kTimeout);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().code, ErrorCode::kTimeout) << status.error().ToString();
  EXPECT_NE(status.error().message.find("not done within 300 ms"), std::string::npos);
  EXPECT_LT(watch.Elapsed(), kBound);
  EXPECT_TRUE(near().IsOpen());
}

TEST_P(StreamConformanceTest, LocalCloseMakesEveryCallDisconnected) {
  near().Close();
  EXPECT_FALSE(near().IsOpen());
  std::uint8_t buffer[4];
  auto r = near().ReadSome(buffer, kLong);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(near().WriteAll(Pattern(4), kLong).error().code, ErrorCode::kDisconnected);
  near().Close();  // closing twice is harmless
}

INSTANTIATE_TEST_SUITE_P(AllStreams, StreamConformanceTest,
                         ::testing::Values(Kind{"Tcp", &TcpEnds}, Kind{"Pty", &PtyEnds},
                                           Kind{"SocketPair", &SocketPairEnds}),
                         [](const ::testing::TestParamInfo<Kind>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace nxtmap::transport
