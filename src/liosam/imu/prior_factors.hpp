#pragma once
// Priors on one state's parameter blocks (layout in nav_state.hpp).
//   PosePriorFactor:       r = S [p - p0, Log(q0^-1 q)]   (tangent order [dp, dtheta])
//   SpeedBiasPriorFactor:  r = S (x - x0) over [v, ba, bg]
// S is the inverse Cholesky factor of the given covariance. Pose Jacobians follow the
// tangent convention of pose_manifold.hpp (7th column zero).
#include <ceres/sized_cost_function.h>

#include "liosam/imu/nav_state.hpp"

namespace liosam::imu {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Inverse lower Cholesky factor S of a covariance (S^T S = cov^-1); throws
/// std::invalid_argument when it is not symmetric positive definite.
template <int N>
Eigen::Matrix<double, N, N> sqrtInformationOf(const Eigen::Matrix<double, N, N>& covariance);

class PosePriorFactor final : public ceres::SizedCostFunction<6, 7> {
 public:
  PosePriorFactor(const Quat& q0, const Vec3& p0, const Mat6& covariance);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Quat q0_;
  Vec3 p0_;
  Mat6 sqrt_info_;
};

class SpeedBiasPriorFactor final : public ceres::SizedCostFunction<9, 9> {
 public:
  SpeedBiasPriorFactor(const Vec3& v0, const ImuBias& b0, const Mat9& covariance);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix<double, 9, 1> x0_;
  Mat9 sqrt_info_;
};

}  // namespace liosam::imu
