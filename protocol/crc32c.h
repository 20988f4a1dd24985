#pragma once
// CRC-32C (Castagnoli: reflected polynomial 0x82F63B78, init 0xFFFFFFFF, final xor
// 0xFFFFFFFF): the frame check of protocol major version 2 (protocol/README.md, "COBS and
// CRC"). Its check value, the CRC of the ASCII bytes "123456789", is 0xE3069283. Chosen
// over CRC-16 because a 16-bit check lets about 1 in 65,536 damaged frames through, which a
// noisy Bluetooth link reaches within hours; CRC-32C's Hamming distance is 6 up to 5,243
// data bits (frames here are at most 57 bytes), and beyond that it passes about 1 in 4.3e9.

#include <cstdint>
#include <span>

namespace nxtmap::protocol {

inline constexpr std::uint32_t kCrc32cCheck = 0xE3069283u;

std::uint32_t Crc32c(std::span<const std::uint8_t> bytes);

}  // namespace nxtmap::protocol
