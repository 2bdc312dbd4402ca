#include "liosam/imu/preintegration.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

struct TrueDelta {
  Quat q;
  Vec3 v, p;
};

TrueDelta trueDelta(const test::AnalyticMotion& m, double t0, double t1) {
  const Vec3 g = gravityVector(m.gravity);
  const double T = t1 - t0;
  const Mat3 R0T = m.q(t0).toRotationMatrix().transpose();
  return {m.q(t0).conjugate() * m.q(t1), R0T * (m.v(t1) - m.v(t0) - g * T),
          R0T * (m.p(t1) - m.p(t0) - m.v(t0) * T - 0.5 * g * T * T)};
}

void expectRelativeAccuracy(const Preintegration& pre, const TrueDelta& truth, double tol) {
  const double rot_err = so3::log(Quat(pre.deltaR().conjugate() * truth.q)).norm();
  EXPECT_LT(rot_err / so3::log(truth.q).norm(), tol);
  EXPECT_LT((pre.deltaV() - truth.v).norm() / truth.v.norm(), tol);
  EXPECT_LT((pre.deltaP() - truth.p).norm() / truth.p.norm(), tol);
}

TEST(Preintegration, MatchesAnalyticMotionOnSampleGrid) {
  const test::AnalyticMotion m;
  const Preintegration pre(m.samples(-0.02, 1.02, 200.0), 0.0, 1.0, {}, {});
  expectRelativeAccuracy(pre, trueDelta(m, 0.0, 1.0), 1e-6);
  EXPECT_EQ(pre.droppedSamples(), 0u);
  EXPECT_EQ(pre.extrapolatedTime(), 0.0);
}

TEST(Preintegration, MatchesAnalyticMotionBetweenSamples) {
  const test::AnalyticMotion m;
  const Preintegration pre(m.samples(-0.1, 1.2, 200.0), 0.0013, 1.0037, {}, {});
  expectRelativeAccuracy(pre, trueDelta(m, 0.0013, 1.0037), 1e-6);
}

TEST(Preintegration, MatchesAnalyticMotionWithIrregularSpacing) {
  const test::AnalyticMotion m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<ImuSample> samples;
  for (int i = -4; i <= 204; ++i) samples.push_back(m.sample((i + jitter(rng)) / 200.0));
  const Preintegration pre(samples, 0.0, 1.0, {}, {});
  expectRelativeAccuracy(pre, trueDelta(m, 0.0, 1.0), 1e-6);
}

TEST(Preintegration, DropsDuplicateAndOutOfOrderSamplesWithCount) {
  const test::AnalyticMotion m;
  const std::vector<ImuSample> clean = m.samples(-0.02, 1.02, 200.0);
  std::vector<ImuSample> messy = clean;
  std::vector<ImuSample> expected = clean;
  std::swap(messy[150], messy[151]);  // the sample moved behind a later one is dropped
  expected.erase(expected.begin() + 150);
  ImuSample changed_duplicate = messy[50];
  changed_duplicate.acc.x() += 5.0;  // same time, different value: the first one is kept
  messy.insert(messy.begin() + 51, changed_duplicate);
  messy.insert(messy.begin() + 120, messy[119]);  // exact repeat
  ImuSample bad = messy[100];
  bad.gyro.x() = std::nan("");
  messy.insert(messy.begin() + 100, bad);  // not finite, at a time that then arrives valid
  const Preintegration a(expected, 0.0, 1.0, {}, {});
  const Preintegration b(messy, 0.0, 1.0, {}, {});
  EXPECT_EQ(b.droppedSamples(), 4u);
  EXPECT_EQ(a.deltaR().coeffs(), b.deltaR().coeffs());
  EXPECT_EQ(a.deltaV(), b.deltaV());
  EXPECT_EQ(a.deltaP(), b.deltaP());
  EXPECT_EQ(a.covariance(), b.covariance());
}

TEST(Preintegration, HoldsNearestSampleWhereSamplesEndAndCountsIt) {
  const test::AnalyticMotion m;
  const Preintegration pre(m.samples(0.1, 0.9, 200.0), 0.0, 1.0, {}, {});
  EXPECT_NEAR(pre.extrapolatedTime(), 0.2, 1e-9);
  EXPECT_TRUE(pre.deltaV().allFinite());
}

TEST(Preintegration, SplitsLongGapsIntoShortSteps) {
  const test::AnalyticMotion m;
  std::vector<ImuSample> samples;
  for (const ImuSample& s : m.samples(-0.02, 1.02, 200.0)) {
    if (s.t < 0.3 - 1e-9 || s.t > 0.8 - 1e-9) samples.push_back(s);
  }
  const Preintegration pre(samples, 0.0, 1.0, {}, {});
  EXPECT_EQ(pre.steps(), 200u - 100u + 25u);  // the 0.5 s gap in steps of 0.02 s
  EXPECT_TRUE(pre.covariance().allFinite());
  EXPECT_EQ(pre.extrapolatedTime(), 0.0);
}

TEST(Preintegration, RejectsUnusableInput) {
  const test::AnalyticMotion m;
  EXPECT_THROW(Preintegration({}, 0.0, 1.0, {}, {}), std::invalid_argument);
  EXPECT_THROW(Preintegration(m.samples(0.0, 1.0, 200.0), 1.0, 0.5, {}, {}),
               std::invalid_argument);
  PreintegrationOptions no_step;
  no_step.max_step = 0.0;
  EXPECT_THROW(Preintegration(m.samples(0.0, 1.0, 200.0), 0.0, 0.5, {}, {}, no_step),
               std::invalid_argument);
}

TEST(Preintegration, BiasJacobiansPredictReintegrationToFirstOrder) {
  const test::AnalyticMotion m;
  const std::vector<ImuSample> samples = m.samples(-0.02, 1.02, 200.0);
  const Preintegration lin(samples, 0.0, 1.0, {}, {});
  auto error_for = [&](double scale) {
    ImuBias b;
    b.acc = scale * Vec3(0.05, -0.03, 0.04);
    b.gyr = scale * Vec3(0.004, 0.003, -0.005);
    const Preintegration exact(samples, 0.0, 1.0, b, {});
    const double change = (exact.deltaV() - lin.deltaV()).norm();
    const double err_r =
        so3::log(Quat(lin.correctedDeltaR(b).conjugate() * exact.deltaR())).norm();
    const double err_v = (lin.correctedDeltaV(b) - exact.deltaV()).norm();
    const double err_p = (lin.correctedDeltaP(b) - exact.deltaP()).norm();
    EXPECT_GT(change, 1e-3 * scale);
    return std::max({err_r, err_v, err_p}) / change;
  };
  const double rel_big = error_for(1.0);
  const double rel_small = error_for(0.1);
  EXPECT_LT(rel_big, 0.02);
  // Relative error of a first-order model shrinks linearly with the perturbation.
  EXPECT_LT(rel_small, 0.2 * rel_big);
}

TEST(Preintegration, RepropagationMovesTheLinearizationPoint) {
  const test::AnalyticMotion m;
  const std::vector<ImuSample> samples = m.samples(-0.02, 1.02, 200.0);
  ImuBias b;
  b.gyr = Vec3(0.02, 0.0, 0.0);
  Preintegration pre(samples, 0.0, 1.0, {}, {});
  EXPECT_TRUE(pre.needsRepropagation(b));
  pre.repropagate(b);
  EXPECT_FALSE(pre.needsRepropagation(b));
  const Preintegration direct(samples, 0.0, 1.0, b, {});
  EXPECT_EQ(pre.deltaV(), direct.deltaV());
  EXPECT_EQ(pre.covariance(), direct.covariance());
}

TEST(Preintegration, ZeroNoiseGivesFiniteCovarianceAndInformation) {
  const test::AnalyticMotion m;
  ImuNoise zero{0.0, 0.0, 0.0, 0.0};
  const Preintegration pre(m.samples(-0.02, 1.02, 200.0), 0.0, 1.0, {}, zero);
  EXPECT_TRUE(pre.covariance().allFinite());
  EXPECT_TRUE(pre.sqrtInformation().allFinite());
  EXPECT_GT(pre.covariance().diagonal().minCoeff(), 0.0);
  const Preintegration empty_window(m.samples(-0.02, 1.02, 200.0), 0.5, 0.5, {}, zero);
  EXPECT_TRUE(empty_window.sqrtInformation().allFinite());
}

TEST(Preintegration, PredictReproducesTheTrueEndState) {
  const test::AnalyticMotion m;
  ImuBias bias;
  bias.acc = Vec3(0.1, -0.2, 0.05);
  bias.gyr = Vec3(0.01, 0.02, -0.01);
  const Preintegration pre(m.samples(-0.02, 1.02, 200.0, bias), 0.0, 1.0, bias, {});
  const NavState s1 = pre.predict(m.state(0.0, bias), gravityVector(m.gravity));
  EXPECT_LT((s1.p - m.p(1.0)).norm(), 1e-6);
  EXPECT_LT((s1.v - m.v(1.0)).norm(), 1e-6);
  EXPECT_LT(so3::log(Quat(s1.q.conjugate() * m.q(1.0))).norm(), 1e-7);
}

}  // namespace
}  // namespace liosam::imu
