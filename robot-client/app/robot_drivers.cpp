#include "robot-client/app/robot_drivers.h"

#include <string>
#include <utility>

#include "common/angle.h"
#include "common/clock.h"
#include "common/world/arenas.h"
#include "protocol/transport/endpoint_uri.h"
#include "protocol/transport/open.h"
#include "robot-client/app/serving_clock.h"
#include "robot-client/app/serving_stream.h"
#include "robot-client/nxt/nxt_brick.h"
#include "robot-client/nxt/nxt_drive.h"
#include "robot-client/nxt/nxt_ultrasonic.h"
#include "common/world/world.h"

namespace nxtmap::robot {
namespace {

// A LEGO NXT over direct commands: the brick's byte stream, the brick client, the drive
// and the ultrasonic sensor, all on the real clock. The stream and the clock serve the
// server's link while the brick is busy: its replies' waits (serving_stream.h) and the
// drive's and the sensor's own waits (serving_clock.h).
class NxtDriver final : public RobotDriver {
 public:
  NxtDriver(std::unique_ptr<ByteStream> stream, double wheel_diameter_m, double track_width_m)
      : stream_(std::make_unique<ServingStream>(std::move(stream))),
        brick_(*stream_),
        wheel_diameter_m_(wheel_diameter_m),
        track_width_m_(track_width_m) {}

  Status Init(const nxt::NxtDriveConfig& drive, const nxt::NxtUltrasonicConfig& sonar) {
    Result<std::unique_ptr<nxt::NxtDrive>> d = nxt::NxtDrive::Create(brick_, clock_, drive);
    if (!d) return d.error();
    drive_ = std::move(d).value();
    Result<std::unique_ptr<nxt::NxtUltrasonic>> u =
        nxt::NxtUltrasonic::Create(brick_, clock_, sonar);
    if (!u) return u.error();
    sonar_ = std::move(u).value();
    return Status::Ok();
  }

  RobotHardware hardware() override {
    // The brick switches itself off after its sleep time unless kept alive (docs/nxt.md).
    return {*drive_, *sonar_, clock_, [this] { return brick_.KeepAliveNoReply(); },
            [this](std::function<void()> hook) {
              stream_->SetHook(hook);
              clock_.SetHook(std::move(hook));
            },
            [this]() -> Result<int> {
              Result<std::uint16_t> mv = brick_.BatteryMillivolts();
              if (!mv) return mv.error();
              return static_cast<int>(*mv);
            },
            [this] {
              return "sonar on port " + std::to_string(sonar_->config().port + 1) + ": " +
                     std::to_string(sonar_->retries()) + " queries retried, " +
                     std::to_string(sonar_->failed_queries()) + " failed every try";
            },
            [this] { return drive_->BrakeNow(); }};
  }

  void Describe(protocol::Capabilities& capabilities) const override {
    capabilities.wheel_diameter_m = wheel_diameter_m_;
    capabilities.track_width_m = track_width_m_;
    capabilities.sonar_range_m = nxt::kUltrasonicReliableRangeM;
    capabilities.sonar_half_angle_rad = DegToRad(nxt::kUltrasonicHalfAngleDeg);
    capabilities.sonar_error_m = nxt::kUltrasonicErrorM;
  }

  Status Finish() override { return drive_->Stop(); }

 private:
  std::unique_ptr<ServingStream> stream_;
  nxt::NxtBrick brick_;
  SteadyClock steady_clock_;
  ServingClock clock_{steady_clock_};
  double wheel_diameter_m_, track_width_m_;
  std::unique_ptr<nxt::NxtDrive> drive_;
  std::unique_ptr<nxt::NxtUltrasonic> sonar_;
};

Result<std::uint8_t> MotorPort(const std::string& flag, const std::string& name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'C') {
    return static_cast<std::uint8_t>(name[0] - 'A');
  }
  return MakeError(ErrorCode::kInvalidArgument, flag + ": '" + name + "' is not A, B or C");
}

}  // namespace

Result<std::unique_ptr<RobotDriver>> MakeNxtDriver(const DriverOptions& options) {
  if (options.nxt_uri.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--nxt: the NXT driver needs the brick's stream, e.g. "
                     "serial:///dev/rfcomm0");
  }
  Result<std::uint8_t> left = MotorPort("--left-motor", options.left_motor);
  if (!left) return left.error();
  Result<std::uint8_t> right = MotorPort("--right-motor", options.right_motor);
  if (!right) return right.error();
  if (options.sonar_port < 1 || options.sonar_port > 4) {
    return MakeError(ErrorCode::kInvalidArgument, "--sonar-port: must be 1 to 4");
  }
  nxt::NxtDriveConfig drive;
  drive.left_port = *left;
  drive.right_port = *right;
  drive.wheel_diameter_m = options.wheel_diameter_m;
  drive.track_width_m = options.track_width_m;
  if (Status valid = nxt::ValidateNxtDriveConfig(drive); !valid.ok()) {
    return InvalidArgument("nxt drive: " + valid.error().message);
  }
  nxt::NxtUltrasonicConfig sonar;
  sonar.port = static_cast<std::uint8_t>(options.sonar_port - 1);

  Result<transport::EndpointUri> uri = transport::ParseEndpointUri(options.nxt_uri);
  if (!uri) return MakeError(uri.error().code, "--nxt: " + uri.error().message);
  Result<std::unique_ptr<ByteStream>> stream = transport::Open(*uri, std::chrono::seconds(10));
  if (!stream) {
    return MakeError(stream.error().code,
                     "--nxt " + options.nxt_uri + ": " + stream.error().message);
  }
  auto driver = std::make_unique<NxtDriver>(std::move(stream).value(), options.wheel_diameter_m,
                                            options.track_width_m);
  if (Status s = driver->Init(drive, sonar); !s) {
    return MakeError(s.error().code, "NXT at " + options.nxt_uri + ": " + s.error().message);
  }
  return std::unique_ptr<RobotDriver>(std::move(driver));
}

Result<std::unique_ptr<RobotDriver>> MakeDriver(const DriverOptions& options) {
  if (options.driver == "sim") return MakeSimDriver(options);
  if (options.driver == "nxt") return MakeNxtDriver(options);
  return MakeError(ErrorCode::kInvalidArgument,
                   "--driver: unknown driver '" + options.driver + "' (sim or nxt)");
}

std::string BuiltInArenaList() {
  std::string list;
  for (const std::string& name : world::BuiltInArenaNames()) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

}  // namespace nxtmap::robot
