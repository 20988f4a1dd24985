#pragma once
// A listening TCP socket that hands out one ByteStream per accepted client: the robot side
// of a TCP link (the simulated robot, a bridge). Bind to port 0 and read LocalPort() back to
// stay clear of fixed ports (docs/protocol.md section 2.3).

#include <cstdint>
#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/result.h"

namespace nxtmap::transport {

class TcpListener {
 public:
  // Binds host:port (an address such as "127.0.0.1", "0.0.0.0", "::", or a local name such
  // as "localhost") with SO_REUSEADDR and starts listening. Port 0 lets the OS pick.
  // Errors: kNotFound for a name that does not resolve, kIo naming the cause otherwise
  // (e.g. "address already in use").
  static Result<std::unique_ptr<TcpListener>> Bind(const std::string& host, std::uint16_t port);

  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // The bound port (the OS's choice when bound to port 0).
  std::uint16_t LocalPort() const;

  // Waits up to `timeout` for one client and returns its stream (TCP_NODELAY set, described
  // as "tcp://PEER:PORT"). kTimeout when nobody connected in time; kDisconnected after Close.
  Result<std::unique_ptr<ByteStream>> Accept(Duration timeout);

  void Close();
  bool IsOpen() const;

  // "tcp-listen://127.0.0.1:4711", with the bound port.
  std::string Describe() const;

 private:
  struct Impl;
  explicit TcpListener(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nxtmap::transport
