#pragma once
// Covariances of the graph's relative-pose factors, derived from scan-to-map registration.
//
// Tangent of a relative pose T_i_j (the residual of between_factor.hpp):
//   e = [ R_i^T (p_j - p_i) - t_ij ,  Log(R_ij^T R_i^T R_j) ]
//   i.e. translation error in frame i, rotation error in frame j.
//
// Registration information is for T_world_lidar in the tangent [dp world, dtheta lidar]
// (registration/scan_matcher.hpp). Keyframe j is registered against a map built from the
// keyframes just before it, so its registration error is (to first order) the error of its
// pose RELATIVE to the previous keyframe i, which anchors that map. The approximation used
// here, documented and conservative in that it ignores the map's own (smaller, averaged)
// error: Sigma(e_ij) = J Sigma(T_world_lidar_j) J^T, with J the Jacobian of e_ij w.r.t. the
// registration tangent of keyframe j holding keyframe i fixed:
//   d(T_world_imu_j)  = [[I, -R_world_lidar hat(t_lidar_imu)], [0, R_imu_lidar]] d(reg)
//   d(e_ij)           = diag(R_i^T, I) d(T_world_imu_j)
// and in information form Lambda_e = J^-T Lambda_reg J^-1 (J is invertible, so a
// rank-deficient Lambda_reg of a degenerate scan stays rank-deficient along the same
// physical directions).
//
// Clamping: in units of (min_sigma_position, min_sigma_rotation) the eigenvalues of the
// information are clamped to [1/max_sigma_factor^2, 1]: no direction is more certain than
// the minimum sigmas, none less certain than max_sigma_factor times them. So degenerate
// scans (zero information along a direction) still give a usable, weak factor. The global
// graph then scales the clamped odometry information by its calibration
// (GlobalGraphParams::odometry_information_scale), so there the bounds are 0.082x these sigmas.
#include <Eigen/Core>

#include "liosam/core/types.hpp"

namespace liosam::graph {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct InformationBounds {
  double min_sigma_position = 0.005;  // m, most certain a relative translation may be
  double min_sigma_rotation = 0.0005;  // rad, most certain a relative rotation may be
  double max_sigma_factor = 100.0;     // least certain = this x the minimum sigmas
};

/// Information of e_ij from the registration information of keyframe j's T_world_lidar.
Matrix6d relativeInformation(const Matrix6d& registration_information, const Pose& T_world_imu_i,
                             const Pose& T_world_lidar_j, const Pose& T_imu_lidar);

/// Symmetrized, with eigenvalues clamped as described above; non-finite input gives the
/// weakest information allowed.
Matrix6d clampInformation(const Matrix6d& information, const InformationBounds& bounds);

/// Upper-triangular S with S^T S = information (information must be positive definite,
/// e.g. the output of clampInformation); throws std::invalid_argument otherwise.
Matrix6d sqrtInformation(const Matrix6d& information);

}  // namespace liosam::graph
