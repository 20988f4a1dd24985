// The proxy's cuts and bounds over loopback: cuts after the configured frame counts, the
// connection cap, the per-direction buffer cap, an unreachable upstream, refused options,
// and a prompt stop with work pending.

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "tests/fault_proxy/fault_plan.h"
#include "tests/fault_proxy/fault_proxy.h"
#include "tests/fault_proxy/fault_proxy_fixture.h"

namespace nxtmap::fault_proxy {
namespace {

using namespace std::chrono_literals;
using testing::Bytes;
using testing::TestClient;
using testing::TestUpstream;

constexpr auto kWait = 10s;  // bounds a wait for what must come; passing tests take far less

TEST(FaultProxyLimitsTest, CutsCloseBothSidesAfterTheTotalCountsAndTheNextClientIsServed) {
  TestUpstream sink(TestUpstream::Mode::kSink);
  FaultProxyOptions options;
  options.cuts = {3, 7};  // over the proxy's life: 3 frames of the first link, 4 of the second
  auto proxy = testing::StartProxy(sink.port(), options);
  ASSERT_TRUE(proxy);
  const std::vector<Bytes> frames = testing::Frames(5, 6);
  const Bytes five = testing::Join(frames);

  for (std::size_t link = 0; link < 2; ++link) {
    SCOPED_TRACE("link " + std::to_string(link));
    TestClient client(proxy->port());
    ASSERT_TRUE(client.Transfer(five, 0, kWait));
    EXPECT_TRUE(client.WaitClosed(kWait));
    ASSERT_TRUE(
        sink.WaitFor([&](const auto& r) { return r.size() == link + 1 && r[link].ended; }, kWait));
    EXPECT_TRUE(sink.records()[link].received == testing::Join(frames, link == 0 ? 3 : 4));
  }

  TestClient third(proxy->port());
  ASSERT_TRUE(third.Transfer(five, 0, kWait));
  ASSERT_TRUE(sink.WaitFor(
      [&](const auto& r) { return r.size() == 3 && r[2].received.size() == five.size(); }, kWait));
  EXPECT_FALSE(sink.records()[2].ended);
  EXPECT_FALSE(third.closed());
  // Counted once the write is done, which may be just after the sink has the bytes.
  EXPECT_TRUE(testing::WaitForStats(
      *proxy,
      [](const FaultProxyStats& s) { return s.client_to_upstream.chunks_forwarded == 3 + 4 + 5; },
      kWait));
  const FaultProxyStats stats = proxy->stats();
  EXPECT_EQ(stats.cuts_done, 2u);
  EXPECT_EQ(stats.connections_accepted, 3u);
}

TEST(FaultProxyLimitsTest, ClientsBeyondTheCapWaitUntilOneLeaves) {
  TestUpstream echo(TestUpstream::Mode::kEcho);
  FaultProxyOptions options;
  options.max_connections = 2;
  auto proxy = testing::StartProxy(echo.port(), options);
  ASSERT_TRUE(proxy);
  const Bytes frame = testing::Join(testing::Frames(1, 7));

  TestClient first(proxy->port());
  TestClient second(proxy->port());
  ASSERT_TRUE(first.Transfer(frame, frame.size(), kWait));
  ASSERT_TRUE(second.Transfer(frame, frame.size(), kWait));
  TestClient third(proxy->port());  // connected by the kernel, not accepted by the proxy
  ASSERT_TRUE(third.connected());
  EXPECT_FALSE(third.Transfer(frame, frame.size(), 300ms));
  EXPECT_EQ(proxy->stats().connections_accepted, 2u);
  EXPECT_EQ(proxy->stats().connections_open, 2u);
  EXPECT_EQ(echo.records().size(), 2u);

  first.Close();
  EXPECT_TRUE(third.Transfer({}, frame.size(), kWait));
  EXPECT_TRUE(third.received() == frame);
  EXPECT_EQ(proxy->stats().connections_accepted, 3u);
  EXPECT_LE(proxy->stats().connections_open, 2u);
}

TEST(FaultProxyLimitsTest, StopsReadingAtTheBufferCapAndStopsPromptlyWithFramesPending) {
  FaultProxyOptions options;
  options.max_buffered_bytes = 16 * 1024;
  options.faults.jitter = 20s;  // nothing is written while the test runs
  options.seed = 3;
  Bytes frame(202, 0x33);
  frame.front() = 0x00;
  frame.back() = 0x00;
  Bytes first = frame;
  const Duration first_delay =
      FaultPlan(options.faults, DirectionSeed(3, Direction::kClientToUpstream, 0))
          .Apply(first)
          .delay;
  ASSERT_GT(first_delay, 5s) << "pick another seed";

  TestUpstream sink(TestUpstream::Mode::kSink);
  auto proxy = testing::StartProxy(sink.port(), options);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  Bytes bytes;
  for (int i = 0; i < 10000; ++i) bytes.insert(bytes.end(), frame.begin(), frame.end());
  client.Transfer(bytes, 0, 100ms);  // 2 MB: the kernel's buffers take what the proxy does not

  EXPECT_TRUE(testing::WaitForStats(
      *proxy,
      [&](const FaultProxyStats& s) {
        return s.client_to_upstream.peak_buffered_bytes >= options.max_buffered_bytes;
      },
      kWait));
  client.Transfer({}, 0, 50ms);
  const FaultProxyStats stats = proxy->stats();
  EXPECT_EQ(stats.client_to_upstream.peak_buffered_bytes, options.max_buffered_bytes);
  EXPECT_EQ(stats.client_to_upstream.chunks_forwarded, 0u);

  const auto start = std::chrono::steady_clock::now();
  proxy.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  EXPECT_TRUE(client.WaitClosed(kWait));
  EXPECT_TRUE(sink.WaitFor([](const auto& r) { return r.size() == 1 && r[0].ended; }, kWait));
}

TEST(FaultProxyLimitsTest, AnUpstreamThatRefusesClosesTheClient) {
  std::uint16_t closed_port = 0;
  {
    TestUpstream gone(TestUpstream::Mode::kSink);
    closed_port = gone.port();
  }
  auto proxy = testing::StartProxy(closed_port);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  EXPECT_TRUE(client.WaitClosed(kWait));
  EXPECT_TRUE(testing::WaitForStats(
      *proxy,
      [](const FaultProxyStats& s) { return s.upstream_failures == 1 && s.connections_open == 0; },
      kWait));
}

TEST(FaultProxyLimitsTest, StartRefusesBadOptionsAndATakenPort) {
  FaultProxyOptions bad;
  bad.upstream_port = 1;
  bad.faults.corrupt_byte_probability = 2.0;
  const auto refused = FaultProxy::Start(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kInvalidArgument);

  auto first = testing::StartProxy(1);
  ASSERT_TRUE(first);
  FaultProxyOptions same_port;
  same_port.upstream_port = 1;
  same_port.listen_port = first->port();
  const auto taken = FaultProxy::Start(same_port);
  ASSERT_FALSE(taken.ok());
  EXPECT_EQ(taken.error().code, ErrorCode::kIo);
  EXPECT_NE(taken.error().message.find("bind"), std::string::npos) << taken.error().message;
}

}  // namespace
}  // namespace nxtmap::fault_proxy
