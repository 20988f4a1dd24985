#pragma once
// Loss and duplicate accounting for the peer's 8-bit sequence numbers (protocol/README.md,
// "Sequence numbers"). Distances are taken modulo 256 as a signed 8-bit value, so 255 -> 0
// is the next frame, not a loss: a forward step of d counts d - 1 frames lost; a step of 0
// is a repeat of the newest frame; a negative step is an older frame arriving late (a
// retransmission that a newer frame overtook).

#include <cstdint>

namespace nxtmap::protocol {

enum class SeqOrder {
  kNew,     // ahead of every frame seen so far (or the first frame)
  kRepeat,  // the same seq as the newest frame seen
  kOld,     // behind the newest frame seen
};

class SequenceTracker {
 public:
  SeqOrder Observe(std::uint8_t seq);

  std::uint64_t gaps() const { return gaps_; }
  bool started() const { return started_; }
  std::uint8_t newest() const { return newest_; }

 private:
  bool started_ = false;
  std::uint8_t newest_ = 0;
  std::uint64_t gaps_ = 0;
};

}  // namespace nxtmap::protocol
