#include "protocol/cobs.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/rng.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes Encode(const Bytes& in) {
  Bytes out(CobsMaxEncodedSize(in.size()));
  out.resize(CobsEncode(in, out));
  return out;
}

std::optional<Bytes> Decode(const Bytes& in) {
  Bytes out(in.size());
  const std::optional<std::size_t> n = CobsDecode(in, out);
  if (!n) return std::nullopt;
  out.resize(*n);
  return out;
}

Bytes Range(int first, int last) {  // first..last inclusive
  Bytes b;
  for (int v = first; v <= last; ++v) b.push_back(static_cast<std::uint8_t>(v));
  return b;
}

Bytes Concat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct Vector {
  Bytes raw, stuffed;
};

// The canonical examples of Cheshire and Baker's COBS (as listed on Wikipedia's "Consistent
// Overhead Byte Stuffing"), without the trailing delimiter.
std::vector<Vector> CanonicalVectors() {
  return {
      {{}, {0x01}},
      {{0x00}, {0x01, 0x01}},
      {{0x00, 0x00}, {0x01, 0x01, 0x01}},
      {{0x00, 0x11, 0x00}, {0x01, 0x02, 0x11, 0x01}},
      {{0x11, 0x22, 0x00, 0x33}, {0x03, 0x11, 0x22, 0x02, 0x33}},
      {{0x11, 0x22, 0x33, 0x44}, {0x05, 0x11, 0x22, 0x33, 0x44}},
      {{0x11, 0x00, 0x00, 0x00}, {0x02, 0x11, 0x01, 0x01, 0x01}},
      {Range(0x01, 0xFE), Concat({0xFF}, Range(0x01, 0xFE))},
      {Range(0x00, 0xFE), Concat({0x01, 0xFF}, Range(0x01, 0xFE))},
      {Range(0x01, 0xFF), Concat(Concat({0xFF}, Range(0x01, 0xFE)), {0x02, 0xFF})},
      {Concat(Range(0x02, 0xFF), {0x00}), Concat(Concat({0xFF}, Range(0x02, 0xFF)), {0x01, 0x01})},
      {Concat(Range(0x03, 0xFF), {0x00, 0x01}),
       Concat(Concat({0xFE}, Range(0x03, 0xFF)), {0x02, 0x01})},
  };
}

TEST(CobsTest, CanonicalVectors) {
  for (const Vector& v : CanonicalVectors()) {
    EXPECT_EQ(Encode(v.raw), v.stuffed) << "raw size " << v.raw.size();
    EXPECT_EQ(Decode(v.stuffed), v.raw) << "raw size " << v.raw.size();
  }
}

TEST(CobsTest, RandomRoundTripHasNoZeroAndBoundedOverhead) {
  Rng rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    Bytes raw(rng.UniformIndex(600));
    for (auto& b : raw) b = rng.Bernoulli(0.3) ? 0 : static_cast<std::uint8_t>(rng());
    const Bytes stuffed = Encode(raw);
    EXPECT_LE(stuffed.size(), CobsMaxEncodedSize(raw.size()));
    for (const std::uint8_t b : stuffed) ASSERT_NE(b, 0);
    EXPECT_EQ(Decode(stuffed), raw);
  }
}

TEST(CobsTest, InvalidEncodingsAreRefused) {
  EXPECT_FALSE(Decode({0x00}));              // a zero inside
  EXPECT_FALSE(Decode({0x03, 0x11}));        // the block runs past the end
  EXPECT_FALSE(Decode({0x02, 0x00}));        // a zero as data
  EXPECT_FALSE(Decode({0x05, 0x11, 0x22}));  // short
}

TEST(CobsTest, DecodeRefusesTooSmallOutput) {
  const Bytes stuffed = {0x05, 0x11, 0x22, 0x33, 0x44};
  Bytes out(3);
  EXPECT_FALSE(CobsDecode(stuffed, out));
}

}  // namespace
}  // namespace nxtmap::protocol
