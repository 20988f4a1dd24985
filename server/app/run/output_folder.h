#pragma once
// The folder a live session writes its outputs to (server/app/README.md, "Outputs"),
// claimed before the robot is reached: a session never writes into a folder that holds an
// earlier session, unless asked to replace it; two runs started in the same second never
// share a default folder; and a run that never reaches its robot leaves no folder it
// created behind, and any other as it was.

#include <string>
#include <vector>

#include "common/result.h"

namespace nxtmap::app {

// "out/session-20261213-090000" (local time): the default folder's name, before
// CreateFreshFolder makes it unique.
std::string DefaultOutDir();

// The files that mark a folder as an earlier session's (session.log, metrics.json, map.pgm,
// trajectory.csv), those of them present in `dir`.
std::vector<std::string> EarlierSessionFiles(const std::string& dir);

// Creates `base`, or else `base`-2, `base`-3, ..., the first name that is free, each with a
// create that fails when the folder exists (mkdir), so that runs racing for one name get
// different folders. Missing parents are created first; the folders this call created
// (parents included, outermost first) are appended to `created`. Returns the folder.
Result<std::string> CreateFreshFolder(const std::string& base, std::vector<std::string>& created);

class OutputFolder {
 public:
  // `dir` empty: a fresh folder named after DefaultOutDir (CreateFreshFolder). Otherwise
  // `dir`, created if missing; refused (kInvalidArgument, naming the folder and the way out)
  // when it is not a writable folder, or holds an earlier session and `overwrite` is false.
  // Nothing in an existing folder is changed.
  static Result<OutputFolder> Claim(const std::string& dir, bool overwrite);

  const std::string& dir() const { return dir_; }
  // The robot is reached: with `overwrite`, removes the earlier session's outputs (every
  // file a session writes, and their temporaries); other files are kept.
  Status ClearEarlierOutputs() const;
  // The run ends before it reached the robot: removes the folders Claim created, innermost
  // first, each only when empty.
  void Release() const;

 private:
  std::string dir_;
  bool overwrite_ = false;
  std::vector<std::string> created_;  // outermost first
};

}  // namespace nxtmap::app
