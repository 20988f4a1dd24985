#pragma once
// Internal to nxtmap_transport (includes Boost.Asio; never include it from a public header).
// AsioStream<S> adapts one Asio stream (a TCP, UNIX or generic socket, a serial port, a
// POSIX descriptor) to ByteStream. It owns its own io_context and runs it for exactly one
// operation per call: the operation is started asynchronously, the context runs until it
// completes or the deadline passes, and on the deadline the operation is cancelled and its
// handler drained, so no handler outlives the call and the API stays blocking, bounded and
// single-threaded (docs/protocol.md section 2.4, per-operation variant).

// <utility> before Asio: Boost 1.74's awaitable.hpp uses std::exchange without including it,
// which g++ 12 in C++20 mode rejects.
#include <utility>
// (keep the blank line: it stops include sorting from moving Asio above <utility>)

#include <algorithm>
#include <boost/asio.hpp>
#include <string>

#include "common/byte_stream.h"

namespace nxtmap::transport::detail {

namespace asio = boost::asio;

// Runs `io` until `done` turns true or `timeout` passes. On the deadline calls `cancel()`
// and runs the context until the cancelled handler has run. Returns false when the deadline
// passed first (the handler then saw operation_aborted, or raced to completion).
// A timeout <= 0 only polls: what is ready completes, nothing is waited for.
template <typename Cancel>
bool RunWithDeadline(asio::io_context& io, const bool& done, Duration timeout, Cancel cancel) {
  // Beyond this a deadline is "never"; it keeps steady_clock::now() + timeout from overflowing.
  constexpr Duration kLongest = std::chrono::hours(24 * 365 * 10);
  io.restart();
  if (timeout <= Duration::zero()) {
    io.poll();
  } else {
    io.run_for(std::min(timeout, kLongest));
  }
  if (done) return true;
  cancel();
  io.restart();
  io.run();
  return false;
}

// Whether `ec` means the peer or the line went away: EOF, ECONNRESET, EPIPE, ECONNABORTED,
// ENOTCONN, ESHUTDOWN, EIO (a pty master or an rfcomm tty whose other side closed), EHOSTDOWN.
bool IsDisconnect(const boost::system::error_code& ec);

// An Error for a failed read or write: kDisconnected for IsDisconnect, else kIo.
// `name` is the stream's Describe(), `what` the operation ("read", "write").
Error IoError(const std::string& name, const char* what, const boost::system::error_code& ec);

// "500 ms" for error messages.
std::string FormatDuration(Duration d);

template <typename S>
class AsioStream final : public ByteStream {
 public:
  explicit AsioStream(std::string name) : stream_(io_), name_(std::move(name)) {}
  ~AsioStream() override { Close(); }
  AsioStream(const AsioStream&) = delete;
  AsioStream& operator=(const AsioStream&) = delete;

  asio::io_context& io() { return io_; }
  S& stream() { return stream_; }
  void set_name(std::string name) { name_ = std::move(name); }

  Result<std::size_t> ReadSome(std::span<std::uint8_t> out, Duration timeout) override {
    if (!stream_.is_open()) return Gone();
    if (out.empty()) return std::size_t{0};
    bool done = false;
    boost::system::error_code ec;
    std::size_t n = 0;
    stream_.async_read_some(asio::buffer(out.data(), out.size()),
                            [&](const boost::system::error_code& e, std::size_t k) {
                              ec = e;
                              n = k;
                              done = true;
                            });
    const bool in_time = RunWithDeadline(io_, done, timeout, [this] { Cancel(); });
    if (!ec) return n;  // data, even if it raced the deadline
    if (ec == asio::error::operation_aborted && !in_time) return std::size_t{0};
    return Fail(IoError(name_, "read", ec), ec);
  }

  Status WriteAll(std::span<const std::uint8_t> bytes, Duration timeout) override {
    if (!stream_.is_open()) return Gone();
    if (bytes.empty()) return Status::Ok();
    bool done = false;
    boost::system::error_code ec;
    std::size_t n = 0;
    // async_write tries one write first and loops only when the OS took part of the bytes.
    asio::async_write(stream_, asio::buffer(bytes.data(), bytes.size()),
                      [&](const boost::system::error_code& e, std::size_t k) {
                        ec = e;
                        n = k;
                        done = true;
                      });
    const bool in_time = RunWithDeadline(io_, done, timeout, [this] { Cancel(); });
    if (!ec) return Status::Ok();
    if (ec == asio::error::operation_aborted && !in_time) {
      return MakeError(ErrorCode::kTimeout, name_ + ": write of " + std::to_string(bytes.size()) +
                                                " bytes not done within " +
                                                FormatDuration(timeout) + " (" +
                                                std::to_string(n) + " sent)");
    }
    return Fail(IoError(name_, "write", ec), ec);
  }

  void Close() override {
    boost::system::error_code ignored;
    stream_.close(ignored);
    if (gone_.message.empty()) gone_ = MakeError(ErrorCode::kDisconnected, name_ + ": closed");
  }

  bool IsOpen() const override { return stream_.is_open(); }
  std::string Describe() const override { return name_; }

 private:
  void Cancel() {
    boost::system::error_code ignored;
    stream_.cancel(ignored);
  }

  // A disconnect closes the stream, so IsOpen() turns false and later calls repeat why.
  Error Fail(Error error, const boost::system::error_code& ec) {
    if (IsDisconnect(ec)) {
      gone_ = error;
      boost::system::error_code ignored;
      stream_.close(ignored);
    }
    return error;
  }

  Error Gone() const {
    return gone_.message.empty() ? MakeError(ErrorCode::kDisconnected, name_ + ": not open")
                                 : gone_;
  }

  asio::io_context io_;  // declared before stream_: the stream is built on it
  S stream_;
  std::string name_;
  Error gone_;  // why the stream closed; empty message while open
};

}  // namespace nxtmap::transport::detail
