// The handshake declared in protocol/connection.h (README "Handshake and version
// refusal"): the server's HELLO and the robot's HELLO_ACK, or its refusal when the major
// versions differ.

#include "common/duration_text.h"
#include "protocol/connection.h"

#include <string>
#include <variant>

#include "protocol/error_text.h"

namespace nxtmap::protocol {
namespace {

using detail::RefusedError;

std::string Version(int major, int minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

}  // namespace

Result<HelloAck> Handshake(Connection& connection, const Hello& hello, Duration timeout) {
  const TimePoint deadline = connection.now() + timeout;
  const std::string ours = Version(hello.major, hello.minor);
  if (Status s = connection.SendReliable(hello); !s.ok()) return s.error();
  Result<Message> got = NextReply(connection, deadline, "HELLO_ACK within " + MillisText(timeout));
  if (!got.ok()) return got.error();
  if (const auto* e = std::get_if<ErrorMessage>(&*got)) {
    if (e->kind == ErrorKind::kVersionMismatch) {
      return MakeError(ErrorCode::kProtocol, "the robot refused protocol version " + ours +
                                                 " (version mismatch): " + e->text);
    }
    return RefusedError(MessageType::kHello, *e);
  }
  const auto* ack = std::get_if<HelloAck>(&*got);
  if (!ack) {
    return MakeError(ErrorCode::kProtocol,
                     std::string("expected HELLO_ACK, got ") + ToString(TypeOf(*got)));
  }
  if (ack->major != hello.major) {
    return MakeError(ErrorCode::kProtocol, "robot '" + ack->name + "' speaks protocol version " +
                                               Version(ack->major, ack->minor) +
                                               ", this server speaks " + ours);
  }
  return *ack;
}

Result<Hello> AcceptHandshake(Connection& connection, const HelloAck& ack, Duration timeout) {
  const TimePoint deadline = connection.now() + timeout;
  const std::string ours = Version(ack.major, ack.minor);
  for (;;) {
    Result<Message> got = NextReply(connection, deadline, "HELLO within " + MillisText(timeout));
    if (!got.ok()) return got.error();
    const auto* hello = std::get_if<Hello>(&*got);
    if (!hello) continue;  // anything before the handshake is ignored
    if (hello->major != ack.major) {
      const std::string theirs = Version(hello->major, hello->minor);
      ErrorMessage refusal{ErrorKind::kVersionMismatch,
                           "robot speaks " + ours + ", server sent " + theirs};
      Status sent = connection.SendReliable(refusal);
      std::string message = "server '" + hello->name + "' speaks protocol version " + theirs +
                            ", this robot speaks " + ours + ": refused";
      if (!sent.ok()) message += " (the refusal was not acknowledged: " + sent.error().message + ")";
      return MakeError(ErrorCode::kProtocol, message);
    }
    if (Status s = connection.SendReliable(ack); !s.ok()) return s.error();
    return *hello;
  }
}

}  // namespace nxtmap::protocol
