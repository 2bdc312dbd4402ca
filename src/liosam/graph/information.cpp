#include "liosam/graph/information.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "liosam/core/so3.hpp"

namespace liosam::graph {

Matrix6d relativeInformation(const Matrix6d& registration_information, const Pose& T_world_imu_i,
                             const Pose& T_world_lidar_j, const Pose& T_imu_lidar) {
  const Pose T_lidar_imu = T_imu_lidar.inverse();
  Matrix6d J_imu = Matrix6d::Identity();  // d(T_world_imu_j) / d(registration tangent)
  J_imu.block<3, 3>(0, 3) = -T_world_lidar_j.linear() * so3::hat(Vec3(T_lidar_imu.translation()));
  J_imu.block<3, 3>(3, 3) = T_imu_lidar.linear();
  Matrix6d J_rel = Matrix6d::Identity();  // d(e_ij) / d(T_world_imu_j)
  J_rel.block<3, 3>(0, 0) = T_world_imu_i.linear().transpose();
  const Matrix6d J_inv = (J_rel * J_imu).inverse();
  return J_inv.transpose() * registration_information * J_inv;
}

Matrix6d clampInformation(const Matrix6d& information, const InformationBounds& bounds) {
  Vector6d unit;  // the minimum sigmas: information in these units is at most 1
  unit << Vec3::Constant(bounds.min_sigma_position), Vec3::Constant(bounds.min_sigma_rotation);
  const double floor = 1.0 / (bounds.max_sigma_factor * bounds.max_sigma_factor);
  if (!information.allFinite()) {
    return Vector6d(unit.cwiseInverse().cwiseAbs2() * floor).asDiagonal();
  }
  const Matrix6d scaled =
      unit.asDiagonal() * (0.5 * (information + information.transpose())) * unit.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(scaled);
  const Vector6d clamped = eig.eigenvalues().cwiseMax(floor).cwiseMin(1.0);
  const Matrix6d bounded = eig.eigenvectors() * clamped.asDiagonal() * eig.eigenvectors().transpose();
  const Matrix6d out = unit.cwiseInverse().asDiagonal() * bounded * unit.cwiseInverse().asDiagonal();
  return 0.5 * (out + out.transpose());
}

Matrix6d sqrtInformation(const Matrix6d& information) {
  const Eigen::LLT<Matrix6d> llt(information);
  if (!information.allFinite() || llt.info() != Eigen::Success) {
    throw std::invalid_argument("graph: factor information is not positive definite");
  }
  return llt.matrixU();
}

}  // namespace liosam::graph
