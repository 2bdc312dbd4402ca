#pragma once
// Bias random walk between the speed_bias blocks of two consecutive states:
//   r = [ (ba_j - ba_i) / (sigma_ba sqrt(dt)),  (bg_j - bg_i) / (sigma_bg sqrt(dt)) ]
// For states not joined by an ImuFactor (which already contains this term), e.g. across an
// IMU outage. Analytic Jacobians.
#include <ceres/sized_cost_function.h>

#include "liosam/imu/imu_noise.hpp"

namespace liosam::imu {

class BiasRandomWalkFactor final : public ceres::SizedCostFunction<6, 9, 9> {
 public:
  /// Throws std::invalid_argument when dt is not > 0.
  BiasRandomWalkFactor(double dt, const ImuNoise& noise);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  double inv_sigma_acc_;
  double inv_sigma_gyr_;
};

}  // namespace liosam::imu
