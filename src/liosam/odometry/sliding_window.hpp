#pragma once
// The tightly-coupled estimator (paper Sec. III-B/C, in one graph): the states of the most
// recent scans, x_k = [T_world_imu, v, b_a, b_g], linked by IMU preintegration factors (which
// carry the bias random walk) and each held by its scan's lidar pose factor; the states that
// leave the window are marginalized into a prior on the oldest kept state. Gravity in the
// map frame can be estimated with them (WindowParams::estimate_tilt), as a tilt shared by the
// IMU factors (imu/gravity_tilt.hpp): a still start cannot tell a horizontal accelerometer
// bias from a tilt, and the map keeps the level it started with, so once turns separate the
// two, gravity has to move instead of the map. Solved with Ceres after every scan, so
// velocity and both biases (and gravity's direction) are estimated from the lidar.
#include <deque>
#include <memory>
#include <optional>

#include "liosam/imu/imu_factor.hpp"
#include "liosam/imu/nav_state.hpp"
#include "liosam/imu/preintegration.hpp"
#include "liosam/odometry/lidar_pose_factor.hpp"
#include "liosam/odometry/marginal_prior.hpp"

namespace liosam::odometry {

struct WindowParams {
  int size = 10;             // states kept (MappingConfig::window_size)
  int max_iterations = 10;   // Levenberg-Marquardt iterations per solve
  double tilt_sigma = 0.01;  // rad, prior on gravity's tilt at a reset (0.1 m/s^2 of bias / g)
  bool estimate_tilt = false;  // false: gravity stays the configured vector (tilt held at 0)
};

/// A registered scan: T_world_lidar and its information (tangent [dp world, dtheta lidar]).
struct LidarMeasurement {
  Pose T_world_lidar = Pose::Identity();
  Matrix6d information = Matrix6d::Identity();
};

struct SolveReport {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool usable = false;  // converged or stopped at a finite cost
  double ms = 0.0;
};

class SlidingWindow {
 public:
  SlidingWindow(const WindowParams& params, const Vec3& gravity, const Pose& T_imu_lidar);

  /// Starts over with one state and a Gaussian prior (covariance over [p, theta, v, ba, bg];
  /// gravity's tilt keeps its estimate, with WindowParams::tilt_sigma).
  void reset(const imu::NavState& x0, const Matrix15d& prior_covariance,
             const std::optional<LidarMeasurement>& lidar = std::nullopt);
  /// Appends a state (initial value `predicted`) linked to the newest one by `preintegration`
  /// (from the newest state's time to predicted.t), held by `lidar` when given.
  void add(const imu::NavState& predicted, std::shared_ptr<imu::Preintegration> preintegration,
           const std::optional<LidarMeasurement>& lidar);
  /// Optimizes the window, re-propagates preintegrations whose bias moved far, then
  /// marginalizes the oldest states beyond the window size.
  SolveReport solve();

  bool empty() const { return nodes_.empty(); }
  int size() const { return static_cast<int>(nodes_.size()); }
  imu::NavState newest() const;
  /// Gravity in the map frame, as estimated.
  Vec3 gravity() const { return imu::gravityFromTilt(tilt_, gravity_); }

 private:
  struct Node {
    double t = 0.0;
    double pose[7];
    double speed_bias[9];
    std::shared_ptr<imu::Preintegration> preintegration;  // from the previous node
    std::unique_ptr<imu::ImuTiltFactor> imu_factor;       // from the previous node
    std::unique_ptr<LidarPoseFactor> lidar_factor;
  };
  void marginalizeOldest();
  imu::NavState state(const Node& node) const;

  WindowParams params_;
  Vec3 gravity_;            // the configured gravity, g0 of the tilt
  double tilt_[2] = {0.0, 0.0};
  Pose T_imu_lidar_;
  std::deque<Node> nodes_;  // deque: element addresses (parameter blocks) stay valid
  std::unique_ptr<MarginalPriorFactor> prior_factor_;
};

}  // namespace liosam::odometry
