#include "robot-client/virtual_nxt/virtual_brick_server.h"

#include <array>

#include "robot-client/nxt/bluetooth_frame.h"

namespace nxtmap::nxt {
namespace {

constexpr Duration kWriteTimeout = std::chrono::milliseconds(1000);

}  // namespace

Status ServeVirtualBrick(VirtualBrick& brick, ByteStream& stream, const std::atomic<bool>& stop,
                         Duration poll) {
  BluetoothFrameParser parser;
  std::array<std::uint8_t, 256> buffer{};
  while (!stop.load()) {
    auto n = stream.ReadSome(buffer, poll);
    if (!n) return n.error();
    parser.Feed(std::span<const std::uint8_t>(buffer.data(), *n));
    while (auto telegram = parser.Next()) {
      auto reply = brick.Handle(*telegram);
      if (!reply) continue;
      if (auto written = stream.WriteAll(FrameBluetooth(*reply), kWriteTimeout); !written) {
        return written;
      }
    }
  }
  return Status::Ok();
}

VirtualBrickServer::VirtualBrickServer(VirtualBrick& brick, ByteStream& stream)
    : thread_([this, &brick, &stream] {
        Status s = ServeVirtualBrick(brick, stream, stop_);
        std::lock_guard lock(mutex_);
        result_ = s;
      }) {}

VirtualBrickServer::~VirtualBrickServer() { Stop(); }

void VirtualBrickServer::Stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

Status VirtualBrickServer::result() const {
  std::lock_guard lock(mutex_);
  return result_;
}

}  // namespace nxtmap::nxt
