#include "liosam/sim/recording.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "liosam/core/config.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::sim {
namespace {

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("liosam_sim_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

TEST(Recording, ParamsYamlGivesBackTheExtrinsic) {
  ScenarioOptions o;
  o.name = "park";
  o.duration = 1.0;
  const Scenario sc = makeScenario(o);
  const Config params = parseConfig(paramsYaml(sc), "params.yaml");
  EXPECT_TRUE(params.extrinsic.T_imu_lidar.isApprox(sc.T_imu_lidar, 1e-12));
  EXPECT_TRUE(params.extrinsic.R_orientation_correction.isApprox(Mat3::Identity(), 1e-12));
  EXPECT_EQ(params.lidar.n_scan, 16);
  EXPECT_EQ(params.lidar.horizon_scan, 1800);
  EXPECT_EQ(params.topics.gps, "gps/fix");
  EXPECT_DOUBLE_EQ(params.imu.gravity, sc.imu.noise.gravity);
  const Config calib = parseConfig(calibrationYaml(sc), "calibration.yaml");
  EXPECT_TRUE(calib.extrinsic.T_imu_lidar.isApprox(sc.T_imu_lidar, 1e-12));
}

TEST(Recording, WritesABagTheReaderUnderstands) {
  ScenarioOptions o;
  o.name = "walking";
  o.duration = 3.0;
  const Scenario sc = makeScenario(o);
  const std::string dir = tempDir("walking");
  const RecordingSummary sum = simulateToDirectory(sc, dir);
  EXPECT_EQ(sum.scans, 30u);
  EXPECT_EQ(sum.imu_samples, 601u);
  EXPECT_EQ(sum.ground_truth_poses, 301u);
  EXPECT_GE(sum.gps_fixes, 6u);
  EXPECT_GT(sum.bag_bytes, 1000000u);

  io::BagReader reader(sum.bag_path);
  reader.selectTopics({"points_raw", "imu_raw", "gps/fix"});
  std::size_t clouds = 0, imu = 0, gps = 0;
  double last_stamp = 0.0;
  while (auto m = reader.next()) {
    EXPECT_GE(m->stamp(), last_stamp - 1e-9);
    last_stamp = m->stamp();
    if (const auto* scan = std::get_if<LidarScan>(&m->data)) {
      ++clouds;
      EXPECT_TRUE(scan->has_ring);
      EXPECT_TRUE(scan->has_time);
      EXPECT_GT(scan->points.size(), 10000u);
    } else if (std::holds_alternative<ImuSample>(m->data)) {
      ++imu;
    } else {
      ++gps;
    }
  }
  EXPECT_EQ(clouds, sum.scans);
  EXPECT_EQ(imu, sum.imu_samples);
  EXPECT_EQ(gps, sum.gps_fixes);

  const Trajectory gt = readTrajectory(dir + "/groundtruth.tum");
  ASSERT_EQ(gt.size(), sum.ground_truth_poses);
  for (std::size_t i = 0; i < gt.size(); i += 37) {
    const Pose truth = sc.trajectory.pose(gt[i].t);
    EXPECT_LT((gt[i].pose.translation() - truth.translation()).norm(), 1e-4);
  }
  const Config params = loadConfig(dir + "/params.yaml");
  EXPECT_TRUE(params.extrinsic.T_imu_lidar.isApprox(sc.T_imu_lidar, 1e-12));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace liosam::sim
