#pragma once
// The whole estimator behind one door, shared by the offline `liosam run` and the ROS1 node:
// measurements go in as they arrive (any interleaving), results come out of process() at
// defined points of the stream, so the same input gives the same output whether it comes
// from a bag or from live topics.
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"

namespace liosam::pipeline {

class LioSamSystem {
 public:
  explicit LioSamSystem(const Config& config);

  void addImu(const ImuSample& sample) { odometry_.addImu(sample); }
  void addScan(const LidarScan& scan) { odometry_.addScan(scan); }
  /// Results of the scans the IMU now covers, in stream order (all pending when `flush`).
  std::vector<odometry::ScanResult> process(bool flush = false) { return odometry_.process(flush); }

  const Config& config() const { return config_; }
  const std::vector<odometry::Keyframe>& keyframes() const { return odometry_.keyframes(); }
  const odometry::OdometryCounters& counters() const { return odometry_.counters(); }
  const imu::ImuBuffer& imu() const { return odometry_.imu(); }

 private:
  Config config_;
  odometry::LidarInertialOdometry odometry_;
};

}  // namespace liosam::pipeline
