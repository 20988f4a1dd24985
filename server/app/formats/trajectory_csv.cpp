#include "server/app/formats/trajectory_csv.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace nxtmap::app {

std::string FormatTrajectoryRow(const TrajectoryRow& row) {
  char buf[320];
  int n = std::snprintf(buf, sizeof buf, "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", row.t_s,
                        row.estimate.x, row.estimate.y, row.estimate.theta, row.odometry.x,
                        row.odometry.y, row.odometry.theta);
  if (row.truth) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ",%.6f,%.6f,%.6f",
                       row.truth->x, row.truth->y, row.truth->theta);
  } else {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), ",,,");
  }
  return {buf, static_cast<std::size_t>(n)};
}

Result<std::unique_ptr<TrajectoryWriter>> TrajectoryWriter::Open(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    return MakeError(ErrorCode::kIo, "cannot write " + path + ": " + std::strerror(errno));
  }
  std::fprintf(file, "%s\n", kTrajectoryHeader);
  std::fflush(file);
  return std::unique_ptr<TrajectoryWriter>(new TrajectoryWriter(file, path));
}

TrajectoryWriter::TrajectoryWriter(std::FILE* file, std::string path)
    : file_(file), path_(std::move(path)) {}

TrajectoryWriter::~TrajectoryWriter() { std::fclose(file_); }

Status TrajectoryWriter::Append(const TrajectoryRow& row) {
  const std::string line = FormatTrajectoryRow(row) + "\n";
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    return MakeError(ErrorCode::kIo, "cannot write " + path_ + ": " + std::strerror(errno));
  }
  return {};
}

namespace {

// Splits on commas, keeping empty fields.
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

bool ParseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

Result<std::vector<TrajectoryRow>> ReadTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, path + ": cannot open the trajectory");
  std::string line;
  if (!std::getline(in, line)) return MakeError(ErrorCode::kInvalidArgument, path + ": empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kTrajectoryHeader) {
    return MakeError(ErrorCode::kInvalidArgument, path + ": line 1: expected the header '" +
                                                      std::string(kTrajectoryHeader) + "'");
  }
  std::vector<TrajectoryRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = SplitCsv(line);
    const auto bad = [&](const std::string& why) {
      return MakeError(ErrorCode::kInvalidArgument,
                       path + ": line " + std::to_string(line_no) + ": " + why);
    };
    if (f.size() != 10) return bad("expected 10 fields, got " + std::to_string(f.size()));
    double v[10] = {};
    for (int i = 0; i < 7; ++i) {
      if (!ParseDouble(f[static_cast<std::size_t>(i)], v[i]))
        return bad("field " + std::to_string(i + 1) + " is not a number");
    }
    TrajectoryRow row{v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, std::nullopt};
    if (!f[7].empty() || !f[8].empty() || !f[9].empty()) {
      for (int i = 7; i < 10; ++i) {
        if (!ParseDouble(f[static_cast<std::size_t>(i)], v[i]))
          return bad("field " + std::to_string(i + 1) + " is not a number");
      }
      row.truth = Pose2{v[7], v[8], v[9]};
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace nxtmap::app
