#pragma once
// One sample of every message, built from wire-exact values (whole mm, cm, ms and 0.1
// degrees, made the way the decoder makes them), so Decode(Encode(m)) == m exactly. Used
// by the protocol tests, the README vectors, the fuzz seeds and the benchmark.

#include <cstdint>
#include <optional>
#include <vector>

#include "common/angle.h"
#include "protocol/hello_proof.h"
#include "protocol/messages.h"

namespace nxtmap::protocol::testing {

inline double Mm(int mm) { return mm / 1000.0; }
inline double Cm(int cm) { return cm / 100.0; }
inline double Ddeg(int ddeg) { return ddeg / (1800.0 / kPi); }
inline Pose2 WirePose(int x_mm, int y_mm, int theta_ddeg) {
  return {Mm(x_mm), Mm(y_mm), Ddeg(theta_ddeg)};
}

inline SonarReading WireReading(int bearing_ddeg, std::optional<int> range_cm, Pose2 pose,
                                std::uint32_t robot_time_ms = 0) {
  SonarReading r;
  r.bearing_rad = Ddeg(bearing_ddeg);
  if (range_cm) r.range_m = Cm(*range_cm);
  r.odom_pose = pose;
  r.robot_time_s = robot_time_ms / 1000.0;
  return r;
}

// The README's example session and token ("Shared token"; its proof vectors).
inline constexpr std::uint32_t kSampleSessionId = 0x5EC7104Eu;
inline constexpr std::uint64_t kSampleNonce = 0x1122334455667788u;
inline constexpr const char* kSampleToken = "correct horse battery staple\n";

// The samples, one per MessageType, in MessageType order. These are the messages of the
// README's test vectors.
inline std::vector<Message> SampleMessages() {
  const TokenKey key = KeyFromToken(kSampleToken);
  Hello hello;
  hello.name = "nxtmap";
  hello.session_id = kSampleSessionId;
  hello.nonce = kSampleNonce;
  hello.proof = HelloProof(key, kSampleNonce, kSampleSessionId);

  HelloAck hello_ack;
  hello_ack.name = "nxt-1";
  hello_ack.capabilities.wheel_diameter_m = Mm(56);
  hello_ack.capabilities.track_width_m = Mm(120);
  hello_ack.capabilities.sonar_range_m = Mm(500);
  hello_ack.capabilities.sonar_half_angle_rad = Ddeg(200);
  hello_ack.capabilities.sonar_error_m = Mm(50);
  hello_ack.capabilities.max_sweep_count = 48;
  hello_ack.capabilities.can_move = true;
  hello_ack.session_id = kSampleSessionId;
  hello_ack.proof = AckProof(key, kSampleNonce, kSampleSessionId);

  // Readings 2 and 3 of a sweep begun facing 60 degrees: the sensor faces forward (bearing
  // 0), the heading is in each reading's pose.
  SweepReadings sweep;
  sweep.command = 10;
  sweep.first_index = 2;
  sweep.total = 23;
  sweep.readings = {WireReading(0, 87, WirePose(1000, -250, 900), 61234),
                    WireReading(0, std::nullopt, WirePose(1000, -250, 1050), 62015)};
  sweep.readings[0].more_echoes_m = {Cm(142), Cm(201)};  // 2.1: two more echoes

  return {
      hello,
      hello_ack,
      Heartbeat{123456},
      Ack{},
      ErrorMessage{ErrorKind::kBusy, "moving", 8},
      MoveTo{WirePose(1500, -300, 900), 5},
      MoveResult{MoveOutcome::kBlocked, WirePose(1234, -56, -1795), 5},
      GetPose{7},
      PoseReport{WirePose(-2000, 3000, 1800), 7},
      SetPose{WirePose(250, 125, -450), 9},
      SweepRequest{23, Ddeg(150), 10},
      sweep,
      ReadingRequest{12},
      Reading{WireReading(0, 254, WirePose(10, 20, 30), 70000), 12},
      Stop{14},
      BatteryReport{7940},
      TachoReport{1234, -56789},
  };
}

// The version refusal of the README (section "Version refusal"): a 1.1 server's HELLO, the
// 2.2 robot's ACK of it and its ERROR, all in version-1 framing with version-1 payloads
// (codec.h EncodeV1). As Decode gives them back.
inline Hello SampleV1Hello() {
  Hello hello{1, 1, "nxtmap"};
  hello.schema_hash = 0;
  return hello;
}
inline ErrorMessage SampleV1Refusal() {
  return {ErrorKind::kVersionMismatch, "robot speaks 2.2, server sent 1.1", 0};
}

}  // namespace nxtmap::protocol::testing
