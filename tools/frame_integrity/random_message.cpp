#include "tools/frame_integrity/random_message.h"

#include <algorithm>
#include <string>
#include <variant>

#include "common/angle.h"

namespace nxtmap::integrity {
namespace {

using namespace protocol;

constexpr double kDecidegreesPerRadian = 1800.0 / kPi;

std::uint16_t Number(Rng& rng) { return static_cast<std::uint16_t>(1 + rng.UniformIndex(65535)); }

std::string Text(Rng& rng, std::size_t max) {
  std::string s(rng.UniformIndex(max + 1), ' ');
  for (char& c : s) c = static_cast<char>(' ' + rng.UniformIndex(95));
  return s;
}

Pose2 RandomPose(Rng& rng) {
  const auto x = static_cast<std::int32_t>(rng.UniformIndex(200001)) - 100000;
  const auto y = static_cast<std::int32_t>(rng.UniformIndex(200001)) - 100000;
  const auto theta = static_cast<int>(rng.UniformIndex(3600)) - 1799;  // (-1800, 1800]
  return {x / 1000.0, y / 1000.0, theta / kDecidegreesPerRadian};
}

SonarReading RandomReading(Rng& rng) {
  SonarReading r;
  r.bearing_rad = (static_cast<int>(rng.UniformIndex(3601)) - 1800) / kDecidegreesPerRadian;
  const auto cm = static_cast<int>(rng.UniformIndex(256));
  if (cm == 0) {
    r.failed = true;
  } else if (cm != 255) {
    r.range_m = cm / 100.0;
  }
  r.odom_pose = RandomPose(rng);
  r.robot_time_s = static_cast<std::uint32_t>(rng()) / 1000.0;
  return r;
}

template <typename T>
T Numbered(T m, Rng& rng) {
  m.command = Number(rng);
  return m;
}

}  // namespace

Message RandomMessage(Rng& rng) {
  switch (rng.UniformIndex(std::variant_size_v<Message>)) {
    case 0: {
      Hello m{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
              Text(rng, kMaxNameLength)};
      m.session_id = static_cast<std::uint32_t>(rng());
      m.schema_hash = static_cast<std::uint32_t>(rng());
      m.nonce = rng();
      m.proof = rng();
      return m;
    }
    case 1: {
      HelloAck m;
      m.major = static_cast<std::uint8_t>(rng());
      m.minor = static_cast<std::uint8_t>(rng());
      m.name = Text(rng, kMaxNameLength);
      Capabilities& c = m.capabilities;
      c.wheel_diameter_m = rng.UniformIndex(65536) / 1000.0;
      c.track_width_m = rng.UniformIndex(65536) / 1000.0;
      c.sonar_range_m = rng.UniformIndex(65536) / 1000.0;
      c.sonar_half_angle_rad = rng.UniformIndex(65536) / kDecidegreesPerRadian;
      c.sonar_error_m = rng.UniformIndex(65536) / 1000.0;
      c.max_sweep_count = static_cast<int>(rng.UniformIndex(256));
      c.can_move = rng.Bernoulli(0.5);
      m.session_id = static_cast<std::uint32_t>(rng());
      m.schema_hash = static_cast<std::uint32_t>(rng());
      m.proof = rng();
      m.resumed = rng.Bernoulli(0.5);
      return m;
    }
    case 2: return Heartbeat{static_cast<std::uint32_t>(rng())};
    case 3: return Ack{};
    case 4:
      return ErrorMessage{static_cast<ErrorKind>(1 + rng.UniformIndex(7)),
                          Text(rng, kMaxErrorTextLength), Number(rng)};
    case 5: return Numbered(MoveTo{RandomPose(rng)}, rng);
    case 6:
      return Numbered(
          MoveResult{static_cast<MoveOutcome>(rng.UniformIndex(4)), RandomPose(rng)}, rng);
    case 7: return Numbered(GetPose{}, rng);
    case 8: return Numbered(PoseReport{RandomPose(rng)}, rng);
    case 9: return Numbered(SetPose{RandomPose(rng)}, rng);
    case 10: {
      SweepRequest m;
      m.count = static_cast<int>(rng.UniformIndex(256));
      m.step_rad = (static_cast<int>(rng.UniformIndex(65536)) - 32768) / kDecidegreesPerRadian;
      return Numbered(m, rng);
    }
    case 11: {
      SweepReadings m;
      m.total = static_cast<int>(rng.UniformIndex(256));
      const int n = static_cast<int>(rng.UniformIndex(std::min(m.total, 2) + 1));
      m.first_index =
          static_cast<int>(rng.UniformIndex(static_cast<std::uint64_t>(m.total - n + 1)));
      for (int i = 0; i < n; ++i) m.readings.push_back(RandomReading(rng));
      return Numbered(m, rng);
    }
    case 12: return Numbered(ReadingRequest{}, rng);
    case 13: return Numbered(Reading{RandomReading(rng)}, rng);
    case 14: return Numbered(Stop{}, rng);
    case 15: return BatteryReport{static_cast<int>(rng.UniformIndex(65536))};
    default:
      return TachoReport{static_cast<std::int32_t>(rng()), static_cast<std::int32_t>(rng())};
  }
}

}  // namespace nxtmap::integrity
