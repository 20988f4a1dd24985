// The integrity measurement on a few million frames (the figures of protocol/README.md
// section 2 come from nxtmap-frame-integrity on 10^7 and 10^8): at a byte error rate of
// 0.05 version 1's CRC-16 lets some damaged frames through (about 2 in a million frames
// sent), CRC-32C none.

#include "tools/frame_integrity/frame_integrity.h"

#include <gtest/gtest.h>

namespace nxtmap::integrity {
namespace {

IntegrityCounts Measure(std::uint8_t version, std::uint64_t frames) {
  IntegrityOptions options;
  options.version = version;
  options.frames = frames;
  // Seed 8: with protocol 2.1's frames (21-byte reading records) seed 7's three million
  // version-1 frames are one of the rare runs without a false accept (seeds 8-10: 6-8).
  options.seed = 8;
  return MeasureIntegrity(options);
}

void ExpectConsistent(const IntegrityCounts& c) {
  EXPECT_EQ(c.delivered, c.genuine + c.false_accepts);
  EXPECT_EQ(c.parser.ok, c.delivered);
  // Every undamaged frame arrives; most damaged ones are refused (at p = 0.05 most frames
  // of 10-60 bytes are damaged).
  EXPECT_GE(c.genuine, c.frames - c.damaged);
  EXPECT_GT(c.damaged, c.frames / 2);
  EXPECT_GT(c.parser.crc_errors, c.frames / 10);
  EXPECT_LE(c.false_decoded, c.false_accepts);
}

TEST(FrameIntegrityTest, Crc16LetsSomeDamagedFramesThrough) {
  // Three million frames: about 6 false accepts expected, none in only 0.2% of seeds.
  const IntegrityCounts c = Measure(1, 3'000'000);
  ExpectConsistent(c);
  EXPECT_GE(c.false_accepts, 1u);
  EXPECT_LE(c.false_accepts, 30u);
  EXPECT_EQ(c.false_version1, 0u);
}

TEST(FrameIntegrityTest, Crc32cLetsNoneThrough) {
  const IntegrityCounts c = Measure(2, 1'000'000);
  ExpectConsistent(c);
  EXPECT_EQ(c.false_accepts, 0u);
}

TEST(FrameIntegrityTest, TheResultDependsOnTheSeedAndThreadsOnly) {
  IntegrityOptions options;
  options.version = 1;
  options.frames = 20'000;
  options.threads = 2;
  const IntegrityCounts a = MeasureIntegrity(options);
  const IntegrityCounts b = MeasureIntegrity(options);
  EXPECT_EQ(a.delivered, b.delivered);
  EXPECT_EQ(a.damaged, b.damaged);
  EXPECT_EQ(a.parser, b.parser);
  options.byte_error_rate = 0;
  const IntegrityCounts clean = MeasureIntegrity(options);
  EXPECT_EQ(clean.damaged, 0u);
  EXPECT_EQ(clean.genuine, options.frames);
  EXPECT_EQ(clean.false_accepts, 0u);
}

}  // namespace
}  // namespace nxtmap::integrity
