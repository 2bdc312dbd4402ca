// Monte-Carlo check of the preintegrated 15x15 covariance: noisy runs (white noise and a
// bias random walk, both inflated so every block matters) against the propagated model.
#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/preintegration.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

TEST(PreintegrationCovariance, MatchesMonteCarloWithinTenPercent) {
  const test::AnalyticMotion m;
  const double rate = 200.0, t0 = 0.0, t1 = 1.0;
  ImuNoise noise;
  noise.acc = 0.02;
  noise.gyr = 0.005;
  noise.acc_bias = 0.05;
  noise.gyr_bias = 0.01;
  const std::vector<ImuSample> clean = m.samples(t0 - 0.02, t1 + 0.02, rate);
  const Preintegration reference(clean, t0, t1, {}, noise);

  const int runs = 4000;
  std::mt19937 rng(2024);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sa = noise.acc * std::sqrt(rate), sg = noise.gyr * std::sqrt(rate);
  const double sba = noise.acc_bias / std::sqrt(rate), sbg = noise.gyr_bias / std::sqrt(rate);
  Mat15 sum = Mat15::Zero();
  for (int run = 0; run < runs; ++run) {
    std::vector<ImuSample> noisy = clean;
    ImuBias drift;  // zero up to t0, then a random walk
    ImuBias at_t1;
    for (ImuSample& s : noisy) {
      if (s.t > t0 + 1e-9) {
        for (int i = 0; i < 3; ++i) {
          drift.acc[i] += sba * n01(rng);
          drift.gyr[i] += sbg * n01(rng);
        }
      }
      if (std::abs(s.t - t1) < 1e-9) at_t1 = drift;
      for (int i = 0; i < 3; ++i) {
        s.acc[i] += drift.acc[i] + sa * n01(rng);
        s.gyro[i] += drift.gyr[i] + sg * n01(rng);
      }
    }
    const Preintegration pre(noisy, t0, t1, {}, noise);
    // Residual convention of the factor: true (reference) minus measured.
    Vec15 e;
    e.segment<3>(0) = so3::log(Quat(pre.deltaR().conjugate() * reference.deltaR()));
    e.segment<3>(3) = reference.deltaV() - pre.deltaV();
    e.segment<3>(6) = reference.deltaP() - pre.deltaP();
    e.segment<3>(9) = at_t1.acc;
    e.segment<3>(12) = at_t1.gyr;
    sum += e * e.transpose();
  }
  const Mat15 mc = sum / runs;
  const Mat15& model = reference.covariance();
  for (int i = 0; i < 15; ++i) {
    EXPECT_NEAR(mc(i, i) / model(i, i), 1.0, 0.10) << "variance " << i;
  }
  // Correlations (off-diagonal structure, incl. the bias-increment coupling).
  const Eigen::VectorXd sd_mc = mc.diagonal().cwiseSqrt(), sd_model = model.diagonal().cwiseSqrt();
  double worst = 0.0;
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < i; ++j) {
      const double c_mc = mc(i, j) / (sd_mc[i] * sd_mc[j]);
      const double c_model = model(i, j) / (sd_model[i] * sd_model[j]);
      worst = std::max(worst, std::abs(c_mc - c_model));
    }
  }
  EXPECT_LT(worst, 0.10);
}

}  // namespace
}  // namespace liosam::imu
