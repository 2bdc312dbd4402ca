#include "liosam/odometry/marginal_prior.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "liosam/core/so3.hpp"
#include "liosam/core/types.hpp"

namespace liosam::odometry {
namespace {

constexpr int kTangent = 17;  // pose 6 + speed_bias 9 of a state, tilt 2

/// S and e from H and b, dropping directions H does not constrain.
void factorize(const Matrix17d& H, const Vector17d& b, MarginalPrior& prior) {
  const Eigen::SelfAdjointEigenSolver<Matrix17d> eig(0.5 * (H + H.transpose()));
  const double cut = std::max(1e-12, 1e-12 * eig.eigenvalues().maxCoeff());
  prior.S.setZero();
  prior.e.setZero();
  for (int k = 0; k < kTangent; ++k) {
    const double lambda = eig.eigenvalues()(k);
    if (lambda <= cut) continue;
    const Vector17d v = eig.eigenvectors().col(k);
    prior.S.row(k) = std::sqrt(lambda) * v.transpose();
    prior.e(k) = v.dot(b) / std::sqrt(lambda);
  }
}

}  // namespace

MarginalPrior gaussianPrior(const double* pose, const double* speed_bias, const double* tilt,
                            const Matrix15d& covariance, double tilt_sigma) {
  MarginalPrior prior;
  std::copy(pose, pose + 7, prior.pose0);
  std::copy(speed_bias, speed_bias + 9, prior.speed_bias0);
  std::copy(tilt, tilt + 2, prior.tilt0);
  Matrix17d information = Matrix17d::Zero();
  information.topLeftCorner<15, 15>() = covariance.inverse();
  information.bottomRightCorner<2, 2>().diagonal().setConstant(1.0 / (tilt_sigma * tilt_sigma));
  factorize(information, Vector17d::Zero(), prior);
  return prior;
}

bool MarginalPriorFactor::Evaluate(double const* const* parameters, double* residuals,
                                   double** jacobians) const {
  const double* pose = parameters[0];
  const double* sb = parameters[1];
  const double* tilt = parameters[2];
  const Quat q0(prior_.pose0[6], prior_.pose0[3], prior_.pose0[4], prior_.pose0[5]);
  const Quat q(pose[6], pose[3], pose[4], pose[5]);
  Vector17d d;
  for (int i = 0; i < 3; ++i) d(i) = pose[i] - prior_.pose0[i];
  const Vec3 dtheta = so3::log(Quat(q0.conjugate() * q));
  d.segment<3>(3) = dtheta;
  for (int i = 0; i < 9; ++i) d(6 + i) = sb[i] - prior_.speed_bias0[i];
  for (int i = 0; i < 2; ++i) d(15 + i) = tilt[i] - prior_.tilt0[i];
  Eigen::Map<Vector17d> r(residuals);
  r = prior_.S * d + prior_.e;
  if (jacobians != nullptr) {
    if (jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 17, 7, Eigen::RowMajor>> J(jacobians[0]);
      J.setZero();
      J.leftCols<3>() = prior_.S.leftCols<3>();
      J.middleCols<3>(3) = prior_.S.middleCols<3>(3) * so3::rightJacobianInverse(dtheta);
    }
    if (jacobians[1] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 17, 9, Eigen::RowMajor>> J(jacobians[1]);
      J = prior_.S.middleCols<9>(6);
    }
    if (jacobians[2] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 17, 2, Eigen::RowMajor>> J(jacobians[2]);
      J = prior_.S.rightCols<2>();
    }
  }
  return true;
}

MarginalPrior marginalize(const std::vector<AttachedFactor>& factors, double* pose0,
                          double* speed_bias0, double* pose1, double* speed_bias1, double* tilt) {
  // Tangent layout of the joint problem: [pose0 6, sb0 9, pose1 6, sb1 9, tilt 2].
  constexpr int kJoint = 15 + kTangent;
  const std::map<const double*, std::pair<int, int>> layout = {{pose0, {0, 6}},
                                                               {speed_bias0, {6, 9}},
                                                               {pose1, {15, 6}},
                                                               {speed_bias1, {21, 9}},
                                                               {tilt, {30, 2}}};
  Eigen::Matrix<double, kJoint, kJoint> H = Eigen::Matrix<double, kJoint, kJoint>::Zero();
  Eigen::Matrix<double, kJoint, 1> b = Eigen::Matrix<double, kJoint, 1>::Zero();
  for (const AttachedFactor& f : factors) {
    const int m = f.cost->num_residuals();
    const auto& sizes = f.cost->parameter_block_sizes();
    Eigen::VectorXd r(m);
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> jac;
    std::vector<double*> jac_ptrs;
    for (int size : sizes) jac.emplace_back(m, size);
    for (auto& j : jac) jac_ptrs.push_back(j.data());
    std::vector<const double*> params(f.blocks.begin(), f.blocks.end());
    if (!f.cost->Evaluate(params.data(), r.data(), jac_ptrs.data()) || !r.allFinite())
      throw std::runtime_error("marginalization: a factor could not be evaluated");
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, kJoint);
    for (std::size_t k = 0; k < f.blocks.size(); ++k) {
      const auto it = layout.find(f.blocks[k]);
      if (it == layout.end()) throw std::logic_error("marginalization: factor touches another state");
      J.middleCols(it->second.first, it->second.second) = jac[k].leftCols(it->second.second);
    }
    H.noalias() += J.transpose() * J;
    b.noalias() += J.transpose() * r;
  }
  const Matrix15d Hmm = H.topLeftCorner<15, 15>();
  const Eigen::SelfAdjointEigenSolver<Matrix15d> eig(0.5 * (Hmm + Hmm.transpose()));
  const double cut = std::max(1e-12, 1e-12 * eig.eigenvalues().maxCoeff());
  const Vector15d inv = eig.eigenvalues().unaryExpr([cut](double l) { return l > cut ? 1.0 / l : 0.0; });
  const Matrix15d Hmm_inv = eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose();
  const Eigen::Matrix<double, kTangent, 15> Hrm = H.bottomLeftCorner<kTangent, 15>();
  const Matrix17d Hk = H.bottomRightCorner<kTangent, kTangent>() - Hrm * Hmm_inv * Hrm.transpose();
  const Vector17d bk = b.tail<kTangent>() - Hrm * Hmm_inv * b.head<15>();

  MarginalPrior prior;
  std::copy(pose1, pose1 + 7, prior.pose0);
  std::copy(speed_bias1, speed_bias1 + 9, prior.speed_bias0);
  std::copy(tilt, tilt + 2, prior.tilt0);
  factorize(Hk, bk, prior);
  return prior;
}

}  // namespace liosam::odometry
