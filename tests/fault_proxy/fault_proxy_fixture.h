#pragma once
// Test ends for the proxy's loopback tests, on Boost.Asio: TestUpstream, a server on
// 127.0.0.1 with its own io thread that keeps (and optionally echoes) what each connection
// sends and can greet each one with given bytes; TestClient, a client whose calls run its own
// io_context for a bounded time, reading and writing at once so neither side stalls; and
// helpers: protocol frames to send, a proxy started or failed, a wait on its counters.

// <utility> before Asio: Boost 1.74's awaitable.hpp uses std::exchange without including it,
// which g++ 12 in C++20 mode rejects.
#include <utility>
// (keep the blank line: it stops include sorting from moving Asio above <utility>)

#include <gtest/gtest.h>

#include <array>
#include <boost/asio.hpp>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <span>
#include <thread>
#include <vector>

#include "protocol/frame.h"
#include "tests/fault_proxy/fault_proxy.h"

namespace nxtmap::fault_proxy::testing {

namespace asio = boost::asio;
using asio::ip::tcp;
using Bytes = std::vector<std::uint8_t>;

// What an upstream connection saw.
struct UpstreamRecord {
  Bytes received;
  bool ended = false;  // the proxy closed it (end of stream or reset)
};

class TestUpstream {
 public:
  enum class Mode { kSink, kEcho };

  explicit TestUpstream(Mode mode, Bytes greeting = {})
      : mode_(mode), greeting_(std::move(greeting)) {
    const tcp::endpoint endpoint(asio::ip::make_address("127.0.0.1"), 0);
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(tcp::acceptor::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen();
    port_ = acceptor_.local_endpoint().port();
    Accept();
    thread_ = std::thread([this] { io_.run(); });
  }

  ~TestUpstream() {
    asio::post(io_, [this] {
      boost::system::error_code ignored;
      acceptor_.close(ignored);
      for (auto& session : sessions_) session->socket.close(ignored);
    });
    thread_.join();
  }
  TestUpstream(const TestUpstream&) = delete;
  TestUpstream& operator=(const TestUpstream&) = delete;

  std::uint16_t port() const { return port_; }

  // A copy of the records, one a connection in accept order.
  std::vector<UpstreamRecord> records() const {
    const std::lock_guard lock(mutex_);
    return records_;
  }

  // Waits up to `timeout` until `done(records)` holds; returns whether it did.
  bool WaitFor(const std::function<bool(const std::vector<UpstreamRecord>&)>& done,
               std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(records_); });
  }

 private:
  struct Session {
    explicit Session(tcp::socket s) : socket(std::move(s)) {}
    tcp::socket socket;
    std::size_t index = 0;
    std::array<std::uint8_t, 4096> buffer{};
  };

  void Accept() {
    acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
      if (ec) return;
      auto session = std::make_shared<Session>(std::move(socket));
      {
        const std::lock_guard lock(mutex_);
        session->index = records_.size();
        records_.emplace_back();
      }
      changed_.notify_all();
      sessions_.push_back(session);
      if (!greeting_.empty()) {
        asio::async_write(session->socket, asio::buffer(greeting_),
                          [session](const boost::system::error_code&, std::size_t) {});
      }
      Read(session);
      Accept();
    });
  }

  void Read(const std::shared_ptr<Session>& session) {
    session->socket.async_read_some(
        asio::buffer(session->buffer),
        [this, session](const boost::system::error_code& ec, std::size_t n) {
          {
            const std::lock_guard lock(mutex_);
            UpstreamRecord& record = records_[session->index];
            record.received.insert(record.received.end(), session->buffer.begin(),
                                   session->buffer.begin() + static_cast<std::ptrdiff_t>(n));
            record.ended = record.ended || static_cast<bool>(ec);
          }
          changed_.notify_all();
          if (ec) {
            boost::system::error_code ignored;
            if (mode_ == Mode::kEcho && ec == asio::error::eof) {
              session->socket.shutdown(tcp::socket::shutdown_send, ignored);
            }
            return;
          }
          if (mode_ == Mode::kSink) return Read(session);
          auto echo = std::make_shared<Bytes>(
              session->buffer.begin(), session->buffer.begin() + static_cast<std::ptrdiff_t>(n));
          asio::async_write(session->socket, asio::buffer(*echo),
                            [this, session, echo](const boost::system::error_code& e, std::size_t) {
                              if (!e) Read(session);
                            });
        });
  }

  Mode mode_;
  Bytes greeting_;
  asio::io_context io_;
  tcp::acceptor acceptor_{io_};
  std::uint16_t port_ = 0;
  std::vector<std::shared_ptr<Session>> sessions_;  // io thread only
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<UpstreamRecord> records_;
  std::thread thread_;
};

class TestClient {
 public:
  explicit TestClient(std::uint16_t port) {
    boost::system::error_code ec;
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port), ec);
    connected_ = !ec;
    if (connected_) socket_.set_option(tcp::no_delay(true), ec);  // small writes go out alone
  }

  bool connected() const { return connected_; }
  const Bytes& received() const { return received_; }
  // The peer ended the connection (end of stream or reset).
  bool closed() const { return closed_; }

  // Writes `bytes` (then shuts down sending when `close_send`) while reading, until the
  // write is done and received() holds `want_received` bytes or the peer closed, or
  // `timeout` passed. Returns whether the write is done and the bytes came.
  bool Transfer(std::span<const std::uint8_t> bytes, std::size_t want_received,
                std::chrono::milliseconds timeout, bool close_send = false) {
    bool written = bytes.empty();
    if (!written) {
      asio::async_write(socket_, asio::buffer(bytes.data(), bytes.size()),
                        [&](const boost::system::error_code& ec, std::size_t) {
                          written = !ec;
                          if (written && close_send) Shutdown();
                        });
    } else if (close_send) {
      Shutdown();
    }
    const auto enough = [&] { return written && (received_.size() >= want_received || closed_); };
    Run(enough, timeout);
    return written && received_.size() >= want_received;
  }

  // Reads until the peer closes or `timeout` passes; returns closed().
  bool WaitClosed(std::chrono::milliseconds timeout) {
    Run([&] { return closed_; }, timeout);
    return closed_;
  }

  void Close() {
    boost::system::error_code ignored;
    socket_.close(ignored);
  }

 private:
  void Shutdown() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_send, ignored);
  }

  // Reads into received_ and runs the io_context until `done()` or the timeout; then
  // cancels what is pending and lets it finish, so no handler outlives the call.
  template <typename Done>
  void Run(Done done, std::chrono::milliseconds timeout) {
    io_.restart();
    StartRead();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done() && !io_.stopped() && std::chrono::steady_clock::now() < deadline) {
      io_.run_one_until(deadline);
    }
    boost::system::error_code ignored;
    socket_.cancel(ignored);
    io_.run();
  }

  void StartRead() {
    if (closed_ || reading_) return;
    reading_ = true;
    socket_.async_read_some(asio::buffer(buffer_),
                            [this](const boost::system::error_code& ec, std::size_t n) {
                              reading_ = false;
                              received_.insert(received_.end(), buffer_.begin(),
                                               buffer_.begin() + static_cast<std::ptrdiff_t>(n));
                              if (ec == asio::error::operation_aborted) return;
                              if (ec) {
                                closed_ = true;
                                return;
                              }
                              StartRead();
                            });
  }

  asio::io_context io_;
  tcp::socket socket_{io_};
  std::array<std::uint8_t, 4096> buffer_{};
  Bytes received_;
  bool connected_ = false;
  bool reading_ = false;
  bool closed_ = false;
};

// `count` protocol frames (0x00 | COBS | 0x00, protocol/frame.h) with seq = index mod 256
// and random payloads of 0 to 48 bytes drawn from `seed`: each is one chunk for the proxy.
inline std::vector<Bytes> Frames(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Bytes> frames;
  for (std::size_t i = 0; i < count; ++i) {
    protocol::FrameHeader header;
    header.type = 0x40;
    header.seq = static_cast<std::uint8_t>(i);
    Bytes payload(rng() % (protocol::kMaxPayloadSize + 1));
    for (auto& b : payload) b = static_cast<std::uint8_t>(rng());
    frames.push_back(protocol::EncodeFrame(header, payload));
  }
  return frames;
}

inline Bytes Join(const std::vector<Bytes>& parts, std::size_t count = SIZE_MAX) {
  Bytes joined;
  for (std::size_t i = 0; i < parts.size() && i < count; ++i) {
    joined.insert(joined.end(), parts[i].begin(), parts[i].end());
  }
  return joined;
}

// A proxy to 127.0.0.1:`upstream_port` with `options` otherwise; a test failure and nullptr
// when it does not start.
inline std::unique_ptr<FaultProxy> StartProxy(std::uint16_t upstream_port,
                                              FaultProxyOptions options = {}) {
  options.upstream_host = "127.0.0.1";
  options.upstream_port = upstream_port;
  auto proxy = FaultProxy::Start(std::move(options));
  if (!proxy) {
    ADD_FAILURE() << proxy.error().ToString();
    return nullptr;
  }
  return std::move(proxy).value();
}

// Polls the proxy's counters until `done(stats)` or `timeout`; returns whether it held.
inline bool WaitForStats(const FaultProxy& proxy,
                         const std::function<bool(const FaultProxyStats&)>& done,
                         std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (done(proxy.stats())) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace nxtmap::fault_proxy::testing
