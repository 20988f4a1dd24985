// Checks the test vectors of protocol/README.md against the implementation: the README is
// read at run time (NXTMAP_SOURCE_DIR, set by ctest), so spec and code cannot drift apart.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string ReadReadme() {
  const char* dir = std::getenv("NXTMAP_SOURCE_DIR");
  const std::string root = dir ? dir : NXTMAP_SOURCE_DIR_FALLBACK;
  std::ifstream in(root + "/protocol/README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct SpecVector {
  FrameHeader header;  // version and type filled in from the name
  Bytes frame;
};

// A two-digit lower-case hex byte, or nullopt.
std::optional<std::uint8_t> HexByte(const std::string& s) {
  if (s.size() != 2) return std::nullopt;
  int value = 0;
  for (const char c : s) {
    int digit = 0;
    if (c >= '0' && c <= '9') digit = c - '0';
    else if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    else return std::nullopt;
    value = value * 16 + digit;
  }
  return static_cast<std::uint8_t>(value);
}

// A "key=xx" token (with an optional trailing ':'), or nullopt.
std::optional<std::uint8_t> Field(const std::string& token, const std::string& key) {
  std::string t = token;
  if (!t.empty() && t.back() == ':') t.pop_back();
  if (t.rfind(key + "=", 0) != 0) return std::nullopt;
  return HexByte(t.substr(key.size() + 1));
}

// Lines "vector NAME seq=xx ack=xx flags=xx: 00 .. 00" (std::regex is avoided: libstdc++'s
// trips -Wmaybe-uninitialized under the sanitizer preset).
std::map<std::string, SpecVector> ReadVectors(const std::string& readme) {
  std::map<std::string, SpecVector> out;
  std::istringstream lines(readme);
  std::string l;
  while (std::getline(lines, l)) {
    if (l.rfind("vector ", 0) != 0) continue;
    std::istringstream tokens(l);
    std::string word, name, seq, ack, flags;
    tokens >> word >> name >> seq >> ack >> flags;
    SpecVector v;
    const std::optional<std::uint8_t> s = Field(seq, "seq"), a = Field(ack, "ack"),
                                      f = Field(flags, "flags");
    const bool ok = s && a && f && flags.back() == ':';
    EXPECT_TRUE(ok) << "malformed vector line: " << l;
    if (!ok) continue;
    v.header.seq = *s;
    v.header.ack = *a;
    v.header.flags = *f;
    std::string hex;
    while (tokens >> hex) {
      const std::optional<std::uint8_t> b = HexByte(hex);
      EXPECT_TRUE(b.has_value()) << "bad byte '" << hex << "' in: " << l;
      if (b) v.frame.push_back(*b);
    }
    EXPECT_TRUE(out.emplace(name, v).second) << "two vectors for " << name;
  }
  return out;
}

TEST(SpecVectorsTest, EveryMessageTypeHasAVectorAndItMatches) {
  const std::string readme = ReadReadme();
  ASSERT_FALSE(readme.empty()) << "protocol/README.md not found";
  const std::map<std::string, SpecVector> vectors = ReadVectors(readme);
  EXPECT_EQ(vectors.size(), std::variant_size_v<Message>);
  for (const Message& m : testing::SampleMessages()) {
    const MessageType type = TypeOf(m);
    const auto it = vectors.find(ToString(type));
    ASSERT_NE(it, vectors.end()) << "no README vector for " << ToString(type);
    FrameHeader header = it->second.header;
    header.version = kProtocolMajor;
    header.type = static_cast<std::uint8_t>(type);
    EXPECT_EQ(header.ack_requested(), IsReliable(type)) << ToString(type);
    EXPECT_EQ(EncodeFrame(header, Encode(m)), it->second.frame) << ToString(type);

    FrameParser parser;
    parser.Feed(it->second.frame);
    const std::optional<Frame> frame = parser.Next();
    ASSERT_TRUE(frame.has_value()) << ToString(type);
    EXPECT_EQ(frame->header, header);
    Result<Message> decoded = Decode(type, frame->payload());
    ASSERT_TRUE(decoded.ok()) << ToString(type) << ": " << decoded.error().ToString();
    EXPECT_TRUE(*decoded == m) << ToString(type);
    EXPECT_FALSE(parser.Next());
  }
}

TEST(SpecVectorsTest, ReadmeStatesThePinnedConstants) {
  const std::string readme = ReadReadme();
  EXPECT_NE(readme.find("**0x29B1**"), std::string::npos);
  EXPECT_EQ(kCrc16Check, 0x29B1);
  EXPECT_NE(readme.find("**58 bytes**"), std::string::npos);
  EXPECT_EQ(kMaxEncodedFrameSize, 58u);
  EXPECT_NE(readme.find("version 1.1"), std::string::npos);
  EXPECT_EQ(kProtocolMajor, 1);
  EXPECT_EQ(kProtocolMinor, 1);
}

}  // namespace
}  // namespace nxtmap::protocol
