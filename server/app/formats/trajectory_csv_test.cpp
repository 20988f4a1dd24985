#include "server/app/formats/trajectory_csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace nxtmap::app {
namespace {

TEST(TrajectoryCsvTest, RoundTripsRowsWithAndWithoutTruth) {
  const std::string path = (std::filesystem::temp_directory_path() / "nxtmap_traj.csv").string();
  {
    auto writer = TrajectoryWriter::Open(path);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append({1.5, {0.1, 0.2, 0.3}, {0.4, 0.5, -0.6}, Pose2{1, 2, 3}}).ok());
    ASSERT_TRUE((*writer)->Append({2.0, {0.7, 0.8, 0.9}, {1.0, 1.1, 1.2}, std::nullopt}).ok());
  }
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, kTrajectoryHeader);
  std::string first, second;
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(
      first,
      "1.500,0.100000,0.200000,0.300000,0.400000,0.500000,-0.600000,1.000000,2.000000,3.000000");
  EXPECT_EQ(second, "2.000,0.700000,0.800000,0.900000,1.000000,1.100000,1.200000,,,");

  Result<std::vector<TrajectoryRow>> rows = ReadTrajectory(path);
  ASSERT_TRUE(rows.ok()) << rows.error().ToString();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_DOUBLE_EQ((*rows)[0].t_s, 1.5);
  ASSERT_TRUE((*rows)[0].truth.has_value());
  EXPECT_DOUBLE_EQ((*rows)[0].truth->y, 2.0);
  EXPECT_DOUBLE_EQ((*rows)[0].odometry.theta, -0.6);
  EXPECT_FALSE((*rows)[1].truth.has_value());
}

TEST(TrajectoryCsvTest, MalformedRowNamesItsLine) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "nxtmap_traj_bad.csv").string();
  std::ofstream(path) << kTrajectoryHeader << "\n1,2,3,4,5,6,7,,,\n1,2,x,4,5,6,7,,,\n";
  Result<std::vector<TrajectoryRow>> rows = ReadTrajectory(path);
  ASSERT_FALSE(rows.ok());
  EXPECT_NE(rows.error().message.find("line 3"), std::string::npos) << rows.error().message;
}

}  // namespace
}  // namespace nxtmap::app
