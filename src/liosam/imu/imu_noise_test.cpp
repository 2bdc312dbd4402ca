#include "liosam/imu/imu_noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/imu/imu_factor.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

TEST(ImuNoise, ZeroNegativeAndNanDensitiesAreClampedToTheFloor) {
  ImuConfig config;
  config.acc_noise = 0.0;
  config.gyr_noise = -1.0;
  config.acc_bias_noise = std::nan("");
  const ImuNoise n = noiseFromConfig(config);
  EXPECT_EQ(n.acc, ImuConfig::kNoiseFloor);
  EXPECT_EQ(n.gyr, ImuConfig::kNoiseFloor);
  EXPECT_EQ(n.acc_bias, ImuConfig::kNoiseFloor);
  EXPECT_EQ(n.gyr_bias, config.gyr_bias_noise);
}

TEST(ImuNoise, ZeroNoiseFactorEvaluatesWithoutNans) {
  const test::AnalyticMotion m;
  ImuConfig config;
  config.acc_noise = config.gyr_noise = config.acc_bias_noise = config.gyr_bias_noise = 0.0;
  auto pre = std::make_shared<Preintegration>(m.samples(-0.02, 0.12, 200.0), 0.0, 0.1,
                                              ImuBias{}, noiseFromConfig(config));
  const ImuFactor factor(pre, gravityVector(m.gravity));
  double pi[7], sbi[9], pj[7], sbj[9];
  toArrays(m.state(0.0), pi, sbi);
  toArrays(m.state(0.1), pj, sbj);
  pj[0] += 0.01;
  const double* params[] = {pi, sbi, pj, sbj};
  double r[15], J0[15 * 7], J1[15 * 9], J2[15 * 7], J3[15 * 9];
  double* jac[] = {J0, J1, J2, J3};
  ASSERT_TRUE(factor.Evaluate(params, r, jac));
  for (double x : r) EXPECT_TRUE(std::isfinite(x));
  for (double x : J1) EXPECT_TRUE(std::isfinite(x));
  EXPECT_TRUE(pre->covariance().allFinite());
}

}  // namespace
}  // namespace liosam::imu
