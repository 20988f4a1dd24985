#include "robot-client/app/robot_host.h"

#include <chrono>
#include <string>

#include "common/duration_text.h"

namespace nxtmap::robot {
Status ServeConnections(LinkSource& source, RobotHardware hardware, Clock& link_clock,
                        const HostOptions& options, const std::atomic<bool>& stop,
                        const HostLog& log) {
  while (!stop.load()) {
    Result<std::unique_ptr<ByteStream>> next = source.Next(options.accept_poll);
    if (!next) return next.error();
    std::unique_ptr<ByteStream> stream = std::move(next).value();
    if (!stream) continue;
    if (log) log("connected: " + stream->Describe());
    protocol::Connection connection(*stream, link_clock, options.connection);
    Status over;
    {
      CommandLoop loop(connection, hardware, link_clock, options.robot);
      int watchdog_stops = 0;
      while (!stop.load()) {
        over = loop.Step();
        if (log && loop.watchdog_stops() != watchdog_stops) {
          watchdog_stops = loop.watchdog_stops();
          const WatchdogStop& w = *loop.last_watchdog_stop();
          log("watchdog: the server was silent for " + MillisText(w.silent) +
              ": brake sent " + MillisText(w.braked_after) + " and confirmed " +
              MillisText(w.stopped_after) + " after its last frame");
        }
        if (!over) break;
      }
    }
    stream->Close();
    (void)hardware.drive.Stop();
    if (log) log("link over: " + (over ? std::string("stopped") : over.error().ToString()));
    if (log && hardware.health) log(hardware.health());
  }
  return Status::Ok();
}

}  // namespace nxtmap::robot
