#include "protocol/crc32c.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace nxtmap::protocol {
namespace {

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

TEST(Crc32cTest, CheckValueIsCastagnoli) {
  EXPECT_EQ(Crc32c(Bytes("123456789")), 0xE3069283u);
  EXPECT_EQ(kCrc32cCheck, 0xE3069283u);
}

TEST(Crc32cTest, EmptyInputIsZero) { EXPECT_EQ(Crc32c({}), 0u); }

// The iSCSI vectors of RFC 3720, appendix B.4.
TEST(Crc32cTest, Rfc3720Vectors) {
  EXPECT_EQ(Crc32c(std::vector<std::uint8_t>(32, 0x00)), 0x8A9136AAu);
  EXPECT_EQ(Crc32c(std::vector<std::uint8_t>(32, 0xFF)), 0x62A8AB43u);
  std::vector<std::uint8_t> up, down;
  for (int i = 0; i < 32; ++i) {
    up.push_back(static_cast<std::uint8_t>(i));
    down.push_back(static_cast<std::uint8_t>(31 - i));
  }
  EXPECT_EQ(Crc32c(up), 0x46DD794Eu);
  EXPECT_EQ(Crc32c(down), 0x113FDB5Cu);
}

// The table-driven CRC against the bitwise definition of protocol/README.md.
TEST(Crc32cTest, AgreesWithTheBitwiseDefinition) {
  std::vector<std::uint8_t> bytes;
  for (int n = 0; n < 300; ++n) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const std::uint8_t b : bytes) {
      crc ^= b;
      for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ ((crc & 1u) ? 0x82F63B78u : 0u);
    }
    ASSERT_EQ(Crc32c(bytes), crc ^ 0xFFFFFFFFu) << n << " bytes";
    bytes.push_back(static_cast<std::uint8_t>(n * 37 + 11));
  }
}

}  // namespace
}  // namespace nxtmap::protocol
