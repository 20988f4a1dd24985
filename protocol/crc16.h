#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final xor): the frame
// check of the nxtmap link (protocol/README.md, "COBS and CRC"). Its check value, the CRC of the
// ASCII bytes "123456789", is 0x29B1.

#include <cstdint>
#include <span>

namespace nxtmap::protocol {

inline constexpr std::uint16_t kCrc16Init = 0xFFFF;
inline constexpr std::uint16_t kCrc16Check = 0x29B1;

// Continues a CRC over `bytes` from `crc` (kCrc16Init for a fresh one).
std::uint16_t Crc16Update(std::uint16_t crc, std::span<const std::uint8_t> bytes);

inline std::uint16_t Crc16(std::span<const std::uint8_t> bytes) {
  return Crc16Update(kCrc16Init, bytes);
}

}  // namespace nxtmap::protocol
