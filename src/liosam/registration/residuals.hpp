#pragma once
// Point-to-line and point-to-plane residuals and their Jacobians for a pose T_world_body
// (R, t) and a point p_body in that body frame: p_world = R p_body + t.
// Tangent [dp, dtheta] with right perturbation: t <- t + dp (world), R <- R Exp(dtheta), so
//   d p_world / d dp = I,   d p_world / d dtheta = -R hat(p_body).
// The matcher uses body = lidar; the Ceres factors use body = imu with
// p_imu = R_imu_lidar p_lidar + t_imu_lidar.
#include <Eigen/Core>

#include "liosam/core/so3.hpp"
#include "liosam/registration/correspondence.hpp"

namespace liosam::registration {

using Matrix36d = Eigen::Matrix<double, 3, 6>;
using Matrix16d = Eigen::Matrix<double, 1, 6>;

/// Jacobian of p_world with respect to [dp, dtheta].
inline Matrix36d pointJacobian(const Eigen::Matrix3d& R, const Eigen::Vector3d& p_body) {
  Matrix36d J;
  J.leftCols<3>().setIdentity();
  J.rightCols<3>() = -R * so3::hat(p_body);
  return J;
}

/// r = u x (p_world - a); returns r and, if J != nullptr, dr/d[dp, dtheta].
inline Eigen::Vector3d lineResidual(const LineCorrespondence& c, const Eigen::Matrix3d& R,
                                    const Eigen::Vector3d& t, const Eigen::Vector3d& p_body,
                                    Matrix36d* J) {
  const Eigen::Vector3d p_world = R * p_body + t;
  if (J != nullptr) *J = so3::hat(c.direction) * pointJacobian(R, p_body);
  return c.direction.cross(p_world - c.line_point);
}

/// r = n . p_world + d; returns r and, if J != nullptr, dr/d[dp, dtheta].
inline double planeResidual(const PlaneCorrespondence& c, const Eigen::Matrix3d& R,
                            const Eigen::Vector3d& t, const Eigen::Vector3d& p_body,
                            Matrix16d* J) {
  const Eigen::Vector3d p_world = R * p_body + t;
  if (J != nullptr) {
    // -n^T R hat(p) = (p x R^T n)^T
    J->leftCols<3>() = c.normal.transpose();
    J->rightCols<3>() = p_body.cross(R.transpose() * c.normal).transpose();
  }
  return c.normal.dot(p_world) + c.offset;
}

}  // namespace liosam::registration
