#include "liosam/imu/preintegration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "liosam/core/so3.hpp"

namespace liosam::imu {
namespace {

using Mat9 = Eigen::Matrix<double, 9, 9>;
using Mat96 = Eigen::Matrix<double, 9, 6>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// One step's transition of the error state [dphi, dv, dp] (F) and its coupling to the bias
/// error [dba, dbg] (G), in 3x3 blocks (w, a: bias-corrected rate and force at the step's
/// middle, R_mid = DR Exp(w h/2)):
///   F = [[Phi, 0, 0], [Fv, I, 0], [Fv h/2, h I, I]]      Phi = Exp(w h)^T,
///                                                         Fv = -h R_mid [a]x Exp(w h/2)^T
///   G = [[0, Gg_phi], [Ga_v, Gg_v], [Ga_v h/2, Gg_p]]     Ga_v = -h R_mid,
///        Gg_phi = -h Jr(w h), Gg_v = h^2/2 R_mid [a]x Jr(w h/2), Gg_p = h/2 Gg_v
/// The same recurrence gives the bias Jacobians: J' = F J + G.
struct StepTransition {
  double h = 0.0;
  Mat3 Phi, Fv, Ga_v, Gg_phi, Gg_v, Gg_p;

  template <int N>
  Eigen::Matrix<double, 9, N> timesF(const Eigen::Matrix<double, 9, N>& X) const {
    Eigen::Matrix<double, 9, N> Y;
    const auto Xphi = X.template topRows<3>();
    const auto Xv = X.template middleRows<3>(3);
    Y.template topRows<3>() = Phi * Xphi;
    Y.template middleRows<3>(3) = Fv * Xphi + Xv;
    Y.template bottomRows<3>() = (0.5 * h) * (Fv * Xphi) + h * Xv + X.template bottomRows<3>();
    return Y;
  }
  template <int N>
  Eigen::Matrix<double, 9, N> timesG(const Eigen::Matrix<double, 6, N>& X) const {
    Eigen::Matrix<double, 9, N> Y;
    const auto Xa = X.template topRows<3>();
    const auto Xg = X.template bottomRows<3>();
    const Eigen::Matrix<double, 3, N> GaXa = Ga_v * Xa;
    Y.template topRows<3>() = Gg_phi * Xg;
    Y.template middleRows<3>(3) = GaXa + Gg_v * Xg;
    Y.template bottomRows<3>() = (0.5 * h) * GaXa + Gg_p * Xg;
    return Y;
  }
};

/// Keeps the samples the signal needs around [t0, t1]: two beyond each end for the cubic.
void trimTo(std::vector<ImuSample>& s, double t0, double t1) {
  const auto first_after_t0 =
      std::upper_bound(s.begin(), s.end(), t0, [](double t, const ImuSample& x) { return t < x.t; });
  const auto first_at_or_after_t1 =
      std::lower_bound(s.begin(), s.end(), t1, [](const ImuSample& x, double t) { return x.t < t; });
  const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, (first_after_t0 - s.begin()) - 3);
  const std::ptrdiff_t hi =
      std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(s.size()),
                               (first_at_or_after_t1 - s.begin()) + 3);
  s = std::vector<ImuSample>(s.begin() + lo, s.begin() + hi);
}

}  // namespace

Preintegration::Preintegration(std::vector<ImuSample> samples, double t0, double t1,
                               const ImuBias& linearization_bias, const ImuNoise& noise,
                               const PreintegrationOptions& options)
    : samples_(std::move(samples)),
      t0_(t0),
      t1_(t1),
      bias_(linearization_bias),
      noise_(clampNoise(noise)),
      options_(options) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || t1 < t0) {
    throw std::invalid_argument(
        fmt::format("IMU preintegration: invalid interval [{:.6f}, {:.6f}]", t0, t1));
  }
  if (!(options.max_step > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "IMU preintegration [{:.6f}, {:.6f}]: max_step must be > 0", t0, t1));
  }
  const std::size_t before = samples_.size();
  dropped_ = keepIncreasing(samples_);
  if (dropped_ > 0) {
    spdlog::warn("IMU preintegration [{:.6f}, {:.6f}]: dropped {} of {} samples "
                 "(duplicate, out of order or not finite)", t0, t1, dropped_, before);
  }
  if (samples_.empty()) {
    throw std::invalid_argument(
        fmt::format("IMU preintegration [{:.6f}, {:.6f}]: no usable IMU sample", t0, t1));
  }
  trimTo(samples_, t0, t1);
  integrate();
  if (extrapolated_ > 0.0) {
    spdlog::warn("IMU preintegration [{:.6f}, {:.6f}]: {:.4f} s not covered by IMU samples "
                 "(samples span [{:.6f}, {:.6f}]); nearest sample held", t0, t1, extrapolated_,
                 samples_.front().t, samples_.back().t);
  }
}

void Preintegration::integrate() {
  delta_ = ImuDelta{};
  jac_.setZero();
  cov_.setZero();
  steps_ = 0;
  extrapolated_ = walkSteps(samples_, t0_, t1_, bias_, options_.max_step,
                            [this](const ImuStep& s) { step(s.u0, s.um, s.u1, s.h); });
  computeSqrtInformation();
}

void Preintegration::step(const ImuReading& u0, const ImuReading& um, const ImuReading& u1,
                          double h) {
  const Vec3& w = um.gyro;
  const Vec3& a = um.acc;
  const Mat3 dR_half = so3::exp(Vec3(0.5 * h * w)).toRotationMatrix();
  const Mat3 R_mid = delta_.q.toRotationMatrix() * dR_half;
  const Mat3 Ra_Jr = R_mid * so3::hat(a) * so3::rightJacobian(0.5 * h * w);
  StepTransition A;
  A.h = h;
  A.Phi = so3::exp(Vec3(h * w)).toRotationMatrix().transpose();
  A.Fv = -h * R_mid * so3::hat(a) * dR_half.transpose();
  A.Ga_v = -h * R_mid;
  A.Gg_phi = -h * so3::rightJacobian(h * w);
  A.Gg_v = (0.5 * h * h) * Ra_Jr;
  A.Gg_p = (0.25 * h * h * h) * Ra_Jr;

  // Covariance [[P, C], [C^T, B]] -> A Sigma A^T + Q with A = [[F, G], [0, I]]:
  //   P' = F P F^T + (F C) G^T + G (F C)^T + G (B + N) G^T,  C' = F C + G B,
  // where N is the white measurement noise (it enters where the bias does).
  const Mat9 P = cov_.topLeftCorner<9, 9>();
  const Mat96 C = cov_.topRightCorner<9, 6>();
  const Mat6 B = cov_.bottomRightCorner<6, 6>();
  Mat6 B_plus_N = B;
  B_plus_N.diagonal().head<3>().array() += noise_.acc * noise_.acc / h;
  B_plus_N.diagonal().tail<3>().array() += noise_.gyr * noise_.gyr / h;
  const Mat96 FC = A.timesF<6>(C);
  const Mat9 G_FCt = A.timesG<9>(FC.transpose());
  const Mat96 G_BN = A.timesG<6>(B_plus_N);
  Mat9 P_next = A.timesF<9>(A.timesF<9>(P).transpose()) + G_FCt + G_FCt.transpose() +
                A.timesG<9>(G_BN.transpose());
  cov_.topLeftCorner<9, 9>() = 0.5 * (P_next + P_next.transpose());
  cov_.topRightCorner<9, 6>() = FC + A.timesG<6>(B);
  cov_.bottomLeftCorner<6, 9>() = cov_.topRightCorner<9, 6>().transpose();
  cov_.block<3, 3>(9, 9).diagonal().array() += noise_.acc_bias * noise_.acc_bias * h;
  cov_.block<3, 3>(12, 12).diagonal().array() += noise_.gyr_bias * noise_.gyr_bias * h;

  jac_ = A.timesF<6>(jac_) + A.timesG<6>(Mat6::Identity());
  delta_ = rk4Step(delta_, u0, um, u1, h);
  ++steps_;
}

void Preintegration::computeSqrtInformation() {
  Mat15 S = 0.5 * (cov_ + cov_.transpose());
  Eigen::LLT<Mat15> llt(S);
  if (llt.info() != Eigen::Success) {
    // Only for a degenerate (zero-length) window: regularize so the factor stays finite.
    const double jitter = std::max(1e-18, 1e-12 * S.diagonal().maxCoeff());
    S.diagonal().array() += jitter;
    llt.compute(S);
  }
  sqrt_info_ = llt.matrixL().solve(Mat15::Identity());
}

Quat Preintegration::correctedDeltaR(const ImuBias& b) const {
  return (delta_.q * so3::exp(Vec3(dR_dbg() * (b.gyr - bias_.gyr)))).normalized();
}

Vec3 Preintegration::correctedDeltaV(const ImuBias& b) const {
  return delta_.v + dV_dba() * (b.acc - bias_.acc) + dV_dbg() * (b.gyr - bias_.gyr);
}

Vec3 Preintegration::correctedDeltaP(const ImuBias& b) const {
  return delta_.p + dP_dba() * (b.acc - bias_.acc) + dP_dbg() * (b.gyr - bias_.gyr);
}

NavState Preintegration::predict(const NavState& s0, const Vec3& gravity) const {
  const double T = dt();
  const Mat3 R0 = s0.q.toRotationMatrix();
  NavState s1 = s0;
  s1.t = t1_;
  s1.q = (s0.q * correctedDeltaR(s0.bias)).normalized();
  s1.v = s0.v + gravity * T + R0 * correctedDeltaV(s0.bias);
  s1.p = s0.p + s0.v * T + 0.5 * gravity * T * T + R0 * correctedDeltaP(s0.bias);
  return s1;
}

bool Preintegration::needsRepropagation(const ImuBias& b) const {
  return (b.acc - bias_.acc).norm() > options_.repropagate_acc_bias ||
         (b.gyr - bias_.gyr).norm() > options_.repropagate_gyr_bias;
}

void Preintegration::repropagate(const ImuBias& b) {
  bias_ = b;
  integrate();
}

}  // namespace liosam::imu
