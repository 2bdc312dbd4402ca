#include "liosam/imu/imu_factor.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "liosam/core/so3.hpp"

namespace liosam::imu {
namespace {

struct Residual {
  Vec15 r;
  Quat E;  // Exp(r_R)
  Vec3 dv_world, dp_world;  // the bracketed world-frame terms of r_v, r_p
};

Residual evaluate(const Preintegration& pre, const Quat& qi, const Vec3& pi, const Vec3& vi,
                  const ImuBias& bi, const Quat& qj, const Vec3& pj, const Vec3& vj,
                  const ImuBias& bj, const Vec3& g) {
  const double T = pre.dt();
  const Mat3 RiT = qi.toRotationMatrix().transpose();
  Residual out;
  out.E = pre.correctedDeltaR(bi).conjugate() * qi.conjugate() * qj;
  out.dv_world = vj - vi - g * T;
  out.dp_world = pj - pi - vi * T - 0.5 * g * T * T;
  out.r.segment<3>(0) = so3::log(out.E);
  out.r.segment<3>(3) = RiT * out.dv_world - pre.correctedDeltaV(bi);
  out.r.segment<3>(6) = RiT * out.dp_world - pre.correctedDeltaP(bi);
  out.r.segment<3>(9) = bj.acc - bi.acc;
  out.r.segment<3>(12) = bj.gyr - bi.gyr;
  return out;
}

/// The whitened residual and the Jacobians of the four state blocks, for gravity g.
void evaluateFactor(const Preintegration& pre, double const* const* parameters, const Vec3& g,
                    double* residuals, double** jacobians) {
  const NavState si = fromArrays(pre.t0(), parameters[0], parameters[1]);
  const NavState sj = fromArrays(pre.t1(), parameters[2], parameters[3]);
  const Residual res =
      evaluate(pre, si.q, si.p, si.v, si.bias, sj.q, sj.p, sj.v, sj.bias, g);
  const Mat15& S = pre.sqrtInformation();
  Eigen::Map<Vec15> residual(residuals);
  residual = S * res.r;
  if (!jacobians) return;

  const double T = pre.dt();
  const Mat3 Ri = si.q.toRotationMatrix();
  const Mat3 RiT = Ri.transpose();
  const Mat3 Rj = sj.q.toRotationMatrix();
  const Vec3 r_R = res.r.segment<3>(0);
  const Mat3 Jr_inv = so3::rightJacobianInverse(r_R);

  // Rows 9..14 of every raw Jacobian are zero or +-I on the bias columns, so only the
  // rows 0..8 (J9) are formed and whitened: S J = S[:, 0:9] J9 (+- S[:, 9:15]).
  const auto S9 = S.leftCols<9>();
  if (jacobians[0]) {
    Eigen::Matrix<double, 9, 7> J9 = Eigen::Matrix<double, 9, 7>::Zero();
    J9.block<3, 3>(0, 3) = -Jr_inv * Rj.transpose() * Ri;
    J9.block<3, 3>(3, 3) = so3::hat(Vec3(RiT * res.dv_world));
    J9.block<3, 3>(6, 0) = -RiT;
    J9.block<3, 3>(6, 3) = so3::hat(Vec3(RiT * res.dp_world));
    Eigen::Map<Eigen::Matrix<double, 15, 7, Eigen::RowMajor>> out(jacobians[0]);
    out = S9 * J9;
  }
  if (jacobians[1]) {
    const Vec3 phi = pre.dR_dbg() * (si.bias.gyr - pre.linearizationBias().gyr);
    Eigen::Matrix<double, 9, 9> J9 = Eigen::Matrix<double, 9, 9>::Zero();
    J9.block<3, 3>(0, 6) = -Jr_inv * res.E.toRotationMatrix().transpose() *
                           so3::rightJacobian(phi) * pre.dR_dbg();
    J9.block<3, 3>(3, 0) = -RiT;
    J9.block<3, 3>(3, 3) = -pre.dV_dba();
    J9.block<3, 3>(3, 6) = -pre.dV_dbg();
    J9.block<3, 3>(6, 0) = -T * RiT;
    J9.block<3, 3>(6, 3) = -pre.dP_dba();
    J9.block<3, 3>(6, 6) = -pre.dP_dbg();
    Eigen::Map<Eigen::Matrix<double, 15, 9, Eigen::RowMajor>> out(jacobians[1]);
    out = S9 * J9;
    out.rightCols<6>() -= S.rightCols<6>();  // r_ba, r_bg w.r.t. ba_i, bg_i: -I
  }
  if (jacobians[2]) {
    Eigen::Matrix<double, 9, 7> J9 = Eigen::Matrix<double, 9, 7>::Zero();
    J9.block<3, 3>(0, 3) = Jr_inv;
    J9.block<3, 3>(6, 0) = RiT;
    Eigen::Map<Eigen::Matrix<double, 15, 7, Eigen::RowMajor>> out(jacobians[2]);
    out = S9 * J9;
  }
  if (jacobians[3]) {
    Eigen::Map<Eigen::Matrix<double, 15, 9, Eigen::RowMajor>> out(jacobians[3]);
    out.leftCols<3>() = S.middleCols<3>(3) * RiT;  // r_v w.r.t. v_j
    out.rightCols<6>() = S.rightCols<6>();           // r_ba, r_bg w.r.t. ba_j, bg_j: +I
  }
}

}  // namespace

Vec15 imuResidual(const Preintegration& pre, const NavState& i, const NavState& j,
                  const Vec3& gravity) {
  return evaluate(pre, i.q.normalized(), i.p, i.v, i.bias, j.q.normalized(), j.p, j.v, j.bias,
                  gravity)
      .r;
}

ImuFactor::ImuFactor(std::shared_ptr<const Preintegration> preintegration, const Vec3& gravity)
    : preintegration_(std::move(preintegration)), gravity_(gravity) {
  if (!preintegration_ || !(preintegration_->dt() > 0.0)) {
    const double t0 = preintegration_ ? preintegration_->t0() : 0.0;
    const double t1 = preintegration_ ? preintegration_->t1() : 0.0;
    throw std::invalid_argument(
        fmt::format("IMU factor [{:.6f}, {:.6f}]: empty preintegration window", t0, t1));
  }
}

bool ImuFactor::Evaluate(double const* const* parameters, double* residuals,
                         double** jacobians) const {
  evaluateFactor(*preintegration_, parameters, gravity_, residuals, jacobians);
  return true;
}

ImuTiltFactor::ImuTiltFactor(std::shared_ptr<const Preintegration> preintegration, const Vec3& g0)
    : factor_(std::move(preintegration), g0) {}

bool ImuTiltFactor::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const Preintegration& pre = factor_.preintegration();
  const bool tilt_jacobian = jacobians && jacobians[4];
  Mat32 dg_dtilt;
  const Vec3 g = gravityFromTilt(parameters[4], factor_.gravity(), tilt_jacobian ? &dg_dtilt : nullptr);
  evaluateFactor(pre, parameters, g, residuals, jacobians);
  if (tilt_jacobian) {
    // r_v and r_p hold -g T and -g T^2 / 2 rotated by R_i^T.
    const double T = pre.dt();
    const Mat3 RiT = fromArrays(pre.t0(), parameters[0], parameters[1]).q.toRotationMatrix().transpose();
    Eigen::Matrix<double, 6, 3> dr_dg;
    dr_dg.topRows<3>() = -T * RiT;
    dr_dg.bottomRows<3>() = -0.5 * T * T * RiT;
    Eigen::Map<Eigen::Matrix<double, 15, 2, Eigen::RowMajor>> out(jacobians[4]);
    out = pre.sqrtInformation().middleCols<6>(3) * (dr_dg * dg_dtilt);
  }
  return true;
}

}  // namespace liosam::imu
