#pragma once
// One sonar reading as the server receives it (common/sonar_reading.h): the seed 4.1
// filtered range (robot-client/hardware/sonar_filter.h: several pings, out-of-character
// ones discarded) with the later echoes of the ping the filter chose, the sensor's bearing
// on the robot, and the odometry pose it was taken from.

#include "common/clock.h"
#include "common/result.h"
#include "common/sonar_reading.h"
#include "robot-client/hardware/drive.h"
#include "robot-client/hardware/range_sensor.h"
#include "robot-client/hardware/sonar_filter.h"

namespace nxtmap::robot {

struct SonarReaderOptions {
  SonarFilterOptions filter;
  double bearing_rad = 0.0;  // the sensor's direction relative to the heading (0: forward)
};

// Refuses invalid options with a message naming the option.
Status Validate(const SonarReaderOptions& options);

class SonarReader {
 public:
  // Aborts on invalid options (validate them where they are loaded). With `clock`, each
  // reading is stamped with its time since the reader was made (SonarReading::robot_time_s).
  SonarReader(RangeSensor& sensor, Drive& drive, SonarReaderOptions options,
              Clock* clock = nullptr);

  // Pings options.filter.pings times, filters, and stamps the odometry pose. A reading
  // whose every ping failed is returned with `failed` set; only a sensor that is gone
  // (kDisconnected) is an error.
  Result<SonarReading> Take();

 private:
  FilteredRangeSensor filtered_;
  Drive& drive_;
  SonarReaderOptions options_;
  Clock* clock_;
  TimePoint epoch_{};
};

}  // namespace nxtmap::robot
