#pragma once
// A cheap estimate of each keyframe's pose covariance, for the GPS rule "add a fix only when
// the estimate is less certain than the fix" (paper Sec. III-D). Instead of the marginal of
// the whole graph (iSAM2's marginal in LIO-SAM; ceres::Covariance would cost as much as a
// full solve), the covariance is filtered along the keyframe chain, as a Kalman filter over
// the newest pose would:
//   - odometry: Sigma_j = A Sigma_i A^T + B Sigma_ij B^T with
//       A = [[I, -R_i hat(t_ij)], [0, R_ij^T]],  B = diag(R_i, I)
//     (tangent [dp world, dtheta body]; Sigma_ij in the tangent of between_factor.hpp);
//   - a GPS factor: Kalman update of the position with the fix covariance (map axes);
//   - a loop to node m: the loop predicts this node from m's stored covariance; the two
//     estimates are fused as if independent.
// For a chain with unary GPS factors this is exactly the newest node's marginal; loops make
// it approximate (overconfident by the ignored correlation). The first node starts at zero.
// An update of an older node (a GPS fix is matched to its keyframe up to max_time_gap late)
// is carried forward by re-propagating the newer nodes from their odometry; an update those
// newer nodes had of their own is then lost (conservative: the covariance only grows).
#include <vector>

#include "liosam/graph/information.hpp"

namespace liosam::graph {

class CovarianceTracker {
 public:
  /// The first node (covariance zero).
  void addFirst();
  /// A node placed from node `from` by an odometry factor with this information.
  void addFromOdometry(int from, const Pose& T_world_from, const Pose& T_from_to,
                       const Matrix6d& information);
  /// Position update of `node` with a covariance in map axes (rows 0..rows-1 used, rows 2 or 3).
  void gpsUpdate(int node, const Mat3& covariance_map, int rows);
  /// Update of node `to` by a loop from node `from`.
  void loopUpdate(int from, int to, const Pose& T_world_from, const Pose& T_from_to,
                  const Matrix6d& information);

  const Matrix6d& covariance(int node) const { return covariances_.at(static_cast<std::size_t>(node)); }
  Mat3 positionCovariance(int node) const { return covariance(node).topLeftCorner<3, 3>(); }
  int size() const { return static_cast<int>(covariances_.size()); }

 private:
  struct Step {
    int from = -1;  // -1 for the first node
    Pose T_world_from = Pose::Identity();
    Pose T_from_to = Pose::Identity();
    Matrix6d information = Matrix6d::Identity();
  };
  static Matrix6d propagate(const Matrix6d& covariance_from, const Pose& T_world_from,
                            const Pose& T_from_to, const Matrix6d& information);
  void repropagateAfter(int node);
  std::vector<Matrix6d> covariances_;
  std::vector<Step> steps_;
};

}  // namespace liosam::graph
