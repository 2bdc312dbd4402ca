// Jacobians of the odometry factors against numeric differentiation in the tangent space of
// imu::PoseManifold, and marginalization against the exact solution of a linear problem.
#include <random>

#include <ceres/problem.h>
#include <ceres/solver.h>
#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/imu/pose_manifold.hpp"
#include "liosam/odometry/lidar_pose_factor.hpp"
#include "liosam/odometry/marginal_prior.hpp"

namespace liosam::odometry {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Central differences of `cost` w.r.t. the tangent of block `k` (pose blocks: 6-dim via the
/// manifold, others Euclidean), compared with the analytic Jacobian's leading columns.
void expectJacobianMatchesNumeric(const ceres::CostFunction& cost, std::vector<double*> blocks,
                                  const std::vector<bool>& is_pose) {
  const int m = cost.num_residuals();
  const auto& sizes = cost.parameter_block_sizes();
  std::vector<RowMatrix> analytic;
  std::vector<double*> ptrs;
  for (int s : sizes) analytic.emplace_back(m, s);
  for (auto& a : analytic) ptrs.push_back(a.data());
  Eigen::VectorXd r0(m);
  std::vector<const double*> cblocks(blocks.begin(), blocks.end());
  ASSERT_TRUE(cost.Evaluate(cblocks.data(), r0.data(), ptrs.data()));
  imu::PoseManifold manifold;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int tangent = is_pose[k] ? 6 : sizes[k];
    for (int d = 0; d < tangent; ++d) {
      Eigen::VectorXd rp(m), rm(m);
      const double h = 1e-6;
      std::vector<double> original(blocks[k], blocks[k] + sizes[k]);
      for (double sign : {1.0, -1.0}) {
        std::vector<double> moved(original);
        if (is_pose[k]) {
          double delta[6] = {0, 0, 0, 0, 0, 0};
          delta[d] = sign * h;
          manifold.Plus(original.data(), delta, moved.data());
        } else {
          moved[d] += sign * h;
        }
        std::vector<const double*> b = cblocks;
        b[k] = moved.data();
        ASSERT_TRUE(cost.Evaluate(b.data(), sign > 0 ? rp.data() : rm.data(), nullptr));
      }
      const Eigen::VectorXd numeric = (rp - rm) / (2 * h);
      const Eigen::VectorXd exact = analytic[k].col(d);
      EXPECT_LT((numeric - exact).norm(), 1e-5 * std::max(1.0, exact.norm()))
          << "block " << k << " dim " << d << "\nnumeric " << numeric.transpose()
          << "\nanalytic " << exact.transpose();
    }
    if (is_pose[k]) EXPECT_EQ(analytic[k].col(6).norm(), 0.0);
  }
}

/// Three standard normals as (x, y, z), z drawn first, then y, then x: the order GCC
/// evaluates Vec3(n(rng), n(rng), n(rng)) in. Spelled out because that expression leaves the
/// order to the compiler (Clang evaluates left to right) and a Clang build must test the same
/// poses.
Vec3 normal3(std::normal_distribution<double>& n, std::mt19937_64& rng) {
  const double z = n(rng);
  const double y = n(rng);
  const double x = n(rng);
  return Vec3(x, y, z);
}

Pose randomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Pose T = Pose::Identity();
  T.linear() = so3::exp(normal3(n, rng)).toRotationMatrix();
  T.translation() = normal3(n, rng) * 3.0;
  return T;
}

void poseToArray(const Pose& T, double* x) {
  const Quat q(T.linear());
  const Vec3 p = T.translation();
  x[0] = p.x(); x[1] = p.y(); x[2] = p.z();
  x[3] = q.x(); x[4] = q.y(); x[5] = q.z(); x[6] = q.w();
}

TEST(LidarPoseFactor, ZeroAtTheMeasurementAndJacobianMatchesNumeric) {
  std::mt19937_64 rng(7);
  const Pose T_il = randomPose(rng);
  const Pose T_wi = randomPose(rng);
  Matrix6d A = Matrix6d::Random();
  const Matrix6d info = A * A.transpose() + Matrix6d::Identity();
  double x[7];
  poseToArray(T_wi, x);
  {
    LidarPoseFactor at_truth(T_wi * T_il, info, T_il);
    double r[6];
    const double* b[] = {x};
    ASSERT_TRUE(at_truth.Evaluate(b, r, nullptr));
    const double norm = Eigen::Map<Eigen::Matrix<double, 6, 1>>(r).norm();
    EXPECT_LT(norm, 1e-9);
  }
  LidarPoseFactor factor(randomPose(rng), info, T_il);
  expectJacobianMatchesNumeric(factor, {x}, {true});
}

TEST(LidarPoseFactor, SqrtInformationOfSingularMatrix) {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal() << 4, 9, 0, 1, 1, 16;
  const Matrix6d S = sqrtInformation(info);
  EXPECT_LT(Matrix6d(S.transpose() * S - info).norm(), 1e-12);
}

TEST(MarginalPrior, JacobianMatchesNumeric) {
  std::mt19937_64 rng(3);
  double pose0[7], pose[7];
  poseToArray(randomPose(rng), pose0);
  poseToArray(randomPose(rng), pose);
  double sb0[9] = {1, 2, 3, 0.1, 0.2, 0.3, 0.01, 0.02, 0.03};
  double sb[9] = {1.5, 2, 2, 0.1, 0.25, 0.3, 0.0, 0.02, 0.05};
  double tilt[2] = {0.01, -0.02};
  MarginalPrior prior;
  std::copy(pose0, pose0 + 7, prior.pose0);
  std::copy(sb0, sb0 + 9, prior.speed_bias0);
  prior.tilt0[0] = -0.005;
  prior.S = Matrix17d::Random();
  prior.e = Vector17d::Random();
  MarginalPriorFactor factor(prior);
  expectJacobianMatchesNumeric(factor, {pose, sb, tilt}, {true, false, false});
}

/// A linear unary factor on a speed_bias block: r = A x - y.
class LinearFactor final : public ceres::CostFunction {
 public:
  LinearFactor(RowMatrix A, Eigen::VectorXd y, std::vector<int> sizes) : A_(std::move(A)), y_(std::move(y)) {
    set_num_residuals(static_cast<int>(y_.size()));
    for (int s : sizes) mutable_parameter_block_sizes()->push_back(s);
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    Eigen::VectorXd x(A_.cols());
    int off = 0;
    for (std::size_t k = 0; k < parameter_block_sizes().size(); ++k)
      for (int i = 0; i < parameter_block_sizes()[k]; ++i) x(off++) = p[k][i];
    Eigen::Map<Eigen::VectorXd> out(r, y_.size());
    out = A_ * x - y_;
    if (J) {
      off = 0;
      for (std::size_t k = 0; k < parameter_block_sizes().size(); ++k) {
        const int s = parameter_block_sizes()[k];
        if (J[k]) Eigen::Map<RowMatrix>(J[k], y_.size(), s) = A_.middleCols(off, s);
        off += s;
      }
    }
    return true;
  }

 private:
  RowMatrix A_;
  Eigen::VectorXd y_;
};

TEST(Marginalization, LinearChainKeepsTheExactMarginal) {
  // Two states whose pose blocks are pinned by strong priors and whose speed_bias blocks are
  // linked, with the shared tilt block, by linear factors: after marginalizing state 0 the
  // prior on state 1 and the tilt, alone with the remaining factor, must give the same
  // state-1 and tilt solution as the full problem.
  std::mt19937_64 rng(11);
  double pose0[7], pose1[7];
  poseToArray(randomPose(rng), pose0);
  poseToArray(randomPose(rng), pose1);
  const Matrix15d tight = Matrix15d::Identity() * 1e-6;
  const double zero_tilt[2] = {0.0, 0.0};
  const MarginalPrior p0 =
      gaussianPrior(pose0, std::vector<double>(9, 0.0).data(), zero_tilt, tight, 0.5);
  MarginalPriorFactor prior0(p0);
  RowMatrix A01 = RowMatrix::Random(12, 20);
  Eigen::VectorXd y01 = Eigen::VectorXd::Random(12);
  LinearFactor link(A01, y01, {9, 9, 2});
  RowMatrix A1 = RowMatrix::Random(6, 9);
  Eigen::VectorXd y1 = Eigen::VectorXd::Random(6);
  LinearFactor unary1(A1, y1, {9});

  auto solve = [](ceres::Problem& problem) {
    ceres::Solver::Options options;
    options.max_num_iterations = 50;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-16;
    options.parameter_tolerance = 1e-16;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
  };
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  imu::PoseManifold manifold;

  double sb0[9] = {0}, sb1[9] = {0}, tilt[2] = {0, 0};
  ceres::Problem full(po);
  full.AddParameterBlock(pose0, 7, &manifold);
  full.AddParameterBlock(pose1, 7, &manifold);
  full.AddResidualBlock(&prior0, nullptr, pose0, sb0, tilt);
  full.AddResidualBlock(&link, nullptr, sb0, sb1, tilt);
  full.AddResidualBlock(&unary1, nullptr, sb1);
  full.SetParameterBlockConstant(pose1);
  solve(full);
  Eigen::Matrix<double, 11, 1> full_solution;
  full_solution << Eigen::Map<Eigen::Matrix<double, 9, 1>>(sb1), tilt[0], tilt[1];

  // Marginalize at a different linearization point (the problem is linear in sb and tilt).
  double m_sb0[9] = {0.3, -0.2, 0.1, 0, 0, 0, 0, 0, 0}, m_sb1[9] = {0.5, 0.5, 0.5, 0, 0, 0, 0, 0, 0};
  double m_tilt[2] = {0.1, -0.1};
  const MarginalPrior p1 = marginalize(
      {{&prior0, {pose0, m_sb0, m_tilt}}, {&link, {m_sb0, m_sb1, m_tilt}}}, pose0, m_sb0, pose1,
      m_sb1, m_tilt);
  MarginalPriorFactor prior1(p1);
  ceres::Problem reduced(po);
  reduced.AddParameterBlock(pose1, 7, &manifold);
  reduced.AddResidualBlock(&prior1, nullptr, pose1, m_sb1, m_tilt);
  reduced.AddResidualBlock(&unary1, nullptr, m_sb1);
  reduced.SetParameterBlockConstant(pose1);
  solve(reduced);
  Eigen::Matrix<double, 11, 1> got;
  got << Eigen::Map<Eigen::Matrix<double, 9, 1>>(m_sb1), m_tilt[0], m_tilt[1];
  EXPECT_LT((got - full_solution).norm(), 1e-6 * std::max(1.0, full_solution.norm()))
      << got.transpose() << "\n" << full_solution.transpose();
}

}  // namespace
}  // namespace liosam::odometry
