// Checks the test vectors of protocol/README.md against the implementation: the README is
// read at run time (NXTMAP_SOURCE_DIR, set by ctest), so spec and code cannot drift apart.
// Every vector is encoded from its sample message and must give the README's bytes, and
// the README's bytes must parse and decode back to the sample.

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "protocol/codec.h"
#include "protocol/crc16.h"
#include "protocol/crc32c.h"
#include "protocol/frame.h"
#include "protocol/frame_parser.h"
#include "protocol/test_messages.h"
#include "protocol/testing/readme.h"

namespace nxtmap::protocol {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct SpecVector {
  FrameHeader header;  // type filled in from the name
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

// Lines "vector NAME ver=xx seq=xx ack=xx flags=xx: 00 .. 00" (std::regex is avoided:
// libstdc++'s trips -Wmaybe-uninitialized under the sanitizer preset).
std::map<std::string, SpecVector> ReadVectors(const std::string& readme) {
  std::map<std::string, SpecVector> out;
  std::istringstream lines(readme);
  std::string l;
  while (std::getline(lines, l)) {
    if (l.rfind("vector ", 0) != 0) continue;
    std::istringstream tokens(l);
    std::string word, name, ver, seq, ack, flags;
    tokens >> word >> name >> ver >> seq >> ack >> flags;
    SpecVector v;
    const std::optional<std::uint8_t> r = Field(ver, "ver"), s = Field(seq, "seq"),
                                      a = Field(ack, "ack"), f = Field(flags, "flags");
    const bool ok = r && s && a && f && flags.back() == ':';
    EXPECT_TRUE(ok) << "malformed vector line: " << l;
    if (!ok) continue;
    v.header.version = *r;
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

// Checks one vector: `payload` (the sample's encoding) framed with the README's header
// gives the README's bytes, and those bytes come back through a 2.0 receiver's parser
// and decoder as `message`.
void CheckVector(const std::map<std::string, SpecVector>& vectors, const std::string& name,
                 std::uint8_t version, const Message& message, const Bytes& payload) {
  const MessageType type = TypeOf(message);
  const auto it = vectors.find(name);
  ASSERT_NE(it, vectors.end()) << "no README vector for " << name;
  FrameHeader header = it->second.header;
  EXPECT_EQ(header.version, version) << name;
  header.type = static_cast<std::uint8_t>(type);
  EXPECT_EQ(header.ack_requested(), IsReliable(type)) << name;
  EXPECT_EQ(EncodeFrame(header, payload), it->second.frame) << name;

  FrameParser parser;
  parser.Feed(it->second.frame);
  const std::optional<Frame> frame = parser.Next();
  ASSERT_TRUE(frame.has_value()) << name;
  EXPECT_EQ(frame->header, header) << name;
  Result<Message> decoded = Decode(type, frame->payload());
  ASSERT_TRUE(decoded.ok()) << name << ": " << decoded.error().ToString();
  EXPECT_TRUE(*decoded == message) << name;
  EXPECT_FALSE(parser.Next());
}

TEST(SpecVectorsTest, EveryMessageTypeHasAVectorAndItMatches) {
  const std::string readme = testing::ReadProtocolReadme();
  ASSERT_FALSE(readme.empty()) << "protocol/README.md not found";
  const std::map<std::string, SpecVector> vectors = ReadVectors(readme);
  EXPECT_EQ(vectors.size(), std::variant_size_v<Message> + 3);  // + the version refusal
  for (const Message& m : testing::SampleMessages()) {
    CheckVector(vectors, ToString(TypeOf(m)), kProtocolMajor, m, Encode(m));
  }
}

TEST(SpecVectorsTest, TheVersionRefusalVectorsAreVersion1Frames) {
  const std::map<std::string, SpecVector> vectors = ReadVectors(testing::ReadProtocolReadme());
  const Hello hello = testing::SampleV1Hello();
  const ErrorMessage refusal = testing::SampleV1Refusal();
  CheckVector(vectors, "V1_HELLO", 1, hello, EncodeV1(hello));
  CheckVector(vectors, "V1_ACK", 1, Ack{}, EncodeV1(Ack{}));
  CheckVector(vectors, "V1_ERROR", 1, refusal, EncodeV1(refusal));
  // A 1.x receiver reads them with its own check and version byte.
  for (const char* name : {"V1_HELLO", "V1_ACK", "V1_ERROR"}) {
    FrameParser old(1);
    old.Feed(vectors.at(name).frame);
    EXPECT_TRUE(old.Next().has_value()) << name;
  }
}

TEST(SpecVectorsTest, ReadmeStatesThePinnedConstants) {
  const std::string readme = testing::ReadProtocolReadme();
  EXPECT_NE(readme.find("**0xE3069283**"), std::string::npos);
  EXPECT_EQ(kCrc32cCheck, 0xE3069283u);
  EXPECT_NE(readme.find("**0x29B1**"), std::string::npos);
  EXPECT_EQ(kCrc16Check, 0x29B1);
  EXPECT_NE(readme.find("**60 bytes**"), std::string::npos);
  EXPECT_EQ(kMaxEncodedFrameSize, 60u);
  EXPECT_NE(readme.find("**21 bytes** (2.0's were 17"), std::string::npos);
  EXPECT_EQ(kReadingRecordSize, 21u);
  EXPECT_EQ(kReadingRecordSizeV20, 17u);
  EXPECT_NE(readme.find("# The nxtmap link protocol, version 2.2"), std::string::npos);
  EXPECT_NE(readme.find("schema nxtmap 2.2\n"), std::string::npos);
  EXPECT_EQ(kProtocolMajor, 2);
  EXPECT_EQ(kProtocolMinor, 2);
}

}  // namespace
}  // namespace nxtmap::protocol
