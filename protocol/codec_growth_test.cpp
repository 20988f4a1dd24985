// The codec's growth rule and version 1's layouts (protocol/README.md "Growth", "Version
// refusal"): bytes after the known fields are ignored, a longer reading record is read at
// its size, a missing field is an error, and version 1's HELLO and ERROR decode.

#include <gtest/gtest.h>

#include <algorithm>
#include <span>

#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

using testing::SampleMessages;
using testing::WirePose;

// README "Growth": a later minor version may append fields; a receiver reads what it knows.
TEST(CodecGrowthTest, BytesAfterTheKnownFieldsAreIgnored) {
  for (const Message& m : SampleMessages()) {
    const MessageType type = TypeOf(m);
    std::vector<std::uint8_t> payload = Encode(m);
    const std::size_t room = kMaxPayloadSize - payload.size();
    for (std::size_t i = 0; i < std::min<std::size_t>(room, 5); ++i) payload.push_back(0xA5);
    Result<Message> back = Decode(type, payload);
    ASSERT_TRUE(back.ok()) << ToString(type) << ": " << back.error().ToString();
    EXPECT_TRUE(*back == m) << ToString(type);
  }
}

// README "Growth": a later minor may lengthen the reading record; the readings are read
// at the record size the frame gives, the rest of each record skipped.
TEST(CodecGrowthTest, ALongerReadingRecordIsReadAtItsSize) {
  const SweepReadings sweep{4, 9,
                            {testing::WireReading(0, 50, WirePose(1, 2, 3), 1000),
                             testing::WireReading(0, 60, WirePose(4, 5, 6), 2000)},
                            77};
  const std::vector<std::uint8_t> payload = Encode(sweep);
  ASSERT_EQ(payload[5], kReadingRecordSize);
  constexpr std::size_t kLonger = kReadingRecordSize + 4;
  std::vector<std::uint8_t> grown(payload.begin(), payload.begin() + 6);
  grown[5] = kLonger;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto record = payload.begin() + 6 + static_cast<std::ptrdiff_t>(i * kReadingRecordSize);
    grown.insert(grown.end(), record, record + kReadingRecordSize);
    grown.insert(grown.end(), {0xDE, 0xAD, 0xBE, 0xEF});
  }
  Result<Message> back = Decode(MessageType::kSweepReadings, grown);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(std::get<SweepReadings>(*back), sweep);
  // A record shorter than 2.0's, or records that run past the payload, are refused.
  std::vector<std::uint8_t> shorter = payload;
  shorter[5] = kReadingRecordSize - 1;
  EXPECT_FALSE(Decode(MessageType::kSweepReadings, shorter).ok());
  grown.pop_back();
  EXPECT_FALSE(Decode(MessageType::kSweepReadings, grown).ok());
}

// Every payload cut short of its fields is refused; the only shorter payloads that decode
// are version 1's HELLO and ERROR (their fields are a prefix of 2.0's), read so that a 1.x
// peer can be refused.
TEST(CodecGrowthTest, AMissingFieldIsAnError) {
  for (const Message& m : SampleMessages()) {
    const MessageType type = TypeOf(m);
    const std::vector<std::uint8_t> payload = Encode(m);
    const std::size_t v1_size = (type == MessageType::kHello || type == MessageType::kError)
                                    ? EncodeV1(m).size()
                                    : payload.size();
    for (std::size_t n = 0; n < payload.size(); ++n) {
      Result<Message> shorter = Decode(type, std::span(payload).first(n));
      if (n == v1_size) {
        EXPECT_TRUE(shorter.ok()) << ToString(type) << " in version 1's layout";
        continue;
      }
      EXPECT_FALSE(shorter.ok()) << ToString(type) << " cut to " << n << " bytes";
      if (!shorter.ok()) {
        EXPECT_EQ(shorter.error().code, ErrorCode::kProtocol);
      }
    }
  }
}

TEST(CodecGrowthTest, Version1HelloAndErrorDecode) {
  // A 1.1 server's HELLO: major, minor, name.
  const std::vector<std::uint8_t> hello = {1, 1, 6, 'n', 'x', 't', 'm', 'a', 'p'};
  Result<Message> back = Decode(MessageType::kHello, hello);
  ASSERT_TRUE(back.ok());
  const Hello& h = std::get<Hello>(*back);
  EXPECT_EQ(h.major, 1);
  EXPECT_EQ(h.minor, 1);
  EXPECT_EQ(h.name, "nxtmap");
  EXPECT_EQ(h.session_id, 0u);
  EXPECT_EQ(h.schema_hash, 0u);  // a 1.x HELLO carries none
  EXPECT_EQ(EncodeV1(h), hello);
  // A 1.x robot's refusal: kind, text.
  const std::vector<std::uint8_t> error = {1, 3, 'o', 'l', 'd'};
  back = Decode(MessageType::kError, error);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<ErrorMessage>(*back), (ErrorMessage{ErrorKind::kVersionMismatch, "old", 0}));
  EXPECT_EQ(EncodeV1(*back), error);
  // Kind 7 came with 2.0: an ERROR in version 1's layout cannot carry it.
  EXPECT_FALSE(Decode(MessageType::kError, std::vector<std::uint8_t>{7, 0}).ok());
  EXPECT_TRUE(Decode(MessageType::kError, std::vector<std::uint8_t>{7, 0, 0, 0}).ok());
  EXPECT_TRUE(EncodeV1(Ack{}).empty());
  // The 2.0 payloads carry their fields after version 1's.
  const std::vector<std::uint8_t> v2 = Encode(ErrorMessage{ErrorKind::kVersionMismatch, "old", 9});
  EXPECT_EQ(v2, (std::vector<std::uint8_t>{1, 3, 'o', 'l', 'd', 9, 0}));
}

}  // namespace
}  // namespace nxtmap::protocol
