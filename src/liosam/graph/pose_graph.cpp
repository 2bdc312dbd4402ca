#include "liosam/graph/pose_graph.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <ceres/solver.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/between_factor.hpp"
#include "liosam/graph/tilt_factor.hpp"
#include "liosam/imu/prior_factors.hpp"

namespace liosam::graph {

PoseGraph::PoseGraph(const PoseGraphParams& params)
    : params_(params), gps_loss_(std::make_unique<ceres::HuberLoss>(params.gps_huber)) {
  ceres::Problem::Options options;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(options);
}

PoseGraph::~PoseGraph() = default;

double* PoseGraph::block(int node) {
  if (node < 0 || node >= size()) {
    throw std::out_of_range("PoseGraph: no node " + std::to_string(node));
  }
  return nodes_[static_cast<std::size_t>(node)].data();
}

int PoseGraph::addNode(const Pose& T_world_imu) {
  Block& b = nodes_.emplace_back();
  toPoseBlock(T_world_imu, b.data());
  problem_->AddParameterBlock(b.data(), 7, &pose_manifold_);
  if (nodes_.size() == 1) {
    Matrix6d cov = Matrix6d::Zero();
    cov.diagonal() << Vec3::Constant(params_.prior_sigma_position * params_.prior_sigma_position),
        Vec3::Constant(params_.prior_sigma_rotation * params_.prior_sigma_rotation);
    problem_->AddResidualBlock(
        new imu::PosePriorFactor(Quat(T_world_imu.linear()), T_world_imu.translation(), cov),
        nullptr, b.data());
  }
  return size() - 1;
}

void PoseGraph::addOdometry(int from, int to, const Pose& T_from_to, const Matrix6d& information) {
  double* const a = block(from);  // before the factor: an unknown node throws, nothing leaks
  double* const b = block(to);
  problem_->AddResidualBlock(new BetweenFactor(T_from_to, information), nullptr, a, b);
  edges_.push_back({EdgeKind::Odometry, from, to, T_from_to, information});
}

void PoseGraph::addLoop(int from, int to, const Pose& T_from_to, const Matrix6d& information) {
  double* const a = block(from);
  double* const b = block(to);
  auto* factor = new BetweenFactor(T_from_to, information);  // validates the information
  const Mat3 position_cov = information.inverse().topLeftCorner<3, 3>();
  const double rms_sigma = std::sqrt(std::max(position_cov.trace() / 3.0, 1e-12));
  losses_.push_back(std::make_unique<ceres::CauchyLoss>(params_.loop_cauchy_metres / rms_sigma));
  problem_->AddResidualBlock(factor, losses_.back().get(), a, b);
  edges_.push_back({EdgeKind::Loop, from, to, T_from_to, information});
}

void PoseGraph::addTilt(int node, const Vec3& up_in_body, double sigma) {
  double* const pose = block(node);
  problem_->AddResidualBlock(new TiltFactor(up_in_body, sigma), nullptr, pose);
}

void PoseGraph::initializeGpsAlignment(const GpsAlignment& alignment) {
  if (gps_aligned_) throw std::logic_error("PoseGraph: GPS alignment already initialized");
  alignment_ = {alignment.yaw, alignment.translation.x(), alignment.translation.y(),
                alignment.translation.z()};
  if (!params_.use_gps_elevation) {
    alignment_manifold_ = std::make_unique<ceres::SubsetManifold>(4, std::vector<int>{3});
    problem_->AddParameterBlock(alignment_.data(), 4, alignment_manifold_.get());
  } else {
    problem_->AddParameterBlock(alignment_.data(), 4);
  }
  gps_aligned_ = true;
}

void PoseGraph::addGps(int node, const Vec3& p_enu, const Mat3& covariance) {
  if (!gps_aligned_) throw std::logic_error("PoseGraph: GPS factor before the alignment");
  double* const pose = block(node);
  auto* factor = new GpsFactor(p_enu, covariance, params_.use_gps_elevation);
  problem_->AddResidualBlock(factor, gps_loss_.get(), pose, alignment_.data());
  gps_.push_back({node, p_enu, covariance});
}

SolveReport PoseGraph::optimize() {
  SolveReport report;
  if (nodes_.empty()) return report;
  const std::deque<Block> before = nodes_;
  ceres::Solver::Options options;
  // Ceres' default SuiteSparse (CHOLMOD): ~25 ms per iteration at 5000 nodes (graph_benchmark);
  // Eigen's sparse Cholesky is 1.6x slower, CXSparse the same.
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.num_threads = params_.num_threads;
  options.max_num_iterations = params_.max_iterations;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem_.get(), &summary);
  report.usable = summary.IsSolutionUsable();
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  report.initial_cost = summary.initial_cost;
  report.final_cost = summary.final_cost;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    Eigen::Map<Quat> q(nodes_[i].data() + 3);
    q.normalize();
    const Pose a = fromPoseBlock(before[i].data()), b = fromPoseBlock(nodes_[i].data());
    report.max_translation_change =
        std::max(report.max_translation_change, (a.translation() - b.translation()).norm());
    report.max_rotation_change = std::max(
        report.max_rotation_change, so3::log(Mat3(a.linear().transpose() * b.linear())).norm());
  }
  return report;
}

Pose PoseGraph::pose(int node) const {
  if (node < 0 || node >= size()) {
    throw std::out_of_range("PoseGraph: no node " + std::to_string(node));
  }
  return fromPoseBlock(nodes_[static_cast<std::size_t>(node)].data());
}

std::vector<Pose> PoseGraph::poses() const {
  std::vector<Pose> out;
  out.reserve(nodes_.size());
  for (const Block& b : nodes_) out.push_back(fromPoseBlock(b.data()));
  return out;
}

GpsAlignment PoseGraph::gpsAlignment() const {
  return {alignment_[0], Vec3(alignment_[1], alignment_[2], alignment_[3])};
}

}  // namespace liosam::graph
