#include "liosam/graph/covariance_tracker.hpp"

#include <Eigen/LU>

#include "liosam/core/so3.hpp"

namespace liosam::graph {

void CovarianceTracker::addFirst() {
  covariances_.assign(1, Matrix6d::Zero());
  steps_.assign(1, Step{});
}

void CovarianceTracker::repropagateAfter(int node) {
  for (std::size_t k = static_cast<std::size_t>(node) + 1; k < covariances_.size(); ++k) {
    const Step& s = steps_[k];
    covariances_[k] = propagate(covariance(s.from), s.T_world_from, s.T_from_to, s.information);
  }
}

Matrix6d CovarianceTracker::propagate(const Matrix6d& covariance_from, const Pose& T_world_from,
                                      const Pose& T_from_to, const Matrix6d& information) {
  Matrix6d A = Matrix6d::Identity();
  A.block<3, 3>(0, 3) = -T_world_from.linear() * so3::hat(Vec3(T_from_to.translation()));
  A.block<3, 3>(3, 3) = T_from_to.linear().transpose();
  Matrix6d B = Matrix6d::Identity();
  B.block<3, 3>(0, 0) = T_world_from.linear();
  const Matrix6d out = A * covariance_from * A.transpose() + B * information.inverse() * B.transpose();
  return 0.5 * (out + out.transpose());
}

void CovarianceTracker::addFromOdometry(int from, const Pose& T_world_from, const Pose& T_from_to,
                                        const Matrix6d& information) {
  covariances_.push_back(propagate(covariance(from), T_world_from, T_from_to, information));
  steps_.push_back({from, T_world_from, T_from_to, information});
}

void CovarianceTracker::gpsUpdate(int node, const Mat3& covariance_map, int rows) {
  Matrix6d& P = covariances_.at(static_cast<std::size_t>(node));
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(rows, 6);
  const Eigen::MatrixXd S = H * P * H.transpose() + covariance_map.topLeftCorner(rows, rows);
  const Eigen::MatrixXd K = P * H.transpose() * S.inverse();
  const Matrix6d IKH = Matrix6d::Identity() - K * H;
  // Joseph form: stays symmetric positive semi-definite.
  const Matrix6d out = IKH * P * IKH.transpose() +
                       K * covariance_map.topLeftCorner(rows, rows) * K.transpose();
  P = 0.5 * (out + out.transpose());
  repropagateAfter(node);
}

void CovarianceTracker::loopUpdate(int from, int to, const Pose& T_world_from, const Pose& T_from_to,
                                   const Matrix6d& information) {
  const Matrix6d predicted = propagate(covariance(from), T_world_from, T_from_to, information);
  Matrix6d& P = covariances_.at(static_cast<std::size_t>(to));
  const Matrix6d K = P * (P + predicted).inverse();
  const Matrix6d out = P - K * P;
  P = 0.5 * (out + out.transpose());
  repropagateAfter(to);
}

}  // namespace liosam::graph
