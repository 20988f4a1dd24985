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
#include "protocol/schema.h"

namespace nxtmap::protocol {

inline constexpr std::uint8_t kProtocolMajor = 2;
// 2.1: a reading record carries the ping's next echoes (README "What 2.1 adds"); 2.2: the
// robot reports its wheels' rotation counts (TACHO_REPORT, README "What 2.2 adds").
inline constexpr std::uint8_t kProtocolMinor = 2;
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
  kTachoReport = 0x1B,  // 2.2
};

// The names used in the spec and in errors: "HELLO", "MOVE_TO", ...
const char* ToString(MessageType type);

// The MessageType with wire id `id`, or nullopt for an id this version does not know.
std::optional<MessageType> ToMessageType(std::uint8_t id);

// The number the server gives each command of a session (from 1, wrapping past 65535 to 1;
// 0: none). A reply carries the number of the command it answers, so a late reply of an
// earlier command is never taken for the answer to a later one, and a command sent again
// after a reconnect under the same number is recognised and never executed twice.
using CommandId = std::uint16_t;

// Server -> robot, first frame of every connection. Its first three fields are those of
// every major version (README "Handshake"); the rest came with 2.0.
struct Hello {
  std::uint8_t major = kProtocolMajor;
  std::uint8_t minor = kProtocolMinor;
  std::string name;  // the server's name, at most kMaxNameLength bytes
  // The server's session: the same for every connection of one session (a reconnect), a
  // new one for each session; never 0 from a 2.0 server.
  std::uint32_t session_id = 0;
  std::uint32_t schema_hash = kSchemaHash;  // of the sender's message set; 0 from a 1.x HELLO
  std::uint64_t nonce = 0;        // the server's fresh random number for this connection
  std::uint64_t proof = 0;        // with a shared token: HelloProof (hello_proof.h); else 0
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
  std::uint32_t session_id = 0;   // the Hello's, echoed
  std::uint32_t schema_hash = kSchemaHash;  // of the robot's message set
  std::uint64_t proof = 0;        // with a shared token: AckProof over the Hello's nonce
  // The robot still holds this session (a reconnect): its last command and any reply not
  // yet acknowledged are kept, and that reply is sent again right after this HelloAck.
  bool resumed = false;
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
  kNotAuthorised = 7,  // the shared token's proof is missing or wrong
};

const char* ToString(ErrorKind kind);

struct ErrorMessage {
  ErrorKind kind = ErrorKind::kHardware;
  std::string text;  // at most kMaxErrorTextLength bytes
  CommandId command = 0;  // the command it answers instead of its reply; 0: none
  friend bool operator==(const ErrorMessage&, const ErrorMessage&) = default;
};

// Move to an absolute pose in the robot's odometry frame, as rotate-translate-rotate.
struct MoveTo {
  Pose2 target;
  CommandId command = 0;
  friend bool operator==(const MoveTo&, const MoveTo&) = default;
};

// How a move ended: at its target; stopped short by an obstacle ahead; ended by a STOP;
// ended by the robot's watchdog because the server fell silent (the move was not finished:
// a server that wants the target sends a new MOVE_TO).
enum class MoveOutcome : std::uint8_t { kArrived = 0, kBlocked = 1, kStopped = 2, kWatchdog = 3 };

const char* ToString(MoveOutcome outcome);

struct MoveResult {
  MoveOutcome outcome = MoveOutcome::kArrived;
  Pose2 odom_pose;  // where the robot stopped, by its odometry
  CommandId command = 0;
  friend bool operator==(const MoveResult&, const MoveResult&) = default;
};

struct GetPose {
  CommandId command = 0;
  friend bool operator==(const GetPose&, const GetPose&) = default;
};

// The answer to GetPose, SetPose and Stop.
struct PoseReport {
  Pose2 odom_pose;
  CommandId command = 0;
  friend bool operator==(const PoseReport&, const PoseReport&) = default;
};

// Overwrite the robot's odometry pose (the synchronisation after resampling).
struct SetPose {
  Pose2 pose;
  CommandId command = 0;
  friend bool operator==(const SetPose&, const SetPose&) = default;
};

struct SweepRequest {
  int count = kSweepReadings;      // common/sweep_spec.h
  double step_rad = kSweepStepRad;
  CommandId command = 0;
  friend bool operator==(const SweepRequest&, const SweepRequest&) = default;
};

// One frame of a sweep's answer: readings [first_index, first_index + readings.size())
// of `total`. A whole sweep has `total` equal to the count asked; an interrupted one (STOP,
// the watchdog) a smaller total: the readings taken before it ended.
struct SweepReadings {
  int first_index = 0;
  int total = 0;
  std::vector<SonarReading> readings;
  CommandId command = 0;
  friend bool operator==(const SweepReadings&, const SweepReadings&) = default;
};

struct ReadingRequest {
  CommandId command = 0;
  friend bool operator==(const ReadingRequest&, const ReadingRequest&) = default;
};

struct Reading {
  SonarReading reading;
  CommandId command = 0;
  friend bool operator==(const Reading&, const Reading&) = default;
};

struct Stop {
  CommandId command = 0;
  friend bool operator==(const Stop&, const Stop&) = default;
};

// Robot -> server, unsolicited and best-effort: the brick's battery, sent after
// the handshake and then every 30 s. Not a reply: receivers set it aside (Connection's
// status handler) and never take it for the answer to a command.
struct BatteryReport {
  int millivolts = 0;
  friend bool operator==(const BatteryReport&, const BatteryReport&) = default;
};

// Robot -> server, unsolicited and best-effort (2.2): the wheel motors' rotation counts in
// whole degrees (the NXT's RotationCount, which no motor command resets), sent after the
// handshake and after every move and sweep. Counts, not angles: the wire's integers as
// they are, positive for the wheel turning the robot forwards. Like BatteryReport, set
// aside by the status handler; sent only to a peer of minor kTachoReportMinor or later
// (codec.h), since an older one does not know the type.
struct TachoReport {
  std::int32_t left_deg = 0;
  std::int32_t right_deg = 0;
  friend bool operator==(const TachoReport&, const TachoReport&) = default;
};

using Message = std::variant<Hello, HelloAck, Heartbeat, Ack, ErrorMessage, MoveTo, MoveResult,
                             GetPose, PoseReport, SetPose, SweepRequest, SweepReadings,
                             ReadingRequest, Reading, Stop, BatteryReport, TachoReport>;

MessageType TypeOf(const Message& message);

// Commands and replies are sent reliably (acknowledged, retransmitted); heartbeats and
// bare acks are not.
bool IsReliable(MessageType type);

// A status report: news from the robot that answers no command (BATTERY_REPORT,
// TACHO_REPORT).
bool IsStatusReport(MessageType type);

// A command: what the server asks of the robot (MOVE_TO, GET_POSE, SET_POSE, SWEEP_REQUEST,
// READING_REQUEST, STOP), each answered by its reply (protocol/README.md, "Messages").
bool IsCommand(MessageType type);

// The command number a command or a reply (ERROR included) carries; 0 for the others.
CommandId CommandOf(const Message& message);
// The same message with its command number set (commands and replies; others unchanged).
Message WithCommand(Message message, CommandId command);

// Whether `reply` is an answer (reply or ERROR) to the command of type `command` numbered
// `id`: README "Session flow" pairs each command type with its reply type.
bool Answers(const Message& reply, MessageType command, CommandId id);

}  // namespace nxtmap::protocol
