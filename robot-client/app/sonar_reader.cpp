#include "robot-client/app/sonar_reader.h"

#include <cmath>
#include <utility>

namespace nxtmap::robot {

Status Validate(const SonarReaderOptions& options) {
  if (Status valid = ValidateSonarFilterOptions(options.filter); !valid.ok()) {
    return InvalidArgument("sonar filter: " + valid.error().message);
  }
  if (!std::isfinite(options.bearing_rad)) {
    return MakeError(ErrorCode::kInvalidArgument, "sonar bearing: must be finite");
  }
  return Status::Ok();
}

SonarReader::SonarReader(RangeSensor& sensor, Drive& drive, SonarReaderOptions options,
                         Clock* clock)
    : filtered_(sensor, options.filter),
      drive_(drive),
      options_(std::move(options)),
      clock_(clock),
      epoch_(clock != nullptr ? clock->Now() : TimePoint{}) {}

Result<SonarReading> SonarReader::Take() {
  // The pose first: the robot stands still while it pings.
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  const double taken_s = clock_ != nullptr ? ToSeconds(clock_->Now() - epoch_) : 0.0;
  Result<Echoes> echoes = filtered_.PingEchoes();
  if (!echoes) {
    const Error& range = echoes.error();
    // A brick that is gone ends the command; a sensor that failed every ping of this
    // reading (I2C errors, timeouts) gives a failed reading, and the sweep goes on.
    if (range.code == ErrorCode::kDisconnected) return range;
    return SonarReading{options_.bearing_rad, std::nullopt, *pose, /*failed=*/true, taken_s, {}};
  }
  SonarReading reading{options_.bearing_rad, std::nullopt, *pose, /*failed=*/false, taken_s, {}};
  if (!echoes->empty()) {
    reading.range_m = echoes->front();
    reading.more_echoes_m.assign(echoes->begin() + 1, echoes->end());
  }
  return reading;
}

}  // namespace nxtmap::robot
