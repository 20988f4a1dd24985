#pragma once
// A ByteStream decorator for a slow link to the hardware (the NXT over Bluetooth: 60-150 ms a
// request/reply pair, docs/nxt.md §1.8): while its reader waits for the hardware's reply,
// the wait is cut into slices and a hook runs between them, so the robot's command loop
// can serve the server's link (acknowledgements, heartbeats, the watchdog's sign of life)
// during every blocking hardware step. The hook must not use this stream.

#include <functional>
#include <memory>
#include <string>

#include "common/forwarding_stream.h"

namespace nxtmap::robot {

class ServingStream final : public ForwardingStream {
 public:
  // How long one slice of a wait lasts before the hook runs again.
  static constexpr Duration kSlice = std::chrono::milliseconds(10);

  explicit ServingStream(std::unique_ptr<ByteStream> inner) : ForwardingStream(std::move(inner)) {}

  // Runs between the slices of every wait; empty: none. Set by the command loop of the
  // connection being served, cleared when that loop ends.
  void SetHook(std::function<void()> hook) { hook_ = std::move(hook); }

  // Waits at most one slice (less when `timeout` is shorter), after running the hook: a
  // reader that loops to its own deadline (the NXT brick client does) sees the same bytes.
  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override;

 private:
  std::function<void()> hook_;
};

}  // namespace nxtmap::robot
