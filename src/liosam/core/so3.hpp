#pragma once
// Rotation group helpers on Eigen types: exp/log maps, hat operator and the right Jacobian,
// in the conventions of Forster et al. (T-RO 2016). All in double.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace liosam::so3 {

/// Skew-symmetric matrix so that hat(a) * b == a.cross(b).
template <typename T>
Eigen::Matrix<T, 3, 3> hat(const Eigen::Matrix<T, 3, 1>& w) {
  Eigen::Matrix<T, 3, 3> m;
  m << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return m;
}

/// Rotation vector -> unit quaternion.
template <typename T>
Eigen::Quaternion<T> exp(const Eigen::Matrix<T, 3, 1>& w) {
  const T theta2 = w.squaredNorm();
  if (theta2 < T(1e-16)) {
    Eigen::Quaternion<T> q(T(1), w.x() / T(2), w.y() / T(2), w.z() / T(2));
    return q.normalized();
  }
  const T theta = std::sqrt(theta2);
  const T s = std::sin(theta / T(2)) / theta;
  return Eigen::Quaternion<T>(std::cos(theta / T(2)), s * w.x(), s * w.y(), s * w.z());
}

/// Unit quaternion -> rotation vector with angle in [0, pi].
template <typename T>
Eigen::Matrix<T, 3, 1> log(const Eigen::Quaternion<T>& q_in) {
  Eigen::Quaternion<T> q = q_in;
  if (q.w() < T(0)) q.coeffs() = -q.coeffs();
  const Eigen::Matrix<T, 3, 1> v = q.vec();
  const T n = v.norm();
  if (n < T(1e-10)) return T(2) * v / q.w();
  const T angle = T(2) * std::atan2(n, q.w());
  return angle * v / n;
}

inline Eigen::Vector3d log(const Eigen::Matrix3d& R) { return log(Eigen::Quaterniond(R)); }

/// Right Jacobian Jr(w): exp(w + dw) ~= exp(w) exp(Jr(w) dw).
inline Eigen::Matrix3d rightJacobian(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const Eigen::Matrix3d W = hat(w);
  if (theta2 < 1e-10) return Eigen::Matrix3d::Identity() - 0.5 * W + W * W / 6.0;
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(theta)) / theta2 * W +
         (theta - std::sin(theta)) / (theta2 * theta) * W * W;
}

/// Inverse of the right Jacobian.
inline Eigen::Matrix3d rightJacobianInverse(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const Eigen::Matrix3d W = hat(w);
  if (theta2 < 1e-10) return Eigen::Matrix3d::Identity() + 0.5 * W + W * W / 12.0;
  const double theta = std::sqrt(theta2);
  return Eigen::Matrix3d::Identity() + 0.5 * W +
         (1.0 / theta2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta))) * W * W;
}

}  // namespace liosam::so3
