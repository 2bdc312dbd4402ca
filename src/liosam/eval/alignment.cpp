#include "liosam/eval/alignment.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>

namespace liosam::eval {

std::string toString(Alignment a) {
  switch (a) {
    case Alignment::None: return "none";
    case Alignment::SE3: return "se3";
    case Alignment::Sim3: return "sim3";
    case Alignment::Yaw: return "yaw";
  }
  return "unknown";
}

Alignment parseAlignment(const std::string& text) {
  if (text == "none") return Alignment::None;
  if (text == "se3") return Alignment::SE3;
  if (text == "sim3") return Alignment::Sim3;
  if (text == "yaw") return Alignment::Yaw;
  throw std::invalid_argument("unknown alignment '" + text + "' (none, se3, sim3, yaw)");
}

Pose Similarity::apply(const Pose& T) const {
  Pose out = Pose::Identity();
  out.linear() = R * T.linear();
  out.translation() = apply(Vec3(T.translation()));
  return out;
}

Similarity umeyama(const std::vector<Vec3>& est, const std::vector<Vec3>& gt, bool with_scale) {
  if (est.size() != gt.size()) throw std::invalid_argument("umeyama: point counts differ");
  Similarity s;
  if (est.empty()) return s;
  const double n = static_cast<double>(est.size());
  Vec3 mu_e = Vec3::Zero(), mu_g = Vec3::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    mu_e += est[i];
    mu_g += gt[i];
  }
  mu_e /= n;
  mu_g /= n;
  Mat3 cov = Mat3::Zero();
  double var_e = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Vec3 de = est[i] - mu_e;
    cov += (gt[i] - mu_g) * de.transpose();
    var_e += de.squaredNorm();
  }
  cov /= n;
  var_e /= n;
  const Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 S = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  s.R = svd.matrixU() * S * svd.matrixV().transpose();
  if (with_scale && var_e > 0.0) s.scale = (svd.singularValues().asDiagonal() * S).trace() / var_e;
  s.t = mu_g - s.scale * s.R * mu_e;
  return s;
}

Similarity alignYaw(const std::vector<Vec3>& est, const std::vector<Vec3>& gt) {
  Similarity out;
  if (est.empty() || est.size() != gt.size()) return out;
  Vec3 mean_e = Vec3::Zero(), mean_g = Vec3::Zero();
  for (std::size_t i = 0; i < est.size(); ++i) {
    mean_e += est[i];
    mean_g += gt[i];
  }
  mean_e /= static_cast<double>(est.size());
  mean_g /= static_cast<double>(gt.size());
  // Minimising sum |g - Rz e|^2 over the yaw: maximise cos * sum(e.g) + sin * sum(e x g)_z.
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const Vec3 e = est[i] - mean_e, g = gt[i] - mean_g;
    dot += e.x() * g.x() + e.y() * g.y();
    cross += e.x() * g.y() - e.y() * g.x();
  }
  out.R = Eigen::AngleAxisd(std::atan2(cross, dot), Vec3::UnitZ()).toRotationMatrix();
  out.t = mean_g - out.R * mean_e;
  return out;
}

}  // namespace liosam::eval
