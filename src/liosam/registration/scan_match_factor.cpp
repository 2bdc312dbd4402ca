#include "liosam/registration/scan_match_factor.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "liosam/registration/residuals.hpp"

namespace liosam::registration {

namespace {

using RowJacobian3 = Eigen::Matrix<double, 3, 7, Eigen::RowMajor>;
using RowJacobian1 = Eigen::Matrix<double, 1, 7, Eigen::RowMajor>;
using RowJacobianX = Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>;

struct PoseBlock {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};

PoseBlock poseOf(const double* pose) {
  const Eigen::Map<const Eigen::Quaterniond> q(pose + 3);
  return {q.normalized().toRotationMatrix(), Eigen::Vector3d(pose[0], pose[1], pose[2])};
}

Eigen::Vector3d toImu(const Eigen::Vector3d& point_lidar, const Pose& T_imu_lidar) {
  return T_imu_lidar * point_lidar;
}

}  // namespace

PointToLineFactor::PointToLineFactor(const LineCorrespondence& correspondence,
                                     const Pose& T_imu_lidar, double sigma)
    : correspondence_(correspondence),
      point_imu_(toImu(correspondence.point_lidar, T_imu_lidar)),
      scale_(std::sqrt(correspondence.weight) / sigma) {}

bool PointToLineFactor::Evaluate(double const* const* parameters, double* residuals,
                                 double** jacobians) const {
  const PoseBlock pose = poseOf(parameters[0]);
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  Matrix36d J;
  Eigen::Map<Eigen::Vector3d> r(residuals);
  r = scale_ * lineResidual(correspondence_, pose.R, pose.t, point_imu_,
                            want_jacobian ? &J : nullptr);
  if (want_jacobian) {
    Eigen::Map<RowJacobian3> out(jacobians[0]);
    out.leftCols<6>() = scale_ * J;
    out.col(6).setZero();
  }
  return true;
}

PointToPlaneFactor::PointToPlaneFactor(const PlaneCorrespondence& correspondence,
                                       const Pose& T_imu_lidar, double sigma)
    : correspondence_(correspondence),
      point_imu_(toImu(correspondence.point_lidar, T_imu_lidar)),
      scale_(std::sqrt(correspondence.weight) / sigma) {}

bool PointToPlaneFactor::Evaluate(double const* const* parameters, double* residuals,
                                  double** jacobians) const {
  const PoseBlock pose = poseOf(parameters[0]);
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  Matrix16d J;
  residuals[0] = scale_ * planeResidual(correspondence_, pose.R, pose.t, point_imu_,
                                        want_jacobian ? &J : nullptr);
  if (want_jacobian) {
    Eigen::Map<RowJacobian1> out(jacobians[0]);
    out.leftCols<6>() = scale_ * J;
    out(6) = 0.0;
  }
  return true;
}

ScanMatchFactor::ScanMatchFactor(const Correspondences& correspondences,
                                 const Pose& T_imu_lidar, double sigma)
    : correspondences_(correspondences), sigma_(sigma) {
  line_points_imu_.reserve(correspondences.lines.size());
  for (const auto& c : correspondences.lines) {
    line_points_imu_.push_back(toImu(c.point_lidar, T_imu_lidar));
  }
  plane_points_imu_.reserve(correspondences.planes.size());
  for (const auto& c : correspondences.planes) {
    plane_points_imu_.push_back(toImu(c.point_lidar, T_imu_lidar));
  }
  set_num_residuals(3 * static_cast<int>(correspondences.lines.size()) +
                    static_cast<int>(correspondences.planes.size()));
  mutable_parameter_block_sizes()->push_back(7);
}

bool ScanMatchFactor::Evaluate(double const* const* parameters, double* residuals,
                               double** jacobians) const {
  const PoseBlock pose = poseOf(parameters[0]);
  const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
  const int rows = num_residuals();
  Eigen::Map<RowJacobianX> out(want_jacobian ? jacobians[0] : nullptr, want_jacobian ? rows : 0, 7);
  int row = 0;
  Matrix36d J3;
  for (std::size_t i = 0; i < correspondences_.lines.size(); ++i, row += 3) {
    const auto& c = correspondences_.lines[i];
    const double scale = std::sqrt(c.weight) / sigma_;
    Eigen::Map<Eigen::Vector3d> r(residuals + row);
    r = scale * lineResidual(c, pose.R, pose.t, line_points_imu_[i], want_jacobian ? &J3 : nullptr);
    if (want_jacobian) {
      out.block<3, 6>(row, 0) = scale * J3;
      out.block<3, 1>(row, 6).setZero();
    }
  }
  Matrix16d J1;
  for (std::size_t i = 0; i < correspondences_.planes.size(); ++i, ++row) {
    const auto& c = correspondences_.planes[i];
    const double scale = std::sqrt(c.weight) / sigma_;
    residuals[row] = scale * planeResidual(c, pose.R, pose.t, plane_points_imu_[i],
                                           want_jacobian ? &J1 : nullptr);
    if (want_jacobian) {
      out.block<1, 6>(row, 0) = scale * J1;
      out(row, 6) = 0.0;
    }
  }
  return true;
}

}  // namespace liosam::registration
