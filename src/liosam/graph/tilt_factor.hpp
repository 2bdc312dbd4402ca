#pragma once
// Tilt (roll and pitch) factor: the direction of gravity in a keyframe's body frame, as the
// lidar-inertial odometry estimated it when it made the keyframe.
//
// Roll and pitch are observed absolutely by the odometry (the IMU senses gravity), yaw and
// position only relative to the start. A graph of relative-pose factors alone treats tilt
// like yaw: a chain of small relative rotations lets the solve tilt the newest keyframes
// whenever that fits a GPS factor better (2-D without elevation: a tilted path is a shorter
// horizontal path, and nothing holds z). The odometry then continues from the corrected,
// tilted pose against a map rebuilt from tilted keyframes, and the tilt grows at every
// correction (simulated park, LIO-GPS: 10 deg after 1000 s, z off by 100 m, then lost).
//
// Residual (2 rows), with u the measured up direction in the body frame (unit) and g the
// estimated one, g = R_world_imu^T e_z:
//   r = S B g,  B = 2x3 orthonormal basis of the plane normal to u,  S = I / sigma
// so |B g| is the sine of the tilt error. Tangent Jacobian (pose_manifold.hpp: right
// perturbation R <- R Exp(dtheta)): d g / d dtheta = hat(g), translation columns zero.
#include <ceres/sized_cost_function.h>

#include "liosam/core/types.hpp"

namespace liosam::graph {

class TiltFactor final : public ceres::SizedCostFunction<2, 7> {
 public:
  /// `up_in_body` = R_world_imu^T e_z of the odometry's estimate (normalized here);
  /// `sigma` (rad) > 0 the standard deviation of each tilt component.
  TiltFactor(const Vec3& up_in_body, double sigma);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Eigen::Matrix<double, 2, 3> basis_;  // S B
};

}  // namespace liosam::graph
