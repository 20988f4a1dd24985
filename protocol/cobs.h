#pragma once
// Consistent Overhead Byte Stuffing (Cheshire and Baker, 1999): rewrites a block so that
// it contains no 0x00, at a cost of one byte per 254, so 0x00 can delimit frames and a
// receiver resynchronises at the next 0x00 whatever came before (protocol/README.md,
// "COBS and CRC"). Both functions write into a caller's buffer: no allocation.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace nxtmap::protocol {

// The largest encoding of `n` bytes.
constexpr std::size_t CobsMaxEncodedSize(std::size_t n) { return n + n / 254 + 1; }

// Encodes `in` into `out` (which must hold CobsMaxEncodedSize(in.size()) bytes; checked).
// Returns the encoded length. The output contains no 0x00 and no delimiter.
std::size_t CobsEncode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out);

// Decodes `in` (one frame without its delimiters) into `out`. nullopt when `in` is not a
// valid encoding (a 0x00 inside, a code byte running past the end) or `out` is too small.
std::optional<std::size_t> CobsDecode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out);

}  // namespace nxtmap::protocol
