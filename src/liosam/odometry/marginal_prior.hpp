#pragma once
// What remains of the states that left the sliding window: a Gaussian prior on the oldest
// kept state (pose[7], speed_bias[9]) and the window's gravity tilt[2] (imu/gravity_tilt.hpp),
// obtained by linearizing every factor attached to the dropped state and taking the Schur
// complement (marginalization, as in sliding-window VIO). With the tangent error
// d = [p - p0, Log(q0^-1 q), sb - sb0, tilt - tilt0] at the linearization point x0, the
// prior's cost is 1/2 d^T H d + b^T d, written as the residual
//   r = S d + e,  S^T S = H,  S^T e = b.
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

namespace liosam::odometry {

using Matrix15d = Eigen::Matrix<double, 15, 15>;
using Vector15d = Eigen::Matrix<double, 15, 1>;
using Matrix17d = Eigen::Matrix<double, 17, 17>;
using Vector17d = Eigen::Matrix<double, 17, 1>;

struct MarginalPrior {
  double pose0[7] = {0, 0, 0, 0, 0, 0, 1};
  double speed_bias0[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  double tilt0[2] = {0, 0};
  Matrix17d S = Matrix17d::Zero();
  Vector17d e = Vector17d::Zero();
};

/// A prior with mean (pose, speed_bias, tilt) and covariance over the tangent
/// [p, theta, v, ba, bg] (15) and an independent standard deviation of each tilt component
/// (e.g. the start-up prior).
MarginalPrior gaussianPrior(const double* pose, const double* speed_bias, const double* tilt,
                            const Matrix15d& covariance, double tilt_sigma);

class MarginalPriorFactor final : public ceres::SizedCostFunction<17, 7, 9, 2> {
 public:
  explicit MarginalPriorFactor(const MarginalPrior& prior) : prior_(prior) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  MarginalPrior prior_;
};

/// One factor attached to the state being dropped, with its parameter blocks.
struct AttachedFactor {
  const ceres::CostFunction* cost = nullptr;
  std::vector<double*> blocks;
};

/// Marginalizes the state (pose0, speed_bias0) out of `factors` (each touching only it, the
/// next state (pose1, speed_bias1) and the tilt), evaluated at the current values of the
/// blocks. Returns the prior on the next state and the tilt. Pose blocks use the tangent
/// convention of imu/pose_manifold.hpp (first 6 Jacobian columns).
MarginalPrior marginalize(const std::vector<AttachedFactor>& factors, double* pose0,
                          double* speed_bias0, double* pose1, double* speed_bias1, double* tilt);

}  // namespace liosam::odometry
