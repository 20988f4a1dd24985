#include "robot-client/sim/truth_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace nxtmap::sim {
namespace {

TEST(TruthLogTest, CsvHasAHeaderAndOneLinePerEntry) {
  TruthLog log;
  log.Append({0.0, MakePose(0.8, 0.8, 0.0), MakePose(0.8, 0.8, 0.0)});
  log.Append({1.5, MakePose(0.95, 0.81, 0.02), MakePose(0.95, 0.8, 0.0)});
  std::ostringstream out;
  log.WriteCsv(out);
  EXPECT_EQ(out.str(),
            "time_s,true_x_m,true_y_m,true_theta_rad,odom_x_m,odom_y_m,odom_theta_rad\n"
            "0.000000,0.800000,0.800000,0.000000,0.800000,0.800000,0.000000\n"
            "1.500000,0.950000,0.810000,0.020000,0.950000,0.800000,0.000000\n");
  ASSERT_EQ(log.entries().size(), 2u);
  log.Clear();
  EXPECT_TRUE(log.entries().empty());
}

TEST(TruthLogTest, WritesAFileAndReportsAnUnwritablePath) {
  TruthLog log;
  log.Append({0.25, MakePose(1, 2, 0.5), MakePose(1, 2, 0.5)});
  const std::string path = ::testing::TempDir() + "truth_log_test.csv";
  ASSERT_TRUE(log.WriteCsvFile(path).ok());
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(line, "0.250000,1.000000,2.000000,0.500000,1.000000,2.000000,0.500000");
  const Status bad = log.WriteCsvFile("/nonexistent-dir/x/trajectory.csv");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kIo);
}

}  // namespace
}  // namespace nxtmap::sim
