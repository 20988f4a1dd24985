// The parser under a flood of random and mutated frames (at least 100,000 for each check,
// also run under ASan+UBSan by tools/test), for both checks: version 2's CRC-32C and version
// 1's CRC-16. Properties: no crash; every frame the parser accepts re-encodes to exactly the
// bytes it was read from (so nothing is "repaired" into a frame); a frame that differs from
// every frame really sent is accepted only by a check collision, at the 2^-16 rate for
// CRC-16 and 2^-32 for CRC-32C; every payload that decodes re-encodes to its known fields.
// tools/frame_integrity measures the collision rates on 10^7 to 10^8 frames.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "common/rng.h"
#include "protocol/codec.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"
#include "protocol/testing/payload_property.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

constexpr int kFrames = 120000;

struct Outcome {
  std::uint64_t accepted = 0;
  std::uint64_t genuine = 0;    // accepted and identical to a frame that was sent
  std::uint64_t collisions = 0; // accepted but never sent: CRC collisions
};

// A random valid frame: a sample message with random header fields, or random payload bytes
// under a random (possibly unknown) type.
Bytes RandomFrame(Rng& rng, const std::vector<Message>& samples, std::uint8_t version) {
  FrameHeader h;
  h.version = version;
  h.seq = static_cast<std::uint8_t>(rng());
  h.ack = static_cast<std::uint8_t>(rng());
  h.flags = static_cast<std::uint8_t>(rng() & 0x07);
  if (rng.Bernoulli(0.7)) {
    const Message& m = samples[rng.UniformIndex(samples.size())];
    h.type = static_cast<std::uint8_t>(TypeOf(m));
    return EncodeFrame(h, Encode(m));
  }
  h.type = static_cast<std::uint8_t>(rng());
  Bytes payload(rng.UniformIndex(kMaxPayloadSize + 1));
  for (auto& b : payload) b = rng.Bernoulli(0.2) ? 0 : static_cast<std::uint8_t>(rng());
  return EncodeFrame(h, payload);
}

void Mutate(Rng& rng, Bytes& f) {
  switch (rng.UniformIndex(7)) {
    case 0: {  // 1 to 4 bit flips
      const std::size_t flips = 1 + rng.UniformIndex(4);
      for (std::size_t i = 0; i < flips; ++i) {
        f[rng.UniformIndex(f.size())] ^= static_cast<std::uint8_t>(1u << rng.UniformIndex(8));
      }
      break;
    }
    case 1:  // a byte replaced
      f[rng.UniformIndex(f.size())] = static_cast<std::uint8_t>(rng());
      break;
    case 2:  // a byte inserted
      f.insert(f.begin() + static_cast<std::ptrdiff_t>(rng.UniformIndex(f.size() + 1)),
               static_cast<std::uint8_t>(rng()));
      break;
    case 3:  // a byte deleted
      f.erase(f.begin() + static_cast<std::ptrdiff_t>(rng.UniformIndex(f.size())));
      break;
    case 4:  // truncated
      f.resize(rng.UniformIndex(f.size()));
      break;
    case 5: {  // a burst of random bytes
      const std::size_t at = rng.UniformIndex(f.size());
      const std::size_t n = std::min(f.size() - at, 1 + rng.UniformIndex(8));
      for (std::size_t i = 0; i < n; ++i) f[at + i] = static_cast<std::uint8_t>(rng());
      break;
    }
    default: {  // made overlong
      const std::size_t at = 1 + rng.UniformIndex(f.size() - 1);
      f.insert(f.begin() + static_cast<std::ptrdiff_t>(at), kMaxStuffedFrameSize, 0x33);
      break;
    }
  }
}

// Feeds `stream` in random chunks; checks every accepted frame.
Outcome ParseAndCheck(Rng& rng, const Bytes& stream, const std::set<Bytes>& sent,
                      FrameParser& parser) {
  Outcome o;
  std::size_t pos = 0;
  while (pos < stream.size()) {
    const std::size_t n = std::min<std::size_t>(stream.size() - pos, 1 + rng.UniformIndex(300));
    parser.Feed(std::span(stream).subspan(pos, n));
    pos += n;
    while (std::optional<Frame> f = parser.Next()) {
      ++o.accepted;
      Bytes again = EncodeFrame(f->header, f->payload());
      const Bytes stuffed(parser.last_stuffed().begin(), parser.last_stuffed().end());
      EXPECT_EQ(Bytes(again.begin() + 1, again.end() - 1), stuffed);
      if (sent.count(again)) {
        ++o.genuine;
      } else {
        ++o.collisions;
      }
      if (const std::optional<MessageType> type = ToMessageType(f->header.type)) {
        EXPECT_TRUE(testing::DecodedPayloadReencodes(*type, f->payload())) << ToString(*type);
      }
    }
  }
  return o;
}

class FrameParserStressTest : public ::testing::TestWithParam<std::uint8_t> {
 protected:
  std::uint8_t version() const { return GetParam(); }
  // Frames that pass by a check collision, out of about 60,000 mutated ones: ~1 expected
  // at 2^-16, ~0 at 2^-32.
  std::uint64_t max_collisions() const { return version() == 1 ? 8 : 0; }
};

TEST_P(FrameParserStressTest, MutatedFramesAreRejectedAndIntactOnesKept) {
  Rng rng(2026);
  const std::vector<Message> samples = testing::SampleMessages();
  Bytes stream;
  std::set<Bytes> sent;
  std::uint64_t intact = 0;
  for (int i = 0; i < kFrames; ++i) {
    Bytes f = RandomFrame(rng, samples, version());
    // A mutation that hits only a delimiter leaves the original frame intact, and the
    // parser rightly accepts it: so every original counts as sent.
    sent.insert(f);
    if (rng.Bernoulli(0.5)) {
      Mutate(rng, f);
    } else {
      ++intact;
    }
    stream.insert(stream.end(), f.begin(), f.end());
    // Ensure the next frame starts fresh even if the mutation removed a delimiter.
    stream.push_back(kDelimiter);
  }
  FrameParser parser(version());
  const Outcome o = ParseAndCheck(rng, stream, sent, parser);
  // Every intact frame came through (a mutated neighbour cannot swallow it: each frame
  // begins and ends with a delimiter).
  EXPECT_GE(o.genuine, intact);
  EXPECT_LE(o.collisions, max_collisions());
  const FrameParserCounters& c = parser.counters();
  EXPECT_EQ(c.ok, o.accepted);
  EXPECT_GT(c.crc_errors, 10000u);
  EXPECT_GT(c.framing_errors, 1000u);
  EXPECT_GT(c.overlong, 1000u);
  std::printf("version %d: %d frames (%llu intact), %llu accepted, %llu check collisions; crc %llu "
              "framing %llu overlong %llu\n",
              version(), kFrames, static_cast<unsigned long long>(intact),
              static_cast<unsigned long long>(o.accepted),
              static_cast<unsigned long long>(o.collisions),
              static_cast<unsigned long long>(c.crc_errors),
              static_cast<unsigned long long>(c.framing_errors),
              static_cast<unsigned long long>(c.overlong));
}

TEST_P(FrameParserStressTest, RandomNoiseYieldsAlmostNothing) {
  Rng rng(99);
  Bytes noise(2'000'000);
  for (auto& b : noise) b = rng.Bernoulli(1.0 / 30) ? 0 : static_cast<std::uint8_t>(rng());
  FrameParser parser(version());
  const Outcome o = ParseAndCheck(rng, noise, {}, parser);
  // About 65,000 candidates, most failing COBS or the check; valid by chance at ~2^-16
  // (CRC-16) or ~2^-32 (CRC-32C) each.
  EXPECT_LE(o.accepted, max_collisions());
  EXPECT_GT(parser.counters().crc_errors + parser.counters().framing_errors, 30000u);
}

TEST_P(FrameParserStressTest, FatigueRunWithASlowReaderLosesNothing) {
  Rng rng(5);
  const std::vector<Message> samples = testing::SampleMessages();
  Bytes stream;
  std::vector<Bytes> frames;
  for (int i = 0; i < 2048; ++i) {
    frames.push_back(RandomFrame(rng, samples, version()));
    stream.insert(stream.end(), frames.back().begin(), frames.back().end());
  }
  FrameParser parser(version());
  std::size_t pos = 0, got = 0;
  while (pos < stream.size()) {
    const std::size_t n = std::min<std::size_t>(stream.size() - pos, 1 + rng.UniformIndex(3));
    parser.Feed(std::span(stream).subspan(pos, n));
    pos += n;
    while (std::optional<Frame> f = parser.Next()) {
      ASSERT_LT(got, frames.size());
      EXPECT_EQ(EncodeFrame(f->header, f->payload()), frames[got]);
      ++got;
    }
  }
  EXPECT_EQ(got, frames.size());
}

INSTANTIATE_TEST_SUITE_P(BothChecks, FrameParserStressTest, ::testing::Values(2, 1),
                         [](const ::testing::TestParamInfo<std::uint8_t>& info) {
                           return info.param == 1 ? std::string("Crc16Version1")
                                                  : std::string("Crc32cVersion2");
                         });

}  // namespace
}  // namespace nxtmap::protocol
