#pragma once
// A range sensor that answers one ping. Two implementations: the NXT ultrasonic sensor
// over I2C direct commands (robot-client/nxt/) and the simulated sonar (robot-client/sim/).
// Filtering several pings into one reading (seed 4.1) is sonar_filter.h's job.

#include <optional>

#include "common/result.h"

namespace nxtmap::robot {

class RangeSensor {
 public:
  virtual ~RangeSensor() = default;
  // One ping: the range in metres, nullopt for no echo (the NXT's 255).
  virtual Result<std::optional<double>> Ping() = 0;
};

}  // namespace nxtmap::robot
