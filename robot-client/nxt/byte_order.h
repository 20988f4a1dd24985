#pragma once
// Little-endian field access for direct-command telegrams (docs/nxt.md §1: "All multi-byte
// fields are little-endian"). A writer appends to a vector; a reader walks a span whose
// length the caller has already checked.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/check.h"

namespace nxtmap::nxt {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void U8(std::uint8_t v) { out_.push_back(v); }
  void S8(std::int8_t v) { out_.push_back(static_cast<std::uint8_t>(v)); }
  void U16(std::uint16_t v) {
    U8(static_cast<std::uint8_t>(v & 0xFF));
    U8(static_cast<std::uint8_t>(v >> 8));
  }
  void S16(std::int16_t v) { U16(static_cast<std::uint16_t>(v)); }
  void U32(std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) U8(static_cast<std::uint8_t>((v >> shift) & 0xFF));
  }
  void S32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void Bytes(std::span<const std::uint8_t> bytes) { out_.insert(out_.end(), bytes.begin(), bytes.end()); }
  void Zeros(std::size_t n) { out_.insert(out_.end(), n, 0); }

 private:
  std::vector<std::uint8_t>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::uint8_t U8() {
    NXTMAP_CHECK(pos_ < bytes_.size(), "ByteReader past the end");
    return bytes_[pos_++];
  }
  std::int8_t S8() { return static_cast<std::int8_t>(U8()); }
  std::uint16_t U16() {
    const std::uint16_t lo = U8();
    const std::uint16_t hi = U8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::int16_t S16() { return static_cast<std::int16_t>(U16()); }
  std::uint32_t U32() {
    std::uint32_t v = 0;
    for (int shift = 0; shift < 32; shift += 8) v |= static_cast<std::uint32_t>(U8()) << shift;
    return v;
  }
  std::int32_t S32() { return static_cast<std::int32_t>(U32()); }
  std::span<const std::uint8_t> Bytes(std::size_t n) {
    NXTMAP_CHECK(n <= remaining(), "ByteReader past the end");
    auto s = bytes_.subspan(pos_, n);
    pos_ += n;
    return s;
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace nxtmap::nxt
