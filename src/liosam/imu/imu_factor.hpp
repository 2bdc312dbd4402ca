#pragma once
// The IMU factor between two states i, j (parameter blocks pose_i[7], speed_bias_i[9],
// pose_j[7], speed_bias_j[9]; layout in nav_state.hpp, manifold in pose_manifold.hpp).
//
// Residual (15) in the order of the preintegration covariance:
//   r_R  = Log( DR(b_i)^T R_i^T R_j )
//   r_v  = R_i^T (v_j - v_i - g dt) - Dv(b_i)
//   r_p  = R_i^T (p_j - p_i - v_i dt - g dt^2/2) - Dp(b_i)
//   r_ba = ba_j - ba_i,   r_bg = bg_j - bg_i        (the bias random walk over dt)
// with D*(b_i) the first-order bias-corrected increments, whitened by the 15x15
// preintegrated covariance. Analytic Jacobians; pose blocks in the tangent convention of
// pose_manifold.hpp (7th column zero). The factor already contains the bias random walk:
// do not add a BiasRandomWalkFactor on the same pair of states.
//
// The factor reads the Preintegration it is given at every evaluation; the owner may
// repropagate() it between solves (never during one).
#include <memory>

#include <ceres/sized_cost_function.h>

#include "liosam/imu/gravity_tilt.hpp"
#include "liosam/imu/preintegration.hpp"

namespace liosam::imu {

/// The unwhitened residual above for two states.
Vec15 imuResidual(const Preintegration& preintegration, const NavState& i, const NavState& j,
                  const Vec3& gravity);

class ImuFactor final : public ceres::SizedCostFunction<15, 7, 9, 7, 9> {
 public:
  /// Throws std::invalid_argument naming the times when the window has no length.
  ImuFactor(std::shared_ptr<const Preintegration> preintegration, const Vec3& gravity);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  const Preintegration& preintegration() const { return *preintegration_; }
  const Vec3& gravity() const { return gravity_; }

 private:
  std::shared_ptr<const Preintegration> preintegration_;
  Vec3 gravity_;
};

/// The same factor with gravity estimated: a fifth parameter block tilt[2] gives
/// g = gravityFromTilt(tilt, g0) (gravity_tilt.hpp), shared by the factors of one window.
class ImuTiltFactor final : public ceres::SizedCostFunction<15, 7, 9, 7, 9, 2> {
 public:
  ImuTiltFactor(std::shared_ptr<const Preintegration> preintegration, const Vec3& g0);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  const Preintegration& preintegration() const { return factor_.preintegration(); }

 private:
  ImuFactor factor_;  // the factor at g0: holds (and checked) the preintegration and g0
};

}  // namespace liosam::imu
