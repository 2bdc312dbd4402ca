#pragma once
// Test support: LidarInertialOdometry on a simulated scenario generated in memory (no bag),
// with the truth it is compared to.
#include <functional>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::odometry::test {

struct SimRunScan {
  ScanResult result;
  Pose truth = Pose::Identity();  // T_world_imu at result.state.t
  Vec3 true_velocity = Vec3::Zero();
  imu::ImuBias true_bias;  // the simulator's bias at result.state.t
};

struct SimRun {
  sim::Scenario scenario;
  Config config;
  std::vector<SimRunScan> scans;
  OdometryCounters counters;
  /// Largest position error (m) after aligning the first scan's pose with the truth.
  double maxPositionError() const;
};

/// Runs the scenario's IMU samples and scans through a fresh odometry, in stamp order;
/// scans for which `drop_scan(seconds since the start)` is true are not recorded (outages).
/// `configure` may change the scenario's config first.
SimRun runScenario(const sim::ScenarioOptions& options,
                   const std::function<bool(double)>& drop_scan = {},
                   const std::function<void(Config&)>& configure = {});

}  // namespace liosam::odometry::test
