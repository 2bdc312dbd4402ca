#pragma once
// The lidar odometry factor of the tightly-coupled estimator: the scan-to-map registration's
// T_world_lidar, with the information of the registration (tangent [dp world, dtheta lidar]),
// as a unary factor on the state's pose block (T_world_imu, see imu/pose_manifold.hpp):
//   T_world_lidar(x) = T_world_imu(x) * T_imu_lidar
//   r = S [ t_wl(x) - t_meas ;  Log(R_meas^T R_wl(x)) ],   S^T S = information.
// Directions the registration found degenerate carry (almost) no information, so the IMU
// prediction decides there.
#include <ceres/sized_cost_function.h>

#include "liosam/core/types.hpp"

namespace liosam::odometry {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// S with S^T S = information, from the eigen-decomposition (information may be singular).
Matrix6d sqrtInformation(const Matrix6d& information);

class LidarPoseFactor final : public ceres::SizedCostFunction<6, 7> {
 public:
  LidarPoseFactor(const Pose& T_world_lidar, const Matrix6d& information, const Pose& T_imu_lidar);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Pose measured_;
  Matrix6d sqrt_info_;
  Pose T_imu_lidar_;
};

}  // namespace liosam::odometry
