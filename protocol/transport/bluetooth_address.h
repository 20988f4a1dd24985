#pragma once
// A Bluetooth device address (BD_ADDR), as written "00:16:53:0A:0B:0C". Parsed here so that
// endpoint URIs can be checked without BlueZ; rfcomm_stream.cpp turns it into sockaddr_rc.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "common/result.h"

namespace nxtmap::transport {

struct BluetoothAddress {
  // In written order: "00:16:53:0A:0B:0C" gives bytes[0] == 0x00, bytes[5] == 0x0C.
  std::array<std::uint8_t, 6> bytes{};

  // Upper-case, colon-separated: "00:16:53:0A:0B:0C".
  std::string ToString() const;

  // BlueZ's bdaddr_t byte order (least significant byte first), as str2ba() fills it.
  std::array<std::uint8_t, 6> ToBdaddr() const;

  bool operator==(const BluetoothAddress&) const = default;
};

// Six pairs of hex digits (either case) separated by ':'; anything else is a
// kInvalidArgument naming the text and the expected form.
Result<BluetoothAddress> ParseBluetoothAddress(std::string_view text);

}  // namespace nxtmap::transport
