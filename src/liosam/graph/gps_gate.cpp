#include "liosam/graph/gps_gate.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace liosam::graph {
namespace {

/// d q / d(yaw, ux, uy, uz) at the prediction q.
Eigen::Matrix<double, 3, 4> alignmentJacobian(const Vec3& q) {
  Eigen::Matrix<double, 3, 4> J = Eigen::Matrix<double, 3, 4>::Zero();
  J.col(0) << q.y(), -q.x(), 0.0;
  J.rightCols<3>() = -Mat3::Identity();
  return J;
}

}  // namespace

GpsAlignmentInformation::GpsAlignmentInformation(bool use_elevation)
    : use_elevation_(use_elevation) {}

void GpsAlignmentInformation::add(const Vec3& p_enu, const Mat3& covariance) {
  const int n = rows();
  const Eigen::MatrixXd J = alignmentJacobian(p_enu).topRows(n);
  const Eigen::MatrixXd C = covariance.topLeftCorner(n, n);
  information_ += J.transpose() * C.inverse() * J;
}

Mat3 GpsAlignmentInformation::predictionCovariance(const Vec3& p_enu) const {
  const int params = rows() + 1;  // without elevation uz is not estimated
  const Eigen::MatrixXd info = information_.topLeftCorner(params, params);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(info);
  if (!info.allFinite() || !lu.isInvertible()) {
    return Mat3::Identity() * std::numeric_limits<double>::infinity();
  }
  const Eigen::MatrixXd J = alignmentJacobian(p_enu).leftCols(params);
  const Mat3 S = J * lu.inverse() * J.transpose();
  return 0.5 * (S + S.transpose());
}

double mahalanobis2(const Vec3& innovation, const Mat3& covariance, int rows) {
  const Eigen::MatrixXd S = covariance.topLeftCorner(rows, rows);
  if (!S.allFinite()) return 0.0;
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (S + S.transpose()));
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXd e = innovation.head(rows);
  return e.dot(llt.solve(e));
}

Mat3 gateAllowance(const GpsGateParams& params, double path_since_gps, double extrapolated_s) {
  const double drift = params.drift_per_metre * path_since_gps;
  const double extrapolation = 0.5 * params.accel * extrapolated_s * extrapolated_s;
  return Mat3::Identity() * (drift * drift + extrapolation * extrapolation);
}

bool RejectionStreak::reject(const Vec3& innovation, const Mat3& covariance, double t,
                             double path, const GpsGateParams& params, int rows) {
  if (open_) return true;
  const double bound = rows == 3 ? params.chi2_3d : params.chi2_2d;
  const Entry entry{innovation, covariance, t, path};
  if (first_) {
    const Mat3 S = covariance + last_.covariance + gateAllowance(params, std::abs(path - last_.path), 0.0);
    if (mahalanobis2(innovation - last_.innovation, S, rows) > bound) first_.reset();
  }
  last_ = entry;
  if (!first_) {
    first_ = entry;
    return false;
  }
  if (std::abs(path - first_->path) < params.reopen_distance || std::abs(t - first_->t) < params.reopen_time)
    return false;
  first_.reset();
  open_ = true;
  return true;
}

}  // namespace liosam::graph
