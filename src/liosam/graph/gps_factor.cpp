#include "liosam/graph/gps_factor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace liosam::graph {

Pose GpsAlignment::T_map_enu() const {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  T.translation() = translation;
  return T;
}

GpsAlignment alignGps(const std::vector<Vec3>& p_enu, const std::vector<Vec3>& p_map,
                      bool use_elevation) {
  GpsAlignment a;
  const std::size_t n = std::min(p_enu.size(), p_map.size());
  if (n == 0) return a;
  Vec3 c_enu = Vec3::Zero(), c_map = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    c_enu += p_enu[i];
    c_map += p_map[i];
  }
  c_enu /= static_cast<double>(n);
  c_map /= static_cast<double>(n);
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = (p_enu[i] - c_enu).head<2>(), m = (p_map[i] - c_map).head<2>();
    dot += e.dot(m);
    cross += e.x() * m.y() - e.y() * m.x();
  }
  a.yaw = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  a.translation = c_map - Eigen::AngleAxisd(a.yaw, Vec3::UnitZ()) * c_enu;
  if (!use_elevation) a.translation.z() = 0.0;
  return a;
}

GpsFactor::GpsFactor(const Vec3& p_enu, const Mat3& covariance, bool use_elevation)
    : p_enu_(p_enu), sqrt_info_(Mat3::Zero()), rows_(use_elevation ? 3 : 2) {
  const Eigen::MatrixXd cov = covariance.topLeftCorner(rows_, rows_);
  const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (cov + cov.transpose()));
  if (!cov.allFinite() || llt.info() != Eigen::Success) {
    throw std::invalid_argument("graph: GPS covariance is not positive definite");
  }
  // S = L^-1 gives S^T S = cov^-1.
  sqrt_info_.topLeftCorner(rows_, rows_) =
      llt.matrixL().solve(Eigen::MatrixXd::Identity(rows_, rows_));
  set_num_residuals(rows_);
  mutable_parameter_block_sizes()->push_back(7);
  mutable_parameter_block_sizes()->push_back(4);
}

bool GpsFactor::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  const Eigen::Map<const Vec3> p(parameters[0]);
  const double yaw = parameters[1][0];
  const Eigen::Map<const Vec3> t(parameters[1] + 1);
  const double c = std::cos(yaw), s = std::sin(yaw);
  Mat3 Rt;  // Rz(yaw)^T
  Rt << c, s, 0, -s, c, 0, 0, 0, 1;
  Mat3 dRt;  // d Rz(yaw)^T / d yaw
  dRt << -s, c, 0, -c, -s, 0, 0, 0, 0;
  const Vec3 e = Rt * (p - t) - p_enu_;
  const Mat3 S = sqrt_info_;
  const Vec3 r = S * e;
  for (int k = 0; k < rows_; ++k) residuals[k] = r(k);
  if (!jacobians) return true;
  if (jacobians[0]) {
    Eigen::Matrix<double, 3, 7> J = Eigen::Matrix<double, 3, 7>::Zero();
    J.leftCols<3>() = S * Rt;
    for (int k = 0; k < rows_; ++k)
      for (int c7 = 0; c7 < 7; ++c7) jacobians[0][k * 7 + c7] = J(k, c7);
  }
  if (jacobians[1]) {
    Eigen::Matrix<double, 3, 4> J;
    J.col(0) = S * (dRt * (p - t));
    J.rightCols<3>() = -S * Rt;
    for (int k = 0; k < rows_; ++k)
      for (int c4 = 0; c4 < 4; ++c4) jacobians[1][k * 4 + c4] = J(k, c4);
  }
  return true;
}

}  // namespace liosam::graph
