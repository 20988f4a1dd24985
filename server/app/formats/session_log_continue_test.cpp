// A continued session's log (session_log.h WriteContinuation): the earlier log's records
// carried over unchanged but its header and config, then the continue record, times and
// connections running on; the earlier session's end is not the continued one's; an old
// version's log cannot hold a continue record.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/fake_clock.h"
#include "server/app/formats/session_log.h"

namespace nxtmap::app {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(getpid()) + ".log")).string();
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// An earlier session: header, connect, a frame, config (after the handshake, as live),
// a sweep note, a second link and its frame, the end; 7 ms of log time.
void WriteEarlier(const std::string& path, FakeClock& clock) {
  auto w = SessionLogWriter::Open(path, clock);
  ASSERT_TRUE(w.ok());
  (*w)->WriteHeader({"p", "sim:default", "t"});
  (*w)->WriteConnect("sim:default");
  const std::uint8_t out[] = {0x00, 0x12, 0x00};
  clock.Advance(std::chrono::milliseconds(2));
  (*w)->WriteFrame(protocol::FrameDirection::kOutgoing, clock.Now(), out);
  (*w)->WriteConfig(9, "a: 1\n");
  (*w)->WriteSweep({3'000'000, 0, 1.5, Pose2{0.1, 0.2, 0.3}});
  (*w)->WriteConnect("sim:default");
  clock.Advance(std::chrono::milliseconds(5));
  (*w)->WriteFrame(protocol::FrameDirection::kIncoming, clock.Now(), out);
  (*w)->WriteEnd("stopped", "stopped on request");
}

TEST(SessionLogContinueTest, CarriesTheEarlierRecordsThenRunsOnAsOneSession) {
  const std::string earlier_path = TempPath("nxtmap_continue_earlier");
  const std::string path = TempPath("nxtmap_continue_new");
  FakeClock clock;
  WriteEarlier(earlier_path, clock);
  Result<SessionLog> earlier = ReadSessionLog(earlier_path);
  ASSERT_TRUE(earlier.ok()) << earlier.error().ToString();
  EXPECT_EQ(earlier->config_line, 4);
  EXPECT_EQ(earlier->last_connection, 1);
  EXPECT_EQ(earlier->last_t_ns, 7'000'000);

  FakeClock later;  // another process, its own clock
  later.Advance(std::chrono::hours(5));
  {
    auto w = SessionLogWriter::Open(path, later);
    ASSERT_TRUE(w.ok());
    (*w)->WriteHeader({"p2", "sim:default", "t2", kContinuedSessionLogVersion});
    (*w)->WriteConfig(*earlier->seed, earlier->config_yaml);
    ContinueRecord record;
    record.from = earlier_path;
    record.earlier_end = "stopped";
    record.alignment = Pose2{0.5, -0.25, 1.0};
    ASSERT_TRUE((*w)->WriteContinuation(earlier_path, *earlier, record).ok());
    later.Advance(std::chrono::milliseconds(1));
    (*w)->WriteConnect("sim:default");
    const std::uint8_t in[] = {0x00, 0x34, 0x00};
    (*w)->WriteFrame(protocol::FrameDirection::kIncoming, later.Now(), in);
  }
  const std::vector<std::string> old_lines = Lines(earlier_path);
  const std::vector<std::string> lines = Lines(path);
  // Header and config are the new log's own; lines 2, 3, 5, 6, 7, 8 of the earlier one follow as they were.
  ASSERT_EQ(lines.size(), 2u + 6u + 1u + 2u);
  EXPECT_NE(lines[0].find("\"version\":2"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[2], old_lines[1]);
  EXPECT_EQ(lines[3], old_lines[2]);
  EXPECT_EQ(lines[4], old_lines[4]);
  EXPECT_EQ(lines[7], old_lines[7]);

  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_TRUE(log.ok()) << log.error().ToString();
  EXPECT_EQ(log->header.version, kContinuedSessionLogVersion);
  EXPECT_EQ(log->seed, 9u);
  ASSERT_EQ(log->continues.size(), 1u);
  const ContinueRecord& c = log->continues[0];
  EXPECT_EQ(c.from, earlier_path);
  EXPECT_EQ(c.earlier_end, "stopped");
  ASSERT_TRUE(c.alignment.has_value());
  EXPECT_EQ(*c.alignment, (Pose2{0.5, -0.25, 1.0}));
  EXPECT_FALSE(c.sim_start.has_value());
  EXPECT_EQ(c.first_frame, 2u);
  EXPECT_EQ(c.t_ns, 7'000'000);
  ASSERT_EQ(log->frames.size(), 3u);
  EXPECT_EQ(log->frames[1].connection, 1);
  EXPECT_EQ(log->frames[2].connection, 2);  // numbered after the earlier links
  EXPECT_EQ(log->frames[2].t_ns, 8'000'000);  // after the earlier log's last time
  ASSERT_EQ(log->sweeps.size(), 1u);
  // The earlier session's end record is carried, but is not this session's: it has none yet.
  EXPECT_FALSE(log->end.has_value());
  std::filesystem::remove(earlier_path);
  std::filesystem::remove(path);
}

TEST(SessionLogContinueTest, AVersionOneLogCannotHoldAContinueRecord) {
  const std::string path = TempPath("nxtmap_continue_v1");
  std::ofstream(path)
      << R"({"type":"header","format":"nxtmap-session-log","version":1,"program":"p","robot":"r","started_utc":"t"})"
      << "\n"
      << R"({"type":"continue","t_ns":1,"from":"x","earlier_end":"stopped","alignment":null,"sim_start":null})"
      << "\n";
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("line 2: a continue record in a version 1 log"), std::string::npos)
      << log.error().message;
  std::filesystem::remove(path);
}

TEST(SessionLogContinueTest, AnUnknownVersionAndASecondConfigAreRefusedNamingTheLine) {
  const std::string path = TempPath("nxtmap_continue_v3");
  const std::string header =
      R"({"type":"header","format":"nxtmap-session-log","version":3,"program":"p","robot":"r","started_utc":"t"})";
  std::ofstream(path) << header << "\n";
  Result<SessionLog> log = ReadSessionLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("line 1: unsupported version 3"), std::string::npos) << log.error().message;

  std::ofstream(path) << R"({"type":"header","format":"nxtmap-session-log","version":1,"program":"p","robot":"r","started_utc":"t"})"
                      << "\n"
                      << R"({"type":"config","seed":1,"yaml":""})" << "\n"
                      << R"({"type":"config","seed":2,"yaml":""})" << "\n";
  log = ReadSessionLog(path);
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("line 3: a second config record (the first is line 2)"), std::string::npos)
      << log.error().message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace nxtmap::app
