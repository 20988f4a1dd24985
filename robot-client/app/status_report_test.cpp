#include "robot-client/app/status_report.h"

#include <gtest/gtest.h>

#include "common/fake_clock.h"

namespace nxtmap::robot {
namespace {

// A link whose every write ends as `result` says.
class WriteResultStream final : public ByteStream {
 public:
  explicit WriteResultStream(Status result) : result_(std::move(result)) {}
  Result<std::size_t> ReadSome(std::span<std::uint8_t>, Duration) override { return std::size_t{0}; }
  Status WriteAll(std::span<const std::uint8_t>, Duration) override {
    ++writes;
    return result_;
  }
  void Close() override {}
  bool IsOpen() const override { return true; }
  std::string Describe() const override { return "write result"; }
  int writes = 0;

 private:
  Status result_;
};

TEST(SendStatusReportTest, SaysWhetherTheReportWentOut) {
  FakeClock clock;
  WriteResultStream link(Status::Ok());
  protocol::Connection connection(link, clock);
  Result<bool> sent = SendStatusReport(connection, protocol::BatteryReport{7400});
  ASSERT_TRUE(sent.ok());
  EXPECT_TRUE(*sent);
  EXPECT_EQ(link.writes, 1);
}

// A write that timed out drops the report: the next one replaces it, the link goes on.
TEST(SendStatusReportTest, AFailedSendDropsTheReport) {
  FakeClock clock;
  WriteResultStream link(MakeError(ErrorCode::kTimeout, "write timed out"));
  protocol::Connection connection(link, clock);
  Result<bool> sent = SendStatusReport(connection, protocol::TachoReport{1, 2});
  ASSERT_TRUE(sent.ok());
  EXPECT_FALSE(*sent);
  EXPECT_EQ(link.writes, 1);  // sent once, not retried
}

TEST(SendStatusReportTest, ALinkThatIsOverIsTheOnlyError) {
  FakeClock clock;
  WriteResultStream link(MakeError(ErrorCode::kDisconnected, "peer closed"));
  protocol::Connection connection(link, clock);
  Result<bool> sent = SendStatusReport(connection, protocol::BatteryReport{7400});
  ASSERT_FALSE(sent.ok());
  EXPECT_EQ(sent.error().code, ErrorCode::kDisconnected);
}

}  // namespace
}  // namespace nxtmap::robot
