#pragma once
// A Bluetooth RFCOMM socket as a ByteStream (BlueZ, through asio's generic stream protocol;
// docs/protocol.md section 2.2). Pairing and the PIN are set up outside, with bluetoothctl.

#include <memory>

#include "common/byte_stream.h"
#include "common/result.h"
#include "protocol/transport/bluetooth_address.h"

namespace nxtmap::transport {

// The message when the kernel has no Bluetooth socket family (containers, CI runners).
inline constexpr const char* kNoBluetoothMessage =
    "Bluetooth RFCOMM is not available on this machine (kernel has no AF_BLUETOOTH)";

// Connects to `address` on RFCOMM `channel` (1..30; the NXT listens on 1) within `timeout`.
// Errors: kUnsupported with kNoBluetoothMessage when socket(AF_BLUETOOTH) fails with
// EAFNOSUPPORT; kInvalidArgument for a channel out of range; kTimeout when the device did
// not answer in time; kIo naming the cause otherwise (host down, refused, no adapter).
// The stream is described as "rfcomm://AA:BB:CC:DD:EE:FF/CHANNEL".
Result<std::unique_ptr<ByteStream>> ConnectRfcomm(const BluetoothAddress& address,
                                                  unsigned channel, Duration timeout);

}  // namespace nxtmap::transport
