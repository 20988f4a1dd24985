#pragma once
// session.log: a JSON Lines record of a whole session (one JSON object a line, each line
// flushed as it is written, so a crash loses at most the line being written). It holds the
// effective config and seed and every frame of the link in both directions with its time,
// which is all nxtmap-replay needs to rebuild the maps bit for bit. The record types and
// their fields are specified in server/app/README.md ("session.log").

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/clock.h"
#include "common/pose2.h"
#include "common/result.h"
#include "protocol/connection.h"

namespace nxtmap::app {

inline constexpr const char* kSessionLogFormat = "nxtmap-session-log";
// The header's version: 1 for a session from its first command; 2 for a continued session,
// whose log carries an earlier session's records before a `continue` record. The reader
// reads both; a reader that knows only 1 refuses a continued log at its header, rather than
// replaying it wrongly.
inline constexpr int kSessionLogVersion = 1;
inline constexpr int kContinuedSessionLogVersion = 2;

struct SessionLogHeader {
  std::string program;      // "nxtmap-server 0.1.0"
  std::string robot;        // the endpoint URI as given
  std::string started_utc;  // ISO 8601
  int version = kSessionLogVersion;
};

struct LoggedFrame {
  std::int64_t t_ns = 0;  // since the log was opened
  protocol::FrameDirection direction = protocol::FrameDirection::kOutgoing;
  int connection = 0;  // 0 for the first connection, +1 after every reconnect
  std::vector<std::uint8_t> bytes;
  int line = 0;  // in the file, from 1 (0: not read from a file)
};

// What the server knew after each sweep, for trajectory.csv and scoring in replays.
struct SweepNote {
  std::int64_t t_ns = 0;
  int index = 0;               // 0 = the start node's sweep
  double robot_time_s = 0.0;   // the robot's clock (the simulator's) or wall time
  std::optional<Pose2> truth;  // the simulator's true pose, when known
  int line = 0;                // in the file, from 1 (0: not read from a file)
};

// A continued session's own records begin here (--continue): the records before it are the
// earlier session's, carried over unchanged, and the link's frames after it are the new
// robot's, whose command numbers start again.
struct ContinueRecord {
  std::int64_t t_ns = 0;
  std::string from;         // the earlier session.log, as given
  std::string earlier_end;  // its end record's reason, kNoEndReason without one
  // The SET_POSE the continued session sends the live robot before its first request (the
  // odometry pose the earlier log last reported), which a replay passes over; none when
  // the earlier log reported no pose.
  std::optional<Pose2> alignment;
  std::optional<Pose2> sim_start;  // in simulation: where the simulated robot was placed
  // Read: the index in SessionLog::frames of the first frame after the record.
  std::size_t first_frame = 0;
  int line = 0;
};

struct SessionEnd {
  std::int64_t t_ns = 0;
  std::string reason;  // "finished", "stopped", "link-lost", "error"
  std::string message;
};

struct SessionLog;

// Writes session.log. One thread at a time (the session's); every record is flushed.
class SessionLogWriter {
 public:
  // Creates (or truncates) `path` and writes every record to it as it comes.
  static Result<std::unique_ptr<SessionLogWriter>> Open(const std::string& path, Clock& clock);
  // A log held in memory until Commit: its first records (the header, the config, the
  // handshake's frames) touch no file, so that a run that never reaches its robot leaves
  // its output folder as it was.
  static std::unique_ptr<SessionLogWriter> Held(Clock& clock);
  ~SessionLogWriter();
  SessionLogWriter(const SessionLogWriter&) = delete;
  SessionLogWriter& operator=(const SessionLogWriter&) = delete;

  void WriteHeader(const SessionLogHeader& header);
  void WriteConfig(std::uint64_t seed, const std::string& effective_yaml);
  // A new link (the first, or after a reconnect): replay resets its duplicate detection.
  void WriteConnect(const std::string& endpoint);
  void WriteFrame(protocol::FrameDirection direction, TimePoint at,
                  std::span<const std::uint8_t> bytes);
  void WriteSweep(const SweepNote& note);
  void WriteEnd(const std::string& reason, const std::string& message);
  // A continued session's log, after its header and config: every record of `earlier` (read
  // from `earlier_path`) but its header and config, unchanged, then `record`. From here on
  // times run on from the earlier log's last and connections are numbered after its last, so
  // the whole log reads as one session.
  Status WriteContinuation(const std::string& earlier_path, const SessionLog& earlier,
                           const ContinueRecord& record);

  // A FrameTap for Connection::SetFrameTap that writes every frame here.
  protocol::Connection::FrameTap Tap();

  // A held log: creates `path`, failing when it exists (kIo), writes the records held so
  // far and from then on every record as it comes. Times stay relative to the log's start.
  Status Commit(const std::string& path);
  bool committed() const { return file_ != nullptr; }

  std::int64_t SinceStartNs(TimePoint at) const;
  // The first write error, if any (the session goes on; the summary reports it).
  const Status& status() const { return status_; }

 private:
  SessionLogWriter(std::FILE* file, std::string path, Clock& clock);
  void WriteLine(const std::string& json_line);

  std::FILE* file_;   // null while held
  std::string held_;  // the records of a held log, each with its newline
  std::string path_;
  Clock& clock_;
  TimePoint start_;
  int connection_ = -1;
  Status status_;
};

struct SessionLog {
  SessionLogHeader header;
  std::optional<std::uint64_t> seed;
  std::string config_yaml;
  int config_line = 0;  // the config record's line (there is one at most)
  std::vector<LoggedFrame> frames;
  std::vector<SweepNote> sweeps;
  std::vector<ContinueRecord> continues;  // in order; a continued session's log has them
  // The last session's end: absent when it crashed (an end record before the last continue
  // record is the earlier session's).
  std::optional<SessionEnd> end;
  bool truncated = false;  // the last line was cut short (a crash mid-write)
  int lines = 0;           // complete records read
  int last_connection = -1;      // the last connect record's number (-1: none)
  std::int64_t last_t_ns = 0;    // the latest time of any record
};

// One sentence on where and why `log` is cut short (no end record, a last line cut in the
// middle), naming the line; empty for a log that ends as a session does.
std::string DescribeCut(const SessionLog& log, const std::string& path);
// What EndReason says of a log without an end record (its session was killed or crashed).
inline constexpr const char* kNoEndReason = "none (crashed)";
// The reason of `log`'s end record, or kNoEndReason without one.
std::string EndReason(const SessionLog& log);

// The note of sweep `index` (the first with that index, as both a replay and a continued
// session take it), or null when the log has none.
const SweepNote* FirstSweepNote(const SessionLog& log, int index);

// Reads a whole session.log; a malformed line (other than a cut-short last line) is an
// error naming its line number.
Result<SessionLog> ReadSessionLog(const std::string& path);

std::string ToHex(std::span<const std::uint8_t> bytes);
Result<std::vector<std::uint8_t>> FromHex(const std::string& hex);

}  // namespace nxtmap::app
