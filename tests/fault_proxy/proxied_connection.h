#pragma once
// Internal to nxtmap_fault_proxy (includes Boost.Asio; fault_proxy.h does not). One client's
// connection through the proxy: the upstream socket it opens for the client and the two
// directions between them. Each direction reads, cuts the bytes into chunks
// (chunk_splitter.h), lets its FaultPlan drop, corrupt and delay each one, and writes the
// rest in order, one chunk at a time: a chunk is due at max(the previous chunk's due time,
// its arrival + its delay), so jitter never reorders. A direction stops reading while it
// holds max_buffered_bytes. An end of stream is passed on (half close) once what came before
// it is written; the connection closes when both directions have ended, on any error, and
// at a cut. Everything here runs on the proxy's one io thread.

// <utility> before Asio: Boost 1.74's awaitable.hpp uses std::exchange without including it,
// which g++ 12 in C++20 mode rejects.
#include <utility>
// (keep the blank line: it stops include sorting from moving Asio above <utility>)

#include <array>
#include <boost/asio.hpp>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "common/clock.h"
#include "tests/fault_proxy/chunk_splitter.h"
#include "tests/fault_proxy/cut_schedule.h"
#include "tests/fault_proxy/fault_plan.h"
#include "tests/fault_proxy/fault_proxy_options.h"
#include "tests/fault_proxy/fault_proxy_stats.h"

namespace nxtmap::fault_proxy::detail {

namespace asio = boost::asio;
using asio::ip::tcp;

// What the connections of one proxy share. Touched on the io thread only, except `stats`,
// which other threads read under `stats_mutex`.
struct ProxyState {
  explicit ProxyState(FaultProxyOptions proxy_options)
      : options(std::move(proxy_options)), cuts(options.cuts) {}

  template <typename Update>
  void Count(Update update) {
    const std::lock_guard lock(stats_mutex);
    update(stats);
  }

  FaultProxyOptions options;
  std::vector<tcp::endpoint> upstream;  // resolved at Start
  CutSchedule cuts;
  std::function<void(std::uint64_t connection_index)> on_closed;  // once per connection
  mutable std::mutex stats_mutex;
  FaultProxyStats stats;
};

class ProxiedConnection : public std::enable_shared_from_this<ProxiedConnection> {
 public:
  // `index`: the connection's place in accept order, from 0 (it seeds the fault plans).
  ProxiedConnection(ProxyState& state, tcp::socket client, std::uint64_t index);

  // Connects to the upstream within options.upstream_connect_timeout (closing the client
  // when that fails) and then forwards both ways.
  void Start();

  // Closes both sockets at once (both peers see the connection end) and drops what is
  // queued. Idempotent; tells state.on_closed the first time.
  void Close();

 private:
  static constexpr std::size_t kReadBytes = 4096;

  struct Pending {
    TimePoint due;
    std::vector<std::uint8_t> bytes;
  };

  // One direction: bytes read from `from` go out on `to`.
  struct Pipe {
    Pipe(Direction d, tcp::socket& from_socket, tcp::socket& to_socket, const FaultRates& rates,
         std::uint64_t seed)
        : direction(d),
          from(from_socket),
          to(to_socket),
          plan(rates, seed),
          timer(from_socket.get_executor()) {}

    Direction direction;
    tcp::socket& from;
    tcp::socket& to;
    ChunkSplitter splitter;
    FaultPlan plan;
    std::deque<Pending> queue;
    std::size_t queued_bytes = 0;
    TimePoint last_due{};
    asio::steady_timer timer;
    std::array<std::uint8_t, kReadBytes> buffer{};
    bool reading = false;
    bool writing = false;    // a write, or the wait for the front chunk's due time
    bool ended = false;      // `from` reached its end of stream
    bool passed_on = false;  // `to` was shut down for sending after the end
  };

  std::size_t Buffered(const Pipe& pipe) const { return pipe.splitter.held() + pipe.queued_bytes; }
  void Read(Pipe& pipe);
  void OnRead(Pipe& pipe, const boost::system::error_code& ec, std::size_t n);
  void Enqueue(Pipe& pipe, std::vector<std::uint8_t> chunk, TimePoint arrival);
  void Write(Pipe& pipe);
  void OnWritten(Pipe& pipe, const boost::system::error_code& ec);
  void PassOnEnd(Pipe& pipe);

  ProxyState& state_;
  std::uint64_t index_;
  tcp::socket client_;
  tcp::socket upstream_;
  asio::steady_timer connect_timer_;
  Pipe to_upstream_;
  Pipe to_client_;
  bool connected_ = false;
  bool closed_ = false;
};

}  // namespace nxtmap::fault_proxy::detail
