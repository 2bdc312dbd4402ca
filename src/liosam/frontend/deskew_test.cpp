#include "liosam/frontend/deskew.hpp"

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"

namespace liosam::frontend {
namespace {

Pose makePose(const Vec3& rotation_vector, const Vec3& translation) {
  Pose T = Pose::Identity();
  T.linear() = so3::exp(rotation_vector).toRotationMatrix();
  T.translation() = translation;
  return T;
}

/// T_world_imu turning about a fixed axis and moving on a straight line: slerp + linear
/// interpolation of its samples reproduces it exactly at any time.
Pose bodyPose(double t) {
  return makePose(Vec3(0.1, -0.2, 2.0) * t, Vec3(1.0, 2.0, 0.3) + Vec3(3.0, -1.0, 0.5) * t);
}

Trajectory sampledTrajectory(double t0, double t1, double dt) {
  Trajectory trajectory;
  for (double t = t0; t <= t1 + 1e-12; t += dt) trajectory.push_back({t, bodyPose(t)});
  return trajectory;
}

const Pose kImuLidar = makePose(Vec3(0.02, 0.03, -0.5), Vec3(0.3, -0.1, 0.4));

TEST(Deskew, TrajectoryMotionMatchesTheDefinitionAtSampleTimes) {
  const double stamp = 50.0;
  const Trajectory trajectory = sampledTrajectory(49.99, 50.11, 0.005);
  const auto motion = motionFromTrajectory(trajectory, kImuLidar, stamp, 0.0, 0.1, 0.0);
  ASSERT_TRUE(motion);
  const Pose T_world_lidar_end = bodyPose(stamp + 0.1) * kImuLidar;
  for (double t : {0.0, 0.035, 0.06, 0.1}) {
    const Pose expected = T_world_lidar_end.inverse() * bodyPose(stamp + t) * kImuLidar;
    const Pose actual = lidarEndFromLidarAt(*motion, t);
    EXPECT_TRUE(actual.matrix().isApprox(expected.matrix(), 1e-9)) << t;
    const Vec3 p(4.0, -2.0, 1.0);
    EXPECT_TRUE(toScanEnd(*motion, t, p).isApprox(expected * p, 1e-9)) << t;
  }
  EXPECT_TRUE(lidarEndFromLidarAt(*motion, 0.1).matrix().isIdentity(1e-12));
}

TEST(Deskew, InterpolatesRotationBySlerpAndTranslationLinearly) {
  Trajectory trajectory = {{0.0, Pose::Identity()}, {1.0, makePose(Vec3(0, 0, 1.0), Vec3(2, 0, 0))}};
  const auto motion = motionFromTrajectory(trajectory, Pose::Identity(), 0.0, 0.0, 1.0, 0.0);
  ASSERT_TRUE(motion);
  // Half way: rotation half the angle, translation half the way (in the end frame).
  const Pose expected = trajectory[1].pose.inverse() * makePose(Vec3(0, 0, 0.5), Vec3(1, 0, 0));
  EXPECT_TRUE(lidarEndFromLidarAt(*motion, 0.5).matrix().isApprox(expected.matrix(), 1e-12));
}

TEST(Deskew, BetweenSamplesDepartsFromSlerpByLessThanTheNlerpBound) {
  // Samples 5 ms apart turning at up to 4 rad/s (slerp half-angles up to 0.01 rad): the
  // normalized lerp between them stays within 3.2e-8 rad of slerp; faster turns use slerp.
  for (double rate : {0.5, 3.9, 4.1, 30.0}) {
    const Pose end = makePose(Vec3(0.0, 0.6, 0.8) * (rate * 0.005), Vec3(0.01, 0.0, 0.0));
    const Trajectory trajectory = {{0.0, Pose::Identity()}, {0.005, end}};
    const auto motion = motionFromTrajectory(trajectory, Pose::Identity(), 0.005, -0.005, 0.0, 0.0);
    ASSERT_TRUE(motion);
    const Quat q0 = Quat(end.rotation()).conjugate();  // T_end_imu at the first sample
    for (double a : {0.1, 0.25, 0.5, 0.8}) {
      const Quat exact = q0.slerp(a, Quat::Identity());
      const Mat3 R = lidarEndFromLidarAt(*motion, -0.005 * (1.0 - a)).rotation();
      const double error = so3::log(Quat(exact.conjugate() * Quat(R))).norm();
      EXPECT_LT(error, rate < 4.0 ? 3.3e-8 : 1e-12) << rate << " " << a;
      const Vec3 p(50.0, 0.0, 0.0);
      const Vec3 point_error = toScanEnd(*motion, -0.005 * (1.0 - a), p) -
                               lidarEndFromLidarAt(*motion, -0.005 * (1.0 - a)) * p;
      EXPECT_LT(point_error.norm(), 1e-9);
    }
  }
}

TEST(Deskew, TrajectoryMustCoverTheScan) {
  const Trajectory trajectory = sampledTrajectory(10.0, 10.08, 0.005);
  EXPECT_FALSE(motionFromTrajectory(trajectory, kImuLidar, 10.0, 0.0, 0.1, 0.005));
  EXPECT_FALSE(motionFromTrajectory({}, kImuLidar, 10.0, 0.0, 0.1, 0.005));
  Trajectory unsorted = sampledTrajectory(9.9, 10.2, 0.005);
  std::swap(unsorted[3], unsorted[4]);
  EXPECT_FALSE(motionFromTrajectory(unsorted, kImuLidar, 10.0, 0.0, 0.1, 0.005));
  // Short by 4 ms: extended from the last segment.
  const auto motion = motionFromTrajectory(trajectory, kImuLidar, 10.0, 0.0, 0.084, 0.005);
  ASSERT_TRUE(motion);
  EXPECT_DOUBLE_EQ(motion->t.back(), 0.084);
}

TEST(Deskew, ConstantVelocityFromPosesReproducesTheOlderPose) {
  const StampedPose older{5.0, makePose(Vec3(0.1, 0.2, 0.3), Vec3(1, 2, 3))};
  const StampedPose newer{5.1, makePose(Vec3(0.12, 0.18, 0.45), Vec3(1.5, 2.2, 3.05))};
  const ConstantVelocity twist = constantVelocityFromPoses(older, newer);
  const Pose T_lidar_imu = kImuLidar.inverse();
  // Back over the whole interval, the motion gives older relative to newer.
  const ScanMotion motion = motionFromConstantVelocity(twist, kImuLidar, -0.1, 0.0);
  const Pose T_newer_older_lidar = T_lidar_imu * newer.pose.inverse() * older.pose * kImuLidar;
  EXPECT_TRUE(lidarEndFromLidarAt(motion, -0.1).matrix().isApprox(T_newer_older_lidar.matrix(), 1e-9));
  EXPECT_TRUE(lidarEndFromLidarAt(motion, 0.0).matrix().isIdentity(1e-12));
  const ConstantVelocity none = constantVelocityFromPoses(newer, older);
  EXPECT_TRUE(none.angular_velocity.isZero() && none.linear_velocity.isZero());
}

TEST(Deskew, ConstantVelocityHandlesFastSpins) {
  ConstantVelocity twist;
  twist.angular_velocity = Vec3(0.0, 0.0, 40.0);  // 4 rad over a 0.1 s scan: beyond pi
  const ScanMotion motion = motionFromConstantVelocity(twist, Pose::Identity(), 0.0, 0.1);
  const Pose T = lidarEndFromLidarAt(motion, 0.0);
  const Mat3 expected = so3::exp(Vec3(0.0, 0.0, -4.0)).toRotationMatrix();
  EXPECT_TRUE(T.rotation().isApprox(expected, 1e-9));
}

TEST(Deskew, DeskewsEveryPointOfAList) {
  struct TimedPoint {
    Eigen::Vector3f xyz;
    float time;
  };
  const Trajectory trajectory = sampledTrajectory(-0.01, 0.11, 0.005);
  const auto motion = motionFromTrajectory(trajectory, kImuLidar, 0.0, 0.0, 0.1, 0.0);
  ASSERT_TRUE(motion);
  const std::vector<TimedPoint> points = {{{1.f, 2.f, 3.f}, 0.f}, {{-4.f, 0.f, 1.f}, 0.05f}};
  const auto out = deskewToScanEnd(*motion, points);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 expected = lidarEndFromLidarAt(*motion, points[i].time) * points[i].xyz.cast<double>();
    EXPECT_TRUE(out[i].cast<double>().isApprox(expected, 1e-6));
  }
}

}  // namespace
}  // namespace liosam::frontend
