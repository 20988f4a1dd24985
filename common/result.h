#pragma once
// The project's error policy (docs/style.md rule 9), stated once:
// - A broken invariant (a bug) is a NXTMAP_CHECK (common/check.h) that aborts.
// - An external failure (I/O, a bad frame, a timeout, a robot that does not answer, a bad
//   file) is a value: Result<T> holding either T or an Error naming the problem.
// - Exceptions only at start-up and config loading (ConfigError, common/config.h), never
//   across a thread or the protocol boundary.

#include <string>
#include <utility>
#include <variant>

#include "common/check.h"

namespace nxtmap {

// What kind of failure, so callers can react (retry on Timeout, reconnect on
// Disconnected) without parsing text. The message says what exactly went wrong.
enum class ErrorCode {
  kInvalidArgument,  // a bad value from a user, a file or a peer
  kNotFound,         // a file, device or named thing that is not there
  kTimeout,          // a peer or device did not answer in time
  kDisconnected,     // the peer went away
  kIo,               // an operating-system I/O failure
  kProtocol,         // a peer broke the protocol (bad frame, wrong reply, version mismatch)
  kUnsupported,      // the platform or peer lacks the feature (e.g. no AF_BLUETOOTH)
  kDevice,           // a device reported an error status
  kCancelled,        // stopped on request
  kInternal,         // should not happen; reported rather than aborting
};

const char* ToString(ErrorCode code);

struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;

  // "timeout: no reply to MOVE_TO after 5 tries"
  std::string ToString() const;
};

inline Error MakeError(ErrorCode code, std::string message) { return {code, std::move(message)}; }
// A refused value (validators of options structs return Status built from this).
inline Error InvalidArgument(std::string message) {
  return MakeError(ErrorCode::kInvalidArgument, std::move(message));
}

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    NXTMAP_CHECK(ok(), "Result::value() on an error");
    return std::get<0>(v_);
  }
  const T& value() const& {
    NXTMAP_CHECK(ok(), "Result::value() on an error");
    return std::get<0>(v_);
  }
  T&& value() && {
    NXTMAP_CHECK(ok(), "Result::value() on an error");
    return std::get<0>(std::move(v_));
  }
  const Error& error() const {
    NXTMAP_CHECK(!ok(), "Result::error() on a value");
    return std::get<1>(v_);
  }

  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit by design

  static Status Ok() { return {}; }
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    NXTMAP_CHECK(!ok_, "Status::error() on success");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace nxtmap
