#include "server/app/run/output_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/testing/temp_files.h"

namespace nxtmap::app {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir = test_support::FreshTempDir("nxtmap_output_folder", name);
  fs::create_directories(dir);
  return dir.string();
}

void Touch(const fs::path& path, const std::string& text = "x") { std::ofstream(path) << text; }

TEST(OutputFolderTest, TheDefaultNameIsDatedUnderOut) {
  const std::string name = DefaultOutDir();
  ASSERT_EQ(name.size(), std::string("out/session-20261213-090000").size()) << name;
  EXPECT_EQ(name.rfind("out/session-", 0), 0u) << name;
}

TEST(OutputFolderTest, RunsInTheSameSecondGetFoldersOfTheirOwn) {
  const std::string root = TempDir("fresh");
  const std::string base = root + "/out/session-20261213-090000";
  std::vector<std::string> created;
  Result<std::string> first = CreateFreshFolder(base, created);
  Result<std::string> second = CreateFreshFolder(base, created);
  Result<std::string> third = CreateFreshFolder(base, created);
  ASSERT_TRUE(first.ok() && second.ok() && third.ok());
  EXPECT_EQ(*first, base);
  EXPECT_EQ(*second, base + "-2");
  EXPECT_EQ(*third, base + "-3");
  // The missing parent was created too, once, and named first.
  EXPECT_EQ(created, (std::vector<std::string>{root + "/out", base, base + "-2", base + "-3"}));
  EXPECT_TRUE(fs::is_directory(base + "-3"));
}

TEST(OutputFolderTest, RacingRunsNeverShareAFolder) {
  const std::string base = TempDir("race") + "/session-20261213-090000";
  constexpr int kRuns = 8;
  std::vector<std::string> got(kRuns);
  std::vector<std::thread> runs;
  for (int i = 0; i < kRuns; ++i) {
    runs.emplace_back([&, i] {
      std::vector<std::string> created;
      Result<std::string> dir = CreateFreshFolder(base, created);
      if (dir.ok()) got[i] = *dir;
    });
  }
  for (std::thread& t : runs) t.join();
  const std::set<std::string> distinct(got.begin(), got.end());
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kRuns));
  EXPECT_EQ(distinct.count(""), 0u);
}

TEST(OutputFolderTest, EachSessionFileMarksAnEarlierSession) {
  const std::string dir = TempDir("markers");
  EXPECT_TRUE(EarlierSessionFiles(dir).empty());
  Touch(fs::path(dir) / "notes.txt");
  Touch(fs::path(dir) / "map.png");  // a picture alone is no session
  EXPECT_TRUE(EarlierSessionFiles(dir).empty());
  for (const char* name : {"session.log", "metrics.json", "map.pgm", "trajectory.csv"}) {
    const std::string one = TempDir(std::string("marker_") + name);
    Touch(fs::path(one) / name);
    EXPECT_EQ(EarlierSessionFiles(one), std::vector<std::string>{name});
  }
}

TEST(OutputFolderTest, AnEarlierSessionIsRefusedNamingTheFolderAndTheWayOut) {
  const std::string dir = TempDir("earlier");
  Touch(fs::path(dir) / "session.log", "earlier");
  Touch(fs::path(dir) / "map.pgm", "earlier");
  const Result<OutputFolder> refused = OutputFolder::Claim(dir, false);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::kInvalidArgument);
  const std::string& m = refused.error().message;
  EXPECT_NE(m.find("--out " + dir + " holds an earlier session (session.log, map.pgm)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
  EXPECT_EQ(test_support::ReadFile(fs::path(dir) / "session.log"), "earlier");
}

TEST(OutputFolderTest, OverwriteClearsOnlyTheSessionsOutputsAndOnlyWhenAsked) {
  const std::string dir = TempDir("overwrite");
  for (const char* name :
       {"session.log", "metrics.json", "map.pgm", "map.yaml", "map.png", "trajectory.csv",
        "odometry_map.pgm", "odometry_map.yaml", "map.png.tmp", "notes.txt"}) {
    Touch(fs::path(dir) / name);
  }
  Result<OutputFolder> claimed = OutputFolder::Claim(dir, true);
  ASSERT_TRUE(claimed.ok()) << claimed.error().ToString();
  EXPECT_EQ(claimed->dir(), dir);
  // Claiming changes nothing; clearing (once the robot answered) leaves the user's file.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 10);
  ASSERT_TRUE(claimed->ClearEarlierOutputs().ok());
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"notes.txt"});
}

TEST(OutputFolderTest, AFolderItCreatedIsRemovedWhenTheRunEndsBeforeTheRobot) {
  const std::string root = TempDir("release");
  const std::string dir = root + "/a/b";
  Result<OutputFolder> claimed = OutputFolder::Claim(dir, false);
  ASSERT_TRUE(claimed.ok()) << claimed.error().ToString();
  EXPECT_TRUE(fs::is_directory(dir));
  claimed->Release();
  EXPECT_FALSE(fs::exists(root + "/a"));
  EXPECT_TRUE(fs::is_directory(root));  // not created by the claim: kept
  // An existing folder is never removed.
  Result<OutputFolder> existing = OutputFolder::Claim(root, false);
  ASSERT_TRUE(existing.ok());
  existing->Release();
  EXPECT_TRUE(fs::is_directory(root));
}

TEST(OutputFolderTest, AFileOrAnUnwritableFolderIsRefused) {
  const std::string root = TempDir("file");
  Touch(fs::path(root) / "plain");
  const Result<OutputFolder> file = OutputFolder::Claim(root + "/plain", false);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("exists and is not a folder"), std::string::npos);
  const Result<OutputFolder> under_file = OutputFolder::Claim(root + "/plain/sub", false);
  ASSERT_FALSE(under_file.ok());
  EXPECT_NE(under_file.error().message.find("cannot create the folder"), std::string::npos)
      << under_file.error().message;
}

}  // namespace
}  // namespace nxtmap::app
