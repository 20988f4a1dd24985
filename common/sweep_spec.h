#pragma once
// A sweep: `count` sonar readings `step_rad` apart, the robot turning in place between them.
// The default is the seed report's ("Lego Robot Remote Mapping", section 4.3: "A reading set
// consists of twenty-three sonar range readings, angled fifteen degrees between each"); the
// protocol's SWEEP_REQUEST, the session's options and the mapping code all start from it.

#include "common/angle.h"

namespace nxtmap {

inline constexpr int kSweepReadings = 23;
inline constexpr double kSweepStepRad = DegToRad(15.0);
// The most readings a sweep can have: SWEEP_REQUEST carries the count in one byte
// (protocol/README.md). A robot may accept fewer (its HELLO_ACK's max sweep count).
inline constexpr int kMaxSweepReadings = 255;

struct SweepSpec {
  int count = kSweepReadings;
  double step_rad = kSweepStepRad;
  friend bool operator==(const SweepSpec&, const SweepSpec&) = default;
};

}  // namespace nxtmap
