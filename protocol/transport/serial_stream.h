#pragma once
// A serial device as a ByteStream: a USB or on-board UART, a Bluetooth /dev/rfcommN bound
// with BlueZ, or a pseudo-terminal. Raw 8N1, no flow control (docs/protocol.md section 2.1).

#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::transport {

// Opens `device` (an absolute path) without waiting and sets `baud` (a standard rate, see
// IsStandardBaud), 8 data bits, no parity, one stop bit, no flow control, raw mode.
// Errors: kNotFound when the device does not exist; kInvalidArgument for a rate the device
// refuses; kIo naming the cause otherwise (permission denied: join group 'dialout';
// not a serial device). The stream is described as "serial:///dev/ttyX?baud=N".
// A line whose other side hangs up (EOF, EIO) reads as kDisconnected.
Result<std::unique_ptr<ByteStream>> OpenSerial(const std::string& device, unsigned baud);

}  // namespace nxtmap::transport
