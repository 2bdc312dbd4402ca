#include "liosam/output/trajectory_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace liosam {
namespace {

Trajectory sampleTrajectory() {
  Trajectory t;
  for (int i = 0; i < 5; ++i) {
    StampedPose s;
    s.t = 1700000000.123456789 + 0.1 * i;
    s.pose = Eigen::AngleAxisd(0.3 * i, Vec3(0.2, 0.5, 1.0).normalized());
    s.pose.translation() = Vec3(1.5 * i, -2.0 + i, 0.25 * i * i);
    t.push_back(s);
  }
  return t;
}

class TrajectoryFileTest : public ::testing::TestWithParam<TrajectoryFormat> {};

TEST_P(TrajectoryFileTest, WriteThenReadRoundTrips) {
  const std::string path = (std::filesystem::temp_directory_path() / "liosam_traj_test.txt").string();
  const Trajectory in = sampleTrajectory();
  writeTrajectory(path, in, GetParam());
  const Trajectory out = readTrajectory(path);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[i].t, in[i].t, 1e-6);
    EXPECT_LT((out[i].pose.translation() - in[i].pose.translation()).norm(), 1e-7);
    EXPECT_LT(Quat(out[i].pose.linear()).angularDistance(Quat(in[i].pose.linear())), 1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, TrajectoryFileTest,
                         ::testing::Values(TrajectoryFormat::Tum, TrajectoryFormat::Kitti));

TEST(TrajectoryFile, WriterFlushesEveryLine) {
  const std::string path = (std::filesystem::temp_directory_path() / "liosam_traj_flush.txt").string();
  TrajectoryWriter writer(path, TrajectoryFormat::Tum);
  writer.write(sampleTrajectory()[1]);
  EXPECT_EQ(readTrajectory(path).size(), 1u);  // readable while the writer is still open
}

TEST(TrajectoryFile, MalformedLineNamesFileAndLine) {
  const std::string path = (std::filesystem::temp_directory_path() / "liosam_traj_bad.txt").string();
  std::ofstream(path) << "# comment\n1 0 0 0 0 0 0 1\n2 0 0 x 0 0 0 1\n";
  try {
    readTrajectory(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "1 2 3\n";
  EXPECT_THROW(readTrajectory(path), std::runtime_error);
  EXPECT_THROW(readTrajectory("/nonexistent/traj.txt"), std::runtime_error);
}

}  // namespace
}  // namespace liosam
