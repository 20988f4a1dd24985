#pragma once
// The nxtmap link's message set, as domain values in SI units (metres, radians) with
// no sentinels: the codec (codec.h) turns them into wire integers (mm, 0.1 degree, cm,
// 255 = no echo) and back, in exactly one place. The byte layouts are specified in
// protocol/README.md.
//
// Session flow (docs/algorithms.md "Session flow"): the server sends Hello, the robot answers
// HelloAck; then every command (MoveTo, GetPose, SetPose, SweepRequest, ReadingRequest,
// Stop) is sent reliably and answered by its reply (MoveResult, PoseReport, SweepReadings
// frames, Reading), also sent reliably. Heartbeats are best-effort. Error replaces a reply
// the robot cannot give.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/pose2.h"
#include "common/sonar_reading.h"
#include "common/sweep_spec.h"

namespace nxtmap::protocol {

inline constexpr std::uint8_t kProtocolMajor = 1;
inline constexpr std::uint8_t kProtocolMinor = 1;  // 1.1: BATTERY_REPORT, failed readings
inline constexpr std::size_t kMaxNameLength = 16;        // bytes of a robot/server name
inline constexpr std::size_t kMaxErrorTextLength = 40;   // bytes of an Error's text

enum class MessageType : std::uint8_t {
  kHello = 0x01,
  kHelloAck = 0x02,
  kHeartbeat = 0x03,
  kAck = 0x04,
  kError = 0x05,
  kMoveTo = 0x10,
  kMoveResult = 0x11,
  kGetPose = 0x12,
  kPoseReport = 0x13,
  kSetPose = 0x14,
  kSweepRequest = 0x15,
  kSweepReadings = 0x16,
  kReadingRequest = 0x17,
  kReading = 0x18,
  kStop = 0x19,
  kBatteryReport = 0x1A,
};

// The names used in the spec and in errors: "HELLO", "MOVE_TO", ...
const char* ToString(MessageType type);

// The MessageType with wire id `id`, or nullopt for an id this version does not know.
std::optional<MessageType> ToMessageType(std::uint8_t id);

// Server -> robot, first frame of a session.
struct Hello {
  std::uint8_t major = kProtocolMajor;
  std::uint8_t minor = kProtocolMinor;
  std::string name;  // the server's name, at most kMaxNameLength bytes
  friend bool operator==(const Hello&, const Hello&) = default;
};

struct Capabilities {
  double wheel_diameter_m = 0.056;   // NXT standard wheel
  double track_width_m = 0.12;
  double sonar_range_m = 0.5;        // reliable range (seed 3.2)
  double sonar_half_angle_rad = DegToRad(20.0);
  double sonar_error_m = 0.05;
  int max_sweep_count = 48;          // largest SweepRequest.count the robot accepts
  bool can_move = true;              // false for a bench rig: moves and sweeps refused
  friend bool operator==(const Capabilities&, const Capabilities&) = default;
};

// Robot -> server, the answer to Hello when the major versions match.
struct HelloAck {
  std::uint8_t major = kProtocolMajor;
  std::uint8_t minor = kProtocolMinor;
  std::string name;  // the robot's name
  Capabilities capabilities;
  friend bool operator==(const HelloAck&, const HelloAck&) = default;
};

struct Heartbeat {
  std::uint32_t uptime_ms = 0;
  friend bool operator==(const Heartbeat&, const Heartbeat&) = default;
};

// A bare acknowledgement (the frame header's ack field carries what it acknowledges).
struct Ack {
  friend bool operator==(const Ack&, const Ack&) = default;
};

enum class ErrorKind : std::uint8_t {
  kVersionMismatch = 1,
  kUnknownCommand = 2,
  kBadArgument = 3,
  kHardware = 4,
  kBusy = 5,
  kNotSupported = 6,
};

const char* ToString(ErrorKind kind);

struct ErrorMessage {
  ErrorKind kind = ErrorKind::kHardware;
  std::string text;  // at most kMaxErrorTextLength bytes
  friend bool operator==(const ErrorMessage&, const ErrorMessage&) = default;
};

// Move to an absolute pose in the robot's odometry frame, as rotate-translate-rotate.
struct MoveTo {
  Pose2 target;
  friend bool operator==(const MoveTo&, const MoveTo&) = default;
};

enum class MoveOutcome : std::uint8_t { kArrived = 0, kBlocked = 1 };

struct MoveResult {
  MoveOutcome outcome = MoveOutcome::kArrived;
  Pose2 odom_pose;  // where the robot stopped, by its odometry
  friend bool operator==(const MoveResult&, const MoveResult&) = default;
};

struct GetPose {
  friend bool operator==(const GetPose&, const GetPose&) = default;
};

// The answer to GetPose, SetPose and Stop.
struct PoseReport {
  Pose2 odom_pose;
  friend bool operator==(const PoseReport&, const PoseReport&) = default;
};

// Overwrite the robot's odometry pose (the synchronisation after resampling).
struct SetPose {
  Pose2 pose;
  friend bool operator==(const SetPose&, const SetPose&) = default;
};

struct SweepRequest {
  int count = kSweepReadings;      // common/sweep_spec.h
  double step_rad = kSweepStepRad;
  friend bool operator==(const SweepRequest&, const SweepRequest&) = default;
};

// One frame of a sweep's answer: readings [first_index, first_index + readings.size())
// of `total`.
struct SweepReadings {
  int first_index = 0;
  int total = 0;
  std::vector<SonarReading> readings;
  friend bool operator==(const SweepReadings&, const SweepReadings&) = default;
};

struct ReadingRequest {
  friend bool operator==(const ReadingRequest&, const ReadingRequest&) = default;
};

struct Reading {
  SonarReading reading;
  friend bool operator==(const Reading&, const Reading&) = default;
};

struct Stop {
  friend bool operator==(const Stop&, const Stop&) = default;
};

// Robot -> server, unsolicited and best-effort (since 1.1): the brick's battery, sent after
// the handshake and then every 30 s. Not a reply: receivers set it aside (Connection's
// status handler) and never take it for the answer to a command.
struct BatteryReport {
  int millivolts = 0;
  friend bool operator==(const BatteryReport&, const BatteryReport&) = default;
};

using Message = std::variant<Hello, HelloAck, Heartbeat, Ack, ErrorMessage, MoveTo, MoveResult,
                             GetPose, PoseReport, SetPose, SweepRequest, SweepReadings,
                             ReadingRequest, Reading, Stop, BatteryReport>;

MessageType TypeOf(const Message& message);

// Commands and replies are sent reliably (acknowledged, retransmitted); heartbeats and
// bare acks are not.
bool IsReliable(MessageType type);

// A status report: news from the robot that answers no command (BATTERY_REPORT).
bool IsStatusReport(MessageType type);

// A command: what the server asks of the robot (MOVE_TO, GET_POSE, SET_POSE, SWEEP_REQUEST,
// READING_REQUEST, STOP), each answered by its reply (protocol/README.md, "Messages").
bool IsCommand(MessageType type);

}  // namespace nxtmap::protocol
