#include "protocol/transport/bluetooth_address.h"

#include <algorithm>
#include <cstdio>

namespace nxtmap::transport {
namespace {

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string BluetoothAddress::ToString() const {
  char text[18];
  std::snprintf(text, sizeof text, "%02X:%02X:%02X:%02X:%02X:%02X", bytes[0], bytes[1],
                bytes[2], bytes[3], bytes[4], bytes[5]);
  return text;
}

std::array<std::uint8_t, 6> BluetoothAddress::ToBdaddr() const {
  std::array<std::uint8_t, 6> reversed = bytes;
  std::reverse(reversed.begin(), reversed.end());
  return reversed;
}

Result<BluetoothAddress> ParseBluetoothAddress(std::string_view text) {
  // "AA:BB:CC:DD:EE:FF" is exactly 17 characters: 6 pairs and 5 colons.
  constexpr std::size_t kTextLength = 17;
  const auto bad = [&] {
    return MakeError(ErrorCode::kInvalidArgument,
                     "bad Bluetooth address '" + std::string(text) +
                         "' (expected six hex pairs like 00:16:53:0A:0B:0C)");
  };
  if (text.size() != kTextLength) return bad();
  BluetoothAddress address;
  for (std::size_t i = 0; i < address.bytes.size(); ++i) {
    const std::size_t at = i * 3;
    const int hi = HexValue(text[at]);
    const int lo = HexValue(text[at + 1]);
    if (hi < 0 || lo < 0) return bad();
    if (i + 1 < address.bytes.size() && text[at + 2] != ':') return bad();
    address.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return address;
}

}  // namespace nxtmap::transport
