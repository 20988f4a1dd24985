#pragma once
// The simulated robot in process (--robot sim:WORLD): the robot client's own CommandLoop
// (robot-client/app/) driving nxtmap-robot's simulated robot (robot::SimDriver,
// robot-client/app/sim_driver.h: the same seeds and clocks), on a thread of its own,
// behind a real byte stream (an AF_UNIX socket pair), so the server runs exactly the
// protocol code it runs against a real robot. The robot's motions run on a simulated
// clock: as fast as possible by default (a FakeClock advanced by the loop's own waits), or
// in real time. The server-side end of the stream is handed out once.
//
// Thread safety: the robot thread owns the simulator; the accessors below take the same
// lock as every drive, sonar and clock call of the robot thread, so the session thread can
// read the truth while the robot runs.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "common/byte_stream.h"
#include "common/result.h"
#include "robot-client/sim/sim_options.h"
#include "common/world/world.h"

namespace nxtmap::app {

struct SimHostOptions {
  std::uint64_t seed = 1;  // the simulator's generators (motion and sonar noise)
  bool realtime = false;   // motions take real time; else as fast as possible
  sim::SimOptions sim;     // the body, motion noise, speeds and sonar (the config's `sim`)
};

struct SimTruth {
  double robot_time_s = 0.0;  // the simulator's clock since the start
  Pose2 true_pose;
};

class SimHost {
 public:
  // Starts the robot thread in `world`.
  static Result<std::unique_ptr<SimHost>> Start(const world::World& world, SimHostOptions options);
  ~SimHost();  // stops the robot thread and joins it
  SimHost(const SimHost&) = delete;
  SimHost& operator=(const SimHost&) = delete;

  // The server's end of the link; nullptr after the first call.
  std::unique_ptr<ByteStream> TakeServerStream();

  SimTruth Truth() const;
  const world::World& world() const;
  // The robot loop's final status once its thread has ended (the link went away).
  std::optional<Status> RobotStatus() const;

  struct Parts;  // the simulator and the command loop (sim_host.cpp)

 private:
  explicit SimHost(std::unique_ptr<Parts> parts);
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<ByteStream> server_end_;
  std::thread thread_;
};

}  // namespace nxtmap::app
