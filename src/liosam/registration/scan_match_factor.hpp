#pragma once
// Ceres cost functions of scan-to-map correspondences, for the tightly-coupled estimator.
// Parameter block: pose[7] = {px, py, pz, qx, qy, qz, qw} of T_world_imu; the constant
// extrinsic T_imu_lidar maps the lidar point into the IMU frame, so
//   p_world = R(q) (R_imu_lidar p_lidar + t_imu_lidar) + p.
// Residuals are those of correspondence.hpp scaled by sqrt(weight) / sigma (cost
// sum w |r|^2 / sigma^2, the same as the scan matcher's). Jacobians are analytic in the
// VINS-Mono layout: columns 0-5 hold the derivative with respect to the tangent
// [dp, dtheta] with p <- p + dp, q <- q (x) Exp(dtheta); column 6 is zero. A manifold with
// PlusJacobian = [I6; 0] (imu::PoseManifold) turns it into the tangent Jacobian.
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>

#include "liosam/core/types.hpp"
#include "liosam/registration/correspondence.hpp"

namespace liosam::registration {

class PointToLineFactor : public ceres::SizedCostFunction<3, 7> {
 public:
  PointToLineFactor(const LineCorrespondence& correspondence, const Pose& T_imu_lidar,
                    double sigma);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  LineCorrespondence correspondence_;
  Eigen::Vector3d point_imu_;
  double scale_;
};

class PointToPlaneFactor : public ceres::SizedCostFunction<1, 7> {
 public:
  PointToPlaneFactor(const PlaneCorrespondence& correspondence, const Pose& T_imu_lidar,
                     double sigma);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  PlaneCorrespondence correspondence_;
  Eigen::Vector3d point_imu_;
  double scale_;
};

/// All correspondences of one scan in one cost function: residuals are the 3 of each line
/// (in order) followed by the 1 of each plane. Same values as the single factors.
class ScanMatchFactor : public ceres::CostFunction {
 public:
  ScanMatchFactor(const Correspondences& correspondences, const Pose& T_imu_lidar,
                  double sigma);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  Correspondences correspondences_;
  std::vector<Eigen::Vector3d> line_points_imu_;
  std::vector<Eigen::Vector3d> plane_points_imu_;
  double sigma_;
};

}  // namespace liosam::registration
