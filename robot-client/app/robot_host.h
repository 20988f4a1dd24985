#pragma once
// Runs the command loop over one connection after another, as long as the robot is on:
// for TCP the robot listens and accepts the server's connection, as the NXT waits for the
// server's Bluetooth connection; a serial or RFCOMM endpoint is (re)opened. The Drive
// outlives every connection, so a reconnecting server finds the odometry where it was.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "common/byte_stream.h"
#include "common/clock.h"
#include "common/result.h"
#include "protocol/connection.h"
#include "robot-client/app/command_loop.h"

namespace nxtmap::robot {

// Where connections come from.
class LinkSource {
 public:
  virtual ~LinkSource() = default;
  // The next connection; nullptr (not an error) when none came within `timeout`. An error
  // is a source that cannot give any more (a listener that failed).
  virtual Result<std::unique_ptr<ByteStream>> Next(Duration timeout) = 0;
  virtual std::string Describe() const = 0;
  // Whether Next can give a second connection while one is served (a listener): it is then
  // asked, and a second client refused (README "One server at a time").
  virtual bool accepts_many() const { return false; }
};

struct HostOptions {
  RobotOptions robot;
  protocol::ConnectionOptions connection;
  // How long one wait for a connection lasts before `stop` is looked at again.
  std::chrono::milliseconds accept_poll{100};
  // Pause before reopening an endpoint that failed to open (serial, RFCOMM, TCP connect).
  std::chrono::milliseconds reopen_delay{1000};
};

// Progress lines for the program's log ("connected: tcp://...", "link over: ...").
using HostLog = std::function<void(const std::string&)>;

// Serves connections from `source` until `stop` turns true or the source fails (returned).
// Each connection gets its own Connection; one CommandLoop serves them all, so a session
// survives a dropped link: between connections its motion goes on, watched by the watchdog
// (which stops it if no new link comes within the watchdog's period), and its replies wait.
// While a connection is served, a second client of a listening source is refused with
// ERROR busy, unless its HELLO carries the served session's id: the old link is then
// dropped and the new one serves the session.
// `link_clock` times the links (real time).
Status ServeConnections(LinkSource& source, RobotHardware hardware, Clock& link_clock,
                        const HostOptions& options, const std::atomic<bool>& stop,
                        const HostLog& log);

}  // namespace nxtmap::robot
