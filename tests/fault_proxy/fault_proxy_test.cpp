// The proxy's faults over loopback: exact pass-through, seeded reproducibility however TCP
// split the bytes, drops, corruption and jitter, each checked against what FaultPlan
// (fault_plan.h) predicts for the same seed.

#include "tests/fault_proxy/fault_proxy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "protocol/frame_parser.h"
#include "tests/fault_proxy/chunk_splitter.h"
#include "tests/fault_proxy/fault_plan.h"
#include "tests/fault_proxy/fault_proxy_fixture.h"

namespace nxtmap::fault_proxy {
namespace {

using namespace std::chrono_literals;
using testing::Bytes;
using testing::TestClient;
using testing::TestUpstream;

constexpr auto kWait = 10s;  // bounds a wait for what must come; passing tests take far less

std::vector<Bytes> SplitAll(const Bytes& bytes) {
  ChunkSplitter splitter;
  std::vector<Bytes> chunks;
  splitter.Feed(bytes, chunks);
  if (auto tail = splitter.Flush()) chunks.push_back(*tail);
  return chunks;
}

// What the proxy's first connection forwards in `direction` of `bytes`, with `rates` and `seed`.
Bytes Predicted(const Bytes& bytes, const FaultRates& rates, std::uint64_t seed,
                Direction direction) {
  FaultPlan plan(rates, DirectionSeed(seed, direction, 0));
  Bytes out;
  for (Bytes& chunk : SplitAll(bytes)) {
    if (!plan.Apply(chunk).dropped) out.insert(out.end(), chunk.begin(), chunk.end());
  }
  return out;
}

// Sends `frames` through a proxy seeded `seed` to a sink, in pieces of `piece` bytes, and
// returns what the sink received once the client's end of stream had come through.
Bytes SendThroughSink(const FaultProxyOptions& options, const Bytes& bytes, std::size_t piece) {
  TestUpstream sink(TestUpstream::Mode::kSink);
  auto proxy = testing::StartProxy(sink.port(), options);
  if (!proxy) return {};
  TestClient client(proxy->port());
  EXPECT_TRUE(client.connected());
  for (std::size_t at = 0; at < bytes.size(); at += piece) {
    const std::size_t n = std::min(piece, bytes.size() - at);
    EXPECT_TRUE(client.Transfer(std::span(bytes).subspan(at, n), 0, kWait));
  }
  EXPECT_TRUE(client.Transfer({}, 0, kWait, /*close_send=*/true));
  EXPECT_TRUE(sink.WaitFor([](const auto& r) { return r.size() == 1 && r[0].ended; }, kWait));
  return sink.records().at(0).received;
}

TEST(FaultProxyTest, PassesBytesExactlyBothWaysWithoutFaults) {
  std::mt19937_64 rng(1);
  Bytes payload(256 * 1024);  // four times max_buffered_bytes: reading must pause and resume
  for (auto& b : payload) b = rng() % 50 == 0 ? 0 : static_cast<std::uint8_t>(rng());
  std::fill_n(payload.begin() + 1000, 600, 0x00);  // a run of empty frames
  std::fill_n(payload.begin() + 5000, 900, 0x7E);  // a run longer than a chunk
  payload.back() = 0x11;                           // a tail flushed at the end of the stream

  TestUpstream echo(TestUpstream::Mode::kEcho);
  auto proxy = testing::StartProxy(echo.port());
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  ASSERT_TRUE(client.Transfer(payload, payload.size(), kWait, /*close_send=*/true));
  EXPECT_TRUE(client.received() == payload);
  EXPECT_TRUE(client.WaitClosed(kWait));  // the echo's end of stream is passed on

  const std::uint64_t chunks = SplitAll(payload).size();
  ASSERT_TRUE(testing::WaitForStats(
      *proxy, [](const FaultProxyStats& s) { return s.connections_open == 0; }, kWait));
  const FaultProxyStats stats = proxy->stats();
  for (Direction d : {Direction::kClientToUpstream, Direction::kUpstreamToClient}) {
    SCOPED_TRACE(ToString(d));
    EXPECT_EQ(stats.of(d).chunks_forwarded, chunks);
    EXPECT_EQ(stats.of(d).bytes_forwarded, payload.size());
    EXPECT_EQ(stats.of(d).chunks_dropped, 0u);
    EXPECT_EQ(stats.of(d).bytes_corrupted, 0u);
    EXPECT_LE(stats.of(d).peak_buffered_bytes, FaultProxyOptions{}.max_buffered_bytes);
  }
  EXPECT_EQ(stats.connections_accepted, 1u);
}

TEST(FaultProxyTest, SameSeedSameFaultsHoweverTcpSplitTheBytes) {
  FaultProxyOptions options;
  options.seed = 42;
  options.faults = {.corrupt_byte_probability = 0.01, .drop_frame_probability = 0.3};
  const Bytes bytes = testing::Join(testing::Frames(300, 5));

  const Bytes at_once = SendThroughSink(options, bytes, bytes.size());
  const Bytes in_pieces = SendThroughSink(options, bytes, 7);
  const Bytes expected =
      Predicted(bytes, options.faults, options.seed, Direction::kClientToUpstream);
  EXPECT_TRUE(at_once == expected);
  EXPECT_TRUE(in_pieces == expected);
  EXPECT_LT(expected.size(), bytes.size() * 8 / 10);  // the faults did happen

  options.seed = 43;
  EXPECT_FALSE(SendThroughSink(options, bytes, bytes.size()) == expected);
}

TEST(FaultProxyTest, DropProbabilityOneDropsEveryFrameBothWays) {
  const std::vector<Bytes> greeting = testing::Frames(50, 1);
  TestUpstream sink(TestUpstream::Mode::kSink, testing::Join(greeting));
  FaultProxyOptions options;
  options.faults.drop_frame_probability = 1.0;
  auto proxy = testing::StartProxy(sink.port(), options);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  ASSERT_TRUE(client.Transfer(testing::Join(testing::Frames(80, 2)), 0, kWait));

  ASSERT_TRUE(testing::WaitForStats(
      *proxy,
      [](const FaultProxyStats& s) {
        return s.client_to_upstream.chunks_dropped == 80 &&
               s.upstream_to_client.chunks_dropped == 50;
      },
      kWait));
  client.Transfer({}, 0, 50ms);  // anything forwarded would be here by now
  EXPECT_TRUE(client.received().empty());
  EXPECT_TRUE(sink.records().at(0).received.empty());
  EXPECT_EQ(proxy->stats().client_to_upstream.chunks_forwarded, 0u);
  EXPECT_EQ(proxy->stats().upstream_to_client.chunks_forwarded, 0u);
}

TEST(FaultProxyTest, DroppedFramesLeaveTheOthersWhole) {
  TestUpstream sink(TestUpstream::Mode::kSink);
  FaultProxyOptions options;
  options.faults.drop_frame_probability = 0.5;
  auto proxy = testing::StartProxy(sink.port(), options);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  ASSERT_TRUE(client.Transfer(testing::Join(testing::Frames(200, 3)), 0, kWait, true));
  ASSERT_TRUE(sink.WaitFor([](const auto& r) { return r.size() == 1 && r[0].ended; }, kWait));

  const Bytes received = sink.records()[0].received;
  protocol::FrameParser parser;
  parser.Feed(received);
  int previous_seq = -1;
  std::uint64_t frames = 0;
  while (auto frame = parser.Next()) {
    EXPECT_GT(frame->header.seq, previous_seq);
    previous_seq = frame->header.seq;
    ++frames;
  }
  EXPECT_EQ(parser.counters().crc_errors + parser.counters().framing_errors, 0u);
  EXPECT_EQ(frames, proxy->stats().client_to_upstream.chunks_forwarded);
  EXPECT_EQ(frames + proxy->stats().client_to_upstream.chunks_dropped, 200u);
  EXPECT_NEAR(static_cast<double>(frames), 100.0, 40.0);
}

TEST(FaultProxyTest, CorruptsAboutTheGivenFractionIndependentlyPerDirection) {
  std::mt19937_64 rng(2);
  Bytes payload(40000);
  for (auto& b : payload) b = static_cast<std::uint8_t>(rng());
  payload.back() = 0x00;  // so the greeting's last chunk is complete (the sink never ends it)
  TestUpstream sink(TestUpstream::Mode::kSink, payload);
  FaultProxyOptions options;
  options.seed = 9;
  options.faults.corrupt_byte_probability = 0.05;
  auto proxy = testing::StartProxy(sink.port(), options);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  ASSERT_TRUE(client.Transfer(payload, payload.size(), kWait, /*close_send=*/true));
  ASSERT_TRUE(sink.WaitFor([](const auto& r) { return r.size() == 1 && r[0].ended; }, kWait));

  const Bytes up = sink.records()[0].received;
  const Bytes& down = client.received();
  ASSERT_EQ(up.size(), payload.size());
  ASSERT_EQ(down.size(), payload.size());
  std::vector<bool> up_changed(payload.size());
  std::vector<bool> down_changed(payload.size());
  std::uint64_t up_count = 0;
  std::uint64_t down_count = 0;
  for (std::size_t i = 0; i < payload.size(); ++i) {
    up_changed[i] = up[i] != payload[i];
    down_changed[i] = down[i] != payload[i];
    up_count += up_changed[i];
    down_count += down_changed[i];
  }
  // 40000 bytes at 0.05: 2000 expected, standard deviation 44; seven of them either side.
  EXPECT_NEAR(static_cast<double>(up_count), 2000.0, 300.0);
  EXPECT_NEAR(static_cast<double>(down_count), 2000.0, 300.0);
  EXPECT_NE(up_changed, down_changed);  // each direction draws from its own generator
  EXPECT_EQ(proxy->stats().client_to_upstream.bytes_corrupted, up_count);
  EXPECT_EQ(proxy->stats().upstream_to_client.bytes_corrupted, down_count);
  EXPECT_TRUE(up == Predicted(payload, options.faults, 9, Direction::kClientToUpstream));
}

TEST(FaultProxyTest, JitterDelaysFramesButKeepsTheirOrder) {
  FaultProxyOptions options;
  options.seed = 7;
  options.faults.jitter = 40ms;
  const std::vector<Bytes> frames = testing::Frames(100, 4);
  const Bytes bytes = testing::Join(frames);
  // Frame k comes back no sooner than its delay on the way up plus its delay on the way down.
  FaultPlan up(options.faults, DirectionSeed(7, Direction::kClientToUpstream, 0));
  FaultPlan down(options.faults, DirectionSeed(7, Direction::kUpstreamToClient, 0));
  Duration least = Duration::zero();
  for (Bytes frame : frames) {
    const Duration there = up.Apply(frame).delay;
    least = std::max(least, there + down.Apply(frame).delay);
  }
  ASSERT_GT(least, 40ms);

  TestUpstream echo(TestUpstream::Mode::kEcho);
  auto proxy = testing::StartProxy(echo.port(), options);
  ASSERT_TRUE(proxy);
  TestClient client(proxy->port());
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(client.Transfer(bytes, bytes.size(), kWait));
  EXPECT_GE(std::chrono::steady_clock::now() - start, least);
  EXPECT_TRUE(client.received() == bytes);  // all of them, in order, both ways
}

}  // namespace
}  // namespace nxtmap::fault_proxy
