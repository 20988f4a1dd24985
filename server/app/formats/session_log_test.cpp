#include "server/app/formats/session_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/fake_clock.h"

namespace nxtmap::app {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(SessionLogTest, RoundTripsEveryRecord) {
  const std::string path = TempPath("nxtmap_session_log_test.log");
  FakeClock clock;
  {
    auto writer = SessionLogWriter::Open(path, clock);
    ASSERT_TRUE(writer.ok());
    SessionLogWriter& w = **writer;
    w.WriteHeader({"nxtmap-server 0.1.0", "sim:default", "2026-12-13T09:00:00Z"});
    w.WriteConfig(42, "mapping:\n  particles: 5\n");
    w.WriteConnect("sim:default");
    clock.Advance(std::chrono::milliseconds(5));
    const std::uint8_t out[] = {0x00, 0x12, 0xab, 0x00};
    w.Tap()(protocol::FrameDirection::kOutgoing, clock.Now(), out);
    w.WriteConnect("sim:default");
    const std::uint8_t in[] = {0x00, 0xff, 0x00};
    w.WriteFrame(protocol::FrameDirection::kIncoming, clock.Now(), in);
    w.WriteSweep({7, 1, 3.25, Pose2{0.8, 0.9, 0.1}});
    w.WriteSweep({8, 2, 4.0, std::nullopt});
    w.WriteEnd("finished", "all nodes explored");
    EXPECT_TRUE(w.status().ok());
  }
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_EQ(log->header.robot, "sim:default");
  EXPECT_EQ(log->seed, 42u);
  EXPECT_EQ(log->config_yaml, "mapping:\n  particles: 5\n");
  ASSERT_EQ(log->frames.size(), 2u);
  EXPECT_EQ(log->frames[0].t_ns, 5'000'000);
  EXPECT_EQ(log->frames[0].direction, protocol::FrameDirection::kOutgoing);
  EXPECT_EQ(log->frames[0].bytes, (std::vector<std::uint8_t>{0x00, 0x12, 0xab, 0x00}));
  EXPECT_EQ(log->frames[0].connection, 0);
  EXPECT_EQ(log->frames[1].connection, 1);
  EXPECT_EQ(log->frames[1].direction, protocol::FrameDirection::kIncoming);
  ASSERT_EQ(log->sweeps.size(), 2u);
  EXPECT_DOUBLE_EQ(log->sweeps[0].robot_time_s, 3.25);
  ASSERT_TRUE(log->sweeps[0].truth.has_value());
  EXPECT_DOUBLE_EQ(log->sweeps[0].truth->y, 0.9);
  EXPECT_FALSE(log->sweeps[1].truth.has_value());
  ASSERT_TRUE(log->end.has_value());
  EXPECT_EQ(log->end->reason, "finished");
  EXPECT_EQ(log->last_t_ns, 5'000'000);  // the frames' and the end's; the notes' are earlier
  EXPECT_FALSE(log->truncated);
}

TEST(SessionLogTest, AHeldLogWritesNothingUntilItIsCommitted) {
  const std::string path = TempPath("nxtmap_session_log_held_" + std::to_string(getpid()) + ".log");
  std::filesystem::remove(path);
  FakeClock clock;
  std::unique_ptr<SessionLogWriter> w = SessionLogWriter::Held(clock);
  w->WriteHeader({"p", "r", "t"});
  w->WriteConfig(3, "a: 1\n");
  clock.Advance(std::chrono::milliseconds(2));
  w->WriteConnect("sim:default");
  const std::uint8_t frame[] = {0x00, 0x01, 0x00};
  w->WriteFrame(protocol::FrameDirection::kOutgoing, clock.Now(), frame);
  EXPECT_FALSE(w->committed());
  EXPECT_FALSE(std::filesystem::exists(path));
  ASSERT_TRUE(w->Commit(path).ok());
  EXPECT_TRUE(w->committed());
  // Written through from now on, the times still from the log's start.
  clock.Advance(std::chrono::milliseconds(3));
  w->WriteEnd("finished", "done");
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_EQ(log->seed, 3u);
  ASSERT_EQ(log->frames.size(), 1u);
  EXPECT_EQ(log->frames[0].t_ns, 2'000'000);
  ASSERT_TRUE(log->end.has_value());
  EXPECT_EQ(log->end->t_ns, 5'000'000);
  w.reset();
  std::filesystem::remove(path);
}

TEST(SessionLogTest, AHeldLogNeverReplacesAnExistingFile) {
  const std::string path =
      TempPath("nxtmap_session_log_exists_" + std::to_string(getpid()) + ".log");
  std::ofstream(path) << "an earlier session\n";
  FakeClock clock;
  std::unique_ptr<SessionLogWriter> w = SessionLogWriter::Held(clock);
  w->WriteHeader({"p", "r", "t"});
  const Status s = w->Commit(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().code, ErrorCode::kIo);
  EXPECT_NE(s.error().message.find("cannot create " + path + ": File exists"), std::string::npos)
      << s.error().message;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "an earlier session");
  std::filesystem::remove(path);
}

TEST(SessionLogTest, ACutShortLastLineIsToleratedAndFlagged) {
  const std::string path = TempPath("nxtmap_session_log_cut.log");
  FakeClock clock;
  {
    auto writer = SessionLogWriter::Open(path, clock);
    ASSERT_TRUE(writer.ok());
    (*writer)->WriteHeader({"p", "r", "t"});
    (*writer)->WriteConfig(1, "");
  }
  std::ofstream(path, std::ios::app) << R"({"type":"frame","t_ns":1,"di)";
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_TRUE(log->truncated);
  EXPECT_FALSE(log->end.has_value());
  EXPECT_EQ(log->seed, 1u);
}

TEST(SessionLogTest, AMalformedLineInTheMiddleNamesItsLine) {
  const std::string path = TempPath("nxtmap_session_log_bad.log");
  std::ofstream(path)
      << R"({"type":"header","format":"nxtmap-session-log","version":1,"program":"p","robot":"r","started_utc":"t"})"
      << "\n{oops\n"
      << R"({"type":"end","t_ns":1,"reason":"x","message":""})"
      << "\n";
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("line 2"), std::string::npos) << log.error().message;
}

TEST(SessionLogTest, ASweepsNoteIsItsFirstAndALogWithoutAnEndCrashed) {
  SessionLog log;
  log.sweeps = {{1, 0, 1.0, std::nullopt}, {2, 1, 2.0, std::nullopt}, {3, 1, 9.0, std::nullopt}};
  const SweepNote* note = FirstSweepNote(log, 1);
  ASSERT_NE(note, nullptr);
  EXPECT_DOUBLE_EQ(note->robot_time_s, 2.0);
  EXPECT_EQ(FirstSweepNote(log, 2), nullptr);
  EXPECT_EQ(EndReason(log), "none (crashed)");
  log.end = SessionEnd{4, "stopped", ""};
  EXPECT_EQ(EndReason(log), "stopped");
}

TEST(SessionLogTest, HexRoundTrips) {
  const std::vector<std::uint8_t> bytes = {0x00, 0x01, 0x7f, 0x80, 0xff};
  EXPECT_EQ(ToHex(bytes), "00017f80ff");
  Result<std::vector<std::uint8_t>> back = FromHex("00017F80ff");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, bytes);
  EXPECT_FALSE(FromHex("0g").ok());
  EXPECT_FALSE(FromHex("abc").ok());
}

}  // namespace
}  // namespace nxtmap::app
