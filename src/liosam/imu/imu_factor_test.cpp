#include "liosam/imu/imu_factor.hpp"

#include <memory>
#include <vector>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/bias_factor.hpp"
#include "liosam/imu/pose_manifold.hpp"
#include "liosam/imu/prior_factors.hpp"
#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

using DynMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Compares each analytic Jacobian block of `cost` at `blocks` with central differences in
/// the tangent space (PoseManifold::Plus for 7-blocks, Euclidean otherwise).
void expectJacobiansMatchNumeric(const ceres::CostFunction& cost,
                                 std::vector<std::vector<double>> blocks, double rel_tol) {
  const int m = cost.num_residuals();
  const std::vector<int32_t>& sizes = cost.parameter_block_sizes();
  std::vector<const double*> params;
  for (auto& b : blocks) params.push_back(b.data());
  std::vector<DynMat> analytic;
  std::vector<double*> jac_ptrs;
  for (int32_t size : sizes) analytic.emplace_back(m, size);
  for (auto& J : analytic) jac_ptrs.push_back(J.data());
  Eigen::VectorXd r0(m);
  ASSERT_TRUE(cost.Evaluate(params.data(), r0.data(), jac_ptrs.data()));
  const PoseManifold manifold;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const bool is_pose = sizes[k] == 7;
    const int tangent = is_pose ? 6 : sizes[k];
    DynMat numeric(m, tangent);
    for (int d = 0; d < tangent; ++d) {
      const double h = 1e-6;
      Eigen::VectorXd r_plus(m), r_minus(m);
      for (double sign : {1.0, -1.0}) {
        std::vector<double> perturbed = blocks[k];
        if (is_pose) {
          double delta[6] = {0, 0, 0, 0, 0, 0};
          delta[d] = sign * h;
          manifold.Plus(blocks[k].data(), delta, perturbed.data());
        } else {
          perturbed[d] += sign * h;
        }
        std::vector<const double*> p = params;
        p[k] = perturbed.data();
        ASSERT_TRUE(cost.Evaluate(p.data(), sign > 0 ? r_plus.data() : r_minus.data(), nullptr));
      }
      numeric.col(d) = (r_plus - r_minus) / (2.0 * h);
    }
    const DynMat tangent_part = analytic[k].leftCols(tangent);
    const double scale = std::max(1.0, numeric.norm());
    EXPECT_LT((tangent_part - numeric).norm() / scale, rel_tol) << "block " << k;
    if (is_pose) EXPECT_EQ(analytic[k].col(6).norm(), 0.0) << "block " << k;
  }
}

std::vector<double> poseBlock(const NavState& s) {
  std::vector<double> b(7), sb(9);
  toArrays(s, b.data(), sb.data());
  return b;
}
std::vector<double> speedBiasBlock(const NavState& s) {
  std::vector<double> b(7), sb(9);
  toArrays(s, b.data(), sb.data());
  return sb;
}

struct FactorFixture {
  test::AnalyticMotion motion;
  ImuBias true_bias{Vec3(0.05, -0.04, 0.08), Vec3(0.01, -0.02, 0.015)};
  std::shared_ptr<Preintegration> pre = std::make_shared<Preintegration>(
      motion.samples(-0.02, 0.32, 200.0, true_bias), 0.0, 0.3, ImuBias{}, ImuNoise{});
  Vec3 g = gravityVector(motion.gravity);
};

TEST(ImuFactor, AnalyticJacobiansMatchNumericInTangentSpace) {
  FactorFixture f;
  NavState si = f.motion.state(0.0, f.true_bias);
  NavState sj = f.motion.state(0.3, f.true_bias);
  // Move away from the measurement so every residual term is non-zero.
  si.q = si.q * so3::exp(Vec3(0.05, -0.02, 0.03));
  si.v += Vec3(0.2, -0.1, 0.05);
  sj.p += Vec3(0.05, 0.1, -0.07);
  sj.bias.acc += Vec3(0.01, 0.0, -0.02);
  sj.bias.gyr += Vec3(-0.003, 0.002, 0.001);
  const ImuFactor factor(f.pre, f.g);
  expectJacobiansMatchNumeric(factor, {poseBlock(si), speedBiasBlock(si), poseBlock(sj),
                                       speedBiasBlock(sj)},
                              1e-5);
}

TEST(ImuTiltFactor, AnalyticJacobiansMatchNumericAndEqualTheFactorAtTheTiltedGravity) {
  FactorFixture f;
  NavState si = f.motion.state(0.0, f.true_bias);
  NavState sj = f.motion.state(0.3, f.true_bias);
  si.v += Vec3(0.2, -0.1, 0.05);
  sj.p += Vec3(0.05, 0.1, -0.07);
  const std::vector<double> tilt = {0.02, -0.03};
  const ImuTiltFactor factor(f.pre, f.g);
  expectJacobiansMatchNumeric(factor, {poseBlock(si), speedBiasBlock(si), poseBlock(sj),
                                       speedBiasBlock(sj), tilt},
                              1e-5);
  const Vec3 g = gravityFromTilt(tilt.data(), f.g);
  EXPECT_NEAR(g.norm(), f.g.norm(), 1e-12);
  EXPECT_GT((g - f.g).norm(), 0.1);
  const ImuFactor fixed(f.pre, g);
  const std::vector<double> a = poseBlock(si), b = speedBiasBlock(si), c = poseBlock(sj),
                            d = speedBiasBlock(sj);
  const double* with_tilt[] = {a.data(), b.data(), c.data(), d.data(), tilt.data()};
  Vec15 r_tilt, r_fixed;
  ASSERT_TRUE(factor.Evaluate(with_tilt, r_tilt.data(), nullptr));
  ASSERT_TRUE(fixed.Evaluate(with_tilt, r_fixed.data(), nullptr));
  EXPECT_LT((r_tilt - r_fixed).norm(), 1e-12 * r_fixed.norm());
}

TEST(GravityTilt, JacobianMatchesNumeric) {
  const Vec3 g0(0.0, 0.0, -9.81);
  const double tilt[2] = {0.05, -0.02};
  Mat32 J;
  gravityFromTilt(tilt, g0, &J);
  for (int k = 0; k < 2; ++k) {
    double plus[2] = {tilt[0], tilt[1]}, minus[2] = {tilt[0], tilt[1]};
    plus[k] += 1e-7;
    minus[k] -= 1e-7;
    const Vec3 numeric = (gravityFromTilt(plus, g0) - gravityFromTilt(minus, g0)) / 2e-7;
    EXPECT_LT((J.col(k) - numeric).norm(), 1e-6) << "component " << k;
  }
  // A tilt about x turns gravity towards +y (right-handed), about y towards -x.
  const double about_x[2] = {0.1, 0.0}, about_y[2] = {0.0, 0.1};
  EXPECT_GT(gravityFromTilt(about_x, g0).y(), 0.9);
  EXPECT_LT(gravityFromTilt(about_y, g0).x(), -0.9);
}

TEST(ImuFactor, ResidualVanishesAtTheTrueStates) {
  FactorFixture f;
  f.pre->repropagate(f.true_bias);
  const Vec15 r = imuResidual(*f.pre, f.motion.state(0.0, f.true_bias),
                              f.motion.state(0.3, f.true_bias), f.g);
  EXPECT_LT(r.norm(), 1e-7);
}

TEST(ImuFactor, RejectsEmptyWindow) {
  const test::AnalyticMotion m;
  auto pre = std::make_shared<Preintegration>(m.samples(0.0, 1.0, 200.0), 0.5, 0.5, ImuBias{},
                                              ImuNoise{});
  EXPECT_THROW(ImuFactor(pre, gravityVector(9.8)), std::invalid_argument);
}

TEST(PriorFactors, AnalyticJacobiansMatchNumeric) {
  const test::AnalyticMotion m;
  const NavState s = m.state(0.4);
  Mat6 pose_cov = Mat6::Identity() * 0.01;
  pose_cov(0, 4) = pose_cov(4, 0) = 0.002;
  const PosePriorFactor pose_prior(s.q * so3::exp(Vec3(0.1, 0.2, -0.1)), s.p + Vec3(0.1, 0, 0),
                                   pose_cov);
  expectJacobiansMatchNumeric(pose_prior, {poseBlock(s)}, 1e-6);
  const SpeedBiasPriorFactor sb_prior(Vec3(1, 2, 3), ImuBias{}, Mat9::Identity() * 0.5);
  expectJacobiansMatchNumeric(sb_prior, {speedBiasBlock(s)}, 1e-6);
  EXPECT_THROW(PosePriorFactor(s.q, s.p, Mat6::Zero()), std::invalid_argument);
}

TEST(BiasRandomWalkFactor, AnalyticJacobiansMatchNumeric) {
  const test::AnalyticMotion m;
  NavState a = m.state(0.0), b = m.state(0.1);
  b.bias.acc = Vec3(0.01, 0.02, 0.03);
  b.bias.gyr = Vec3(-0.001, 0.002, 0.0);
  const BiasRandomWalkFactor factor(0.1, ImuNoise{});
  expectJacobiansMatchNumeric(factor, {speedBiasBlock(a), speedBiasBlock(b)}, 1e-6);
  EXPECT_THROW(BiasRandomWalkFactor(0.0, ImuNoise{}), std::invalid_argument);
}

TEST(PoseManifold, PlusMinusRoundTrip) {
  const PoseManifold manifold;
  const test::AnalyticMotion m;
  double x[7], sb[9], y[7], d[6];
  toArrays(m.state(0.7), x, sb);
  const double delta[6] = {0.1, -0.2, 0.3, 0.05, -0.04, 0.2};
  manifold.Plus(x, delta, y);
  manifold.Minus(y, x, d);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(d[i], delta[i], 1e-12);
  EXPECT_NEAR(Eigen::Map<const Quat>(y + 3).norm(), 1.0, 1e-15);
}

TEST(ImuFactor, TwoStateCeresProblemRecoversVelocityAndGyroBias) {
  FactorFixture f;
  f.true_bias.acc.setZero();
  f.pre = std::make_shared<Preintegration>(f.motion.samples(-0.02, 0.32, 200.0, f.true_bias),
                                           0.0, 0.3, ImuBias{}, ImuNoise{});
  const NavState ti = f.motion.state(0.0, f.true_bias);
  const NavState tj = f.motion.state(0.3, f.true_bias);
  double pose_i[7], sb_i[9], pose_j[7], sb_j[9];
  toArrays(ti, pose_i, sb_i);
  toArrays(tj, pose_j, sb_j);
  // Initial guess: wrong velocities, zero biases.
  for (int k = 0; k < 3; ++k) {
    sb_i[k] += 0.5;
    sb_j[k] -= 0.4;
  }
  for (int k = 3; k < 9; ++k) sb_i[k] = sb_j[k] = 0.0;

  ceres::Problem problem;
  problem.AddParameterBlock(pose_i, 7, new PoseManifold);
  problem.AddParameterBlock(pose_j, 7, new PoseManifold);
  problem.AddResidualBlock(new ImuFactor(f.pre, f.g), nullptr, pose_i, sb_i, pose_j, sb_j);
  problem.AddResidualBlock(new PosePriorFactor(ti.q, ti.p, Mat6::Identity() * 1e-8), nullptr,
                           pose_i);
  problem.AddResidualBlock(new PosePriorFactor(tj.q, tj.p, Mat6::Identity() * 1e-8), nullptr,
                           pose_j);
  // Accelerometer bias and velocity trade off with two poses only: pin ba weakly at zero.
  Mat9 sb_cov = Mat9::Identity() * 100.0;
  sb_cov.block<3, 3>(3, 3) = Mat3::Identity() * 1e-4;
  problem.AddResidualBlock(new SpeedBiasPriorFactor(Vec3::Zero(), ImuBias{}, sb_cov), nullptr,
                           sb_i);
  ceres::Solver::Options options;
  options.max_num_iterations = 50;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  for (int round = 0; round < 3; ++round) {
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    ASSERT_TRUE(summary.IsSolutionUsable());
    const NavState si = fromArrays(0.0, pose_i, sb_i);
    if (!f.pre->needsRepropagation(si.bias)) break;
    f.pre->repropagate(si.bias);
  }
  const NavState si = fromArrays(0.0, pose_i, sb_i);
  const NavState sj = fromArrays(0.3, pose_j, sb_j);
  EXPECT_LT((si.v - ti.v).norm(), 1e-4);
  EXPECT_LT((sj.v - tj.v).norm(), 1e-4);
  EXPECT_LT((si.bias.gyr - f.true_bias.gyr).norm(), 1e-4);
  EXPECT_LT(si.bias.acc.norm(), 1e-3);
}

}  // namespace
}  // namespace liosam::imu
