#pragma once
// Test-only helpers for transport_test: read loops, byte patterns and a stopwatch for the
// "ends within its timeout" bounds (bounds, not speed tests).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "common/byte_stream.h"

namespace nxtmap::transport::testing {

// Every byte value, repeated up to `n` bytes, with a twist so long runs are not periodic
// in 256 (a dropped or repeated block would show).
inline std::vector<std::uint8_t> Pattern(std::size_t n) {
  std::vector<std::uint8_t> bytes(n);
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i + i / 256);
  return bytes;
}

// Reads until `n` bytes have arrived, an error, or `timeout` in total; returns what came.
inline std::vector<std::uint8_t> ReadExactly(ByteStream& stream, std::size_t n,
                                             std::chrono::milliseconds timeout) {
  std::vector<std::uint8_t> got;
  std::vector<std::uint8_t> chunk(64 * 1024);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < n) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= Duration::zero()) break;
    auto r = stream.ReadSome(std::span(chunk.data(), std::min(chunk.size(), n - got.size())),
                             left);
    if (!r.ok()) {
      ADD_FAILURE() << r.error().ToString();
      break;
    }
    got.insert(got.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(*r));
  }
  return got;
}

class Stopwatch {
 public:
  std::chrono::milliseconds Elapsed() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 start_);
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace nxtmap::transport::testing
