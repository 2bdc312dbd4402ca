#pragma once
// IMU preintegration between two times t0 < t1 after Forster et al. (T-RO 2016).
//
// Increments, in the IMU frame at t0, with the linearization bias b removed from the samples:
//   DR = R_0^T R_1,  Dv = R_0^T (v_1 - v_0 - g dt),  Dp = R_0^T (p_1 - p_0 - v_0 dt - g dt^2/2).
// The mean is integrated with RK4 on a polynomial through the raw samples (imu_signal.hpp);
// the window ends t0, t1 need not fall on samples (the signal is interpolated there).
//
// Error state and covariance order (15): [dphi, dv, dp, dba, dbg], with DR_true =
// DR Exp(dphi). The covariance is propagated with the first-order midpoint model per step
// of length d (w = gyro - bg and a = acc - ba at the step's middle, R_mid = DR Exp(w d/2)):
//   discrete white noise variance density^2 / d for gyro and accel, bias random walk
//   variance density^2 * d. The bias Jacobians follow the same recurrence, so
//   DR(b) ~= DR Exp(dR_dbg (bg - bg_lin)),  Dv(b) ~= Dv + dV_dba dba + dV_dbg dbg, same for p.
//
// Re-propagation: when the bias moves from the linearization point by more than
// `repropagate_acc_bias` (m/s^2) or `repropagate_gyr_bias` (rad/s) (VINS-Mono's 0.1 / 0.01),
// the first-order correction is no longer trusted: call repropagate(new_bias), which
// re-integrates the stored samples. It is not done inside factor evaluation (const, may run
// in parallel); the estimator calls it between solves.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "liosam/imu/imu_noise.hpp"
#include "liosam/imu/imu_signal.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu {

using Mat15 = Eigen::Matrix<double, 15, 15>;
using Vec15 = Eigen::Matrix<double, 15, 1>;

struct PreintegrationOptions {
  double repropagate_acc_bias = 0.1;   // m/s^2
  double repropagate_gyr_bias = 0.01;  // rad/s
  /// Longer sample intervals (gaps) are split into steps of at most this length (s, > 0).
  double max_step = 0.02;
};

class Preintegration {
 public:
  /// `samples`: raw samples in time order around [t0, t1] (e.g.
  /// ImuBuffer::samplesCovering); a sample not later than the last kept one (duplicate or
  /// out of order) or with a non-finite value is dropped and counted (one warning). Throws std::invalid_argument
  /// naming the times when t1 < t0, max_step <= 0 or no usable sample is left.
  Preintegration(std::vector<ImuSample> samples, double t0, double t1,
                 const ImuBias& linearization_bias, const ImuNoise& noise,
                 const PreintegrationOptions& options = {});

  double t0() const { return t0_; }
  double t1() const { return t1_; }
  double dt() const { return t1_ - t0_; }
  const ImuBias& linearizationBias() const { return bias_; }
  const ImuNoise& noise() const { return noise_; }

  const Quat& deltaR() const { return delta_.q; }
  const Vec3& deltaV() const { return delta_.v; }
  const Vec3& deltaP() const { return delta_.p; }

  // Bias Jacobians at the linearization bias.
  Mat3 dR_dbg() const { return jac_.block<3, 3>(0, 3); }
  Mat3 dV_dba() const { return jac_.block<3, 3>(3, 0); }
  Mat3 dV_dbg() const { return jac_.block<3, 3>(3, 3); }
  Mat3 dP_dba() const { return jac_.block<3, 3>(6, 0); }
  Mat3 dP_dbg() const { return jac_.block<3, 3>(6, 3); }
  /// All of them: rows [dphi, dv, dp], columns [ba, bg].
  const Eigen::Matrix<double, 9, 6>& biasJacobian() const { return jac_; }

  const Mat15& covariance() const { return cov_; }
  /// S with S^T S = covariance^-1 (lower triangular); whitened residual = S r.
  const Mat15& sqrtInformation() const { return sqrt_info_; }

  // First-order corrections of the increments to another bias.
  Quat correctedDeltaR(const ImuBias& b) const;
  Vec3 correctedDeltaV(const ImuBias& b) const;
  Vec3 correctedDeltaP(const ImuBias& b) const;

  /// The state at t1 predicted from the state at t0 (its bias, first-order corrected).
  NavState predict(const NavState& s0, const Vec3& gravity) const;

  bool needsRepropagation(const ImuBias& b) const;
  /// Re-integrates with `b` as the new linearization bias.
  void repropagate(const ImuBias& b);

  /// Samples dropped as duplicate / out of order / non-finite.
  std::size_t droppedSamples() const { return dropped_; }
  /// Seconds of [t0, t1] not covered by samples (the nearest sample was held).
  double extrapolatedTime() const { return extrapolated_; }
  /// Number of integration steps of the last integration.
  std::size_t steps() const { return steps_; }

 private:
  void integrate();
  void step(const ImuReading& u0, const ImuReading& um, const ImuReading& u1, double h);
  void computeSqrtInformation();

  std::vector<ImuSample> samples_;
  double t0_, t1_;
  ImuBias bias_;
  ImuNoise noise_;
  PreintegrationOptions options_;
  ImuDelta delta_;
  Eigen::Matrix<double, 9, 6> jac_;
  Mat15 cov_;
  Mat15 sqrt_info_;
  std::size_t dropped_ = 0;
  double extrapolated_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace liosam::imu
