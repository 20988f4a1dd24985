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

SonarReader::SonarReader(RangeSensor& sensor, Drive& drive, SonarReaderOptions options)
    : filtered_(sensor, options.filter), drive_(drive), options_(std::move(options)) {}

Result<SonarReading> SonarReader::Take() {
  // The pose first: the robot stands still while it pings.
  Result<Pose2> pose = drive_.OdometryPose();
  if (!pose) return pose.error();
  Result<std::optional<double>> range = filtered_.Ping();
  if (!range) return range.error();
  return SonarReading{options_.bearing_rad, *range, *pose};
}

}  // namespace nxtmap::robot
