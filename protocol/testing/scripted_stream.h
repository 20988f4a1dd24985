#pragma once
// Test support (header-only): a peer that sends a script and then nothing. Its reads hand
// out the script as fast as they are asked, then return nothing at once, so with a
// FakeClock only the Connection's own waits move the time; what is written to it is kept
// (one frame per WriteAll, as the Connection writes) and never answered.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "common/byte_stream.h"

namespace nxtmap::protocol::testing {

class ScriptedStream final : public ByteStream {
 public:
  // No script: a peer that never says anything.
  explicit ScriptedStream(std::vector<std::uint8_t> script = {}) : script_(std::move(script)) {}

  // Called before every read, for a test that acts at a moment of the Connection's waits
  // (raising a cancel flag once the clock reaches a time, as a Ctrl-C would).
  void SetReadHook(std::function<void()> hook) { read_hook_ = std::move(hook); }

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration) override {
    if (read_hook_) read_hook_();
    const std::size_t n = std::min(out.size(), script_.size() - read_);
    std::copy_n(script_.begin() + static_cast<std::ptrdiff_t>(read_), n, out.begin());
    read_ += n;
    return n;
  }
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration) override {
    written.emplace_back(bytes.begin(), bytes.end());
    return Status::Ok();
  }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "scripted"; }

  std::vector<std::vector<std::uint8_t>> written;

 private:
  std::vector<std::uint8_t> script_;
  std::size_t read_ = 0;
  std::function<void()> read_hook_;
};

}  // namespace nxtmap::protocol::testing
