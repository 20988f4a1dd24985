#include "protocol/frame.h"

#include "common/check.h"
#include "protocol/crc16.h"
#include "protocol/crc32c.h"

namespace nxtmap::protocol {

bool IsVersionIndependent(std::uint8_t type) {
  return type == static_cast<std::uint8_t>(MessageType::kHello) ||
         type == static_cast<std::uint8_t>(MessageType::kAck) ||
         type == static_cast<std::uint8_t>(MessageType::kError);
}

std::size_t EncodeFrame(const FrameHeader& header, std::span<const std::uint8_t> payload,
                        std::span<std::uint8_t> out) {
  NXTMAP_CHECK(payload.size() <= kMaxPayloadSize, "frame payload over kMaxPayloadSize bytes");
  NXTMAP_CHECK(out.size() >= kMaxEncodedFrameSize, "frame output buffer too small");
  std::array<std::uint8_t, kMaxRawFrameSize> raw{};
  raw[0] = header.version;
  raw[1] = header.type;
  raw[2] = header.seq;
  raw[3] = header.ack;
  raw[4] = header.flags;
  std::size_t n = kHeaderSize;
  for (const std::uint8_t b : payload) raw[n++] = b;
  const std::uint32_t check =
      header.version == 1 ? Crc16({raw.data(), n}) : Crc32c({raw.data(), n});
  for (std::size_t i = 0; i < CheckSize(header.version); ++i) {
    raw[n++] = static_cast<std::uint8_t>((check >> (8 * i)) & 0xFF);
  }

  out[0] = kDelimiter;
  const std::size_t stuffed = CobsEncode({raw.data(), n}, out.subspan(1, kMaxStuffedFrameSize));
  out[1 + stuffed] = kDelimiter;
  return stuffed + 2;
}

std::vector<std::uint8_t> EncodeFrame(const FrameHeader& header,
                                      std::span<const std::uint8_t> payload) {
  std::array<std::uint8_t, kMaxEncodedFrameSize> buffer{};
  const std::size_t n = EncodeFrame(header, payload, buffer);
  return {buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n)};
}

}  // namespace nxtmap::protocol
