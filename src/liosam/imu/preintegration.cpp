#include "liosam/imu/preintegration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

ImuReading corrected(const ImuReading& r, const ImuBias& b) { return {r.gyro - b.gyr, r.acc - b.acc}; }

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
  extrapolated_ = 0.0;
  steps_ = 0;
  const auto n = static_cast<std::ptrdiff_t>(samples_.size());
  // k: index of the piece [s_k, s_k+1]; -1 before the first sample, n-1 after the last.
  std::ptrdiff_t k =
      std::upper_bound(samples_.begin(), samples_.end(), t0_,
                       [](double t, const ImuSample& x) { return t < x.t; }) -
      samples_.begin() - 1;
  double ta = t0_;
  ImuReading u0 = corrected(readingAt(samples_, k, ta), bias_);
  while (ta < t1_) {
    const double piece_end =
        k + 1 < n ? samples_[k + 1].t : std::numeric_limits<double>::infinity();
    const double tb = std::min(piece_end, t1_);
    if (k < 0 || k >= n - 1) extrapolated_ += tb - ta;
    const int m = std::max(1, static_cast<int>(std::ceil((tb - ta) / options_.max_step)));
    const double h = (tb - ta) / m;
    for (int i = 0; i < m; ++i) {
      const double a = ta + i * h;
      const double b = i + 1 == m ? tb : a + h;
      const ImuReading um = corrected(readingAt(samples_, k, 0.5 * (a + b)), bias_);
      const ImuReading u1 = corrected(readingAt(samples_, k, b), bias_);
      step(u0, um, u1, b - a);
      u0 = u1;
    }
    ta = tb;
    ++k;
  }
  computeSqrtInformation();
}

void Preintegration::step(const ImuReading& u0, const ImuReading& um, const ImuReading& u1,
                          double h) {
  const Vec3& w = um.gyro;
  const Vec3& a = um.acc;
  const Mat3 R = delta_.q.toRotationMatrix();
  const Mat3 dR_half = so3::exp(Vec3(0.5 * h * w)).toRotationMatrix();
  const Mat3 dR = so3::exp(Vec3(h * w)).toRotationMatrix();
  const Mat3 R_mid = R * dR_half;
  const Mat3 Ra = R_mid * so3::hat(a);
  const Mat3 Jr_half = so3::rightJacobian(0.5 * h * w);

  // Transition of [dphi, dv, dp] (F) and its coupling to [dba, dbg] (G).
  Mat9 F = Mat9::Identity();
  F.block<3, 3>(0, 0) = dR.transpose();
  F.block<3, 3>(3, 0) = -h * Ra * dR_half.transpose();
  F.block<3, 3>(6, 0) = 0.5 * h * F.block<3, 3>(3, 0);
  F.block<3, 3>(6, 3) = h * Mat3::Identity();
  Mat96 G = Mat96::Zero();
  G.block<3, 3>(0, 3) = -h * so3::rightJacobian(h * w);
  G.block<3, 3>(3, 0) = -h * R_mid;
  G.block<3, 3>(3, 3) = (0.5 * h * h) * Ra * Jr_half;
  G.block<3, 3>(6, 0) = -0.5 * h * h * R_mid;
  G.block<3, 3>(6, 3) = (0.25 * h * h * h) * Ra * Jr_half;

  // Covariance [[P, C], [C^T, B]] -> A Sigma A^T + Q with A = [[F, G], [0, I]].
  const Mat9 P = cov_.topLeftCorner<9, 9>();
  const Mat96 C = cov_.topRightCorner<9, 6>();
  const Mat6 B = cov_.bottomRightCorner<6, 6>();
  const Mat96 FC = F * C;
  const Mat96 GB = G * B;
  Mat9 P_next = F * P * F.transpose() + FC * G.transpose() + G * FC.transpose() +
                GB * G.transpose();
  // White measurement noise enters where the bias does (noise = -bias perturbation).
  const double var_a = noise_.acc * noise_.acc / h;
  const double var_g = noise_.gyr * noise_.gyr / h;
  P_next += var_a * G.leftCols<3>() * G.leftCols<3>().transpose() +
            var_g * G.rightCols<3>() * G.rightCols<3>().transpose();
  cov_.topLeftCorner<9, 9>() = P_next;
  cov_.topRightCorner<9, 6>() = FC + GB;
  cov_.bottomLeftCorner<6, 9>() = cov_.topRightCorner<9, 6>().transpose();
  cov_.block<3, 3>(9, 9).diagonal().array() += noise_.acc_bias * noise_.acc_bias * h;
  cov_.block<3, 3>(12, 12).diagonal().array() += noise_.gyr_bias * noise_.gyr_bias * h;

  jac_ = F * jac_ + G;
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
