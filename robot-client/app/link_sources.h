#pragma once
// The two ways a robot gets its connections (robot_host.h's LinkSource): listening on a
// TCP port for the server (the simulated robot, as the NXT waits for the server's
// Bluetooth connection), or opening an endpoint itself (serial://, rfcomm://, tcp://),
// again each time the link is over.

#include <chrono>
#include <memory>
#include <string>

#include "common/clock.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/tcp_listener.h"
#include "robot-client/app/robot_host.h"

namespace nxtmap::robot {

// Accepts one client at a time on a bound listener.
class ListenSource final : public LinkSource {
 public:
  // Binds a tcp-listen:// or tcp:// URI (the address to bind; port 0: the OS picks).
  static Result<std::unique_ptr<ListenSource>> Bind(const transport::EndpointUri& uri);

  Result<std::unique_ptr<ByteStream>> Next(Duration timeout) override;
  std::string Describe() const override;
  bool accepts_many() const override { return true; }
  std::uint16_t port() const { return listener_->LocalPort(); }

 private:
  explicit ListenSource(std::unique_ptr<transport::TcpListener> listener);
  std::unique_ptr<transport::TcpListener> listener_;
};

// Opens a client endpoint, and opens it again after the link is over. A failure to open
// is retried after `reopen_delay` (a serial device that is not there yet, a server that is
// not listening yet); only the first attempt's failure is returned, so a wrong URI is
// reported at start-up.
class OpenSource final : public LinkSource {
 public:
  OpenSource(transport::EndpointUri uri, Clock& clock, std::chrono::milliseconds reopen_delay);

  // Opens the endpoint once, to report an unreachable one at start-up; the stream is
  // handed out by the first Next().
  Status OpenFirst(Duration timeout);

  Result<std::unique_ptr<ByteStream>> Next(Duration timeout) override;
  std::string Describe() const override { return uri_.ToString(); }

 private:
  transport::EndpointUri uri_;
  Clock& clock_;
  std::chrono::milliseconds reopen_delay_;
  std::unique_ptr<ByteStream> first_;
  TimePoint next_attempt_{};
};

}  // namespace nxtmap::robot
