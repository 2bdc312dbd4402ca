#include "liosam/graph/tilt_factor.hpp"

#include <cmath>
#include <stdexcept>

#include "liosam/core/so3.hpp"

namespace liosam::graph {

TiltFactor::TiltFactor(const Vec3& up_in_body, double sigma) {
  if (!up_in_body.allFinite() || up_in_body.norm() < 1e-9 || !(sigma > 0.0) || !std::isfinite(sigma)) {
    throw std::invalid_argument("graph: tilt factor needs a finite up direction and sigma > 0");
  }
  const Vec3 u = up_in_body.normalized();
  // Any axis not parallel to u gives the first basis vector.
  const Vec3 seed = std::abs(u.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = u.cross(seed).normalized();
  const Vec3 b2 = u.cross(b1);
  basis_.row(0) = b1.transpose() / sigma;
  basis_.row(1) = b2.transpose() / sigma;
}

bool TiltFactor::Evaluate(double const* const* parameters, double* residuals,
                          double** jacobians) const {
  const Quat q = Eigen::Map<const Quat>(parameters[0] + 3).normalized();
  const Vec3 g = q.conjugate() * Vec3::UnitZ();
  Eigen::Map<Eigen::Vector2d> r(residuals);
  r = basis_ * g;
  if (jacobians && jacobians[0]) {
    Eigen::Map<Eigen::Matrix<double, 2, 7, Eigen::RowMajor>> J(jacobians[0]);
    J.setZero();
    J.block<2, 3>(0, 3) = basis_ * so3::hat(g);
  }
  return true;
}

}  // namespace liosam::graph
