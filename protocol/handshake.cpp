// The handshake declared in protocol/connection.h (README "Handshake and version
// refusal"): the server's HELLO, retried until the connect time runs out, and the robot's
// HELLO_ACK, or its refusal when the major versions differ or the robot will not serve.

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

bool AnswersHello(const Message& m) {
  return std::holds_alternative<HelloAck>(m) || std::holds_alternative<ErrorMessage>(m);
}

}  // namespace

Result<HelloAck> Handshake(Connection& connection, const Hello& hello, Duration timeout) {
  const TimePoint deadline = connection.now() + timeout;
  const std::string ours = Version(hello.major, hello.minor);
  SendOptions send;
  send.deadline = deadline;  // HELLO is resent for the whole connect time, however noisy
  send.answered = AnswersHello;
  if (Status s = connection.SendReliable(hello, send); !s.ok()) {
    return MakeError(s.error().code,
                     s.error().message +
                         " (a robot of protocol 1.x cannot read this server's 2.0 frames and "
                         "stays silent)");
  }
  Result<Message> got = NextReply(connection, deadline, "HELLO_ACK within " + MillisText(timeout),
                                  nullptr, AnswersHello);
  if (!got.ok()) return got.error();
  if (const auto* e = std::get_if<ErrorMessage>(&*got)) {
    if (e->kind == ErrorKind::kVersionMismatch) {
      return MakeError(ErrorCode::kProtocol, "the robot refused protocol version " + ours +
                                                 " (version mismatch): " + e->text);
    }
    return RefusedError(MessageType::kHello, *e);
  }
  const auto& ack = std::get<HelloAck>(*got);
  connection.set_peer_minor(ack.minor);
  if (ack.major != hello.major) {
    return MakeError(ErrorCode::kProtocol, "robot '" + ack.name + "' speaks protocol version " +
                                               Version(ack.major, ack.minor) +
                                               ", this server speaks " + ours);
  }
  if (ack.session_id != hello.session_id) {
    return MakeError(ErrorCode::kProtocol,
                     "robot '" + ack.name + "' answered session " + std::to_string(ack.session_id) +
                         " to a HELLO of session " + std::to_string(hello.session_id));
  }
  return ack;
}

Result<Hello> AcceptHandshake(Connection& connection, const HelloAnswer& answer,
                              Duration timeout) {
  const TimePoint deadline = connection.now() + timeout;
  for (;;) {
    Result<Message> got = NextReply(connection, deadline, "HELLO within " + MillisText(timeout));
    if (!got.ok()) return got.error();
    const auto* hello = std::get_if<Hello>(&*got);
    if (!hello) continue;  // anything before the handshake is ignored (README "Handshake")
    if (hello->major != kProtocolMajor) {
      const std::string ours = Version(kProtocolMajor, kProtocolMinor);
      const std::string theirs = Version(hello->major, hello->minor);
      ErrorMessage refusal{ErrorKind::kVersionMismatch,
                           "robot speaks " + ours + ", server sent " + theirs};
      // Sent until acknowledged or the link is lost: `timeout` bounds the wait for a HELLO.
      Status sent = connection.SendReliable(refusal);
      std::string message = "server '" + hello->name + "' speaks protocol version " + theirs +
                            ", this robot speaks " + ours + ": refused";
      if (!sent.ok()) message += " (the refusal was not acknowledged: " + sent.error().message + ")";
      return MakeError(ErrorCode::kProtocol, message);
    }
    connection.set_peer_minor(hello->minor);
    const Message reply = answer(*hello);
    if (Status s = connection.SendReliable(reply); !s.ok()) return s.error();
    if (const auto* e = std::get_if<ErrorMessage>(&reply)) {
      return MakeError(ErrorCode::kDevice, "refused server '" + hello->name + "' (" +
                                               ToString(e->kind) + "): " + e->text);
    }
    return *hello;
  }
}

Result<Hello> AcceptHandshake(Connection& connection, const HelloAck& ack, Duration timeout) {
  return AcceptHandshake(
      connection,
      [&ack](const Hello& hello) -> Message {
        HelloAck answer = ack;
        answer.session_id = hello.session_id;
        return answer;
      },
      timeout);
}

}  // namespace nxtmap::protocol
