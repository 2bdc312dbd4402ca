#include "liosam/odometry/sliding_window.hpp"

#include <chrono>
#include <cmath>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include "liosam/imu/pose_manifold.hpp"

namespace liosam::odometry {

SlidingWindow::SlidingWindow(const WindowParams& params, const Vec3& gravity,
                             const Pose& T_imu_lidar)
    : params_(params), gravity_(gravity), T_imu_lidar_(T_imu_lidar) {}

imu::NavState SlidingWindow::state(const Node& node) const {
  return imu::fromArrays(node.t, node.pose, node.speed_bias);
}

imu::NavState SlidingWindow::newest() const { return state(nodes_.back()); }

void SlidingWindow::reset(const imu::NavState& x0, const Matrix15d& prior_covariance,
                          const std::optional<LidarMeasurement>& lidar) {
  nodes_.clear();
  Node& node = nodes_.emplace_back();
  node.t = x0.t;
  imu::toArrays(x0, node.pose, node.speed_bias);
  if (lidar)
    node.lidar_factor = std::make_unique<LidarPoseFactor>(lidar->T_world_lidar, lidar->information, T_imu_lidar_);
  prior_factor_ = std::make_unique<MarginalPriorFactor>(
      gaussianPrior(node.pose, node.speed_bias, tilt_, prior_covariance, params_.tilt_sigma));
}

void SlidingWindow::add(const imu::NavState& predicted,
                        std::shared_ptr<imu::Preintegration> preintegration,
                        const std::optional<LidarMeasurement>& lidar) {
  Node& node = nodes_.emplace_back();
  node.t = predicted.t;
  imu::toArrays(predicted, node.pose, node.speed_bias);
  node.imu_factor = std::make_unique<imu::ImuTiltFactor>(preintegration, gravity_);
  node.preintegration = std::move(preintegration);
  if (lidar)
    node.lidar_factor = std::make_unique<LidarPoseFactor>(lidar->T_world_lidar, lidar->information, T_imu_lidar_);
}

SolveReport SlidingWindow::solve() {
  const auto start = std::chrono::steady_clock::now();
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  imu::PoseManifold manifold;
  problem.AddParameterBlock(tilt_, 2);
  if (!params_.estimate_tilt) problem.SetParameterBlockConstant(tilt_);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    Node& n = nodes_[k];
    problem.AddParameterBlock(n.pose, 7, &manifold);
    problem.AddParameterBlock(n.speed_bias, 9);
    if (k == 0) problem.AddResidualBlock(prior_factor_.get(), nullptr, n.pose, n.speed_bias, tilt_);
    if (n.lidar_factor) problem.AddResidualBlock(n.lidar_factor.get(), nullptr, n.pose);
    if (k > 0) {
      Node& prev = nodes_[k - 1];
      problem.AddResidualBlock(n.imu_factor.get(), nullptr, prev.pose, prev.speed_bias, n.pose,
                               n.speed_bias, tilt_);
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = params_.max_iterations;
  options.num_threads = 1;
  // The IMU prediction starts the solve next to the optimum: begin with (almost) undamped
  // Gauss-Newton steps. Ceres' default radius (1e4) damped them so much that 9 of 10 solves
  // stopped at the iteration limit (sliding_window_benchmark: 9.3 -> 2.3 iterations).
  options.initial_trust_region_radius = 1e8;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  SolveReport report;
  report.iterations = static_cast<int>(summary.iterations.size());
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  report.usable = summary.IsSolutionUsable() && std::isfinite(summary.final_cost);

  for (std::size_t k = 1; k < nodes_.size(); ++k) {
    const imu::ImuBias bias = state(nodes_[k - 1]).bias;
    if (nodes_[k].preintegration->needsRepropagation(bias))
      nodes_[k].preintegration->repropagate(bias);
  }
  while (static_cast<int>(nodes_.size()) > params_.size) marginalizeOldest();
  report.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

void SlidingWindow::marginalizeOldest() {
  Node& old = nodes_[0];
  Node& next = nodes_[1];
  std::vector<AttachedFactor> attached;
  attached.push_back({prior_factor_.get(), {old.pose, old.speed_bias, tilt_}});
  if (old.lidar_factor) attached.push_back({old.lidar_factor.get(), {old.pose}});
  attached.push_back(
      {next.imu_factor.get(), {old.pose, old.speed_bias, next.pose, next.speed_bias, tilt_}});
  prior_factor_ = std::make_unique<MarginalPriorFactor>(
      marginalize(attached, old.pose, old.speed_bias, next.pose, next.speed_bias, tilt_));
  next.imu_factor.reset();
  next.preintegration.reset();
  nodes_.pop_front();
}

}  // namespace liosam::odometry
