// IMU and GPS error models.
#include <cmath>

#include <gtest/gtest.h>

#include "liosam/sim/gps_simulator.hpp"
#include "liosam/sim/imu_simulator.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::sim {
namespace {

Scenario standing(double duration, bool six_axis = false) {
  ScenarioOptions o;
  o.name = "drive";
  o.duration = duration;
  o.six_axis = six_axis;
  return makeScenario(o);
}

TEST(ImuSimulator, StaticNoiseMatchesDensityAndBias) {
  // The car stands still for the first 2.5 s: measurement - truth = bias + white noise.
  const Scenario sc = standing(3.0);
  ImuParams p = sc.imu;
  p.noise.gyr_bias_noise = 0.0;  // freeze the bias to check the white part exactly
  p.noise.acc_bias_noise = 0.0;
  ImuSimulator imu(sc.trajectory, p, sc.start_time, 5);
  Vec3 sum_g = Vec3::Zero(), sum_a = Vec3::Zero(), sq_g = Vec3::Zero(), sq_a = Vec3::Zero();
  int n = 0;
  double max_jitter = 0.0;
  while (imu.nextTime() < sc.start_time + 2.3) {
    const double t_true = imu.nextTime();
    const ImuSample s = imu.next();
    const ImuSample ideal = idealImu(sc.trajectory, t_true, p.noise.gravity);
    const Vec3 eg = s.gyro - ideal.gyro, ea = s.acc - ideal.acc;
    sum_g += eg;
    sum_a += ea;
    sq_g += eg.cwiseAbs2();
    sq_a += ea.cwiseAbs2();
    max_jitter = std::max(max_jitter, std::abs(s.t - t_true));
    ASSERT_TRUE(s.orientation.has_value());
    ++n;
  }
  const Vec3 mean_g = sum_g / n, mean_a = sum_a / n;
  const double sigma_g = p.noise.gyr_noise * std::sqrt(p.rate);
  const double sigma_a = p.noise.acc_noise * std::sqrt(p.rate);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean_g[i], p.gyro_bias[i], 4.0 * sigma_g / std::sqrt(n));
    EXPECT_NEAR(mean_a[i], p.acc_bias[i], 4.0 * sigma_a / std::sqrt(n));
    const double sd_g = std::sqrt(sq_g[i] / n - mean_g[i] * mean_g[i]);
    const double sd_a = std::sqrt(sq_a[i] / n - mean_a[i] * mean_a[i]);
    EXPECT_NEAR(sd_g / sigma_g, 1.0, 0.15);
    EXPECT_NEAR(sd_a / sigma_a, 1.0, 0.15);
  }
  EXPECT_GT(max_jitter, 0.0);
  EXPECT_LE(max_jitter, p.stamp_jitter);
}

TEST(ImuSimulator, BiasWalksAndOrientationHeadingWanders) {
  const Scenario sc = standing(3.0);
  ImuParams p = sc.imu;
  p.noise.gyr_bias_noise = 1e-3;  // exaggerated so the walk shows within 2 s
  ImuSimulator imu(sc.trajectory, p, sc.start_time, 9);
  double max_yaw_err = 0.0;
  for (int i = 0; i < 400; ++i) {
    const double t = imu.nextTime();
    const ImuSample s = imu.next();
    const Quat truth(sc.trajectory.pose(t).linear());
    const Quat err = *s.orientation * truth.inverse();  // world-frame error
    max_yaw_err = std::max(max_yaw_err, std::abs(Eigen::AngleAxisd(err).angle()));
  }
  EXPECT_GT((imu.gyroBias() - p.gyro_bias).norm(), 1e-4);
  EXPECT_GT(max_yaw_err, 0.5 * p.yaw_offset);
  EXPECT_LT(max_yaw_err, 0.1);
  // Same seed, same stream.
  ImuSimulator a(sc.trajectory, p, sc.start_time, 9), b(sc.trajectory, p, sc.start_time, 9);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a.next().gyro, b.next().gyro);
}

TEST(ImuSimulator, SixAxisHasNoOrientation) {
  const Scenario sc = standing(2.0, true);
  ImuSimulator imu(sc.trajectory, sc.imu, sc.start_time, 1);
  EXPECT_FALSE(imu.next().orientation.has_value());
}

TEST(GpsSimulator, GeodeticRoundTripAndCovariance) {
  GpsParams p;
  const Vec3 world(123.4, -56.7, 8.9);
  const Vec3 back = geodeticToWorld(p, worldToGeodetic(p, world));
  EXPECT_LT((back - world).norm(), 1e-6);
  EXPECT_NEAR(worldToGeodetic(p, Vec3::Zero()).x(), p.origin_lla.x(), 1e-12);

  const Scenario sc = standing(3.0);
  GpsParams gp = sc.gps;
  gp.rate = 5.0;
  gp.correlation_time = 0.02;  // white at 5 Hz, so 2000 fixes give good statistics
  gp.outages = {{sc.start_time + 1.0, sc.start_time + 2.0}};
  GpsSimulator gps(sc.trajectory, gp, sc.start_time, 3);
  int n = 0, in_outage = 0;
  Vec3 sq = Vec3::Zero();
  for (int i = 0; i < 2000; ++i) {
    const double t = gps.nextTime();
    const auto fix = gps.next();
    if (inOutage(gp, t)) {
      EXPECT_FALSE(fix.has_value());
      ++in_outage;
      continue;
    }
    ASSERT_TRUE(fix);
    EXPECT_EQ(fix->kind, GpsFix::Kind::Geodetic);
    EXPECT_NEAR(fix->covariance(0, 0), gp.sigma_horizontal * gp.sigma_horizontal, 1e-12);
    EXPECT_NEAR(fix->covariance(2, 2), gp.sigma_vertical * gp.sigma_vertical, 1e-12);
    const Vec3 err = geodeticToWorld(gp, fix->value) - sc.trajectory.position(t);
    sq += err.cwiseAbs2();
    ++n;
  }
  EXPECT_EQ(in_outage, 5);
  const Vec3 rms = (sq / n).cwiseSqrt();
  EXPECT_NEAR(rms.x() / gp.sigma_horizontal, 1.0, 0.2);
  EXPECT_NEAR(rms.y() / gp.sigma_horizontal, 1.0, 0.2);
  EXPECT_NEAR(rms.z() / gp.sigma_vertical, 1.0, 0.2);
}

TEST(Scenario, GpsWindowsOfCampusLeaveMostOfTheWalkUncovered) {
  ScenarioOptions o;
  o.name = "campus";
  const Scenario sc = makeScenario(o);
  double covered = 0.0;
  const double step = 1.0;
  for (double t = sc.start_time; t < sc.end_time; t += step)
    if (!inOutage(sc.gps, t)) covered += step;
  const double frac = covered / (sc.end_time - sc.start_time);
  EXPECT_GT(frac, 0.1);
  EXPECT_LT(frac, 0.3);
  EXPECT_FALSE(inOutage(sc.gps, sc.start_time + 1.0));  // open at the start
}

}  // namespace
}  // namespace liosam::sim
