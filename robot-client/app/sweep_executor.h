#pragma once
// A sweep (docs/algorithms.md, "Mapping loop": 23 readings 15 degrees apart, the robot turning
// in place between readings): reading i is taken facing the start heading + i * step, by
// the odometry, so turn errors do not accumulate; no turn follows the last reading.
// Steppable like MoveExecutor, so the link stays alive and a Stop can end it.

#include <vector>

#include "common/result.h"
#include "common/sonar_reading.h"
#include "protocol/messages.h"
#include "robot-client/app/sonar_reader.h"
#include "robot-client/hardware/drive.h"

namespace nxtmap::robot {

class SweepExecutor {
 public:
  SweepExecutor(Drive& drive, SonarReader& reader);

  // Begins a sweep of request.count readings request.step_rad apart (the count is checked
  // by the caller). Takes the first reading at once.
  Status Start(const protocol::SweepRequest& request);

  // Takes the next reading when the turn towards it is done. Returns true while the sweep
  // is in progress; once false, readings() holds all request.count readings. A drive or
  // sensor failure stops the motors and is returned.
  Result<bool> Step();

  // Stops the motors now and ends the sweep with the readings taken so far.
  Status Abort();

  bool active() const { return active_; }
  const std::vector<SonarReading>& readings() const { return readings_; }

 private:
  // Takes reading readings_.size(), then turns towards the next one or finishes.
  Status ReadAndTurn();

  Drive& drive_;
  SonarReader& reader_;
  protocol::SweepRequest request_;
  double start_heading_rad_ = 0.0;
  bool active_ = false;
  std::vector<SonarReading> readings_;
};

}  // namespace nxtmap::robot
