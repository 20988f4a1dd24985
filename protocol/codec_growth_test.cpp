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
  constexpr std::size_t kLonger = kReadingRecordSize + 2;
  std::vector<std::uint8_t> grown(payload.begin(), payload.begin() + 6);
  grown[5] = kLonger;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto record = payload.begin() + 6 + static_cast<std::ptrdiff_t>(i * kReadingRecordSize);
    grown.insert(grown.end(), record, record + kReadingRecordSize);
    grown.insert(grown.end(), {0xDE, 0xAD});
  }
  Result<Message> back = Decode(MessageType::kSweepReadings, grown);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(std::get<SweepReadings>(*back), sweep);
  // A record shorter than 2.0's, one that cuts 2.1's fields short, or records that run
  // past the payload, are refused.
  for (std::size_t size : {kReadingRecordSizeV20 - 1, kReadingRecordSizeV20 + 1, kReadingRecordSize - 1}) {
    std::vector<std::uint8_t> shorter = payload;
    shorter[5] = static_cast<std::uint8_t>(size);
    EXPECT_FALSE(Decode(MessageType::kSweepReadings, shorter).ok()) << size;
  }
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
    // Version 1's HELLO and ERROR, and 2.0's READING (its record without 2.1's echoes).
    const std::size_t v1_size = (type == MessageType::kHello || type == MessageType::kError)
                                    ? EncodeV1(m).size()
                                : type == MessageType::kReading ? Encode(m, 0).size()
                                                                : payload.size();
    for (std::size_t n = 0; n < payload.size(); ++n) {
      Result<Message> shorter = Decode(type, std::span(payload).first(n));
      if (n == v1_size) {
        EXPECT_TRUE(shorter.ok()) << ToString(type) << " in an older version's layout";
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

// 2.1's more echoes: the next four echoes of a reading in cm, ascending, 255 for none.
SonarReading ThreeEchoes() {
  SonarReading r = testing::WireReading(0, 87, WirePose(1000, -250, 900), 61234);
  r.more_echoes_m = {1.42, 2.01};
  return r;
}

TEST(CodecGrowthTest, MoreEchoesRoundTripAndGoAtTheRecordsEnd) {
  const SweepReadings sweep{10, 23, {ThreeEchoes(), testing::WireReading(0, std::nullopt, {}, 5)}, 2};
  const std::vector<std::uint8_t> payload = Encode(sweep);
  ASSERT_EQ(payload.size(), 6 + 2 * kReadingRecordSize);
  ASSERT_EQ(payload.size(), kMaxPayloadSize);
  const auto echoes = payload.begin() + 6 + kReadingRecordSizeV20;
  EXPECT_EQ(std::vector<std::uint8_t>(echoes, echoes + 4), (std::vector<std::uint8_t>{142, 201, 255, 255}));
  Result<Message> back = Decode(MessageType::kSweepReadings, payload);
  ASSERT_TRUE(back.ok()) << back.error().ToString();
  EXPECT_EQ(std::get<SweepReadings>(*back), sweep);
  const Reading one{ThreeEchoes(), 12};
  ASSERT_EQ(Encode(one).size(), 2 + kReadingRecordSize);
  back = Decode(MessageType::kReading, Encode(one));
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(std::get<Reading>(*back), one);
}

TEST(CodecGrowthTest, ForA20PeerAndFromOneReadingsHaveNoMoreEchoes) {
  const SweepReadings sweep{10, 23, {ThreeEchoes()}, 2};
  const std::vector<std::uint8_t> v20 = Encode(sweep, 0);
  ASSERT_EQ(v20.size(), 6 + kReadingRecordSizeV20);
  EXPECT_EQ(v20[5], kReadingRecordSizeV20);
  // The 2.1 payload's first fields are 2.0's, records aside.
  Result<Message> back = Decode(MessageType::kSweepReadings, v20);
  ASSERT_TRUE(back.ok());
  SweepReadings expected = sweep;
  expected.readings[0].more_echoes_m.clear();
  EXPECT_EQ(std::get<SweepReadings>(*back), expected);
  const std::vector<std::uint8_t> reading = Encode(Reading{ThreeEchoes(), 3}, 0);
  ASSERT_EQ(reading.size(), 2 + kReadingRecordSizeV20);
  back = Decode(MessageType::kReading, reading);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(std::get<Reading>(*back).reading.more_echoes_m.empty());
  // A 2.1 READING cut inside its echoes is refused.
  std::vector<std::uint8_t> cut = Encode(Reading{ThreeEchoes(), 3});
  cut.pop_back();
  EXPECT_FALSE(Decode(MessageType::kReading, cut).ok());
}

TEST(CodecGrowthTest, TheSenderKeepsFourAscendingEchoesInWholeCentimetres) {
  SonarReading r = ThreeEchoes();
  // 0.874 rounds to 87, not beyond the range; two echoes past 2.535 m are both 254.
  r.more_echoes_m = {0.874, 1.0, 1.5, 2.0, 2.6, 2.7, 2.8};
  const std::vector<std::uint8_t> p = Encode(Reading{r, 1});
  EXPECT_EQ(std::vector<std::uint8_t>(p.end() - 4, p.end()), (std::vector<std::uint8_t>{100, 150, 200, 254}));
  r.more_echoes_m = {2.6, 2.7};
  const std::vector<std::uint8_t> q = Encode(Reading{r, 1});
  EXPECT_EQ(std::vector<std::uint8_t>(q.end() - 4, q.end()), (std::vector<std::uint8_t>{254, 255, 255, 255}));
  // A reading with no echo, or a failed one, sends none.
  r.range_m.reset();
  const std::vector<std::uint8_t> none = Encode(Reading{r, 1});
  EXPECT_EQ(std::vector<std::uint8_t>(none.end() - 4, none.end()), (std::vector<std::uint8_t>(4, 255)));
}

TEST(CodecGrowthTest, MoreEchoesThatDoNotAscendAreInvalid) {
  const std::vector<std::uint8_t> good = Encode(Reading{ThreeEchoes(), 1});  // 87: 142 201
  auto with = [&good](std::vector<std::uint8_t> tail) {
    std::vector<std::uint8_t> p(good.begin(), good.end() - 4);
    p.insert(p.end(), tail.begin(), tail.end());
    return Decode(MessageType::kReading, p);
  };
  EXPECT_TRUE(with({142, 201, 255, 255}).ok());
  EXPECT_TRUE(with({255, 255, 255, 255}).ok());
  EXPECT_FALSE(with({80, 255, 255, 255}).ok());    // not beyond the range
  EXPECT_FALSE(with({87, 255, 255, 255}).ok());
  EXPECT_FALSE(with({142, 142, 255, 255}).ok());   // not ascending
  EXPECT_FALSE(with({142, 255, 201, 255}).ok());   // an echo after "none"
  EXPECT_FALSE(with({0, 255, 255, 255}).ok());
  std::vector<std::uint8_t> no_echo = good;
  no_echo[4] = 255;  // the range: no echo, then an echo
  EXPECT_FALSE(Decode(MessageType::kReading, no_echo).ok());
}

}  // namespace
}  // namespace nxtmap::protocol
