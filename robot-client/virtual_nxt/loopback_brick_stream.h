#pragma once
// The virtual brick in-process behind a ByteStream: each frame written is handed straight
// to VirtualBrick::Handle, so the brick's time passes on the clock it shares with the
// driver while the driver writes (a telegram's latency, and a reply's penalty on top), and
// its replies wait to be read. Single-threaded and deterministic: no serving thread races
// the clock, as a brick on a pty would (virtual_brick_server.h). Counts the telegrams by
// opcode, so a driver's cost in round trips can be measured.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/byte_stream.h"
#include "robot-client/nxt/bluetooth_frame.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::nxt {

class LoopbackBrickStream final : public ByteStream {
 public:
  explicit LoopbackBrickStream(VirtualBrick& brick) : brick_(brick) {}

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override;
  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override;
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "loopback virtual brick"; }

  // Telegrams handled so far with `opcode` (its second byte), and in all.
  int telegrams(std::uint8_t opcode) const { return by_opcode_[opcode]; }
  int telegrams() const { return total_; }

 private:
  VirtualBrick& brick_;
  BluetoothFrameParser parser_;
  std::vector<std::uint8_t> replies_;
  std::array<int, 256> by_opcode_{};
  int total_ = 0;
};

}  // namespace nxtmap::nxt
