#include "liosam/graph/between_factor.hpp"

#include "liosam/core/so3.hpp"

namespace liosam::graph {

void toPoseBlock(const Pose& T, double* block) {
  const Quat q(T.linear());
  Eigen::Map<Vec3> p(block);
  Eigen::Map<Quat> q_out(block + 3);
  p = T.translation();
  q_out = q.normalized();
}

Pose fromPoseBlock(const double* block) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Map<const Vec3>(block);
  T.linear() = Eigen::Map<const Quat>(block + 3).normalized().toRotationMatrix();
  return T;
}

BetweenFactor::BetweenFactor(const Pose& T_i_j, const Matrix6d& information)
    : q_ij_(Quat(T_i_j.linear()).normalized()),
      t_ij_(T_i_j.translation()),
      sqrt_info_(sqrtInformation(information)) {}

Vector6d BetweenFactor::error(const Pose& T_i_j, const Pose& T_world_i, const Pose& T_world_j) {
  Vector6d e;
  e.head<3>() = T_world_i.linear().transpose() * (T_world_j.translation() - T_world_i.translation()) -
                T_i_j.translation();
  e.tail<3>() = so3::log(Mat3(T_i_j.linear().transpose() * T_world_i.linear().transpose() *
                              T_world_j.linear()));
  return e;
}

bool BetweenFactor::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const Eigen::Map<const Vec3> p_i(parameters[0]), p_j(parameters[1]);
  const Quat q_i = Eigen::Map<const Quat>(parameters[0] + 3).normalized();
  const Quat q_j = Eigen::Map<const Quat>(parameters[1] + 3).normalized();
  const Mat3 Rt_i = q_i.toRotationMatrix().transpose();
  const Vec3 d = Rt_i * (p_j - p_i);
  Vector6d e;
  e.head<3>() = d - t_ij_;
  e.tail<3>() = so3::log(Quat(q_ij_.conjugate() * q_i.conjugate() * q_j));
  Eigen::Map<Vector6d> r(residuals);
  r = sqrt_info_ * e;
  if (!jacobians) return true;
  const Mat3 Jr_inv = so3::rightJacobianInverse(e.tail<3>());
  using Jac = Eigen::Matrix<double, 6, 7, Eigen::RowMajor>;
  if (jacobians[0]) {
    Jac J = Jac::Zero();
    J.block<3, 3>(0, 0) = -Rt_i;
    J.block<3, 3>(0, 3) = so3::hat(d);
    J.block<3, 3>(3, 3) = -Jr_inv * q_j.toRotationMatrix().transpose() * q_i.toRotationMatrix();
    Eigen::Map<Jac> out(jacobians[0]);
    out = sqrt_info_ * J;
  }
  if (jacobians[1]) {
    Jac J = Jac::Zero();
    J.block<3, 3>(0, 0) = Rt_i;
    J.block<3, 3>(3, 3) = Jr_inv;
    Eigen::Map<Jac> out(jacobians[1]);
    out = sqrt_info_ * J;
  }
  return true;
}

}  // namespace liosam::graph
