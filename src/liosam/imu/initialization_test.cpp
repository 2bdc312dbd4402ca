#include "liosam/imu/initialization.hpp"

#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

constexpr double kDeg = M_PI / 180.0;

ImuBuffer bufferOf(const std::vector<ImuSample>& samples) {
  ImuBuffer buffer;
  for (const ImuSample& s : samples) buffer.push(s);
  return buffer;
}

/// Angle between the estimated and true world-up directions seen in the body frame.
double tiltError(const Quat& estimate, const Quat& truth) {
  const Vec3 a = estimate.conjugate() * Vec3::UnitZ();
  const Vec3 b = truth.conjugate() * Vec3::UnitZ();
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double yawOf(const Quat& q) {
  const Mat3 R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

/// Tilted, oscillating in roll/pitch with a yaw rate and a periodic translation (1 Hz, so
/// the mean linear acceleration over a 2 s window is zero).
test::AnalyticMotion swayingMotion() {
  test::AnalyticMotion m;
  const double w = 2.0 * M_PI;
  m.rotation = {Vec3(0.15, 0.2, 0.1), Vec3(w, w, 2.0 * w), Vec3(0.3, 1.1, 0.0),
                Vec3(0.0, 0.0, 0.5)};
  m.position = {Vec3(0.05, 0.04, 0.02), Vec3(w, w, 2.0 * w), Vec3(0.0, 0.5, 0.0),
                Vec3(1.2, 0.3, 0.0)};
  return m;
}

TEST(Initialization, GravityAlignmentFromStaticNoisyInterval) {
  const ImuConfig config;
  const ImuBias bias{Vec3::Zero(), Vec3(0.003, -0.002, 0.004)};
  for (const Vec3 rpy : {Vec3(0.1, -0.2, 0.7), Vec3(-0.6, 0.4, -2.0), Vec3(0.02, 1.3, 0.0)}) {
    const test::AnalyticMotion m = test::stillMotion(rpy[0], rpy[1], rpy[2]);
    std::vector<ImuSample> samples = m.samples(0.0, 1.5, 200.0, bias);
    std::mt19937 rng(11);
    test::addNoise(samples, noiseFromConfig(config), 200.0, rng);
    const InitialState init = initializeState(bufferOf(samples), 1.5, config, {});
    EXPECT_TRUE(init.static_start);
    EXPECT_FALSE(init.used_orientation);
    EXPECT_LT(tiltError(init.state.q, m.q(0.0)), 0.1 * kDeg);
    EXPECT_NEAR(yawOf(init.state.q), 0.0, 1e-12);
    const Vec3 gyr_sigma = init.speed_bias_covariance.block<3, 3>(6, 6).diagonal().cwiseSqrt();
    EXPECT_TRUE(((init.state.bias.gyr - bias.gyr).cwiseAbs().array() <
                 3.0 * gyr_sigma.array()).all());
    EXPECT_LT((init.state.bias.gyr - bias.gyr).norm(), 5e-3);
    EXPECT_EQ(init.state.v, Vec3::Zero());
    EXPECT_DOUBLE_EQ(init.state.t, 1.5);
  }
}

TEST(Initialization, MovingStartUsesMotionCompensatedSpecificForce) {
  const ImuConfig config;
  const test::AnalyticMotion m = swayingMotion();
  std::vector<ImuSample> samples = m.samples(0.0, 2.5, 200.0);
  std::mt19937 rng(5);
  test::addNoise(samples, noiseFromConfig(config), 200.0, rng);
  const InitialState init = initializeState(bufferOf(samples), 2.5, config, {});
  EXPECT_FALSE(init.static_start);
  EXPECT_LT(tiltError(init.state.q, m.q(2.5)), 0.2 * kDeg);
  // Wide priors where nothing was measured.
  EXPECT_EQ(init.state.bias.gyr, Vec3::Zero());
  EXPECT_GE(init.speed_bias_covariance(6, 6), 0.05 * 0.05);
  EXPECT_GE(init.speed_bias_covariance(0, 0), 1.0);

  // The same window averaged without rotating the forces would be far off: the
  // compensation is what the test exercises.
  Vec3 naive = Vec3::Zero();
  int n = 0;
  for (const ImuSample& s : samples) {
    if (s.t >= 0.5) naive += s.acc, ++n;
  }
  EXPECT_GT(tiltError(tiltFromSpecificForce(naive / n), m.q(2.5)), 2.0 * kDeg);
}

TEST(Initialization, MovingStartTiltErrorStaysWithinItsSigmaUnderMeanAcceleration) {
  const ImuConfig config;
  test::AnalyticMotion m = swayingMotion();
  m.position.amp = Vec3(0.3, 0.02, 0.01);
  m.position.freq = Vec3(0.4, 2.0 * M_PI, 2.0 * M_PI);  // slow surge: net acceleration
  const std::vector<ImuSample> samples = m.samples(0.0, 2.5, 200.0);
  const InitialState init = initializeState(bufferOf(samples), 2.5, config, {});
  EXPECT_FALSE(init.static_start);
  const double mean_acc = (m.v(2.5) - m.v(0.5)).norm() / 2.0;
  ASSERT_GT(mean_acc, 0.02);
  ASSERT_LT(mean_acc, InitializationOptions{}.moving_max_mean_acc);
  const double err = tiltError(init.state.q, m.q(2.5));
  EXPECT_LT(err, std::atan(mean_acc / config.gravity) * 1.05);
  EXPECT_LT(err, std::sqrt(init.pose_covariance(3, 3) + init.pose_covariance(4, 4)));
}

TEST(Initialization, SlowConstantRotationIsNotTakenForGyroBias) {
  test::AnalyticMotion m = test::stillMotion(0.1, 0.05, 0.0);
  m.rotation.rate = Vec3(0.0, 0.0, 0.12);
  const InitialState init = initializeState(bufferOf(m.samples(0.0, 1.5, 200.0)), 1.5, {}, {});
  EXPECT_FALSE(init.static_start);
  EXPECT_EQ(init.state.bias.gyr, Vec3::Zero());
}

TEST(Initialization, NineAxisOrientationGivesRollPitchAndOptionallyYaw) {
  ImuConfig config;
  config.use_orientation = true;
  ExtrinsicConfig extrinsic;
  extrinsic.R_orientation_correction = so3::exp(Vec3(0.0, 0.0, 0.4)).toRotationMatrix();
  const test::AnalyticMotion m = swayingMotion();
  std::vector<ImuSample> samples = m.samples(0.0, 2.5, 200.0);
  for (ImuSample& s : samples) {
    s.orientation = m.q(s.t) * Quat(extrinsic.R_orientation_correction).conjugate();
  }
  const ImuBuffer imu = bufferOf(samples);
  const InitialState init = initializeState(imu, 2.5, config, extrinsic);
  EXPECT_TRUE(init.used_orientation);
  EXPECT_LT(tiltError(init.state.q, m.q(2.5)), 1e-9);
  EXPECT_NEAR(yawOf(init.state.q), 0.0, 1e-12);

  InitializationOptions with_yaw;
  with_yaw.use_orientation_yaw = true;
  const InitialState full = initializeState(imu, 2.5, config, extrinsic, with_yaw);
  EXPECT_LT(so3::log(Quat(full.state.q.conjugate() * m.q(2.5))).norm(), 1e-9);

  config.use_orientation = false;
  EXPECT_FALSE(initializeState(imu, 2.5, config, extrinsic).used_orientation);
}

TEST(Initialization, StillStartKeepsAccelerometerTiltAndTakesOnlyTheHeading) {
  // A 9-axis unit whose orientation output is tilted by 1 degree (its filter error): on a
  // still start the accelerometer's tilt is used, the reported heading only on request.
  ImuConfig config;
  config.use_orientation = true;
  const test::AnalyticMotion m = test::stillMotion(0.1, -0.2, 0.7);
  std::vector<ImuSample> samples = m.samples(0.0, 1.5, 200.0);
  const Quat tilted = so3::exp(Vec3(kDeg, 0.0, 0.0)) * m.q(0.0);
  for (ImuSample& s : samples) s.orientation = tilted;
  const ImuBuffer imu = bufferOf(samples);
  const InitialState plain = initializeState(imu, 1.5, config, {});
  EXPECT_TRUE(plain.static_start);
  EXPECT_FALSE(plain.used_orientation);
  EXPECT_LT(tiltError(plain.state.q, m.q(0.0)), 1e-6);
  EXPECT_NEAR(yawOf(plain.state.q), 0.0, 1e-12);

  InitializationOptions with_yaw;
  with_yaw.use_orientation_yaw = true;
  const InitialState headed = initializeState(imu, 1.5, config, {}, with_yaw);
  EXPECT_TRUE(headed.used_orientation);
  EXPECT_LT(tiltError(headed.state.q, m.q(0.0)), 1e-6);
  EXPECT_NEAR(yawOf(headed.state.q), yawOf(tilted), 1e-9);
}

TEST(Initialization, PriorCovariancesAreUsable) {
  const test::AnalyticMotion m = test::stillMotion(0.3, -0.2, 0.0);
  const InitialState init = initializeState(bufferOf(m.samples(0.0, 1.5, 200.0)), 1.5, {}, {});
  EXPECT_NO_THROW(sqrtInformationOf<6>(init.pose_covariance));
  EXPECT_NO_THROW(sqrtInformationOf<9>(init.speed_bias_covariance));
}

TEST(Initialization, TooFewSamplesThrowsNamingTheTime) {
  const test::AnalyticMotion m = test::stillMotion(0.0, 0.0, 0.0);
  const ImuBuffer imu = bufferOf(m.samples(0.0, 0.02, 200.0));
  try {
    initializeState(imu, 0.02, {}, {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("t=0.020000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace liosam::imu
