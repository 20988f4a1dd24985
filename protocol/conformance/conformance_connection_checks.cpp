// The conformance checks that open other connections to the robot (protocol/README.md
// sections 7.3 and 7.5; TCP, given ConformanceOptions::open_another): a HELLO of another
// session on a second connection is refused with ERROR busy and that connection closed; a
// HELLO of the live session on a new connection takes over, resumed, with the reply left
// unacknowledged on the old connection sent again on the new one, and the old connection
// closed. They run last: the takeover ends the suite's first connection.

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "common/duration_text.h"
#include "protocol/conformance/conformance_checks.h"
#include "protocol/conformance/raw_link.h"

namespace nxtmap::conformance::checks {
namespace {

using namespace std::chrono_literals;
using protocol::Message;
using protocol::MessageType;

// How long a connection the robot should close is watched for its end, and the longest
// wait on another connection: the first one is not served meanwhile (no heartbeats), and
// the robot must not take it for lost (README section 6: 5 s).
constexpr Duration kCloseWait = 2s;
constexpr Duration kOtherConnectionWait = 2s;

Outcome NoSecondConnection() {
  return Skip("no second connection to open (the robot's endpoint is not TCP, or the suite "
              "was given a connection only)");
}

// Reads `link` until the robot closes it (true) or `wait` passes (false).
Result<bool> ClosedWithin(RawLink& link, Duration wait) {
  const TimePoint deadline = link.clock().Now() + wait;
  while (link.clock().Now() < deadline) {
    Result<std::optional<RawFrame>> frame = link.Read(deadline - link.clock().Now());
    if (!frame) {
      if (frame.error().code == ErrorCode::kDisconnected) return true;
      return frame.error();
    }
    if (!frame->has_value()) return false;
  }
  return false;
}

Outcome SecondServer(Suite& s) {
  if (!s.options.open_another) return NoSecondConnection();
  Result<std::unique_ptr<ByteStream>> other = s.options.open_another();
  if (!other) return Fail("opening a second connection: " + other.error().message);
  const Duration wait = std::min<Duration>(s.options.reply_timeout, kOtherConnectionWait);
  RawLink link(**other, s.probe.link().clock());
  Probe probe(link, wait);
  protocol::Hello hello = MakeHello(s);
  hello.session_id = ~s.hello.session_id;  // another server's session
  if (hello.session_id == 0) hello.session_id = 1;
  Result<Message> reply = probe.Ask(hello, MessageType::kError, wait);
  if (!reply) return Fail("a HELLO on a second connection: " + reply.error().message);
  const auto& e = std::get<protocol::ErrorMessage>(*reply);
  if (e.kind != protocol::ErrorKind::kBusy) {
    return Fail("a HELLO of another session on a second connection answered by " +
                Describe(*reply) + ", not busy");
  }
  Result<bool> closed = ClosedWithin(link, kCloseWait);
  if (!closed) return Fail(closed.error().message);
  if (!*closed) {
    return Fail("ERROR busy \"" + e.text + "\", but the second connection was still open " +
                MillisText(kCloseWait) + " later");
  }
  return Pass("a HELLO of another session on a second connection: ERROR busy \"" + e.text +
              "\", that connection closed; the first one served on");
}

Outcome Takeover(Suite& s) {
  if (!s.options.open_another) return NoSecondConnection();
  // A reply left unacknowledged on the first connection, as if its ACK had been lost.
  RawLink& old_link = s.probe.link();
  old_link.set_auto_ack(false);
  Result<SentCommand> ask = s.probe.Command(protocol::GetPose{});
  if (!ask) return Fail(ask.error().message);
  Result<Message> first = s.probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!first) return Fail(first.error().message);

  Result<std::unique_ptr<ByteStream>> other = s.options.open_another();
  if (!other) return Fail("opening a new connection: " + other.error().message);
  const Duration wait = std::min<Duration>(s.options.reply_timeout, kOtherConnectionWait);
  RawLink link(**other, old_link.clock());
  Probe probe(link, wait);
  const protocol::Hello hello = MakeHello(s);  // the live session's id
  Result<Message> reply = probe.Ask(hello, MessageType::kHelloAck, wait);
  if (!reply) return Fail("a HELLO of the live session on a new connection: " +
                          reply.error().message);
  const auto& ack = std::get<protocol::HelloAck>(*reply);
  if (!ack.resumed) return Fail("HELLO_ACK on the new connection is not resumed");
  // README section 7.3: right after HELLO_ACK, the replies not yet acknowledged.
  Result<Message> again =
      probe.NextReplyOf({ask->number}, s.options.reply_timeout, "POSE_REPORT sent again");
  if (!again) {
    return Fail("the POSE_REPORT #" + std::to_string(ask->number) + " left unacknowledged: " +
                again.error().message);
  }
  if (!(*again == *first)) {
    return Fail("sent again as " + Describe(*again) + ", not as the POSE_REPORT of before");
  }
  // The session's numbering goes on on the new connection.
  Result<SentCommand> next = probe.Command(protocol::GetPose{s.probe.TakeNumber()});
  if (!next) return Fail("GET_POSE on the new connection: " + next.error().message);
  Result<Message> pose = probe.Expect(MessageType::kPoseReport, s.options.reply_timeout);
  if (!pose) return Fail("GET_POSE on the new connection: " + pose.error().message);
  Result<bool> closed = ClosedWithin(old_link, kCloseWait);
  if (!closed) return Fail(closed.error().message);
  if (!*closed) {
    return Fail("the new connection took over, but the old one was still open " +
                MillisText(kCloseWait) + " later");
  }
  return Pass("HELLO of the live session on a new connection: HELLO_ACK resumed, POSE_REPORT #" +
              std::to_string(ask->number) + " left unacknowledged sent again, GET_POSE answered, "
              "the old connection closed");
}

constexpr CheckDef kConnectionChecks[] = {
    {"second-server",
     "a HELLO of another session on a second connection is refused with ERROR busy and that "
     "connection closed",
     false, SecondServer},
    {"takeover",
     "a HELLO of the live session on a new connection takes over: resumed, unacknowledged "
     "replies sent again, the old connection closed",
     false, Takeover},
};

}  // namespace

std::span<const CheckDef> ConnectionChecks() { return kConnectionChecks; }

}  // namespace nxtmap::conformance::checks
