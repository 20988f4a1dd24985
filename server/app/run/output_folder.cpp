#include "server/app/run/output_folder.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

namespace nxtmap::app {
namespace {

namespace fs = std::filesystem;

// The files whose presence marks an earlier session.
constexpr const char* kSessionMarkers[] = {"session.log", "metrics.json", "map.pgm",
                                           "trajectory.csv"};
// Every file a session writes (session_outputs.h, session_log.h); replaced with --overwrite.
constexpr const char* kOutputFiles[] = {"session.log",      "metrics.json",     "map.pgm",
                                        "map.yaml",         "map.png",          "trajectory.csv",
                                        "odometry_map.pgm", "odometry_map.yaml"};
// Enough for every run of one second on one machine.
constexpr int kMaxSuffix = 1000;

// mkdir that fails when the folder exists (EEXIST) and on any other error.
int MakeFolder(const std::string& path) { return ::mkdir(path.c_str(), 0755) == 0 ? 0 : errno; }

Error CannotCreate(const std::string& dir, int error) {
  return MakeError(ErrorCode::kInvalidArgument,
                   "--out " + dir + ": cannot create the folder: " + std::strerror(error));
}

// Creates the missing folders of `dir` from the outermost, appending those it made.
Status CreateFolders(const std::string& dir, std::vector<std::string>& created) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = fs::path(dir).lexically_normal(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    const int error = MakeFolder(it->string());
    if (error == 0) {
      created.push_back(it->string());
    } else if (error != EEXIST) {
      return CannotCreate(dir, error);
    }
  }
  return Status::Ok();
}

std::string Join(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

std::string DefaultOutDir() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "out/session-%Y%m%d-%H%M%S", &tm);
  return buf;
}

std::vector<std::string> EarlierSessionFiles(const std::string& dir) {
  std::vector<std::string> present;
  std::error_code ec;
  for (const char* name : kSessionMarkers) {
    if (fs::exists(fs::path(dir) / name, ec)) present.emplace_back(name);
  }
  return present;
}

Result<std::string> CreateFreshFolder(const std::string& base, std::vector<std::string>& created) {
  const fs::path parent = fs::path(base).parent_path();
  if (!parent.empty()) {
    if (Status s = CreateFolders(parent.string(), created); !s.ok()) return s.error();
  }
  for (int n = 1; n <= kMaxSuffix; ++n) {
    const std::string name = n == 1 ? base : base + "-" + std::to_string(n);
    const int error = MakeFolder(name);
    if (error == 0) {
      created.push_back(name);
      return name;
    }
    if (error != EEXIST) return CannotCreate(name, error);
  }
  return MakeError(ErrorCode::kInvalidArgument, "--out: " + base + " and " + base + "-2 to -" +
                                                    std::to_string(kMaxSuffix) +
                                                    " all exist; give --out a folder");
}

Result<OutputFolder> OutputFolder::Claim(const std::string& dir, bool overwrite) {
  OutputFolder folder;
  folder.overwrite_ = overwrite;
  if (dir.empty()) {
    Result<std::string> fresh = CreateFreshFolder(DefaultOutDir(), folder.created_);
    if (!fresh.ok()) {
      folder.Release();
      return fresh.error();
    }
    folder.dir_ = *fresh;
    return folder;
  }
  folder.dir_ = dir;
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--out " + dir + ": exists and is not a folder");
    }
    if (const std::vector<std::string> earlier = EarlierSessionFiles(dir);
        !earlier.empty() && !overwrite) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--out " + dir + " holds an earlier session (" + Join(earlier) +
                           "); nothing was written. Choose another folder (or leave --out out "
                           "for a fresh one), or give --overwrite to replace that session");
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "--out " + dir + ": cannot write to the folder: " + std::strerror(errno));
    }
    return folder;
  }
  if (Status s = CreateFolders(dir, folder.created_); !s.ok()) {
    folder.Release();
    return s.error();
  }
  return folder;
}

Status OutputFolder::ClearEarlierOutputs() const {
  if (!overwrite_) return Status::Ok();
  for (const char* name : kOutputFiles) {
    for (const std::string& file : {std::string(name), std::string(name) + ".tmp"}) {
      const fs::path path = fs::path(dir_) / file;
      std::error_code ec;
      fs::remove(path, ec);
      if (ec) {
        return MakeError(ErrorCode::kIo,
                         "--overwrite: cannot remove " + path.string() + ": " + ec.message());
      }
    }
  }
  return Status::Ok();
}

void OutputFolder::Release() const {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) ::rmdir(it->c_str());
}

}  // namespace nxtmap::app
