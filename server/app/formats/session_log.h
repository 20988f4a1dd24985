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
inline constexpr int kSessionLogVersion = 1;

struct SessionLogHeader {
  std::string program;      // "nxtmap-server 0.1.0"
  std::string robot;        // the endpoint URI as given
  std::string started_utc;  // ISO 8601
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
};

struct SessionEnd {
  std::int64_t t_ns = 0;
  std::string reason;  // "finished", "stopped", "link-lost", "error"
  std::string message;
};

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
  std::vector<LoggedFrame> frames;
  std::vector<SweepNote> sweeps;
  std::optional<SessionEnd> end;  // absent when the session crashed
  bool truncated = false;         // the last line was cut short (a crash mid-write)
  int lines = 0;                  // complete records read
};

// One sentence on where and why `log` is cut short (no end record, a last line cut in the
// middle), naming the line; empty for a log that ends as a session does.
std::string DescribeCut(const SessionLog& log, const std::string& path);

// Reads a whole session.log; a malformed line (other than a cut-short last line) is an
// error naming its line number.
Result<SessionLog> ReadSessionLog(const std::string& path);

std::string ToHex(std::span<const std::uint8_t> bytes);
Result<std::vector<std::uint8_t>> FromHex(const std::string& hex);

}  // namespace nxtmap::app
