#pragma once
// Relative-pose factor between two keyframe poses (lidar odometry and loop closures).
// Parameter blocks: pose_i[7], pose_j[7] (T_world_imu, layout and tangent Jacobian
// convention of imu/pose_manifold.hpp). Measurement T_i_j = (R_ij, t_ij).
//   e = [ R_i^T (p_j - p_i) - t_ij ,  Log(R_ij^T R_i^T R_j) ],   r = S e,  S^T S = information
// Jacobians w.r.t. the tangents [dp world, dtheta body]:
//   de/dp_i = [-R_i^T; 0]          de/dtheta_i = [hat(R_i^T (p_j - p_i)); -Jr^-1(e_r) R_j^T R_i]
//   de/dp_j = [ R_i^T; 0]          de/dtheta_j = [0; Jr^-1(e_r)]
#include <ceres/sized_cost_function.h>

#include "liosam/graph/information.hpp"

namespace liosam::graph {

class BetweenFactor final : public ceres::SizedCostFunction<6, 7, 7> {
 public:
  /// `information` must be positive definite (see clampInformation).
  BetweenFactor(const Pose& T_i_j, const Matrix6d& information);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// The unweighted error e for two poses (for tests and diagnostics).
  static Vector6d error(const Pose& T_i_j, const Pose& T_world_i, const Pose& T_world_j);

 private:
  Quat q_ij_;
  Vec3 t_ij_;
  Matrix6d sqrt_info_;
};

/// T_world_imu <-> pose parameter block {px, py, pz, qx, qy, qz, qw}.
void toPoseBlock(const Pose& T, double* block);
Pose fromPoseBlock(const double* block);

}  // namespace liosam::graph
