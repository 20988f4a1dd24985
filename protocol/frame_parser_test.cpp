#include "protocol/frame_parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "common/rng.h"
#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "protocol/crc32c.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Parsed {
  FrameHeader header;
  Bytes payload;
  friend bool operator==(const Parsed&, const Parsed&) = default;
};

// Feeds `stream` in the given chunk sizes (cycled), collecting every frame.
std::vector<Parsed> ParseChunked(FrameParser& parser, const Bytes& stream,
                                 const std::vector<std::size_t>& chunks) {
  std::vector<Parsed> out;
  std::size_t pos = 0, c = 0;
  while (pos < stream.size()) {
    const std::size_t n = std::min(chunks[c++ % chunks.size()], stream.size() - pos);
    parser.Feed(std::span(stream).subspan(pos, n));
    pos += n;
    while (std::optional<Frame> f = parser.Next()) {
      out.push_back({f->header, {f->payload().begin(), f->payload().end()}});
    }
  }
  return out;
}

std::vector<Parsed> Parse(const Bytes& stream, std::uint8_t version = kProtocolMajor) {
  FrameParser parser(version);
  return ParseChunked(parser, stream, {stream.size() + 1});
}

// Every sample message as a frame of `version` with its own seq, and the frames they should
// give a parser of that version.
std::vector<Parsed> SampleFrames(Bytes& stream, std::uint8_t version = kProtocolMajor) {
  std::vector<Parsed> expected;
  std::uint8_t seq = 250;  // wraps within the samples
  for (const Message& m : testing::SampleMessages()) {
    const FrameHeader h{version, static_cast<std::uint8_t>(TypeOf(m)), seq++, 7,
                        kFlagAckRequested};
    const Bytes payload = Encode(m);
    const Bytes frame = EncodeFrame(h, payload);
    stream.insert(stream.end(), frame.begin(), frame.end());
    expected.push_back({h, payload});
  }
  return expected;
}

TEST(FrameTest, EncodedFrameFitsTheNxtTelegram) {
  const Bytes payload(kMaxPayloadSize, 0x00);  // worst case for COBS: all zeros
  const Bytes frame = EncodeFrame(FrameHeader{}, payload);
  EXPECT_LE(frame.size(), kMaxEncodedFrameSize);
  EXPECT_LE(kMaxEncodedFrameSize, 64u);
  EXPECT_EQ(frame.front(), 0x00);
  EXPECT_EQ(frame.back(), 0x00);
  for (std::size_t i = 1; i + 1 < frame.size(); ++i) EXPECT_NE(frame[i], 0x00);
  const Bytes full(kMaxPayloadSize, 0xAB);
  EXPECT_EQ(EncodeFrame(FrameHeader{}, full).size(), kMaxEncodedFrameSize);
  EXPECT_EQ(kMaxEncodedFrameSize, 60u);
}

// README "Frame layout": version 2 frames end in a 4-byte CRC-32C, version 1 frames in
// version 1's 2-byte CRC-16, both low byte first.
TEST(FrameTest, TheCheckDependsOnTheVersionByte) {
  const Bytes payload = {0x11, 0x00, 0x33};
  for (const std::uint8_t version : {std::uint8_t{1}, std::uint8_t{2}, std::uint8_t{3}}) {
    const Bytes frame = EncodeFrame(FrameHeader{version, 0x03, 1, 0, 0}, payload);
    std::array<std::uint8_t, kMaxRawFrameSize> raw{};
    const std::optional<std::size_t> n =
        CobsDecode(std::span(frame).subspan(1, frame.size() - 2), raw);
    ASSERT_TRUE(n.has_value());
    const Bytes body = {version, 0x03, 1, 0, 0, 0x11, 0x00, 0x33};
    ASSERT_EQ(*n, body.size() + CheckSize(version));
    EXPECT_TRUE(std::equal(body.begin(), body.end(), raw.begin()));
    const std::uint32_t check = version == 1 ? Crc16(body) : Crc32c(body);
    for (std::size_t i = 0; i < CheckSize(version); ++i) {
      EXPECT_EQ(raw[body.size() + i], (check >> (8 * i)) & 0xFF) << "version " << int{version};
    }
  }
  EXPECT_EQ(CheckSize(1), 2u);
  EXPECT_EQ(CheckSize(2), 4u);
}

TEST(FrameParserTest, ByteAtATimeRandomChunksAndAllAtOnceAgree) {
  for (const std::uint8_t version : {std::uint8_t{2}, std::uint8_t{1}}) {
    Bytes stream;
    const std::vector<Parsed> expected = SampleFrames(stream, version);
    EXPECT_EQ(Parse(stream, version), expected);
    FrameParser one(version);
    EXPECT_EQ(ParseChunked(one, stream, {1}), expected);
    Rng rng(3);
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<std::size_t> chunks;
      for (int i = 0; i < 20; ++i) chunks.push_back(1 + rng.UniformIndex(70));
      FrameParser parser(version);
      EXPECT_EQ(ParseChunked(parser, stream, chunks), expected) << "trial " << trial;
      EXPECT_EQ(parser.counters().ok, expected.size());
      EXPECT_EQ(parser.counters().crc_errors + parser.counters().framing_errors, 0u);
    }
  }
}

TEST(FrameParserTest, GarbageBeforeAfterAndBetweenLosesNoFrame) {
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Bytes clean;
    const std::vector<Parsed> expected = SampleFrames(clean);
    // Rebuild the stream with random bytes (zeros included) between the frames.
    Bytes stream;
    std::size_t frame_start = 0;
    for (std::size_t i = 1; i <= clean.size(); ++i) {
      if (i == clean.size() || (clean[i] == 0 && clean[i - 1] == 0)) {
        const std::size_t n = rng.UniformIndex(80);
        for (std::size_t g = 0; g < n; ++g) {
          stream.push_back(rng.Bernoulli(0.1) ? 0 : static_cast<std::uint8_t>(rng()));
        }
        stream.insert(stream.end(), clean.begin() + static_cast<std::ptrdiff_t>(frame_start),
                      clean.begin() + static_cast<std::ptrdiff_t>(i));
        frame_start = i;
      }
    }
    for (std::size_t g = 0; g < 30; ++g) stream.push_back(static_cast<std::uint8_t>(rng()));
    const std::vector<Parsed> got = Parse(stream);
    // Every valid frame is recovered, in order; garbage yields no frame of its own unless
    // it happens to hold a valid CRC (2^-16 per candidate).
    std::size_t found = 0;
    for (const Parsed& p : got) {
      if (found < expected.size() && p == expected[found]) ++found;
    }
    EXPECT_EQ(found, expected.size()) << "trial " << trial;
    EXPECT_EQ(got.size(), expected.size()) << "trial " << trial;
  }
}

TEST(FrameParserTest, EverySingleBitFlipIsRejected) {
  for (const std::uint8_t version : {std::uint8_t{2}, std::uint8_t{1}}) {
    for (const Message& m : testing::SampleMessages()) {
      const FrameHeader h{version, static_cast<std::uint8_t>(TypeOf(m)), 42, 9,
                          kFlagAckRequested};
      const Bytes frame = EncodeFrame(h, Encode(m));
      for (std::size_t byte = 0; byte < frame.size(); ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
          Bytes bad = frame;
          bad[byte] ^= static_cast<std::uint8_t>(1u << bit);
          // A 2.0 receiver and one of the frame's own version both refuse it.
          EXPECT_TRUE(Parse(bad).empty() && Parse(bad, version).empty())
              << "version " << int{version} << " " << ToString(TypeOf(m)) << " byte " << byte
              << " bit " << bit;
        }
      }
    }
  }
}

TEST(FrameParserTest, OverlongFrameIsDiscardedAndParsingResumes) {
  const Bytes good = EncodeFrame(FrameHeader{2, 0x03, 1, 0, 0}, Encode(Heartbeat{5}));
  Bytes stream = good;
  stream.pop_back();  // the following run joins the frame, making it overlong
  for (int i = 0; i < 100; ++i) stream.push_back(0x5A);
  stream.push_back(0x00);
  stream.insert(stream.end(), good.begin(), good.end());
  FrameParser parser;
  const std::vector<Parsed> got = ParseChunked(parser, stream, {7});
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].header.seq, 1);
  EXPECT_EQ(parser.counters().overlong, 1u);

  // The largest legal frame still passes; one byte more is overlong.
  Bytes longest = EncodeFrame(FrameHeader{}, Bytes(kMaxPayloadSize, 0x11));
  EXPECT_EQ(Parse(longest).size(), 1u);
  longest.insert(longest.begin() + 1, 0x01);  // kMaxStuffedFrameSize + 1 bytes
  FrameParser p2;
  EXPECT_TRUE(ParseChunked(p2, longest, {100}).empty());
  EXPECT_EQ(p2.counters().overlong, 1u);
}

TEST(FrameParserTest, EmptyFramesAreIgnoredSilently) {
  Bytes stream(10, 0x00);
  const Bytes good = EncodeFrame(FrameHeader{2, 0x04, 3, 2, kFlagHasAck}, {});
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), 5, 0x00);
  FrameParser parser;
  EXPECT_EQ(ParseChunked(parser, stream, {3}).size(), 1u);
  EXPECT_EQ(parser.counters(), (FrameParserCounters{1, 0, 0, 0, 0}));
}

TEST(FrameParserTest, CountsCrcAndFramingErrors) {
  Bytes bad_crc = EncodeFrame(FrameHeader{2, 0x03, 0, 0, 0}, Encode(Heartbeat{1}));
  bad_crc[3] ^= 0x40;
  FrameParser parser;
  ParseChunked(parser, bad_crc, {64});
  EXPECT_EQ(parser.counters().crc_errors, 1u);
  const Bytes short_frame = {0x00, 0x03, 0x01, 0x02, 0x00};  // 2 bytes: no header
  const Bytes bad_cobs = {0x00, 0x09, 0x01, 0x02, 0x00};     // block runs past the end
  ParseChunked(parser, short_frame, {64});
  ParseChunked(parser, bad_cobs, {64});
  EXPECT_EQ(parser.counters().framing_errors, 2u);
  EXPECT_EQ(parser.counters().ok, 0u);
}

// README "Version refusal": HELLO, ACK and ERROR are accepted whatever the version byte
// (a version-1 frame checked by its CRC-16, any other by CRC-32C); frames of another type
// and version are dropped and counted.
TEST(FrameParserTest, OtherVersionsAreDroppedExceptVersionIndependentTypes) {
  const Bytes v1_move = EncodeFrame(FrameHeader{1, 0x10, 0, 0, kFlagAckRequested},
                                    Encode(MoveTo{}));
  const Bytes v1_hello = EncodeFrame(FrameHeader{1, 0x01, 1, 0, kFlagAckRequested},
                                     EncodeV1(Hello{1, 1, "old"}));
  const Bytes v1_ack = EncodeFrame(FrameHeader{1, 0x04, 2, 1, kFlagHasAck}, {});
  const Bytes v1_error = EncodeFrame(FrameHeader{1, 0x05, 3, 0, kFlagAckRequested},
                                     EncodeV1(ErrorMessage{ErrorKind::kVersionMismatch, "v"}));
  const Bytes v3_hello = EncodeFrame(FrameHeader{3, 0x01, 4, 0, kFlagAckRequested},
                                     Encode(Hello{3, 0, "future"}));
  const Bytes v3_pose = EncodeFrame(FrameHeader{3, 0x13, 5, 0, kFlagAckRequested},
                                    Encode(PoseReport{}));
  const Bytes reserved = EncodeFrame(FrameHeader{2, 0x03, 6, 0, kFlagReservedMask}, Bytes(4));
  const Bytes compat = EncodeFrame(FrameHeader{2, 0x03, 7, 0, 0xF0}, Bytes(4));
  Bytes stream;
  for (const Bytes* b :
       {&v1_move, &v1_hello, &v1_ack, &v1_error, &v3_hello, &v3_pose, &reserved, &compat}) {
    stream.insert(stream.end(), b->begin(), b->end());
  }
  FrameParser parser;
  const std::vector<Parsed> got = ParseChunked(parser, stream, {1000});
  ASSERT_EQ(got.size(), 5u);
  EXPECT_EQ(got[0].header, (FrameHeader{1, 0x01, 1, 0, kFlagAckRequested}));
  EXPECT_EQ(got[1].header.type, 0x04);
  EXPECT_EQ(got[2].header.type, 0x05);
  EXPECT_EQ(got[3].header, (FrameHeader{3, 0x01, 4, 0, kFlagAckRequested}));
  EXPECT_EQ(got[4].header.seq, 7);  // compat bits are ignored
  EXPECT_EQ(parser.counters().version_errors, 3u);
  EXPECT_EQ(parser.counters().crc_errors, 0u);
  // The version-1 HELLO decodes, so that it can be refused.
  Result<Message> hello = Decode(MessageType::kHello, got[0].payload);
  ASSERT_TRUE(hello.ok());
  EXPECT_EQ(std::get<Hello>(*hello).major, 1);
  // A 1.x receiver checks a CRC-16 in the last two bytes of every frame: a 2.0 frame fails
  // it (README "Version refusal": a 1.x peer cannot read 2.0 frames).
  const Bytes v2_hello = EncodeFrame(FrameHeader{2, 0x01, 0, 0, kFlagAckRequested},
                                     Encode(Hello{}));
  std::array<std::uint8_t, kMaxRawFrameSize> raw{};
  const std::optional<std::size_t> n =
      CobsDecode(std::span(v2_hello).subspan(1, v2_hello.size() - 2), raw);
  ASSERT_TRUE(n.has_value());
  const std::uint16_t crc16 = Crc16(std::span(raw).first(*n - 2));
  EXPECT_NE(raw[*n - 2] | (raw[*n - 1] << 8), crc16);
}

TEST(FrameParserTest, PartialFrameWaitsForMoreBytes) {
  const Bytes frame =
      EncodeFrame(FrameHeader{2, 0x12, 9, 0, kFlagAckRequested}, Encode(GetPose{3}));
  FrameParser parser;
  parser.Feed(std::span(frame).first(4));
  EXPECT_FALSE(parser.Next());
  parser.Feed(std::span(frame).subspan(4));
  const std::optional<Frame> f = parser.Next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->header.seq, 9);
  EXPECT_EQ(Bytes(parser.last_stuffed().begin(), parser.last_stuffed().end()),
            Bytes(frame.begin() + 1, frame.end() - 1));
  EXPECT_FALSE(parser.Next());
}

}  // namespace
}  // namespace nxtmap::protocol
