#pragma once
// The base of a ByteStream decorator: it owns the stream it wraps and forwards every call
// to it, so a decorator overrides only what it changes (usually ReadSome, to do something
// while a reader waits).

#include <memory>
#include <string>
#include <utility>

#include "common/byte_stream.h"

namespace nxtmap {

class ForwardingStream : public ByteStream {
 public:
  explicit ForwardingStream(std::unique_ptr<ByteStream> inner) : inner_(std::move(inner)) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    return inner_->ReadSome(out, timeout);
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    return inner_->WriteAll(bytes, timeout);
  }
  void Close() override { inner_->Close(); }
  bool IsOpen() const override { return inner_->IsOpen(); }
  std::string Describe() const override { return inner_->Describe(); }

 protected:
  ByteStream& inner() { return *inner_; }

 private:
  std::unique_ptr<ByteStream> inner_;
};

}  // namespace nxtmap
