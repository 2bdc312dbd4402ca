#pragma once
// The keyframe pose graph (paper Sec. III-A/D/E), in Ceres: one pose node per keyframe
// (T_world_imu, parameter block layout of imu/pose_manifold.hpp), a prior on the first node,
// relative-pose factors for lidar odometry (plain least squares) and loop closures (Cauchy
// kernel), unary tilt factors holding each keyframe's roll and pitch near the odometry's
// gravity-referenced estimate (tilt_factor.hpp), and unary GPS position factors (Huber
// kernel) through the estimated GPS-to-map alignment (gps_factor.hpp).
//
// optimize() solves the whole graph; deciding when to call it (only when a loop or GPS
// factor was added: a new node placed by its odometry factor alone already is the optimum)
// is global_graph.hpp's job. Deterministic: single fixed thread count, no time limits.
#include <array>
#include <deque>
#include <memory>
#include <vector>

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include "liosam/graph/gps_factor.hpp"
#include "liosam/graph/information.hpp"
#include "liosam/imu/pose_manifold.hpp"

namespace liosam::graph {

struct PoseGraphParams {
  int num_threads = 1;
  int max_iterations = 30;
  double prior_sigma_position = 1e-3;  // m, prior on the first node
  double prior_sigma_rotation = 1e-4;  // rad
  double gps_huber = 3.0;  // whitened GPS residual (sigmas) beyond which Huber grows linearly
  /// Loop factors: Cauchy kernel whose scale, in whitened units, is loop_cauchy_metres
  /// divided by the factor's rms position sigma, so a loop starts to be discounted when it
  /// disagrees with the rest of the graph by about this many metres, whatever its covariance.
  double loop_cauchy_metres = 0.5;
  bool use_gps_elevation = false;  // 3-D GPS residuals and estimated tz; else 2-D, tz fixed
};

enum class EdgeKind { Odometry, Loop };

struct PoseEdge {
  EdgeKind kind = EdgeKind::Odometry;
  int from = 0, to = 0;
  Pose T_from_to = Pose::Identity();
  Matrix6d information = Matrix6d::Identity();  // tangent of between_factor.hpp
};

struct GpsMeasurement {
  int node = 0;
  Vec3 p_enu = Vec3::Zero();
  Mat3 covariance = Mat3::Identity();
};

struct SolveReport {
  bool usable = false;  // Ceres returned a usable solution
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  double max_translation_change = 0.0;  // m, largest node move in this solve
  double max_rotation_change = 0.0;     // rad
};

class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphParams& params = {});
  ~PoseGraph();
  PoseGraph(const PoseGraph&) = delete;
  PoseGraph& operator=(const PoseGraph&) = delete;

  /// Adds a node at this initial pose and returns its index; the first node gets the prior.
  int addNode(const Pose& T_world_imu);
  /// Relative-pose factors; `information` is clamped by the caller (positive definite).
  /// Both throw std::out_of_range for an unknown node.
  void addOdometry(int from, int to, const Pose& T_from_to, const Matrix6d& information);
  void addLoop(int from, int to, const Pose& T_from_to, const Matrix6d& information);
  /// A tilt factor on `node` (tilt_factor.hpp; throws std::out_of_range for an unknown node).
  void addTilt(int node, const Vec3& up_in_body, double sigma);

  bool hasGpsAlignment() const { return gps_aligned_; }
  /// Adds the alignment block at this initial value (throws std::logic_error if present).
  void initializeGpsAlignment(const GpsAlignment& alignment);
  /// A GPS factor on `node`; requires the alignment (std::logic_error otherwise).
  void addGps(int node, const Vec3& p_enu, const Mat3& covariance);

  /// Solves the whole graph from the current estimate.
  SolveReport optimize();

  int size() const { return static_cast<int>(nodes_.size()); }
  Pose pose(int node) const;
  std::vector<Pose> poses() const;
  GpsAlignment gpsAlignment() const;
  const std::vector<PoseEdge>& edges() const { return edges_; }
  const std::vector<GpsMeasurement>& gpsMeasurements() const { return gps_; }
  const PoseGraphParams& params() const { return params_; }

 private:
  using Block = std::array<double, 7>;
  double* block(int node);

  PoseGraphParams params_;
  imu::PoseManifold pose_manifold_;
  std::unique_ptr<ceres::Manifold> alignment_manifold_;
  std::unique_ptr<ceres::LossFunction> gps_loss_;
  std::vector<std::unique_ptr<ceres::LossFunction>> losses_;  // one per loop factor
  std::deque<Block> nodes_;  // deque: blocks never move, Ceres keeps pointers to them
  std::array<double, 4> alignment_{};
  std::vector<PoseEdge> edges_;
  std::vector<GpsMeasurement> gps_;
  bool gps_aligned_ = false;
  std::unique_ptr<ceres::Problem> problem_;  // last member: destroyed first
};

}  // namespace liosam::graph
