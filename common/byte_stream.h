#pragma once
// A bidirectional byte stream with timeouts: what a transport provides and what the
// protocol's connection and the NXT driver read and write. Implementations: TCP, serial
// (including /dev/rfcommN), Bluetooth RFCOMM sockets (protocol/transport/), and
// in-memory pipes for tests (common/memory_stream.h). Never blocks past its timeout.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "common/clock.h"
#include "common/result.h"

namespace nxtmap {

class ByteStream {
 public:
  virtual ~ByteStream() = default;

  // Reads at least one byte and at most out.size(), waiting up to `timeout`.
  // Returns the number read; 0 means the timeout passed with nothing to read (not an
  // error). A peer that went away is ErrorCode::kDisconnected.
  virtual Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) = 0;

  // Writes all of `bytes` (one write call where the OS allows, so a frame is not split by
  // the sender), or fails with kTimeout / kDisconnected / kIo.
  virtual Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) = 0;

  virtual void Close() = 0;
  virtual bool IsOpen() const = 0;

  // A human-readable name of the peer, e.g. "tcp://127.0.0.1:4711".
  virtual std::string Describe() const = 0;
};

}  // namespace nxtmap
