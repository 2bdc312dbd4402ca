#include "liosam/imu/prior_factors.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>

#include "liosam/core/so3.hpp"

namespace liosam::imu {

template <int N>
Eigen::Matrix<double, N, N> sqrtInformationOf(const Eigen::Matrix<double, N, N>& covariance) {
  using MatN = Eigen::Matrix<double, N, N>;
  const Eigen::LLT<MatN> llt(MatN(0.5 * (covariance + covariance.transpose())));
  if (!covariance.allFinite() || llt.info() != Eigen::Success) {
    throw std::invalid_argument("prior covariance is not symmetric positive definite");
  }
  return llt.matrixL().solve(MatN::Identity());
}

template Mat6 sqrtInformationOf<6>(const Mat6&);
template Mat9 sqrtInformationOf<9>(const Mat9&);

PosePriorFactor::PosePriorFactor(const Quat& q0, const Vec3& p0, const Mat6& covariance)
    : q0_(q0.normalized()), p0_(p0), sqrt_info_(sqrtInformationOf<6>(covariance)) {}

bool PosePriorFactor::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  const Eigen::Map<const Vec3> p(parameters[0]);
  const Quat q = Eigen::Map<const Quat>(parameters[0] + 3).normalized();
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = p - p0_;
  r.tail<3>() = so3::log(Quat(q0_.conjugate() * q));
  Eigen::Map<Eigen::Matrix<double, 6, 1>> residual(residuals);
  residual = sqrt_info_ * r;
  if (jacobians && jacobians[0]) {
    Eigen::Matrix<double, 6, 7> J = Eigen::Matrix<double, 6, 7>::Zero();
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(3, 3) = so3::rightJacobianInverse(r.tail<3>());
    Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> out(jacobians[0]);
    out = sqrt_info_ * J;
  }
  return true;
}

SpeedBiasPriorFactor::SpeedBiasPriorFactor(const Vec3& v0, const ImuBias& b0,
                                           const Mat9& covariance)
    : sqrt_info_(sqrtInformationOf<9>(covariance)) {
  toSpeedBiasArray(v0, b0, x0_.data());
}

bool SpeedBiasPriorFactor::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> x(parameters[0]);
  Eigen::Map<Eigen::Matrix<double, 9, 1>> residual(residuals);
  residual = sqrt_info_ * (x - x0_);
  if (jacobians && jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 9, 9, Eigen::RowMajor>> out(jacobians[0]);
    out = sqrt_info_;
  }
  return true;
}

}  // namespace liosam::imu
