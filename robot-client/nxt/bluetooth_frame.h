#pragma once
// Bluetooth framing of NXT telegrams (docs/nxt.md §1.1): `LEN_LO LEN_HI telegram`, the 2-byte
// little-endian length counting the telegram only. Pure: no I/O. The parser takes bytes in
// any pieces (a frame can arrive one byte at a time) and hands out whole telegrams.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace nxtmap::nxt {

inline constexpr std::size_t kBluetoothLengthBytes = 2;

// The frame for `telegram`: its length (LE u16) followed by the telegram.
std::vector<std::uint8_t> FrameBluetooth(std::span<const std::uint8_t> telegram);

class BluetoothFrameParser {
 public:
  void Feed(std::span<const std::uint8_t> bytes);
  // The next whole telegram (without the length), or nullopt until one is complete.
  // A zero-length frame carries no telegram and is skipped.
  std::optional<std::vector<std::uint8_t>> Next();
  // Bytes received but not yet part of a whole frame.
  std::size_t buffered() const { return buffer_.size(); }
  void Clear() { buffer_.clear(); }

 private:
  std::vector<std::uint8_t> buffer_;
};

}  // namespace nxtmap::nxt
