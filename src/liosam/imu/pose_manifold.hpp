#pragma once
// The manifold of a pose parameter block pose[7] = {px, py, pz, qx, qy, qz, qw}
// (T_world_imu, Eigen quaternion coefficient order).
//
//   Plus(x, d):  p <- p + d[0:3]           (world frame)
//                q <- q * Exp(d[3:6])      (right perturbation, body frame)
//   tangent order [dp, dtheta].
//
// Jacobian convention (as in VINS-Mono): PlusJacobian is the lift [I6; 0] (7x6), NOT the
// true derivative of Plus. Every cost function taking a pose block therefore writes its
// Jacobian w.r.t. the TANGENT directly: the 7-column row-major block holds
// d residual / d[dp, dtheta] in columns 0..5 and zeros in column 6. Ceres multiplies it by
// [I6; 0] and so sees exactly the tangent Jacobian. All cost functions of liosam that take a
// pose block (IMU, prior, lidar factors) must follow this convention.
// MinusJacobian is [I6 0] accordingly, so MinusJacobian * PlusJacobian = I6.
#include <ceres/manifold.h>

namespace liosam::imu {

class PoseManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 7; }
  int TangentSize() const override { return 6; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace liosam::imu
