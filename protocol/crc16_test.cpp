#include "protocol/crc16.h"

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

namespace nxtmap::protocol {
namespace {

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

TEST(Crc16Test, CheckValueIsCcittFalse) {
  EXPECT_EQ(Crc16(Bytes("123456789")), 0x29B1);
  EXPECT_EQ(kCrc16Check, 0x29B1);
}

TEST(Crc16Test, EmptyInputIsTheInitialValue) { EXPECT_EQ(Crc16({}), 0xFFFF); }

TEST(Crc16Test, UpdateInPiecesEqualsWhole) {
  const std::vector<std::uint8_t> all = Bytes("123456789");
  const std::uint16_t part = Crc16Update(kCrc16Init, std::span(all).first(4));
  EXPECT_EQ(Crc16Update(part, std::span(all).subspan(4)), 0x29B1);
}

TEST(Crc16Test, KnownSingleBytes) {
  // Reference values of CRC-16/CCITT-FALSE (reveng catalogue parameters).
  EXPECT_EQ(Crc16(std::vector<std::uint8_t>{0x00}), 0xE1F0);
  EXPECT_EQ(Crc16(Bytes("A")), 0xB915);
}

}  // namespace
}  // namespace nxtmap::protocol
