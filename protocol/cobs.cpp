#include "protocol/cobs.h"

#include "common/check.h"

namespace nxtmap::protocol {

std::size_t CobsEncode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  NXTMAP_CHECK(out.size() >= CobsMaxEncodedSize(in.size()), "COBS output buffer too small");
  std::size_t code_pos = 0;  // where the current block's code byte goes
  std::size_t write = 1;
  std::uint8_t code = 1;  // 1 + bytes in the current block
  for (std::size_t i = 0; i < in.size(); ++i) {
    const std::uint8_t b = in[i];
    if (b == 0) {
      out[code_pos] = code;
      code_pos = write++;
      code = 1;
      continue;
    }
    out[write++] = b;
    // A full block of 254 non-zero bytes has no implied zero after it; the canonical
    // encoding opens the next block only if input remains.
    if (++code == 0xFF && i + 1 < in.size()) {
      out[code_pos] = code;
      code_pos = write++;
      code = 1;
    }
  }
  out[code_pos] = code;
  return write;
}

std::optional<std::size_t> CobsDecode(std::span<const std::uint8_t> in,
                                      std::span<std::uint8_t> out) {
  std::size_t read = 0;
  std::size_t write = 0;
  while (read < in.size()) {
    const std::uint8_t code = in[read++];
    if (code == 0) return std::nullopt;
    const std::size_t run = code - 1u;
    if (read + run > in.size()) return std::nullopt;  // the block runs past the end
    if (write + run > out.size()) return std::nullopt;
    for (std::size_t i = 0; i < run; ++i) {
      const std::uint8_t b = in[read++];
      if (b == 0) return std::nullopt;
      out[write++] = b;
    }
    // A block shorter than 254 implies a zero after it, except at the very end.
    if (code != 0xFF && read < in.size()) {
      if (write >= out.size()) return std::nullopt;
      out[write++] = 0;
    }
  }
  return write;
}

}  // namespace nxtmap::protocol
