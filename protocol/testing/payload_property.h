#pragma once
// The property the stress test and both fuzz targets check of a payload that decodes
// (protocol/README.md section 8.4, "Growth"; test use only): the message re-encodes to the
// payload's known fields, that is to its first bytes (or, for version 1's HELLO and ERROR,
// to the whole payload in version 1's layout; for a SWEEP_READINGS of 17-byte records or a
// READING of 19 bytes, 2.0's layouts, to minor 0's encoding), unless a SWEEP_READINGS
// carries records longer than 2.1's (the re-encoding then has 21-byte records); and the
// re-encoding decodes to the same message.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "protocol/codec.h"

namespace nxtmap::protocol::testing {

// True when `payload` does not decode as `type`, or decodes and has the property above.
inline bool DecodedPayloadReencodes(MessageType type, std::span<const std::uint8_t> payload) {
  Result<Message> message = Decode(type, payload);
  if (!message.ok()) return true;
  std::vector<std::uint8_t> encoded = Encode(*message);
  const bool v20_sweep = type == MessageType::kSweepReadings && payload.size() >= 6 &&
                         payload[5] == kReadingRecordSizeV20;
  const bool v20_reading = type == MessageType::kReading && payload.size() == 2 + kReadingRecordSizeV20;
  if (v20_sweep || v20_reading) encoded = Encode(*message, 0);
  if (encoded.size() > payload.size()) {
    // Only version 1's HELLO and ERROR decode from fewer bytes than 2.0 writes.
    if (type != MessageType::kHello && type != MessageType::kError) return false;
    encoded = EncodeV1(*message);
    if (encoded.size() != payload.size()) return false;
  }
  const bool longer_records = type == MessageType::kSweepReadings && payload.size() >= 6 &&
                              payload[5] > kReadingRecordSize;
  if (!longer_records && !std::equal(encoded.begin(), encoded.end(), payload.begin())) {
    return false;
  }
  Result<Message> again = Decode(type, encoded);
  return again.ok() && *again == *message;
}

}  // namespace nxtmap::protocol::testing
