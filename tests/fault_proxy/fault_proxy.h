#pragma once
// A fault-injecting TCP proxy for tests: it listens on 127.0.0.1, connects each client it
// accepts to an upstream host:port and forwards both ways, dropping, corrupting and delaying
// frames (chunks at the 0x00 delimiters, chunk_splitter.h) as its seeded FaultPlans decide,
// one per direction and connection, and cutting connections after given frame counts. A run
// is reproducible from its seed as long as the clients connect in the same order. Bounded:
// at most max_connections at once, at most max_buffered_bytes held per direction.
// tests/fault_proxy/README.md shows its use.

#include <cstdint>
#include <memory>

#include "common/result.h"
#include "tests/fault_proxy/fault_proxy_options.h"
#include "tests/fault_proxy/fault_proxy_stats.h"

namespace nxtmap::fault_proxy {

class FaultProxy {
 public:
  // Validates `options`, resolves the upstream (a name once, here), listens and starts the
  // proxy's io thread. The upstream is connected to per client, so it need not be up yet.
  // Errors: kInvalidArgument naming the option; kNotFound when the upstream name does not
  // resolve; kIo when the listening socket cannot be set up (e.g. the port is taken).
  static Result<std::unique_ptr<FaultProxy>> Start(FaultProxyOptions options);

  // Stops accepting, closes every connection's sockets and joins the io thread.
  ~FaultProxy();
  FaultProxy(const FaultProxy&) = delete;
  FaultProxy& operator=(const FaultProxy&) = delete;

  // The port listened on (the OS's choice when options.listen_port was 0).
  std::uint16_t port() const;

  // A consistent copy of the counters; callable from any thread.
  FaultProxyStats stats() const;

 private:
  struct Impl;
  explicit FaultProxy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nxtmap::fault_proxy
