#include "protocol/crc32c.h"

#include <array>

namespace nxtmap::protocol {
namespace {

constexpr std::uint32_t kPolynomialReflected = 0x82F63B78u;

// The 256-entry table (1 KiB), built at compile time from the bitwise definition:
// crc = (crc >> 1) ^ (crc & 1 ? polynomial : 0), eight times per byte.
constexpr std::array<std::uint32_t, 256> MakeTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t crc = i;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ ((crc & 1u) ? kPolynomialReflected : 0u);
    table[i] = crc;
  }
  return table;
}

constexpr std::array<std::uint32_t, 256> kTable = MakeTable();

}  // namespace

std::uint32_t Crc32c(std::span<const std::uint8_t> bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t b : bytes) crc = (crc >> 8) ^ kTable[(crc ^ b) & 0xFFu];
  return crc ^ 0xFFFFFFFFu;
}

}  // namespace nxtmap::protocol
