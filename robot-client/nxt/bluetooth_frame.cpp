#include "robot-client/nxt/bluetooth_frame.h"

#include "common/check.h"

namespace nxtmap::nxt {

std::vector<std::uint8_t> FrameBluetooth(std::span<const std::uint8_t> telegram) {
  NXTMAP_CHECK(telegram.size() <= 0xFFFF, "telegram longer than a Bluetooth frame can carry");
  std::vector<std::uint8_t> frame;
  frame.reserve(kBluetoothLengthBytes + telegram.size());
  frame.push_back(static_cast<std::uint8_t>(telegram.size() & 0xFF));
  frame.push_back(static_cast<std::uint8_t>(telegram.size() >> 8));
  frame.insert(frame.end(), telegram.begin(), telegram.end());
  return frame;
}

void BluetoothFrameParser::Feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<std::vector<std::uint8_t>> BluetoothFrameParser::Next() {
  while (buffer_.size() >= kBluetoothLengthBytes) {
    const std::size_t length =
        static_cast<std::size_t>(buffer_[0]) | (static_cast<std::size_t>(buffer_[1]) << 8);
    if (buffer_.size() < kBluetoothLengthBytes + length) return std::nullopt;
    const auto begin = buffer_.begin() + kBluetoothLengthBytes;
    const auto end = begin + static_cast<std::ptrdiff_t>(length);
    std::vector<std::uint8_t> telegram(begin, end);
    buffer_.erase(buffer_.begin(), end);
    if (!telegram.empty()) return telegram;
  }
  return std::nullopt;
}

}  // namespace nxtmap::nxt
