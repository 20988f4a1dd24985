// The request helpers declared in protocol/connection.h (README "Session flow"): a command
// and the reply it waits for (NextReply, Request), and a sweep gathered from, or split
// into, SWEEP_READINGS frames (RequestSweep, SendSweep).

#include "common/duration_text.h"
#include "protocol/connection.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "protocol/codec.h"
#include "protocol/error_text.h"

namespace nxtmap::protocol {
namespace {

using detail::RefusedError;

Duration Remaining(const Connection& c, TimePoint deadline) {
  return std::max(Duration::zero(), deadline - c.now());
}

}  // namespace

Result<Message> NextReply(Connection& connection, TimePoint deadline, const std::string& awaited,
                          const std::atomic<bool>* cancel,
                          const std::function<bool(const Message&)>& accept) {
  for (;;) {
    if (cancel != nullptr && cancel->load()) {
      return MakeError(ErrorCode::kCancelled, "stopped on request while waiting for " + awaited);
    }
    Duration wait = Remaining(connection, deadline);
    if (cancel != nullptr) wait = std::min(wait, kCancelPollInterval);
    Result<std::optional<Message>> got = connection.Receive(wait);
    if (!got.ok()) return got.error();
    if (!got->has_value()) {
      if (connection.now() >= deadline) return MakeError(ErrorCode::kTimeout, "no " + awaited);
      continue;  // one slice of a cancellable wait passed
    }
    if (std::holds_alternative<Heartbeat>(**got) || IsStatusReport(TypeOf(**got))) continue;
    if (accept && !accept(**got)) continue;  // a late answer to an earlier command
    return std::move(**got);
  }
}

namespace {

// The send of a command: acknowledged by its ACK or, if every ACK was lost, by its answer.
SendOptions CommandSend(const Message& command) {
  SendOptions o;
  o.answered = [type = TypeOf(command), id = CommandOf(command)](const Message& m) {
    return Answers(m, type, id);
  };
  return o;
}

}  // namespace

Result<Message> Request(Connection& connection, const Message& command, MessageType reply,
                        Duration timeout, const std::atomic<bool>* cancel) {
  const TimePoint deadline = connection.now() + timeout;
  const MessageType sent = TypeOf(command);
  const CommandId id = CommandOf(command);
  if (Status s = connection.SendReliable(command, CommandSend(command)); !s.ok()) {
    return s.error();
  }
  Result<Message> got = NextReply(
      connection, deadline,
      std::string(ToString(reply)) + " reply to " + ToString(sent) + " within " +
          MillisText(timeout),
      cancel, [sent, id](const Message& m) { return Answers(m, sent, id); });
  if (!got.ok()) return got;
  if (const auto* e = std::get_if<ErrorMessage>(&*got)) return RefusedError(sent, *e);
  if (TypeOf(*got) != reply) {
    return MakeError(ErrorCode::kProtocol, std::string("expected ") + ToString(reply) +
                                               " in reply to " + ToString(sent) + ", got " +
                                               ToString(TypeOf(*got)));
  }
  return got;
}

Result<std::vector<SonarReading>> RequestSweep(Connection& connection,
                                               const SweepRequest& request, Duration timeout,
                                               const std::atomic<bool>* cancel) {
  const TimePoint deadline = connection.now() + timeout;
  const CommandId id = request.command;
  if (Status s = connection.SendReliable(request, CommandSend(request)); !s.ok()) {
    return s.error();
  }
  std::vector<std::optional<SonarReading>> slots;
  std::optional<int> total;  // from the first frame: the count, or fewer if interrupted
  std::size_t filled = 0;
  const auto ours = [id](const Message& m) {
    return Answers(m, MessageType::kSweepRequest, id);
  };
  do {
    Result<Message> got = NextReply(connection, deadline,
                                    "complete SWEEP_READINGS (" + std::to_string(filled) + " of " +
                                        std::to_string(request.count) + " in) within " +
                                        MillisText(timeout),
                                    cancel, ours);
    if (!got.ok()) return got.error();
    if (const auto* e = std::get_if<ErrorMessage>(&*got)) {
      return RefusedError(MessageType::kSweepRequest, *e);
    }
    const auto& part = std::get<SweepReadings>(*got);
    if (part.total > request.count || (total && part.total != *total)) {
      return MakeError(ErrorCode::kProtocol,
                       "sweep of " + std::to_string(request.count) + " answered with a total of " +
                           std::to_string(part.total) +
                           (total ? " after " + std::to_string(*total) : std::string()));
    }
    if (!total) {
      total = part.total;
      slots.resize(static_cast<std::size_t>(*total));
    }
    for (std::size_t i = 0; i < part.readings.size(); ++i) {
      std::optional<SonarReading>& slot = slots[static_cast<std::size_t>(part.first_index) + i];
      // A frame sent again (the robot re-delivers its reply after a reconnect): the first
      // copy stands.
      if (slot) continue;
      slot = part.readings[i];
      ++filled;
    }
  } while (filled < slots.size());
  std::vector<SonarReading> readings;
  readings.reserve(slots.size());
  for (const auto& slot : slots) readings.push_back(*slot);
  return readings;
}

Status SendSweep(Connection& connection, const std::vector<SonarReading>& readings,
                 CommandId command) {
  if (readings.size() > 255) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "a sweep of " + std::to_string(readings.size()) + " readings (at most 255)");
  }
  for (const SweepReadings& part : SplitSweep(readings)) {
    if (Status s = connection.SendReliable(WithCommand(part, command)); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace nxtmap::protocol
