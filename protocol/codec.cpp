#include "protocol/codec.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "common/angle.h"
#include "common/check.h"
#include "common/units.h"
#include "protocol/frame.h"

namespace nxtmap::protocol {
namespace {

constexpr double kDecidegreesPerRadian = 1800.0 / kPi;
constexpr std::uint8_t kCapabilityCanMove = 0x01;
constexpr std::uint8_t kMoveOutcomeMax = static_cast<std::uint8_t>(MoveOutcome::kWatchdog);
constexpr std::uint8_t kHelloAckResumed = 0x01;
constexpr double kMsPerSecond = 1000.0;
constexpr double kRobotClockWrapMs = 4294967296.0;  // 2^32

// Rounds to the nearest integer of type T, saturating at its limits (NaN becomes 0).
template <typename T>
T Saturate(double value) {
  if (std::isnan(value)) return 0;
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::clamp(std::round(value), lo, hi));
}

std::int32_t ToMm(double metres) { return Saturate<std::int32_t>(metres * units::kMillimetresPerMetre); }
double FromMm(double mm) { return mm / units::kMillimetresPerMetre; }
std::int16_t ToDecidegrees(double rad) { return Saturate<std::int16_t>(rad * kDecidegreesPerRadian); }
double FromDecidegrees(double ddeg) { return ddeg / kDecidegreesPerRadian; }

// A heading in 0.1 degree within (-1800, 1800]: -180 degrees is sent as +180, like
// NormaliseAngle's (-pi, pi].
constexpr std::int16_t kHalfTurnDecidegrees = 1800;
std::int16_t PoseTheta(double theta_rad) {
  const std::int16_t ddeg = ToDecidegrees(NormaliseAngle(theta_rad));
  return ddeg == -kHalfTurnDecidegrees ? kHalfTurnDecidegrees : ddeg;
}

// An echo in whole cm, 1..254 (an echo at 2.535 m or beyond is sent as 254).
std::uint8_t ToEchoCm(double range_m) {
  return std::clamp(Saturate<std::uint8_t>(range_m * units::kCentimetresPerMetre),
                    static_cast<std::uint8_t>(kFailedReadingCm + 1),
                    static_cast<std::uint8_t>(kNoEchoCm - 1));
}

// 0 is a failed reading, so a real echo is sent as at least 1 cm.
std::uint8_t ToRangeCm(const SonarReading& r) {
  if (r.failed) return kFailedReadingCm;
  if (!r.range_m) return kNoEchoCm;
  return ToEchoCm(*r.range_m);
}

class Writer {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U16(std::uint16_t v) {
    U8(static_cast<std::uint8_t>(v & 0xFF));
    U8(static_cast<std::uint8_t>(v >> 8));
  }
  void I16(std::int16_t v) { U16(static_cast<std::uint16_t>(v)); }
  void U32(std::uint32_t v) {
    U16(static_cast<std::uint16_t>(v & 0xFFFF));
    U16(static_cast<std::uint16_t>(v >> 16));
  }
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void String(const std::string& s, std::size_t max) {
    const std::size_t n = std::min(s.size(), max);
    U8(static_cast<std::uint8_t>(n));
    for (std::size_t i = 0; i < n; ++i) U8(static_cast<std::uint8_t>(s[i]));
  }
  // x, y in mm (int32), theta in 0.1 degree (int16) normalised to [-1800, 1800].
  void Pose(const Pose2& p) {
    I32(ToMm(p.x));
    I32(ToMm(p.y));
    I16(PoseTheta(p.theta));
  }
  // bearing 0.1 degree (int16), range cm (uint8, 255 = no echo), odometry pose.
  // + the robot's clock in ms (uint32, wrapping): kReadingRecordSize bytes.
  void Reading(const SonarReading& r, bool more_echoes) {
    I16(ToDecidegrees(r.bearing_rad));
    const std::uint8_t range_cm = ToRangeCm(r);
    U8(range_cm);
    Pose(r.odom_pose);
    // The clock wraps at 2^32 ms (49.7 days); a time that is not known is sent as 0.
    double ms = std::round(r.robot_time_s * kMsPerSecond);
    if (!std::isfinite(ms) || ms < 0) ms = 0;
    U32(static_cast<std::uint32_t>(std::fmod(ms, kRobotClockWrapMs)));
    if (more_echoes) MoreEchoes(r, range_cm);
  }
  // 2.1: the next echoes in cm, each beyond the one before, then 255s. An echo that is not
  // beyond the last one sent once both are whole cm (two echoes at 254) is left out.
  void MoreEchoes(const SonarReading& r, std::uint8_t range_cm) {
    std::size_t sent = 0;
    if (range_cm != kFailedReadingCm && range_cm != kNoEchoCm) {
      std::uint8_t last = range_cm;
      for (double echo_m : r.more_echoes_m) {
        if (sent == kMoreEchoesPerRecord) break;
        const std::uint8_t cm = ToEchoCm(echo_m);
        if (cm <= last) continue;
        U8(cm);
        last = cm;
        ++sent;
      }
    }
    for (; sent < kMoreEchoesPerRecord; ++sent) U8(kNoEchoCm);
  }
  void U64(std::uint64_t v) {
    U32(static_cast<std::uint32_t>(v & 0xFFFFFFFFu));
    U32(static_cast<std::uint32_t>(v >> 32));
  }
  std::vector<std::uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

// Reads little-endian fields; a read past the end sets failed() and returns 0.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t U8() {
    if (pos_ >= bytes_.size()) {
      failed_ = true;
      return 0;
    }
    return bytes_[pos_++];
  }
  std::uint16_t U16() {
    const std::uint16_t lo = U8();
    return static_cast<std::uint16_t>(lo | (U8() << 8));
  }
  std::int16_t I16() { return static_cast<std::int16_t>(U16()); }
  std::uint32_t U32() {
    const std::uint32_t lo = U16();
    return lo | (static_cast<std::uint32_t>(U16()) << 16);
  }
  std::int32_t I32() { return static_cast<std::int32_t>(U32()); }
  std::uint64_t U64() {
    const std::uint64_t lo = U32();
    return lo | (static_cast<std::uint64_t>(U32()) << 32);
  }
  // A length-prefixed string of at most `max` bytes.
  std::string String(std::size_t max) {
    const std::size_t n = U8();
    if (n > max) failed_ = true;
    std::string s;
    for (std::size_t i = 0; i < n && !failed_; ++i) s.push_back(static_cast<char>(U8()));
    return s;
  }
  Pose2 Pose() {
    const double x = FromMm(I32());
    const double y = FromMm(I32());
    const std::int16_t theta = I16();
    if (theta <= -kHalfTurnDecidegrees || theta > kHalfTurnDecidegrees) failed_ = true;
    return MakePose(x, y, FromDecidegrees(theta));
  }
  // A reading's 2.0 fields, then with `more_echoes` its 2.1 ones.
  SonarReading Reading(bool more_echoes) {
    SonarReading r;
    r.bearing_rad = FromDecidegrees(I16());
    const std::uint8_t cm = U8();
    if (cm == kFailedReadingCm) {
      r.failed = true;
    } else if (cm != kNoEchoCm) {
      r.range_m = cm / units::kCentimetresPerMetre;
    }
    r.odom_pose = Pose();
    r.robot_time_s = U32() / kMsPerSecond;
    if (more_echoes) MoreEchoes(cm, r);
    return r;
  }
  // README "Messages": each echo beyond the one before (and the range), 255 for none and
  // none after a 255; a failed or no-echo reading has none. Anything else is invalid.
  void MoreEchoes(std::uint8_t range_cm, SonarReading& r) {
    bool ended = range_cm == kFailedReadingCm || range_cm == kNoEchoCm;
    std::uint8_t last = range_cm;
    for (std::size_t i = 0; i < kMoreEchoesPerRecord; ++i) {
      const std::uint8_t cm = U8();
      if (cm == kNoEchoCm) {
        ended = true;
      } else if (ended || cm <= last) {
        Fail();
      } else {
        r.more_echoes_m.push_back(cm / units::kCentimetresPerMetre);
        last = cm;
      }
    }
  }
  // A record of `size` bytes: 2.0's 17, or at least 2.1's 21 (a later minor's fields after
  // them are skipped); in between, 2.1's fields are cut short (invalid).
  SonarReading ReadingRecord(std::size_t size) {
    const std::size_t end = pos_ + size;
    SonarReading r = Reading(size >= kReadingRecordSize);
    Skip(end);
    return r;
  }
  void Fail() { failed_ = true; }
  std::size_t Remaining() const { return pos_ <= bytes_.size() ? bytes_.size() - pos_ : 0; }
  // True when every field read was there and valid. Bytes after them are fields a later
  // minor version appended (README "Growth"): ignored.
  bool Done() const { return !failed_; }

 private:
  // Moves on to byte `to` (the end of a record), failing when the payload ends before it.
  void Skip(std::size_t to) {
    if (to > bytes_.size()) {
      failed_ = true;
      pos_ = bytes_.size();
    } else {
      pos_ = std::max(pos_, to);
    }
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

bool SweepShapeValid(int first_index, int total, std::size_t count) {
  return first_index >= 0 && total >= 0 && total <= 255 && count <= kMaxReadingsPerFrame &&
         first_index + static_cast<int>(count) <= total;
}

Error Invalid(MessageType type, const std::string& what) {
  return MakeError(ErrorCode::kInvalidArgument, std::string(ToString(type)) + ": " + what);
}

}  // namespace

Status CheckEncodable(const Message& message) {
  if (const auto* s = std::get_if<SweepRequest>(&message)) {
    if (s->count < 0 || s->count > kMaxSweepReadings) {
      return Invalid(MessageType::kSweepRequest, "count " + std::to_string(s->count) +
                                                     " is outside 0.." +
                                                     std::to_string(kMaxSweepReadings));
    }
  }
  if (const auto* s = std::get_if<SweepReadings>(&message)) {
    if (!SweepShapeValid(s->first_index, s->total, s->readings.size())) {
      return Invalid(MessageType::kSweepReadings,
                     "readings [" + std::to_string(s->first_index) + ", +" +
                         std::to_string(s->readings.size()) + ") of " + std::to_string(s->total) +
                         " do not fit one frame (at most " +
                         std::to_string(kMaxReadingsPerFrame) +
                         " readings, indices within 0..255)");
    }
  }
  return Status::Ok();
}

std::vector<std::uint8_t> Encode(const Message& message, std::uint8_t minor) {
  NXTMAP_CHECK(CheckEncodable(message).ok(), "Encode of a message CheckEncodable refuses");
  const bool more_echoes = minor >= kMoreEchoesMinor;
  Writer w;
  std::visit(
      [&w, more_echoes](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, Hello>) {
          w.U8(m.major);
          w.U8(m.minor);
          w.String(m.name, kMaxNameLength);
          w.U32(m.session_id);
          w.U32(m.schema_hash);
          w.U64(m.nonce);
          w.U64(m.proof);
        } else if constexpr (std::is_same_v<T, HelloAck>) {
          const Capabilities& c = m.capabilities;
          w.U8(m.major);
          w.U8(m.minor);
          w.U16(Saturate<std::uint16_t>(c.wheel_diameter_m * units::kMillimetresPerMetre));
          w.U16(Saturate<std::uint16_t>(c.track_width_m * units::kMillimetresPerMetre));
          w.U16(Saturate<std::uint16_t>(c.sonar_range_m * units::kMillimetresPerMetre));
          w.U16(Saturate<std::uint16_t>(c.sonar_half_angle_rad * kDecidegreesPerRadian));
          w.U16(Saturate<std::uint16_t>(c.sonar_error_m * units::kMillimetresPerMetre));
          w.U8(Saturate<std::uint8_t>(c.max_sweep_count));
          w.U8(c.can_move ? kCapabilityCanMove : 0);
          w.String(m.name, kMaxNameLength);
          w.U32(m.session_id);
          w.U32(m.schema_hash);
          w.U64(m.proof);
          w.U8(m.resumed ? kHelloAckResumed : 0);
        } else if constexpr (std::is_same_v<T, Heartbeat>) {
          w.U32(m.uptime_ms);
        } else if constexpr (std::is_same_v<T, ErrorMessage>) {
          w.U8(static_cast<std::uint8_t>(m.kind));
          w.String(m.text, kMaxErrorTextLength);
          w.U16(m.command);
        } else if constexpr (std::is_same_v<T, MoveTo>) {
          w.U16(m.command);
          w.Pose(m.target);
        } else if constexpr (std::is_same_v<T, MoveResult>) {
          w.U16(m.command);
          w.U8(static_cast<std::uint8_t>(m.outcome));
          w.Pose(m.odom_pose);
        } else if constexpr (std::is_same_v<T, PoseReport>) {
          w.U16(m.command);
          w.Pose(m.odom_pose);
        } else if constexpr (std::is_same_v<T, SetPose>) {
          w.U16(m.command);
          w.Pose(m.pose);
        } else if constexpr (std::is_same_v<T, SweepRequest>) {
          w.U16(m.command);
          w.U8(static_cast<std::uint8_t>(m.count));
          w.I16(ToDecidegrees(m.step_rad));
        } else if constexpr (std::is_same_v<T, SweepReadings>) {
          w.U16(m.command);
          w.U8(static_cast<std::uint8_t>(m.first_index));
          w.U8(static_cast<std::uint8_t>(m.total));
          w.U8(static_cast<std::uint8_t>(m.readings.size()));
          w.U8(static_cast<std::uint8_t>(more_echoes ? kReadingRecordSize : kReadingRecordSizeV20));
          for (const SonarReading& r : m.readings) w.Reading(r, more_echoes);
        } else if constexpr (std::is_same_v<T, Reading>) {
          w.U16(m.command);
          w.Reading(m.reading, more_echoes);
        } else if constexpr (std::is_same_v<T, BatteryReport>) {
          w.U16(Saturate<std::uint16_t>(m.millivolts));
        } else if constexpr (std::is_same_v<T, TachoReport>) {
          w.I32(m.left_deg);
          w.I32(m.right_deg);
        } else if constexpr (std::is_same_v<T, GetPose> || std::is_same_v<T, ReadingRequest> ||
                             std::is_same_v<T, Stop>) {
          w.U16(m.command);
        } else {
          static_assert(std::is_same_v<T, Ack>, "Ack is the one message without fields");
        }
      },
      message);
  std::vector<std::uint8_t> bytes = w.Take();
  NXTMAP_CHECK(bytes.size() <= kMaxPayloadSize, "an encoded payload over kMaxPayloadSize bytes");
  return bytes;
}

std::vector<std::uint8_t> EncodeV1(const Message& message) {
  Writer w;
  if (const auto* hello = std::get_if<Hello>(&message)) {
    w.U8(hello->major);
    w.U8(hello->minor);
    w.String(hello->name, kMaxNameLength);
  } else if (const auto* error = std::get_if<ErrorMessage>(&message)) {
    NXTMAP_CHECK(error->kind <= ErrorKind::kNotSupported, "EncodeV1 of an ERROR kind 1.x lacks");
    w.U8(static_cast<std::uint8_t>(error->kind));
    w.String(error->text, kMaxErrorTextLength);
  } else {
    NXTMAP_CHECK(std::holds_alternative<Ack>(message), "EncodeV1 of a type 1.x does not share");
  }
  return w.Take();
}

Result<Message> Decode(MessageType type, std::span<const std::uint8_t> payload) {
  Reader r(payload);
  Message message;
  switch (type) {
    case MessageType::kHello: {
      Hello m;
      m.major = r.U8();
      m.minor = r.U8();
      m.name = r.String(kMaxNameLength);
      // A HELLO of major version 1 ends here; it is read whole so that it can be refused.
      if (r.Remaining() > 0) {
        m.session_id = r.U32();
        m.schema_hash = r.U32();
        m.nonce = r.U64();
        m.proof = r.U64();
      } else {
        m.schema_hash = 0;
      }
      message = std::move(m);
      break;
    }
    case MessageType::kHelloAck: {
      HelloAck m;
      Capabilities& c = m.capabilities;
      m.major = r.U8();
      m.minor = r.U8();
      c.wheel_diameter_m = FromMm(r.U16());
      c.track_width_m = FromMm(r.U16());
      c.sonar_range_m = FromMm(r.U16());
      c.sonar_half_angle_rad = FromDecidegrees(r.U16());
      c.sonar_error_m = FromMm(r.U16());
      c.max_sweep_count = r.U8();
      const std::uint8_t flags = r.U8();
      if ((flags & ~kCapabilityCanMove) != 0) r.Fail();
      c.can_move = (flags & kCapabilityCanMove) != 0;
      m.name = r.String(kMaxNameLength);
      m.session_id = r.U32();
      m.schema_hash = r.U32();
      m.proof = r.U64();
      const std::uint8_t ack_flags = r.U8();
      if ((ack_flags & ~kHelloAckResumed) != 0) r.Fail();
      m.resumed = (ack_flags & kHelloAckResumed) != 0;
      message = std::move(m);
      break;
    }
    case MessageType::kHeartbeat:
      message = Heartbeat{r.U32()};
      break;
    case MessageType::kAck:
      message = Ack{};
      break;
    case MessageType::kError: {
      ErrorMessage m;
      const std::uint8_t kind = r.U8();
      if (kind < static_cast<std::uint8_t>(ErrorKind::kVersionMismatch) ||
          kind > static_cast<std::uint8_t>(ErrorKind::kNotAuthorised)) {
        r.Fail();
      }
      m.kind = static_cast<ErrorKind>(kind);
      m.text = r.String(kMaxErrorTextLength);
      // An ERROR of major version 1 (a refusal from an older peer) ends here, and has
      // only version 1's kinds.
      if (r.Remaining() > 0) {
        m.command = r.U16();
      } else if (m.kind > ErrorKind::kNotSupported) {
        r.Fail();
      }
      message = std::move(m);
      break;
    }
    case MessageType::kMoveTo: {
      MoveTo m;
      m.command = r.U16();
      m.target = r.Pose();
      message = m;
      break;
    }
    case MessageType::kMoveResult: {
      MoveResult m;
      m.command = r.U16();
      const std::uint8_t outcome = r.U8();
      if (outcome > kMoveOutcomeMax) r.Fail();
      m.outcome = static_cast<MoveOutcome>(outcome);
      m.odom_pose = r.Pose();
      message = m;
      break;
    }
    case MessageType::kGetPose:
      message = GetPose{r.U16()};
      break;
    case MessageType::kPoseReport: {
      PoseReport m;
      m.command = r.U16();
      m.odom_pose = r.Pose();
      message = m;
      break;
    }
    case MessageType::kSetPose: {
      SetPose m;
      m.command = r.U16();
      m.pose = r.Pose();
      message = m;
      break;
    }
    case MessageType::kSweepRequest: {
      SweepRequest m;
      m.command = r.U16();
      m.count = r.U8();
      m.step_rad = FromDecidegrees(r.I16());
      message = m;
      break;
    }
    case MessageType::kSweepReadings: {
      SweepReadings m;
      m.command = r.U16();
      m.first_index = r.U8();
      m.total = r.U8();
      const std::size_t n = r.U8();
      const std::size_t record = r.U8();
      if (!SweepShapeValid(m.first_index, m.total, n) ||
          (record != kReadingRecordSizeV20 && record < kReadingRecordSize)) {
        r.Fail();
      }
      for (std::size_t i = 0; i < n && i < kMaxReadingsPerFrame && r.Done(); ++i) {
        m.readings.push_back(r.ReadingRecord(record));
      }
      message = std::move(m);
      break;
    }
    case MessageType::kReadingRequest:
      message = ReadingRequest{r.U16()};
      break;
    case MessageType::kReading: {
      Reading m;
      m.command = r.U16();
      // 2.0's READING ends after the record's 2.0 fields; a longer one carries 2.1's.
      m.reading = r.Reading(payload.size() > 2 + kReadingRecordSizeV20);
      message = m;
      break;
    }
    case MessageType::kStop:
      message = Stop{r.U16()};
      break;
    case MessageType::kBatteryReport:
      message = BatteryReport{r.U16()};
      break;
    case MessageType::kTachoReport: {
      TachoReport m;
      m.left_deg = r.I32();
      m.right_deg = r.I32();
      message = m;
      break;
    }
    default:
      return MakeError(ErrorCode::kProtocol, "unknown message type " +
                                                 std::to_string(static_cast<int>(type)));
  }
  if (!r.Done()) {
    return MakeError(ErrorCode::kProtocol, std::string("malformed ") + ToString(type) +
                                               " payload (" + std::to_string(payload.size()) +
                                               " bytes)");
  }
  return message;
}

std::vector<SweepReadings> SplitSweep(const std::vector<SonarReading>& readings) {
  std::vector<SweepReadings> frames;
  const int total = static_cast<int>(readings.size());
  for (std::size_t first = 0; first < readings.size() || frames.empty();
       first += kMaxReadingsPerFrame) {
    SweepReadings f;
    f.first_index = static_cast<int>(first);
    f.total = total;
    const std::size_t end = std::min(readings.size(), first + kMaxReadingsPerFrame);
    f.readings.assign(readings.begin() + static_cast<std::ptrdiff_t>(first),
                      readings.begin() + static_cast<std::ptrdiff_t>(end));
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace nxtmap::protocol
