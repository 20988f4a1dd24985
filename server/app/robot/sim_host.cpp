#include "server/app/robot/sim_host.h"

#include <utility>

#include "common/clock.h"
#include "protocol/connection.h"
#include "protocol/transport/socket_pair.h"
#include "robot-client/app/command_loop.h"
#include "robot-client/app/sim_driver.h"

namespace nxtmap::app {
namespace {

// The decorators below serialise every call of the robot thread into the simulator with
// the truth queries of the session thread (one recursive lock: a drive call may read the
// clock).
class LockedClock final : public Clock {
 public:
  LockedClock(Clock& inner, std::recursive_mutex& mutex) : inner_(inner), mutex_(mutex) {}
  TimePoint Now() const override {
    std::lock_guard lock(mutex_);
    return inner_.Now();
  }
  void SleepFor(Duration d) override {
    std::unique_lock lock(mutex_);
    inner_.SleepFor(d);  // a FakeClock advances at once (the real-time clock is not locked)
  }

 private:
  Clock& inner_;
  std::recursive_mutex& mutex_;
};

class LockedDrive final : public robot::Drive {
 public:
  LockedDrive(robot::Drive& inner, std::recursive_mutex& mutex) : inner_(inner), mutex_(mutex) {}
  Status StartRotate(double angle_rad) override {
    std::lock_guard lock(mutex_);
    return inner_.StartRotate(angle_rad);
  }
  Status StartTravel(double distance_m) override {
    std::lock_guard lock(mutex_);
    return inner_.StartTravel(distance_m);
  }
  Result<bool> Update() override {
    std::lock_guard lock(mutex_);
    return inner_.Update();
  }
  Status Stop() override {
    std::lock_guard lock(mutex_);
    return inner_.Stop();
  }
  Result<Pose2> OdometryPose() override {
    std::lock_guard lock(mutex_);
    return inner_.OdometryPose();
  }
  Status SetOdometryPose(const Pose2& pose) override {
    std::lock_guard lock(mutex_);
    return inner_.SetOdometryPose(pose);
  }
  Result<robot::WheelCounts> WheelRotationCounts() override {
    std::lock_guard lock(mutex_);
    return inner_.WheelRotationCounts();
  }

 private:
  robot::Drive& inner_;
  std::recursive_mutex& mutex_;
};

class LockedSensor final : public robot::RangeSensor {
 public:
  LockedSensor(robot::RangeSensor& inner, std::recursive_mutex& mutex)
      : inner_(inner), mutex_(mutex) {}
  Result<robot::Echoes> PingEchoes() override {
    std::lock_guard lock(mutex_);
    return inner_.PingEchoes();
  }

 private:
  robot::RangeSensor& inner_;
  std::recursive_mutex& mutex_;
};

// The simulated robot of nxtmap-robot --driver sim with the host's seed, clock and
// simulator options.
robot::DriverOptions DriverOptionsFor(const SimHostOptions& options) {
  robot::DriverOptions driver;
  driver.seed = options.seed;
  driver.realtime = options.realtime;
  driver.sim = options.sim;
  return driver;
}

}  // namespace

struct SimHost::Parts {
  Parts(const world::World& world, const SimHostOptions& options)
      : driver(world, DriverOptionsFor(options)),
        hardware(driver.hardware()),
        locked_clock(hardware.clock, mutex),
        locked_drive(hardware.drive, mutex),
        locked_sensor(hardware.sensor, mutex),
        realtime(options.realtime) {}

  mutable std::recursive_mutex mutex;
  robot::SimDriver driver;
  robot::RobotHardware hardware;  // the driver's, unlocked
  LockedClock locked_clock;
  LockedDrive locked_drive;
  LockedSensor locked_sensor;
  bool realtime;

  SteadyClock link_clock;
  std::unique_ptr<ByteStream> robot_end;
  std::atomic<bool> stop{false};
  mutable std::mutex status_mutex;
  std::optional<Status> status;

  void Run() {
    protocol::Connection connection(*robot_end, link_clock);
    robot::RobotOptions robot_options;
    robot_options.name = "nxtmap-sim";
    // In process there is no link latency to make up for (move_executor.h, predict_stop).
    robot_options.move.predict_stop = false;
    driver.Describe(robot_options.capabilities);
    // A real-time clock sleeps outside the lock, so the session thread is not held up.
    Clock& clock = realtime ? hardware.clock : static_cast<Clock&>(locked_clock);
    robot::CommandLoop loop(connection,
                            {locked_drive, locked_sensor, clock, {}, {}, hardware.battery_mv, {}, {}},
                            link_clock, robot_options);
    Status result;
    while (!stop.load()) {
      if (Status s = loop.Step(); !s.ok()) {
        result = s;
        break;
      }
    }
    (void)locked_drive.Stop();
    robot_end->Close();
    std::lock_guard lock(status_mutex);
    status = result;
  }
};

Result<std::unique_ptr<SimHost>> SimHost::Start(const world::World& world, SimHostOptions options) {
  auto parts = std::make_unique<Parts>(world, options);
  Result<transport::StreamPair> pair = transport::MakeSocketStreamPair("sim:" + world.name);
  if (!pair.ok()) return pair.error();
  parts->robot_end = std::move(pair->second);
  std::unique_ptr<SimHost> host(new SimHost(std::move(parts)));
  host->server_end_ = std::move(pair->first);
  Parts* p = host->parts_.get();
  host->thread_ = std::thread([p] { p->Run(); });
  return host;
}

SimHost::SimHost(std::unique_ptr<Parts> parts) : parts_(std::move(parts)) {}

SimHost::~SimHost() {
  parts_->stop.store(true);
  if (thread_.joinable()) thread_.join();
}

std::unique_ptr<ByteStream> SimHost::TakeServerStream() { return std::move(server_end_); }

SimTruth SimHost::Truth() const {
  std::lock_guard lock(parts_->mutex);
  return {parts_->driver.robot_time_s(), parts_->driver.true_pose()};
}

const world::World& SimHost::world() const { return parts_->driver.world(); }

std::optional<Status> SimHost::RobotStatus() const {
  std::lock_guard lock(parts_->status_mutex);
  return parts_->status;
}

}  // namespace nxtmap::app
