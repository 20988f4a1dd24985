#pragma once
// Serves a VirtualBrick on one ByteStream with Bluetooth framing (docs/nxt.md §1.1): frames
// are read in whatever pieces they arrive, each telegram goes to the brick, and each
// reply frame is written with a single WriteAll, as the brick's Bluetooth chip delivers
// it.

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "common/byte_stream.h"
#include "common/result.h"
#include "robot-client/virtual_nxt/virtual_brick.h"

namespace nxtmap::nxt {

// Runs until `stop` is set (looked at every `poll` at least) or the stream fails; returns
// Ok after a stop, else the stream's error (a peer that went away: kDisconnected).
Status ServeVirtualBrick(VirtualBrick& brick, ByteStream& stream, const std::atomic<bool>& stop,
                         Duration poll = std::chrono::milliseconds(20));

// ServeVirtualBrick on its own thread, from construction to Stop() or destruction.
class VirtualBrickServer {
 public:
  // `brick` and `stream` must outlive the server.
  VirtualBrickServer(VirtualBrick& brick, ByteStream& stream);
  ~VirtualBrickServer();
  VirtualBrickServer(const VirtualBrickServer&) = delete;
  VirtualBrickServer& operator=(const VirtualBrickServer&) = delete;

  // Stops the loop and joins the thread; idempotent.
  void Stop();
  // Why the loop ended (Ok while running or after Stop).
  Status result() const;

 private:
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  Status result_;
  std::thread thread_;
};

}  // namespace nxtmap::nxt
