#include "liosam/odometry/lidar_pose_factor.hpp"

#include <Eigen/Eigenvalues>

#include "liosam/core/so3.hpp"

namespace liosam::odometry {

Matrix6d sqrtInformation(const Matrix6d& information) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(0.5 * (information + information.transpose()));
  const Eigen::Matrix<double, 6, 1> root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return root.asDiagonal() * eig.eigenvectors().transpose();
}

LidarPoseFactor::LidarPoseFactor(const Pose& T_world_lidar, const Matrix6d& information,
                                 const Pose& T_imu_lidar)
    : measured_(T_world_lidar), sqrt_info_(sqrtInformation(information)), T_imu_lidar_(T_imu_lidar) {}

bool LidarPoseFactor::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  const double* x = parameters[0];
  const Eigen::Map<const Vec3> p_wi(x);
  const Quat q_wi(x[6], x[3], x[4], x[5]);
  const Mat3 R_wi = q_wi.normalized().toRotationMatrix();
  const Mat3 R_il = T_imu_lidar_.linear();
  const Vec3 t_il = T_imu_lidar_.translation();

  const Vec3 t_wl = R_wi * t_il + p_wi;
  const Mat3 R_wl = R_wi * R_il;
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = t_wl - measured_.translation();
  const Vec3 r_theta = so3::log(Mat3(measured_.linear().transpose() * R_wl));
  e.tail<3>() = r_theta;
  Eigen::Map<Eigen::Matrix<double, 6, 1>> r(residuals);
  r = sqrt_info_ * e;

  if (jacobians != nullptr && jacobians[0] != nullptr) {
    // Tangent of the IMU pose [dp, dtheta_imu]: t_wl += dp - R_wi hat(t_il) dtheta,
    // R_wl = R_wl Exp(R_il^T dtheta) so d r_theta = Jr^-1(r_theta) R_il^T dtheta.
    Matrix6d de = Matrix6d::Zero();
    de.block<3, 3>(0, 0).setIdentity();
    de.block<3, 3>(0, 3) = -R_wi * so3::hat(t_il);
    de.block<3, 3>(3, 3) = so3::rightJacobianInverse(r_theta) * R_il.transpose();
    Eigen::Map<Eigen::Matrix<double, 6, 7, Eigen::RowMajor>> J(jacobians[0]);
    J.leftCols<6>() = sqrt_info_ * de;
    J.col(6).setZero();
  }
  return true;
}

}  // namespace liosam::odometry
