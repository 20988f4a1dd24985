// Checks the test vectors of protocol/README.md against the implementation: the README is
// read at run time (NXTMAP_SOURCE_DIR, set by ctest), so spec and code cannot drift apart.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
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

std::map<std::string, SpecVector> ReadVectors(const std::string& readme) {
  std::map<std::string, SpecVector> out;
  const std::regex line(
      R"(^vector ([A-Z_]+) seq=([0-9a-f]{2}) ack=([0-9a-f]{2}) flags=([0-9a-f]{2}): ((?:[0-9a-f]{2} ?)+)$)");
  std::istringstream lines(readme);
  std::string l;
  while (std::getline(lines, l)) {
    std::smatch m;
    if (!std::regex_match(l, m, line)) {
      EXPECT_NE(l.rfind("vector ", 0), 0u) << "malformed vector line: " << l;
      continue;
    }
    SpecVector v;
    v.header.seq = static_cast<std::uint8_t>(std::stoul(m[2], nullptr, 16));
    v.header.ack = static_cast<std::uint8_t>(std::stoul(m[3], nullptr, 16));
    v.header.flags = static_cast<std::uint8_t>(std::stoul(m[4], nullptr, 16));
    std::istringstream hex(m[5]);
    std::string byte;
    while (hex >> byte) v.frame.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
    EXPECT_TRUE(out.emplace(m[1], v).second) << "two vectors for " << m[1];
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
  EXPECT_NE(readme.find("version 1.0"), std::string::npos);
  EXPECT_EQ(kProtocolMajor, 1);
  EXPECT_EQ(kProtocolMinor, 0);
}

}  // namespace
}  // namespace nxtmap::protocol
