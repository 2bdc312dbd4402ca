// The tightly-coupled window on an analytic motion: with lidar poses only (no velocity or
// bias measurement), IMU factors must recover velocity and both biases, and marginalization
// must keep that knowledge as the window slides.
#include "liosam/odometry/sliding_window.hpp"

#include <gtest/gtest.h>

#include "liosam/imu/test_motion.hpp"

namespace liosam::odometry {
namespace {

struct Scenario {
  imu::test::AnalyticMotion motion;
  imu::ImuBias bias;
  Pose T_imu_lidar = Pose::Identity();
  Scenario() {
    bias.acc = Vec3(0.08, -0.05, 0.06);
    bias.gyr = Vec3(0.004, -0.006, 0.003);
    T_imu_lidar.linear() = so3::exp(Vec3(0.1, -0.3, 0.5)).toRotationMatrix();
    T_imu_lidar.translation() = Vec3(0.15, -0.05, 0.2);
  }
  LidarMeasurement lidarAt(double t) const {
    LidarMeasurement m;
    m.T_world_lidar = motion.state(t).pose() * T_imu_lidar;
    m.information = Matrix6d::Identity() * 1e4;  // 1 cm, 0.01 rad
    return m;
  }
};

imu::ImuNoise noise() { return imu::ImuNoise{}; }

TEST(SlidingWindow, EstimatesVelocityAndBiasesFromLidarPoses) {
  const Scenario s;
  const Vec3 g = imu::gravityVector(s.motion.gravity);
  WindowParams params;
  params.size = 10;
  SlidingWindow window(params, g, s.T_imu_lidar);

  const double dt = 0.1;
  imu::NavState x0 = s.motion.state(0.0);
  x0.v += Vec3(0.5, -0.3, 0.2);  // wrong initial velocity, zero bias
  Vector15d sigmas;
  sigmas << Vec3::Constant(0.01), Vec3::Constant(0.01), Vec3::Constant(1.0), Vec3::Constant(0.2),
      Vec3::Constant(0.02);
  window.reset(x0, Matrix15d(sigmas.cwiseAbs2().asDiagonal()), s.lidarAt(0.0));
  for (int k = 1; k <= 100; ++k) {
    const double t0 = (k - 1) * dt, t1 = k * dt;
    const imu::NavState prev = window.newest();
    auto pre = std::make_shared<imu::Preintegration>(
        s.motion.samples(t0 - 0.01, t1 + 0.01, 200.0, s.bias), t0, t1, prev.bias, noise());
    window.add(pre->predict(prev, g), pre, s.lidarAt(t1));
    const SolveReport report = window.solve();
    ASSERT_TRUE(report.usable) << "scan " << k;
    EXPECT_LE(window.size(), params.size);
  }
  const imu::NavState est = window.newest();
  const imu::NavState truth = s.motion.state(100 * dt);
  EXPECT_LT((est.v - truth.v).norm(), 0.02) << est.v.transpose() << " vs " << truth.v.transpose();
  EXPECT_LT((est.bias.gyr - s.bias.gyr).norm(), 1e-3) << est.bias.gyr.transpose();
  EXPECT_LT((est.bias.acc - s.bias.acc).norm(), 0.03) << est.bias.acc.transpose();
  EXPECT_LT((est.p - truth.p).norm(), 0.01);
}

TEST(SlidingWindow, CarriesTheStateThroughScansWithoutLidar) {
  // After converging, a second of scans with no lidar factor (e.g. degenerate) must still be
  // tracked by the IMU alone, thanks to the estimated biases kept in the marginal prior.
  const Scenario s;
  const Vec3 g = imu::gravityVector(s.motion.gravity);
  SlidingWindow window(WindowParams{}, g, s.T_imu_lidar);
  imu::NavState x0 = s.motion.state(0.0);
  Vector15d sigmas;
  sigmas << Vec3::Constant(0.01), Vec3::Constant(0.01), Vec3::Constant(0.1), Vec3::Constant(0.2),
      Vec3::Constant(0.02);
  window.reset(x0, Matrix15d(sigmas.cwiseAbs2().asDiagonal()), s.lidarAt(0.0));
  const double dt = 0.1;
  for (int k = 1; k <= 80; ++k) {
    const double t0 = (k - 1) * dt, t1 = k * dt;
    const imu::NavState prev = window.newest();
    auto pre = std::make_shared<imu::Preintegration>(
        s.motion.samples(t0 - 0.01, t1 + 0.01, 200.0, s.bias), t0, t1, prev.bias, noise());
    std::optional<LidarMeasurement> lidar;
    if (k <= 70) lidar = s.lidarAt(t1);
    window.add(pre->predict(prev, g), pre, lidar);
    ASSERT_TRUE(window.solve().usable);
  }
  EXPECT_LT((window.newest().p - s.motion.state(8.0).p).norm(), 0.05);
}

}  // namespace
}  // namespace liosam::odometry
