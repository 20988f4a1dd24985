#include "server/app/formats/session_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace nxtmap::app {

using nlohmann::json;

std::string ToHex(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (std::uint8_t b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 0x0f];
  }
  return out;
}

Result<std::vector<std::uint8_t>> FromHex(const std::string& hex) {
  const auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  if (hex.size() % 2 != 0) return MakeError(ErrorCode::kInvalidArgument, "odd-length hex string");
  std::vector<std::uint8_t> out(hex.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return MakeError(ErrorCode::kInvalidArgument, "bad hex digit");
    out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return out;
}

Result<std::unique_ptr<SessionLogWriter>> SessionLogWriter::Open(const std::string& path,
                                                                 Clock& clock) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return MakeError(ErrorCode::kIo, "cannot write " + path + ": " + std::strerror(errno));
  }
  return std::unique_ptr<SessionLogWriter>(new SessionLogWriter(file, path, clock));
}

std::unique_ptr<SessionLogWriter> SessionLogWriter::Held(Clock& clock) {
  return std::unique_ptr<SessionLogWriter>(new SessionLogWriter(nullptr, std::string(), clock));
}

SessionLogWriter::SessionLogWriter(std::FILE* file, std::string path, Clock& clock)
    : file_(file), path_(std::move(path)), clock_(clock), start_(clock.Now()) {}

SessionLogWriter::~SessionLogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

Status SessionLogWriter::Commit(const std::string& path) {
  if (file_ != nullptr) {
    return MakeError(ErrorCode::kInternal, path_ + ": the log is already written");
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    return MakeError(ErrorCode::kIo, "cannot create " + path + ": " + std::strerror(errno));
  }
  std::FILE* file = ::fdopen(fd, "w");
  if (file == nullptr) {
    const int error = errno;
    ::close(fd);
    return MakeError(ErrorCode::kIo, "cannot write " + path + ": " + std::strerror(error));
  }
  file_ = file;
  path_ = path;
  const bool ok =
      std::fwrite(held_.data(), 1, held_.size(), file_) == held_.size() && std::fflush(file_) == 0;
  held_.clear();
  held_.shrink_to_fit();
  if (!ok) return MakeError(ErrorCode::kIo, "cannot write " + path_ + ": " + std::strerror(errno));
  return Status::Ok();
}

std::int64_t SessionLogWriter::SinceStartNs(TimePoint at) const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(at - start_).count();
}

void SessionLogWriter::WriteLine(const std::string& json_line) {
  if (file_ == nullptr) {
    held_ += json_line;
    held_ += '\n';
    return;
  }
  const bool ok = std::fputs(json_line.c_str(), file_) >= 0 && std::fputc('\n', file_) != EOF &&
                  std::fflush(file_) == 0;
  if (!ok && status_.ok()) {
    status_ = MakeError(ErrorCode::kIo, "cannot write " + path_ + ": " + std::strerror(errno));
  }
}

void SessionLogWriter::WriteHeader(const SessionLogHeader& header) {
  WriteLine(json{{"type", "header"},
                 {"format", kSessionLogFormat},
                 {"version", header.version},
                 {"program", header.program},
                 {"robot", header.robot},
                 {"started_utc", header.started_utc}}
                .dump());
}

void SessionLogWriter::WriteConfig(std::uint64_t seed, const std::string& effective_yaml) {
  WriteLine(json{{"type", "config"}, {"seed", seed}, {"yaml", effective_yaml}}.dump());
}

void SessionLogWriter::WriteConnect(const std::string& endpoint) {
  ++connection_;
  WriteLine(json{{"type", "connect"},
                 {"t_ns", SinceStartNs(clock_.Now())},
                 {"connection", connection_},
                 {"endpoint", endpoint}}
                .dump());
}

void SessionLogWriter::WriteFrame(protocol::FrameDirection direction, TimePoint at,
                                  std::span<const std::uint8_t> bytes) {
  WriteLine(json{{"type", "frame"},
                 {"t_ns", SinceStartNs(at)},
                 {"dir", direction == protocol::FrameDirection::kIncoming ? "in" : "out"},
                 {"hex", ToHex(bytes)}}
                .dump());
}

void SessionLogWriter::WriteSweep(const SweepNote& note) {
  json j{{"type", "sweep"},
         {"t_ns", note.t_ns},
         {"index", note.index},
         {"robot_time_s", note.robot_time_s},
         {"truth", nullptr}};
  if (note.truth) j["truth"] = {note.truth->x, note.truth->y, note.truth->theta};
  WriteLine(j.dump());
}

void SessionLogWriter::WriteEnd(const std::string& reason, const std::string& message) {
  WriteLine(json{
      {"type", "end"},
      {"t_ns", SinceStartNs(clock_.Now())},
      {"reason", reason},
      {"message",
       message}}.dump());
}

namespace {

json PoseOrNull(const std::optional<Pose2>& pose) {
  return pose ? json{pose->x, pose->y, pose->theta} : json(nullptr);
}

}  // namespace

Status SessionLogWriter::WriteContinuation(const std::string& earlier_path, const SessionLog& earlier,
                                           const ContinueRecord& record) {
  std::ifstream in(earlier_path);
  if (!in) return MakeError(ErrorCode::kNotFound, earlier_path + ": cannot open the session log");
  // Line 1 is the header (the reader insists); a cut-short last line is left out.
  int line = 0;
  for (std::string text; line < earlier.lines && std::getline(in, text);) {
    ++line;
    if (line != 1 && line != earlier.config_line) WriteLine(text);
  }
  if (line != earlier.lines) {
    return MakeError(ErrorCode::kIo, earlier_path + ": changed while it was being read (" +
                                         std::to_string(line) + " of " +
                                         std::to_string(earlier.lines) + " lines)");
  }
  start_ = clock_.Now() - std::chrono::nanoseconds(earlier.last_t_ns);
  connection_ = std::max(connection_, earlier.last_connection);
  WriteLine(json{{"type", "continue"},
                 {"t_ns", SinceStartNs(clock_.Now())},
                 {"from", record.from},
                 {"earlier_end", record.earlier_end},
                 {"alignment", PoseOrNull(record.alignment)},
                 {"sim_start", PoseOrNull(record.sim_start)}}
                .dump());
  return status_;
}

protocol::Connection::FrameTap SessionLogWriter::Tap() {
  return [this](protocol::FrameDirection direction, TimePoint at,
                std::span<const std::uint8_t> bytes) { WriteFrame(direction, at, bytes); };
}

}  // namespace nxtmap::app
