#pragma once
// One sample of every message, built from wire-exact values (whole mm, cm and 0.1
// degrees, made the way the decoder makes them), so Decode(Encode(m)) == m exactly. Used
// by the protocol tests, the README vectors, the fuzz seeds and the benchmark.

#include <vector>

#include "common/angle.h"
#include "protocol/messages.h"

namespace nxtmap::protocol::testing {

inline double Mm(int mm) { return mm / 1000.0; }
inline double Cm(int cm) { return cm / 100.0; }
inline double Ddeg(int ddeg) { return ddeg / (1800.0 / kPi); }
inline Pose2 WirePose(int x_mm, int y_mm, int theta_ddeg) {
  return {Mm(x_mm), Mm(y_mm), Ddeg(theta_ddeg)};
}

inline SonarReading WireReading(int bearing_ddeg, std::optional<int> range_cm, Pose2 pose) {
  SonarReading r;
  r.bearing_rad = Ddeg(bearing_ddeg);
  if (range_cm) r.range_m = Cm(*range_cm);
  r.odom_pose = pose;
  return r;
}

// The samples, one per MessageType, in MessageType order. These are the messages of the
// README's test vectors.
inline std::vector<Message> SampleMessages() {
  HelloAck hello_ack;
  hello_ack.minor = 0;  // the README's vector is a 1.0 robot's
  hello_ack.name = "nxt-1";
  hello_ack.capabilities.wheel_diameter_m = Mm(56);
  hello_ack.capabilities.track_width_m = Mm(120);
  hello_ack.capabilities.sonar_range_m = Mm(500);
  hello_ack.capabilities.sonar_half_angle_rad = Ddeg(200);
  hello_ack.capabilities.sonar_error_m = Mm(50);
  hello_ack.capabilities.max_sweep_count = 48;
  hello_ack.capabilities.can_move = true;

  SweepReadings sweep;
  sweep.first_index = 3;
  sweep.total = 23;
  sweep.readings = {WireReading(450, 87, WirePose(1000, -250, 900)),
                    WireReading(600, std::nullopt, WirePose(1000, -250, 1050)),
                    WireReading(750, 254, WirePose(1001, -249, 1200))};

  return {
      Hello{1, 0, "nxtmap"},
      hello_ack,
      Heartbeat{123456},
      Ack{},
      ErrorMessage{ErrorKind::kBusy, "moving"},
      MoveTo{WirePose(1500, -300, 900)},
      MoveResult{MoveOutcome::kBlocked, WirePose(1234, -56, -1795)},
      GetPose{},
      PoseReport{WirePose(-2000, 3000, 1800)},
      SetPose{WirePose(250, 125, -450)},
      SweepRequest{23, Ddeg(150)},
      sweep,
      ReadingRequest{},
      Reading{WireReading(0, 42, WirePose(10, 20, 30))},
      Stop{},
      BatteryReport{7940},
  };
}

}  // namespace nxtmap::protocol::testing
