#include "server/app/sim_host.h"

#include <utility>

#include "common/clock.h"
#include "common/fake_clock.h"
#include "common/rng.h"
#include "protocol/connection.h"
#include "protocol/transport/socket_pair.h"
#include "robot-client/app/command_loop.h"
#include "robot-client/sim/sim_drive.h"
#include "robot-client/sim/sim_robot.h"
#include "robot-client/sim/sim_sonar.h"

namespace nxtmap::app {
namespace {

// As robot-client/app/robot_drivers.cpp: the sonar's generator is seeded apart from the
// motion's, so how often the sonar pings does not change the motion noise of a run.
constexpr std::uint64_t kSonarSeedOffset = 0x9E3779B97F4A7C15ull;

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
    inner_.SleepFor(d);  // a FakeClock advances at once; a SteadyClock really sleeps...
  }

 private:
  Clock& inner_;
  std::recursive_mutex& mutex_;
};

// ...so the real-time clock sleeps outside the lock.
class UnlockedSleepClock final : public Clock {
 public:
  TimePoint Now() const override { return steady_.Now(); }
  void SleepFor(Duration d) override { steady_.SleepFor(d); }

 private:
  SteadyClock steady_;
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

 private:
  robot::Drive& inner_;
  std::recursive_mutex& mutex_;
};

class LockedSensor final : public robot::RangeSensor {
 public:
  LockedSensor(robot::RangeSensor& inner, std::recursive_mutex& mutex)
      : inner_(inner), mutex_(mutex) {}
  Result<std::optional<double>> Ping() override {
    std::lock_guard lock(mutex_);
    return inner_.Ping();
  }

 private:
  robot::RangeSensor& inner_;
  std::recursive_mutex& mutex_;
};

}  // namespace

struct SimHost::Parts {
  Parts(const sim::World& w, const SimHostOptions& options)
      : world(w),
        motion_rng(options.seed),
        sonar_rng(options.seed + kSonarSeedOffset),
        sim_clock(options.realtime ? static_cast<Clock*>(&realtime_clock) : &fast_clock),
        body(world, sim::SimRobotOptions{}, motion_rng),
        drive(body, *sim_clock),
        sonar(body, sonar_options, sonar_rng, Pose2{}, sim_clock),
        locked_clock(*sim_clock, mutex),
        locked_drive(drive, mutex),
        locked_sensor(sonar, mutex),
        realtime(options.realtime) {}

  mutable std::recursive_mutex mutex;
  sim::World world;
  Rng motion_rng;
  Rng sonar_rng;
  FakeClock fast_clock;
  UnlockedSleepClock realtime_clock;
  Clock* sim_clock;
  sim::SimSonarOptions sonar_options;
  sim::SimRobot body;
  sim::SimDrive drive;
  sim::SimSonar sonar;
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
    robot_options.capabilities.sonar_range_m = sonar_options.max_range_m;
    robot_options.capabilities.sonar_half_angle_rad = sonar_options.half_angle_rad;
    robot_options.capabilities.sonar_error_m = sonar_options.max_error_m;
    Clock& clock = realtime ? static_cast<Clock&>(realtime_clock) : locked_clock;
    robot::CommandLoop loop(connection, {locked_drive, locked_sensor, clock, {}}, link_clock,
                            robot_options);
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

Result<std::unique_ptr<SimHost>> SimHost::Start(const sim::World& world, SimHostOptions options) {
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
  return {parts_->drive.robot_time_s(), parts_->body.true_pose()};
}

const sim::World& SimHost::world() const { return parts_->world; }

std::optional<Status> SimHost::RobotStatus() const {
  std::lock_guard lock(parts_->status_mutex);
  return parts_->status;
}

}  // namespace nxtmap::app
