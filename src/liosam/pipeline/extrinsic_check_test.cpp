// The extrinsic check's parts on synthetic data: the ground plane of a cloud, the angle of
// the IMU's up from it, and the lidar/gyro rotation agreement over a rotating platform.
#include "liosam/pipeline/extrinsic_check.hpp"

#include "liosam/pipeline/extrinsic_residuals.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"

namespace liosam::pipeline {
namespace {

constexpr double kPi = 3.141592653589793;

Mat3 rot(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

/// Ground 1.4 m below the sensor out to 25 m, a wall 6 m away and a pole, on a grid.
frontend::PointCloud groundAndWall() {
  frontend::PointCloud cloud;
  for (double x = -25.0; x <= 25.0; x += 0.5)
    for (double y = -25.0; y <= 25.0; y += 0.5)
      if (std::hypot(x, y) > 2.0) cloud.emplace_back(x, y, -1.4f + 0.01f * std::sin(x * y));
  for (double y = -10.0; y <= 10.0; y += 0.25)
    for (double z = -1.4; z <= 3.0; z += 0.25) cloud.emplace_back(6.0f, y, z);
  for (double z = -1.4; z <= 4.0; z += 0.1) cloud.emplace_back(-3.0f, 2.0f, z);
  return cloud;
}

TEST(GroundPlane, TheLargestPlaneIsTheGroundWithItsNormalTowardsTheSensor) {
  const auto plane = largestPlane(groundAndWall());
  ASSERT_TRUE(plane.has_value());
  EXPECT_GT(plane->normal.z(), 0.999);
  EXPECT_NEAR(plane->offset, 1.4, 0.02);
  EXPECT_GT(plane->inliers, 5000u);
  // Turned upside down, the same ground is above the sensor: the normal points down.
  frontend::PointCloud flipped = groundAndWall();
  for (auto& p : flipped) p = rot(kPi, Vec3::UnitX()).cast<float>() * p;
  const auto above = largestPlane(flipped);
  ASSERT_TRUE(above.has_value());
  EXPECT_LT(above->normal.z(), -0.999);
}

TEST(GroundPlane, NoneInACloudWithoutEnoughPoints) {
  frontend::PointCloud few;
  for (int i = 0; i < 50; ++i) few.emplace_back(static_cast<float>(i), 0.f, -1.f);
  EXPECT_FALSE(largestPlane(few).has_value());
}

TEST(ExtrinsicCheck, GroundAngleIsSmallForTheRightRotationAndNear180ForAFlippedOne) {
  Plane ground;  // seen from a level lidar under an IMU mounted upside down and turned
  const Mat3 R_imu_lidar = rot(0.6, Vec3::UnitZ()) * rot(kPi, Vec3::UnitX()) * rot(0.1, Vec3::UnitY());
  const Quat q_world_imu(rot(0.3, Vec3::UnitZ()) * R_imu_lidar.transpose());
  ground.normal = Vec3::UnitZ();
  EXPECT_LT(groundAngleDeg(ground, q_world_imu, R_imu_lidar), 1e-6);
  EXPECT_GT(groundAngleDeg(ground, q_world_imu, R_imu_lidar * rot(kPi, Vec3::UnitX())), 179.0);
  // Wrong about the vertical, the ground still looks below: the rotation check's case.
  EXPECT_LT(groundAngleDeg(ground, q_world_imu, R_imu_lidar * rot(kPi, Vec3::UnitZ())), 1e-6);
}

/// A platform turning about a tilted axis (yaw with roll and pitch parts, like a walker's
/// rig): its IMU at 200 Hz, exact, and its lidar registered every 0.1 s at the true pose,
/// fed to a check configured with R_config.
ExtrinsicCheck runTurningPlatform(const Mat3& R_true, const Mat3& R_config, std::optional<std::string>* error) {
  const Vec3 rate(0.15, -0.1, 0.4);  // rad/s in the IMU frame
  const Vec3 gravity(0.0, 0.0, -9.8);
  auto orientation = [&](double t) { return Quat(so3::exp(Vec3(rate * t))); };
  imu::ImuBuffer buffer;
  for (int i = 0; i <= 1400; ++i) {
    ImuSample s;
    s.t = 0.005 * i;
    s.gyro = rate;
    s.acc = orientation(s.t).conjugate() * (-gravity);
    buffer.push(s);
  }
  Pose T_true = Pose::Identity(), T_config = Pose::Identity();
  T_true.linear() = R_true;
  T_config.linear() = R_config;
  ExtrinsicCheck check(T_config, "test.yaml");
  odometry::Keyframe first;
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k + 0.5;
    odometry::ScanResult r;
    r.stamp = t - 0.1;
    r.state.t = t;
    r.state.q = orientation(t);
    r.status = k == 0 ? odometry::ScanStatus::Initialized : odometry::ScanStatus::Tracked;
    r.registration.T_world_lidar = r.state.pose() * T_true;
    first.T_world_lidar = r.state.pose() * T_config;  // the map's origin, as the odometry sets it
    if (auto e = check.add(r, first, buffer); e && !*error) *error = e;
  }
  return check;
}

TEST(ExtrinsicCheck, RegisteredRotationsAgreeWithTheGyroThroughTheRightExtrinsic) {
  const Mat3 R = rot(0.6, Vec3::UnitZ()) * rot(kPi, Vec3::UnitX());
  std::optional<std::string> error;
  const ExtrinsicCheck check = runTurningPlatform(R, R, &error);
  EXPECT_FALSE(error.has_value()) << *error;
  EXPECT_EQ(check.stats().verdict, ExtrinsicVerdict::Agrees);
  EXPECT_LT(check.stats().rotation.disagreement(), 1e-3);
  EXPECT_GE(check.stats().rotation.samples, ExtrinsicCheckParams{}.min_rotation_pairs);
}

TEST(ExtrinsicCheck, AnExtrinsicWrongBy180DegreesAboutAnyAxisIsReportedNamingTheKey) {
  const Mat3 R = rot(0.6, Vec3::UnitZ()) * rot(kPi, Vec3::UnitX());
  for (const Vec3& axis : {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()}) {
    SCOPED_TRACE(axis.transpose());
    std::optional<std::string> error;
    const ExtrinsicCheck check = runTurningPlatform(R, R * rot(kPi, axis), &error);
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(error->find("extrinsicRot / T_imu_lidar in test.yaml"), std::string::npos) << *error;
    EXPECT_EQ(check.stats().verdict, ExtrinsicVerdict::Disagrees);
    EXPECT_GT(check.stats().rotation.disagreement(), ExtrinsicCheckParams{}.max_disagreement);
  }
}

}  // namespace
}  // namespace liosam::pipeline
