#pragma once
// What remains of the states that left the sliding window: a Gaussian prior on the oldest
// kept state (pose[7], speed_bias[9]), obtained by linearizing every factor attached to the
// dropped state and taking the Schur complement (marginalization, as in sliding-window
// VIO). With the tangent error d = [p - p0, Log(q0^-1 q), sb - sb0] at the linearization
// point x0, the prior's cost is 1/2 d^T H d + b^T d, written as the residual
//   r = S d + e,  S^T S = H,  S^T e = b.
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>
#include <Eigen/Core>

namespace liosam::odometry {

using Matrix15d = Eigen::Matrix<double, 15, 15>;
using Vector15d = Eigen::Matrix<double, 15, 1>;

struct MarginalPrior {
  double pose0[7] = {0, 0, 0, 0, 0, 0, 1};
  double speed_bias0[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  Matrix15d S = Matrix15d::Zero();
  Vector15d e = Vector15d::Zero();
};

/// A prior with mean (pose, speed_bias) and covariance over the tangent [p, theta, v, ba, bg]
/// (e.g. the start-up prior).
MarginalPrior gaussianPrior(const double* pose, const double* speed_bias, const Matrix15d& covariance);

class MarginalPriorFactor final : public ceres::SizedCostFunction<15, 7, 9> {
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

/// Marginalizes the state (pose0, speed_bias0) out of `factors` (each touching only it and
/// the next state (pose1, speed_bias1)), evaluated at the current values of the blocks.
/// Returns the prior on the next state. Pose blocks use the tangent convention of
/// imu/pose_manifold.hpp (first 6 Jacobian columns).
MarginalPrior marginalize(const std::vector<AttachedFactor>& factors, double* pose0,
                          double* speed_bias0, double* pose1, double* speed_bias1);

}  // namespace liosam::odometry
