#include "liosam/imu/propagation.hpp"

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/extrinsics.hpp"
#include "liosam/imu/imu_odometry.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

const ImuBias kBias{Vec3(0.1, -0.05, 0.2), Vec3(0.01, 0.02, -0.015)};

ImuBuffer bufferOf(const std::vector<ImuSample>& samples) {
  ImuBuffer buffer;
  for (const ImuSample& s : samples) buffer.push(s);
  return buffer;
}

double rotationError(const Quat& a, const Quat& b) { return so3::log(Quat(a.conjugate() * b)).norm(); }

TEST(Propagation, PredictsTheTrueStateFromAnEarlierOne) {
  const test::AnalyticMotion m;
  const ImuBuffer imu = bufferOf(m.samples(0.0, 2.0, 200.0, kBias));
  const Vec3 g = gravityVector(m.gravity);
  const NavState s = propagate(m.state(0.1012, kBias), imu, 0.9031, g);
  EXPECT_DOUBLE_EQ(s.t, 0.9031);
  EXPECT_LT((s.p - m.p(0.9031)).norm(), 1e-7);
  EXPECT_LT((s.v - m.v(0.9031)).norm(), 1e-7);
  EXPECT_LT(rotationError(s.q, m.q(0.9031)), 1e-8);
  EXPECT_THROW(propagate(m.state(0.5), imu, 0.4, g), std::invalid_argument);
  EXPECT_THROW(propagate(m.state(0.5), ImuBuffer(), 0.6, g), std::invalid_argument);
}

TEST(Propagation, PosesBetweenSampleEveryImuSampleOfTheScan) {
  const test::AnalyticMotion m;
  const ImuBuffer imu = bufferOf(m.samples(0.0, 2.0, 200.0, kBias));
  const Vec3 g = gravityVector(m.gravity);
  const Trajectory poses = posesBetween(m.state(0.2, kBias), imu, 0.5012, 0.6012, g);
  ASSERT_EQ(poses.size(), 22u);  // t0, 20 samples 0.505 .. 0.6, t1
  EXPECT_DOUBLE_EQ(poses.front().t, 0.5012);
  EXPECT_NEAR(poses[1].t, 0.505, 1e-12);
  EXPECT_DOUBLE_EQ(poses.back().t, 0.6012);
  for (const StampedPose& sp : poses) {
    EXPECT_LT((sp.pose.translation() - m.p(sp.t)).norm(), 1e-7) << sp.t;
    EXPECT_LT(rotationError(Quat(sp.pose.linear()), m.q(sp.t)), 1e-8) << sp.t;
  }
  EXPECT_THROW(posesBetween(m.state(0.2), imu, 0.6, 0.5, g), std::invalid_argument);
}

TEST(Propagation, HoldsTheNewestSampleBeyondTheBuffer) {
  const test::AnalyticMotion m;
  const ImuBuffer imu = bufferOf(m.samples(0.0, 1.0, 200.0));
  const NavState s = propagate(m.state(0.9), imu, 1.05, gravityVector(m.gravity));
  EXPECT_TRUE(s.p.allFinite());
  EXPECT_LT((s.p - m.p(1.05)).norm(), 1e-3);
}

TEST(ImuOdometry, TracksTheMotionAtImuRateAfterAReset) {
  const test::AnalyticMotion m;
  const std::vector<ImuSample> samples = m.samples(0.0, 1.5, 200.0, kBias);
  ImuBuffer imu;
  ImuOdometry odom;
  EXPECT_FALSE(odom.update(samples[0]).has_value());
  std::size_t i = 0;
  for (; samples[i].t <= 0.5; ++i) imu.push(samples[i]);
  odom.reset(m.state(0.2, kBias), gravityVector(m.gravity), imu);  // the optimized state arrives late
  EXPECT_NEAR(odom.state().t, 0.5, 1e-12);
  double worst_p = 0.0, worst_v = 0.0, worst_w = 0.0;
  for (; i < samples.size(); ++i) {
    const auto out = odom.update(samples[i]);
    ASSERT_TRUE(out.has_value());
    worst_p = std::max(worst_p, (out->T_world_imu.translation() - m.p(out->t)).norm());
    worst_v = std::max(worst_v, (out->velocity - m.v(out->t)).norm());
    worst_w = std::max(worst_w, (out->angular_velocity - m.omegaBody(out->t)).norm());
  }
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_w, 1e-12);
  EXPECT_FALSE(odom.update(samples.back()).has_value());  // not newer
  EXPECT_EQ(odom.rejected(), 2u);
}

TEST(Extrinsics, LidarVelocityIsTheDerivativeOfTheLidarPosition) {
  const test::AnalyticMotion m;
  Pose T_imu_lidar = Pose::Identity();
  T_imu_lidar.linear() = so3::exp(Vec3(0.1, -0.3, 2.0)).toRotationMatrix();
  T_imu_lidar.translation() = Vec3(0.3, -0.2, 0.5);
  const double t = 0.77, h = 1e-5;
  const Vec3 numeric = (lidarPose(m.state(t + h).pose(), T_imu_lidar).translation() -
                        lidarPose(m.state(t - h).pose(), T_imu_lidar).translation()) /
                       (2.0 * h);
  const Vec3 v = lidarVelocity(m.q(t), m.v(t), m.omegaBody(t), T_imu_lidar);
  EXPECT_LT((v - numeric).norm(), 1e-8);
  EXPECT_GT((v - m.v(t)).norm(), 0.1);  // the lever arm matters here
  const Pose T = lidarPose(m.state(t).pose(), T_imu_lidar);
  EXPECT_LT((T.translation() - (m.p(t) + m.q(t) * T_imu_lidar.translation())).norm(), 1e-12);
}

}  // namespace
}  // namespace liosam::imu
