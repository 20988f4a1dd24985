// TACHO_REPORT (README "What 2.2 adds"): its 8-byte layout, round trips at the ends of
// i32, the refusal of a payload cut short, and the Connection's handling: a status report
// goes to the status handler, never to Receive; a receiver that does not know a type (a
// 2.1 peer meeting 0x1B) counts it and carries on.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "common/clock.h"
#include "common/memory_stream.h"
#include "protocol/codec.h"
#include "protocol/connection.h"
#include "protocol/frame.h"
#include "protocol/messages.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;
using std::chrono::milliseconds;

static_assert(static_cast<std::uint8_t>(MessageType::kTachoReport) == 0x1B);
static_assert(kTachoReportMinor > 1, "2.1 peers do not know TACHO_REPORT");
static_assert(kTachoReportMinor <= kProtocolMinor);

TEST(TachoReportTest, TwoSignedLittleEndianI32s) {
  EXPECT_EQ(Encode(TachoReport{1234, -2}),
            (Bytes{0xd2, 0x04, 0x00, 0x00, 0xfe, 0xff, 0xff, 0xff}));
  EXPECT_STREQ(ToString(MessageType::kTachoReport), "TACHO_REPORT");
  EXPECT_EQ(ToMessageType(0x1B), MessageType::kTachoReport);
  EXPECT_TRUE(IsStatusReport(MessageType::kTachoReport));
  EXPECT_FALSE(IsReliable(MessageType::kTachoReport));
  EXPECT_FALSE(IsCommand(MessageType::kTachoReport));
  EXPECT_EQ(CommandOf(WithCommand(TachoReport{1, 2}, 77)), 0);  // it carries no number
}

TEST(TachoReportTest, RoundTripsAtTheEndsOfI32) {
  constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
  constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();
  for (const TachoReport& t : {TachoReport{0, 0}, TachoReport{kMin, kMax}, TachoReport{kMax, kMin},
                               TachoReport{-1, 1}, TachoReport{643, 641}}) {
    const Bytes payload = Encode(t);
    ASSERT_EQ(payload.size(), 8u);
    Result<Message> back = Decode(MessageType::kTachoReport, payload);
    ASSERT_TRUE(back.ok()) << back.error().ToString();
    EXPECT_EQ(std::get<TachoReport>(*back), t);
  }
}

TEST(TachoReportTest, AShortPayloadIsRefusedALongerOneRead) {
  const Bytes payload = Encode(TachoReport{360, -360});
  for (std::size_t n = 0; n < payload.size(); ++n) {
    Result<Message> cut = Decode(MessageType::kTachoReport, std::span(payload).first(n));
    ASSERT_FALSE(cut.ok()) << n << " bytes";
    EXPECT_EQ(cut.error().code, ErrorCode::kProtocol);
    EXPECT_NE(cut.error().message.find("TACHO_REPORT"), std::string::npos) << cut.error().message;
  }
  Bytes grown = payload;  // README "Growth": a later minor's fields after them are skipped
  grown.push_back(0x42);
  Result<Message> back = Decode(MessageType::kTachoReport, grown);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<TachoReport>(*back), (TachoReport{360, -360}));
}

// Writes one best-effort frame of raw type `type` into `to`.
void WriteFrame(ByteStream& to, std::uint8_t type, std::uint8_t seq, const Bytes& payload) {
  const Bytes frame = EncodeFrame({kProtocolMajor, type, seq, 0, 0}, payload);
  ASSERT_TRUE(to.WriteAll(frame, milliseconds(100)).ok());
}

TEST(TachoReportTest, ItGoesToTheStatusHandlerNotToReceive) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock);
  std::vector<Message> reports;
  server.SetStatusHandler([&](const Message& m) { reports.push_back(m); });
  WriteFrame(*b, 0x1B, 1, Encode(TachoReport{720, 700}));
  WriteFrame(*b, static_cast<std::uint8_t>(MessageType::kHeartbeat), 2, Encode(Heartbeat{5}));
  Result<std::optional<Message>> got = server.Receive(milliseconds(500));
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_TRUE(std::holds_alternative<Heartbeat>(**got));  // the report never comes here
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(std::get<TachoReport>(reports[0]), (TachoReport{720, 700}));
}

// What a 2.1 receiver does with 0x1B, shown with a type this version does not know either:
// counted, not delivered, the link goes on.
TEST(TachoReportTest, AnUnknownTypeIsCountedAndIgnored) {
  auto [a, b] = MakeMemoryStreamPair("pipe");
  SteadyClock clock;
  Connection server(*a, clock);
  ASSERT_FALSE(ToMessageType(0x1C).has_value());
  WriteFrame(*b, 0x1C, 1, Encode(TachoReport{1, 2}));
  WriteFrame(*b, static_cast<std::uint8_t>(MessageType::kHeartbeat), 2, Encode(Heartbeat{6}));
  Result<std::optional<Message>> got = server.Receive(milliseconds(500));
  ASSERT_TRUE(got.ok() && got->has_value());
  EXPECT_EQ(std::get<Heartbeat>(**got).uptime_ms, 6u);
  EXPECT_EQ(server.stats().unknown_types, 1u);
  EXPECT_EQ(server.stats().bad_payloads, 0u);
}

}  // namespace
}  // namespace nxtmap::protocol
