#include "robot-client/app/robot_host.h"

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
      while (!stop.load()) {
        over = loop.Step();
        if (!over) break;
      }
    }
    stream->Close();
    (void)hardware.drive.Stop();
    if (log) log("link over: " + (over ? std::string("stopped") : over.error().ToString()));
  }
  return Status::Ok();
}

}  // namespace nxtmap::robot
