#include "robot-client/app/robot_host.h"

#include <chrono>
#include <list>
#include <string>
#include <variant>

#include "common/duration_text.h"

namespace nxtmap::robot {
namespace {

// How long a refused second client is given to read its refusal before it is closed.
constexpr Duration kRefusalLinger = std::chrono::milliseconds(200);
// How often the listener is looked at for a second client while one is served.
constexpr Duration kSecondClientPoll = std::chrono::milliseconds(100);

// A second client while a session's server is served (README "One server at a time"): its
// HELLO is answered with ERROR busy and the link closed, unless the HELLO is the served
// session's (the same server over a new link: a takeover).
struct Intruder {
  std::unique_ptr<ByteStream> stream;
  std::unique_ptr<protocol::Connection> connection;
  TimePoint until;
  bool refused = false;
};

void LogWatchdog(const CommandLoop& loop, int& seen, const HostLog& log) {
  if (!log || loop.watchdog_stops() == seen) return;
  seen = loop.watchdog_stops();
  const WatchdogStop& w = *loop.last_watchdog_stop();
  log("watchdog: the server was silent for " + MillisText(w.silent) + ": brake sent " +
      MillisText(w.braked_after) + " and confirmed " + MillisText(w.stopped_after) +
      " after its last frame");
}

// Once: the drive gives no wheel counts, so no TACHO_REPORT is sent.
void LogTacho(const CommandLoop& loop, bool& logged, const HostLog& log) {
  if (!log || logged || !loop.tacho().unavailable()) return;
  logged = true;
  log("no TACHO_REPORT: " + loop.tacho().unavailable()->message);
}

}  // namespace

Status ServeConnections(LinkSource& source, RobotHardware hardware, Clock& link_clock,
                        const HostOptions& options, const std::atomic<bool>& stop,
                        const HostLog& log) {
  CommandLoop loop(nullptr, hardware, link_clock, options.robot);
  int watchdog_stops = 0;
  bool tacho_logged = false;
  std::unique_ptr<ByteStream> taken_over;
  std::optional<protocol::Hello> takeover_hello;
  std::optional<protocol::LinkStats> last_stats;  // the last connection's, for its RTT
  while (!stop.load()) {
    std::unique_ptr<ByteStream> stream = std::move(taken_over);
    if (!stream) {
      // Between connections the motion of the session goes on, watched by the watchdog.
      const Duration poll = loop.busy() ? Duration(options.robot.motion_poll) : options.accept_poll;
      Result<std::unique_ptr<ByteStream>> next = source.Next(poll);
      if (!next) return next.error();
      stream = std::move(next).value();
      if (!stream) {
        (void)loop.StepDetached();
        LogWatchdog(loop, watchdog_stops, log);
        continue;
      }
    }
    if (log) log("connected: " + stream->Describe());
    protocol::ConnectionOptions connection_options = options.connection;
    if (last_stats) connection_options.initial_rto = protocol::InitialRtoAfter(*last_stats, options.connection);
    protocol::Connection connection(*stream, link_clock, connection_options);
    loop.Attach(connection, std::move(takeover_hello));
    takeover_hello.reset();
    std::list<Intruder> intruders;
    TimePoint next_look = link_clock.Now();
    // A second client: refused, or (the served session's HELLO) the new link of the session,
    // which ends this connection, also in the middle of a send to it.
    const auto watch_listener = [&] {
      if (!source.accepts_many() || taken_over || link_clock.Now() < next_look) return;
      next_look = link_clock.Now() + kSecondClientPoll;
      Result<std::unique_ptr<ByteStream>> other = source.Next(Duration::zero());
      if (other && *other) {
        if (log) log("second client " + (*other)->Describe() + " while serving " + stream->Describe());
        Intruder intruder;
        intruder.stream = std::move(other).value();
        intruder.connection =
            std::make_unique<protocol::Connection>(*intruder.stream, link_clock, options.connection);
        intruder.until = link_clock.Now() + options.robot.handshake_deadline;
        intruders.push_back(std::move(intruder));
      }
      for (auto it = intruders.begin(); it != intruders.end();) {
        Result<std::optional<protocol::Message>> got = it->connection->Receive(Duration::zero());
        bool done = !got || link_clock.Now() >= it->until;
        if (got && got->has_value()) {
          if (const auto* hello = std::get_if<protocol::Hello>(&**got)) {
            if (!it->refused && hello->session_id != 0 && hello->session_id == loop.session_id() &&
                hello->major == protocol::kProtocolMajor && loop.Accepts(*hello)) {
              // The served session's server over a new link: the old one is dead.
              if (log) log("takeover: session " + std::to_string(hello->session_id) +
                           " continues on " + it->stream->Describe());
              takeover_hello = *hello;
              taken_over = std::move(it->stream);
              it->connection.reset();
              intruders.erase(it);
              stream->Close();  // a send under way to the old link ends at once
              return;
            }
            // Best-effort, so that the served session never waits on a stranger; sent again
            // for each HELLO it retries until it is closed.
            protocol::ErrorMessage busy{protocol::ErrorKind::kBusy, "serving another server"};
            (void)it->connection->SendBestEffort(busy);
            if (!it->refused && log) {
              log("refused " + it->stream->Describe() + ": serving another server");
            }
            if (!it->refused) it->until = link_clock.Now() + kRefusalLinger;
            it->refused = true;
          }
        }
        if (done) {
          if (it->stream) it->stream->Close();
          it = intruders.erase(it);
        } else {
          ++it;
        }
      }
    };
    loop.SetWaitHook(watch_listener);
    Status over;
    while (!stop.load() && !taken_over) {
      over = loop.Step();
      LogWatchdog(loop, watchdog_stops, log);
      LogTacho(loop, tacho_logged, log);
      if (!over) break;
      watch_listener();
    }
    loop.SetWaitHook(nullptr);
    for (Intruder& i : intruders) {
      if (i.stream) i.stream->Close();
    }
    loop.Detach();
    last_stats = connection.stats();
    stream->Close();
    if (log) {
      log("link over: " + (taken_over ? std::string("taken over by a new link of the session")
                           : over    ? std::string("stopped")
                                     : over.error().ToString()) +
          (loop.busy() ? "; the motion goes on until the watchdog stops it" : ""));
    }
    if (log && hardware.health) log(hardware.health());
  }
  return Status::Ok();
}

}  // namespace nxtmap::robot
