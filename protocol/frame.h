#pragma once
// One frame of the nxtmap link (protocol/README.md, "Frame layout"):
//   0x00 | COBS( ver | type | seq | ack | flags | payload[0..48] | check LE ) | 0x00
// The check is CRC-32C (4 bytes) in major version 2 and later; a frame whose version byte
// is 1 carries version 1's CRC-16 (2 bytes), so that a peer of version 1 can still be read
// and refused (README "Handshake and version refusal").
// FrameHeader is the five header bytes as they are on the wire; EncodeFrame builds the
// complete frame, delimiters included.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "protocol/cobs.h"
#include "protocol/messages.h"

namespace nxtmap::protocol {

inline constexpr std::size_t kHeaderSize = 5;
inline constexpr std::size_t kCrcSize = 4;        // CRC-32C, major version 2 on
inline constexpr std::size_t kCrc16Size = 2;      // major version 1
inline constexpr std::size_t kMaxPayloadSize = 48;
// Header + payload + check before COBS, and after it (without the two delimiters).
inline constexpr std::size_t kMaxRawFrameSize = kHeaderSize + kMaxPayloadSize + kCrcSize;  // 57
inline constexpr std::size_t kMaxStuffedFrameSize = CobsMaxEncodedSize(kMaxRawFrameSize);  // 58
inline constexpr std::size_t kMaxEncodedFrameSize = kMaxStuffedFrameSize + 2;  // 60 <= 64

// The size of the check a frame of major version `version` carries.
constexpr std::size_t CheckSize(std::uint8_t version) { return version == 1 ? kCrc16Size : kCrcSize; }
inline constexpr std::uint8_t kDelimiter = 0x00;

// Header flag bits.
inline constexpr std::uint8_t kFlagAckRequested = 0x01;  // reliable: acknowledge this frame
inline constexpr std::uint8_t kFlagRetransmit = 0x02;    // a repeat of an earlier send
inline constexpr std::uint8_t kFlagHasAck = 0x04;        // `ack` acknowledges a peer frame
inline constexpr std::uint8_t kFlagReservedMask = 0x08;  // must be 0: the frame is dropped
inline constexpr std::uint8_t kFlagCompatMask = 0xF0;    // ignored by receivers, sent as 0
// Compatible (2.0): the sender received a damaged frame (a CRC or framing error) since its
// last frame; a peer with a reliable frame in flight resends it at once, as that frame, or
// its acknowledgement, may have been the damaged one (README "Flags").
inline constexpr std::uint8_t kFlagDamageSeen = 0x10;

struct FrameHeader {
  std::uint8_t version = kProtocolMajor;
  std::uint8_t type = 0;  // a MessageType value; unknown values are passed on
  std::uint8_t seq = 0;
  std::uint8_t ack = 0;
  std::uint8_t flags = 0;

  bool ack_requested() const { return (flags & kFlagAckRequested) != 0; }
  bool retransmit() const { return (flags & kFlagRetransmit) != 0; }
  bool has_ack() const { return (flags & kFlagHasAck) != 0; }
  friend bool operator==(const FrameHeader&, const FrameHeader&) = default;
};

// A decoded frame: header and payload, no allocation.
struct Frame {
  FrameHeader header;
  std::array<std::uint8_t, kMaxPayloadSize> payload_bytes{};
  std::size_t payload_size = 0;

  std::span<const std::uint8_t> payload() const { return {payload_bytes.data(), payload_size}; }
};

// Frames of these types are accepted whatever their version byte, and their payload
// layouts never change, so a peer of another major version can be refused with a clear
// error (README "Handshake and version refusal").
bool IsVersionIndependent(std::uint8_t type);

// Writes the complete frame (both delimiters included) into `out`, which must hold
// kMaxEncodedFrameSize bytes; `payload` must be at most kMaxPayloadSize (both checked).
// Returns the number of bytes written.
std::size_t EncodeFrame(const FrameHeader& header, std::span<const std::uint8_t> payload,
                        std::span<std::uint8_t> out);

// The same, returned as a vector.
std::vector<std::uint8_t> EncodeFrame(const FrameHeader& header,
                                      std::span<const std::uint8_t> payload);

}  // namespace nxtmap::protocol
