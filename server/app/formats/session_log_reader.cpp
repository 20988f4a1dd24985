// session.log's reader (its writer is session_log.cpp; the records: server/app/README.md,
// "session.log"): every record of a log, in order, each checked as it is read.
#include "server/app/formats/session_log.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace nxtmap::app {

using nlohmann::json;

namespace {

// [x, y, theta], or null; anything else throws json's error (a bad record).
std::optional<Pose2> PoseOrNull(const json& j) {
  if (j.is_null()) return std::nullopt;
  return Pose2{j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

}  // namespace

Result<SessionLog> ReadSessionLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, path + ": cannot open the session log");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const bool ends_with_newline = [&] {
    std::ifstream raw(path, std::ios::binary | std::ios::ate);
    if (raw.tellg() <= 0) return true;
    raw.seekg(-1, std::ios::end);
    return raw.get() == '\n';
  }();

  SessionLog log;
  int connection = 0;
  bool seen_header = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string where = path + ": line " + std::to_string(i + 1) + ": ";
    const bool last = i + 1 == lines.size();
    json j;
    try {
      j = json::parse(lines[i]);
    } catch (const json::exception& e) {
      if (last && !ends_with_newline) {
        log.truncated = true;
        break;
      }
      return MakeError(ErrorCode::kInvalidArgument, where + "not JSON (" + e.what() + ")");
    }
    try {
      const std::string type = j.at("type").get<std::string>();
      if (!seen_header && type != "header") {
        return MakeError(ErrorCode::kInvalidArgument, where + "expected the header record first");
      }
      if (type == "header") {
        if (j.at("format").get<std::string>() != kSessionLogFormat) {
          return MakeError(ErrorCode::kInvalidArgument, where + "not an nxtmap session log");
        }
        const int version = j.at("version").get<int>();
        if (version != kSessionLogVersion && version != kContinuedSessionLogVersion) {
          return MakeError(ErrorCode::kInvalidArgument,
                           where + "unsupported version " + j.at("version").dump());
        }
        seen_header = true;
        log.header = {j.at("program").get<std::string>(), j.at("robot").get<std::string>(),
                      j.at("started_utc").get<std::string>(), version};
      } else if (type == "config") {
        if (log.config_line != 0) {
          return MakeError(ErrorCode::kInvalidArgument,
                           where + "a second config record (the first is line " +
                               std::to_string(log.config_line) + ")");
        }
        log.seed = j.at("seed").get<std::uint64_t>();
        log.config_yaml = j.at("yaml").get<std::string>();
        log.config_line = static_cast<int>(i + 1);
      } else if (type == "connect") {
        connection = j.at("connection").get<int>();
        log.last_connection = connection;
      } else if (type == "frame") {
        LoggedFrame f;
        f.t_ns = j.at("t_ns").get<std::int64_t>();
        const std::string dir = j.at("dir").get<std::string>();
        if (dir != "in" && dir != "out") {
          return MakeError(ErrorCode::kInvalidArgument, where + "dir must be in or out");
        }
        f.direction =
            dir == "in" ? protocol::FrameDirection::kIncoming : protocol::FrameDirection::kOutgoing;
        f.connection = connection;
        Result<std::vector<std::uint8_t>> bytes = FromHex(j.at("hex").get<std::string>());
        if (!bytes.ok())
          return MakeError(ErrorCode::kInvalidArgument, where + bytes.error().message);
        f.bytes = std::move(bytes).value();
        f.line = static_cast<int>(i + 1);
        log.frames.push_back(std::move(f));
      } else if (type == "sweep") {
        SweepNote n;
        n.t_ns = j.at("t_ns").get<std::int64_t>();
        n.line = static_cast<int>(i + 1);
        n.index = j.at("index").get<int>();
        n.robot_time_s = j.at("robot_time_s").get<double>();
        n.truth = PoseOrNull(j.at("truth"));
        log.sweeps.push_back(n);
      } else if (type == "end") {
        log.end = SessionEnd{j.at("t_ns").get<std::int64_t>(), j.at("reason").get<std::string>(),
                             j.at("message").get<std::string>()};
      } else if (type == "continue") {
        if (log.header.version < kContinuedSessionLogVersion) {
          return MakeError(ErrorCode::kInvalidArgument,
                           where + "a continue record in a version " +
                               std::to_string(log.header.version) + " log (continued logs are version " +
                               std::to_string(kContinuedSessionLogVersion) + ")");
        }
        ContinueRecord c;
        c.t_ns = j.at("t_ns").get<std::int64_t>();
        c.from = j.at("from").get<std::string>();
        c.earlier_end = j.at("earlier_end").get<std::string>();
        c.alignment = PoseOrNull(j.at("alignment"));
        c.sim_start = PoseOrNull(j.at("sim_start"));
        c.first_frame = log.frames.size();
        c.line = static_cast<int>(i + 1);
        log.continues.push_back(std::move(c));
        log.end.reset();  // the earlier session's end is not this one's
      } else {
        return MakeError(ErrorCode::kInvalidArgument, where + "unknown record type '" + type + "'");
      }
      // Every record but the header and the config has a time; the log keeps the latest.
      if (type != "header" && type != "config") {
        log.last_t_ns = std::max(log.last_t_ns, j.at("t_ns").get<std::int64_t>());
      }
    } catch (const json::exception& e) {
      return MakeError(ErrorCode::kInvalidArgument, where + "bad record (" + e.what() + ")");
    }
  }
  if (!seen_header) return MakeError(ErrorCode::kInvalidArgument, path + ": no header record");
  log.lines = static_cast<int>(lines.size()) - (log.truncated ? 1 : 0);
  return log;
}

std::string DescribeCut(const SessionLog& log, const std::string& path) {
  if (log.truncated) {
    return path + " is cut short: line " + std::to_string(log.lines + 1) +
           " is incomplete (the live session was killed or crashed while writing it); "
           "replaying the " + std::to_string(log.lines) + " lines before it";
  }
  if (!log.end) {
    return path + " is cut short after line " + std::to_string(log.lines) +
           ": it has no end record (the live session was killed or crashed)";
  }
  return {};
}

std::string EndReason(const SessionLog& log) { return log.end ? log.end->reason : kNoEndReason; }

const SweepNote* FirstSweepNote(const SessionLog& log, int index) {
  const auto first = std::find_if(log.sweeps.begin(), log.sweeps.end(),
                                  [index](const SweepNote& n) { return n.index == index; });
  return first == log.sweeps.end() ? nullptr : &*first;
}

}  // namespace nxtmap::app
