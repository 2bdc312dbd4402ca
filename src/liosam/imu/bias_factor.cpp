#include "liosam/imu/bias_factor.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Core>
#include <fmt/format.h>

namespace liosam::imu {

BiasRandomWalkFactor::BiasRandomWalkFactor(double dt, const ImuNoise& noise) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument(fmt::format("bias random-walk factor: dt = {} is not > 0", dt));
  }
  const ImuNoise n = clampNoise(noise);
  inv_sigma_acc_ = 1.0 / (n.acc_bias * std::sqrt(dt));
  inv_sigma_gyr_ = 1.0 / (n.gyr_bias * std::sqrt(dt));
}

bool BiasRandomWalkFactor::Evaluate(double const* const* parameters, double* residuals,
                                    double** jacobians) const {
  const double* bi = parameters[0] + 3;
  const double* bj = parameters[1] + 3;
  for (int k = 0; k < 6; ++k) {
    const double w = k < 3 ? inv_sigma_acc_ : inv_sigma_gyr_;
    residuals[k] = w * (bj[k] - bi[k]);
  }
  for (int block = 0; block < 2; ++block) {
    if (!jacobians || !jacobians[block]) continue;
    Eigen::Map<Eigen::Matrix<double, 6, 9, Eigen::RowMajor>> J(jacobians[block]);
    J.setZero();
    const double sign = block == 0 ? -1.0 : 1.0;
    for (int k = 0; k < 6; ++k) J(k, 3 + k) = sign * (k < 3 ? inv_sigma_acc_ : inv_sigma_gyr_);
  }
  return true;
}

}  // namespace liosam::imu
