#include "liosam/frontend/front_end.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/frontend/test_scene.hpp"

namespace liosam::frontend {
namespace {

constexpr double kStamp = 1000.0;

Pose makePose(const Vec3& rotation_vector, const Vec3& translation) {
  Pose T = Pose::Identity();
  T.linear() = so3::exp(rotation_vector).toRotationMatrix();
  T.translation() = translation;
  return T;
}

const Pose kImuLidar = makePose(Vec3(0.0, 0.05, 0.3), Vec3(0.2, 0.0, 0.15));

/// T_world_imu: yawing at 2 rad/s (115 deg/s) with some roll, moving at 2.5 m/s.
Pose imuPose(double t) {
  const double dt = t - kStamp;
  return makePose(Vec3(0.3, 0.0, 2.0) * dt, Vec3(-1.0, 0.5, 0.2) + Vec3(2.0, 1.5, 0.1) * dt);
}

Trajectory imuTrajectory(double t0, double t1) {
  Trajectory trajectory;
  for (double t = t0; t <= t1 + 1e-9; t += 0.005) trajectory.push_back({t, imuPose(t)});
  return trajectory;
}

LidarScan movingScan() {
  return test::spinScan(test::Room{}, test::vlp16Layout(),
                        [](double t) { return imuPose(t) * kImuLidar; }, kStamp);
}

/// Median distance of a scan-end cloud to the room.
double medianDistance(const PointCloud& cloud, const Pose& T_world_lidar_end) {
  std::vector<double> d;
  for (const auto& p : cloud) {
    d.push_back(test::distanceToSurface(test::Room{}, T_world_lidar_end * p.cast<double>()));
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

TEST(ProcessScan, DeskewsAFastTurningScanIntoTheScanEndFrame) {
  const LidarScan scan = movingScan();
  const Config config;
  const FrontEndResult skewed = processScan(scan, {}, kImuLidar, config, std::nullopt);
  const FrontEndResult imu =
      processScan(scan, imuTrajectory(kStamp - 0.01, kStamp + 0.11), kImuLidar, config, std::nullopt);
  EXPECT_EQ(skewed.stats.deskew, DeskewSource::None);
  EXPECT_EQ(imu.stats.deskew, DeskewSource::ImuTrajectory);
  EXPECT_NEAR(imu.scan_end_time, kStamp + 0.1 * 1799 / 1800, 1e-6);
  const Pose T_world_lidar_end = imuPose(imu.scan_end_time) * kImuLidar;
  const double before = medianDistance(skewed.features.cloud, T_world_lidar_end);
  const double after = medianDistance(imu.features.cloud, T_world_lidar_end);
  EXPECT_GT(before, 0.1);
  EXPECT_LT(after, 1e-3);
  EXPECT_LT(medianDistance(imu.features.planes, T_world_lidar_end), 1e-3);
}

TEST(ProcessScan, FallsBackToConstantVelocityWhenTheImuDoesNotCoverTheScan) {
  const LidarScan scan = movingScan();
  const ConstantVelocity twist =
      constantVelocityFromPoses({kStamp, imuPose(kStamp)}, {kStamp + 0.1, imuPose(kStamp + 0.1)});
  const Trajectory short_imu = imuTrajectory(kStamp - 0.01, kStamp + 0.05);
  const FrontEndResult r = processScan(scan, short_imu, kImuLidar, Config{}, twist);
  EXPECT_EQ(r.stats.deskew, DeskewSource::ConstantVelocity);
  // The motion is a rotation about a fixed axis plus a straight line, not a constant body
  // twist, so the fallback is close but not exact.
  EXPECT_LT(medianDistance(r.features.cloud, imuPose(r.scan_end_time) * kImuLidar), 0.01);
}

TEST(ProcessScan, SameInputGivesBitIdenticalOutput) {
  LidarScan scan = movingScan();
  for (auto& p : scan.points) p.ring = -1;
  scan.has_ring = false;
  const Trajectory imu = imuTrajectory(kStamp - 0.01, kStamp + 0.11);
  const FrontEndResult a = processScan(scan, imu, kImuLidar, Config{}, std::nullopt);
  const FrontEndResult b = processScan(scan, imu, kImuLidar, Config{}, std::nullopt);
  const auto same = [](const PointCloud& x, const PointCloud& y) {
    return x.size() == y.size() &&
           std::memcmp(x.data(), y.data(), x.size() * sizeof(Eigen::Vector3f)) == 0;
  };
  EXPECT_TRUE(same(a.features.edges, b.features.edges));
  EXPECT_TRUE(same(a.features.planes, b.features.planes));
  EXPECT_TRUE(same(a.features.cloud, b.features.cloud));
  EXPECT_GT(a.features.edges.size(), 0u);
}

TEST(ProcessScan, CloudsWithoutRingAndTimeFieldsGiveTheSameFeatures) {
  const LidarScan scan = movingScan();
  LidarScan bare = scan;
  for (auto& p : bare.points) {
    p.ring = -1;
    p.time = std::numeric_limits<float>::quiet_NaN();
  }
  bare.has_ring = bare.has_time = false;
  const Trajectory imu = imuTrajectory(kStamp - 0.01, kStamp + 0.11);
  const FrontEndResult full = processScan(scan, imu, kImuLidar, Config{}, std::nullopt);
  const FrontEndResult inferred = processScan(bare, imu, kImuLidar, Config{}, std::nullopt);
  EXPECT_TRUE(inferred.stats.rings_inferred && inferred.stats.times_inferred);
  EXPECT_TRUE(inferred.stats.firing_order);
  EXPECT_FALSE(inferred.stats.ring_free_features);
  EXPECT_EQ(inferred.features.cloud.size(), full.features.cloud.size());
  EXPECT_NEAR(inferred.scan_end_time, full.scan_end_time, 1e-6);
  EXPECT_LT(medianDistance(inferred.features.cloud, imuPose(inferred.scan_end_time) * kImuLidar),
            1e-3);
  EXPECT_EQ(inferred.features.edges.size(), full.features.edges.size());
}

TEST(ProcessScan, CountsBadPointsAndSurvivesEmptyScans) {
  LidarScan scan = movingScan();
  const std::size_t n = scan.points.size();
  scan.points[10].x = std::numeric_limits<float>::infinity();
  scan.points[20].time = std::numeric_limits<float>::quiet_NaN();
  scan.points[30].time = 5.f;  // 50 scan periods away
  scan.points[40].ring = 99;
  const FrontEndResult r = processScan(scan, {}, kImuLidar, Config{}, std::nullopt);
  EXPECT_EQ(r.stats.input_points, n);
  EXPECT_EQ(r.stats.invalid_points, 4u);
  EXPECT_EQ(r.stats.kept_points + r.stats.invalid_points + r.stats.out_of_range +
                r.stats.cell_conflicts + r.stats.skipped_ring,
            n);

  LidarScan empty;
  empty.stamp = 3.0;
  const FrontEndResult e = processScan(empty, {}, kImuLidar, Config{}, std::nullopt);
  EXPECT_TRUE(e.features.cloud.empty() && e.features.edges.empty() && e.features.planes.empty());
  EXPECT_DOUBLE_EQ(e.scan_end_time, 3.0);
}

TEST(ProcessScan, RejectsAnUnusableConfigNamingTheScanTime) {
  Config config;
  config.lidar.horizon_scan = 0;
  LidarScan scan;
  scan.stamp = 12.5;
  try {
    processScan(scan, {}, kImuLidar, config, std::nullopt);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t=12.5"), std::string::npos) << e.what();
  }
  Pose broken = kImuLidar;
  broken.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(processScan(scan, {}, broken, Config{}, std::nullopt), std::invalid_argument);
}

TEST(ProcessScan, NScanSmallerThanTheLidarIsAConfigurationError) {
  const LidarScan scan = movingScan();  // 16 beams; one stray ring above is a bad point (above)
  Config config;
  config.lidar.n_scan = 8;
  try {
    processScan(scan, imuTrajectory(scan.stamp - 0.01, scan.stamp + 0.11), kImuLidar, config, std::nullopt);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("N_SCAN (8; highest ring 15)"), std::string::npos) << what;
  }
}

TEST(ProcessScan, CloudsWithoutBeamStructureTakeTheRingFreePath) {
  LidarScan scan;
  scan.stamp = kStamp;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), elevation(-0.4, 0.2);
  for (int i = 0; i < 20000; ++i) {
    const double az = azimuth(rng), el = elevation(rng);
    const Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const auto range = test::raycast(test::Room{}, Vec3::Zero(), dir);
    LidarPoint p;
    p.x = static_cast<float>(*range * dir.x());
    p.y = static_cast<float>(*range * dir.y());
    p.z = static_cast<float>(*range * dir.z());
    scan.points.push_back(p);
  }
  const FrontEndResult r = processScan(scan, {}, Pose::Identity(), Config{}, std::nullopt);
  EXPECT_TRUE(r.stats.rings_inferred && r.stats.times_inferred);
  EXPECT_TRUE(r.stats.ring_free_features);
  EXPECT_GT(r.features.planes.size(), 50u);
  EXPECT_LT(medianDistance(r.features.planes, Pose::Identity()), 0.01);
}

TEST(ProcessScan, LivoxCloudsTakeTheRingFreePath) {
  LidarScan scan = movingScan();
  for (auto& p : scan.points) p.ring = -1;
  scan.has_ring = false;
  Config config;
  config.lidar.type = LidarType::Livox;
  const FrontEndResult r =
      processScan(scan, imuTrajectory(kStamp - 0.01, kStamp + 0.11), kImuLidar, config, std::nullopt);
  EXPECT_TRUE(r.stats.ring_free_features);
  EXPECT_EQ(r.stats.kept_points, scan.points.size());
  EXPECT_GT(r.features.planes.size(), 100u);
  EXPECT_LT(medianDistance(r.features.planes, imuPose(r.scan_end_time) * kImuLidar), 0.01);
}

}  // namespace
}  // namespace liosam::frontend
