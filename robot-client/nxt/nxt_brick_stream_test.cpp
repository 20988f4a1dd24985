// NxtBrick's reading loop against a scripted brick on an in-memory stream: a reply cut
// short is a timeout naming the partial frame, and a late reply to an earlier request is
// not taken for the answer to the next.

#include <gtest/gtest.h>

#include <array>
#include <mutex>
#include <thread>

#include "common/fake_clock.h"
#include "common/memory_stream.h"
#include "common/rng.h"
#include "common/world/arenas.h"
#include "robot-client/nxt/bluetooth_frame.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/virtual_nxt/virtual_brick.h"
#include "robot-client/virtual_nxt/virtual_brick_server.h"
#include "common/world/world.h"

namespace nxtmap::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Reads one request frame from `stream` (the brick's end).
Bytes ReadRequest(ByteStream& stream) {
  BluetoothFrameParser parser;
  std::array<std::uint8_t, 64> buffer{};
  for (int i = 0; i < 100; ++i) {
    auto n = stream.ReadSome(buffer, std::chrono::milliseconds(50));
    if (!n.ok()) break;
    parser.Feed(std::span<const std::uint8_t>(buffer.data(), *n));
    if (auto t = parser.Next()) return *t;
  }
  return {};
}

TEST(NxtBrickStreamTest, ReplyCutShortIsATimeoutNamingThePartialFrame) {
  auto [client, fake] = MakeMemoryStreamPair("nxt");
  NxtBrickOptions options;
  options.reply_timeout = std::chrono::milliseconds(100);
  NxtBrick brick(*client, options);
  std::thread peer([&fake = *fake] {
    EXPECT_EQ(ReadRequest(fake), (Bytes{0x00, 0x0B}));
    const Bytes part{0x05, 0x00, 0x02, 0x0B};  // 4 of the 7 bytes
    ASSERT_TRUE(fake.WriteAll(part, std::chrono::milliseconds(100)).ok());
  });
  auto mv = brick.BatteryMillivolts();
  peer.join();
  ASSERT_FALSE(mv.ok());
  EXPECT_EQ(mv.error().code, ErrorCode::kTimeout);
  EXPECT_EQ(mv.error().message,
            "NXT on nxt[a] did not answer GETBATTERYLEVEL within 100 ms (partial frame of 4 "
            "bytes)");
}

TEST(NxtBrickStreamTest, LateReplyToAnEarlierRequestIsSkipped) {
  auto [client, fake] = MakeMemoryStreamPair("nxt");
  NxtBrick brick(*client);
  std::thread peer([&fake = *fake] {
    EXPECT_EQ(ReadRequest(fake), (Bytes{0x00, 0x0D}));
    // An answer to a GETBATTERYLEVEL that timed out earlier, then the real one.
    Bytes both = FrameBluetooth(Bytes{0x02, 0x0B, 0x00, 0xD2, 0x1E});
    const Bytes keepalive = FrameBluetooth(Bytes{0x02, 0x0D, 0x00, 0xC0, 0x27, 0x09, 0x00});
    both.insert(both.end(), keepalive.begin(), keepalive.end());
    ASSERT_TRUE(fake.WriteAll(both, std::chrono::milliseconds(100)).ok());
  });
  auto sleep = brick.KeepAlive();
  peer.join();
  ASSERT_TRUE(sleep.ok()) << sleep.error().ToString();
  EXPECT_EQ(sleep->count(), 600000);
}

TEST(NxtBrickStreamTest, ADisconnectedBrickIsReportedAsSuch) {
  auto [client, fake] = MakeMemoryStreamPair("nxt");
  NxtBrick brick(*client);
  fake->Close();
  auto mv = brick.BatteryMillivolts();
  ASSERT_FALSE(mv.ok());
  EXPECT_EQ(mv.error().code, ErrorCode::kDisconnected);
  EXPECT_EQ(mv.error().message.rfind("NXT GETBATTERYLEVEL not sent to nxt[a]", 0), 0u)
      << mv.error().message;
}

// Records every WriteAll of the stream it wraps.
class WriteRecorder final : public ByteStream {
 public:
  explicit WriteRecorder(ByteStream& inner) : inner_(inner) {}
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    return inner_.ReadSome(out, timeout);
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    {
      std::lock_guard lock(mutex_);
      writes_.emplace_back(bytes.begin(), bytes.end());
    }
    return inner_.WriteAll(bytes, timeout);
  }
  void Close() override { inner_.Close(); }
  bool IsOpen() const override { return inner_.IsOpen(); }
  std::string Describe() const override { return inner_.Describe(); }
  std::vector<Bytes> writes() const {
    std::lock_guard lock(mutex_);
    return writes_;
  }

 private:
  ByteStream& inner_;
  mutable std::mutex mutex_;
  std::vector<Bytes> writes_;
};

TEST(VirtualBrickServerTest, EachReplyFrameIsWrittenInOneWrite) {
  auto world = world::BuiltInArena("default");
  ASSERT_TRUE(world.ok());
  Rng body_rng(1), sonar_rng(2);
  sim::SimRobot robot(*world, {}, body_rng);
  FakeClock clock;
  VirtualBrick virtual_brick(robot, clock, sonar_rng);
  auto [client, brick_end] = MakeMemoryStreamPair("nxt");
  WriteRecorder recorder(*brick_end);
  VirtualBrickServer server(virtual_brick, recorder);
  NxtBrick brick(*client);
  ASSERT_TRUE(brick.GetDeviceInfo().ok());
  ASSERT_TRUE(brick.KeepAliveNoReply().ok());  // no reply, no write
  ASSERT_TRUE(brick.GetOutputState(kOutputPortA).ok());
  ASSERT_TRUE(brick.BatteryMillivolts().ok());
  server.Stop();
  const auto writes = recorder.writes();
  ASSERT_EQ(writes.size(), 3u);
  const std::size_t sizes[] = {2 + kGetDeviceInfoReplyBytes, 2 + kGetOutputStateReplyBytes,
                               2 + kGetBatteryLevelReplyBytes};
  for (std::size_t i = 0; i < writes.size(); ++i) {
    EXPECT_EQ(writes[i].size(), sizes[i]);
    EXPECT_EQ(writes[i][0] | (writes[i][1] << 8), static_cast<int>(sizes[i] - 2));
  }
}

}  // namespace
}  // namespace nxtmap::nxt
