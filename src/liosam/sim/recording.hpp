#pragma once
// Writes a whole scenario to a directory, streaming as it generates (nothing but the current
// scan is held in memory):
//   <name>.bag        points_raw (PointCloud2), imu_raw (Imu), gps/fix (NavSatFix) and
//                     odometry/gps (Odometry, local ENU) in ROS1 format
//   groundtruth.tum   T_world_imu at 100 Hz (world = ENU at the GPS origin)
//   calibration.yaml  lio_sam: T_imu_lidar {rotation (row-major), translation}
//   params.yaml       lio_sam: topics, lidar, IMU noise, gravity and the extrinsic as
//                     LIO-SAM's extrinsicRot / extrinsicRPY / extrinsicTrans
#include <cstdint>
#include <string>

#include "liosam/sim/scenario.hpp"

namespace liosam::sim {

struct RecordingSummary {
  std::string bag_path;
  std::uint64_t scans = 0, imu_samples = 0, gps_fixes = 0, ground_truth_poses = 0;
  std::uint64_t points = 0;
  std::uint64_t bag_bytes = 0;
  double duration = 0.0;      // s of recording
  double wall_seconds = 0.0;  // generation time
};

/// The params.yaml text for a scenario (see the header comment of liosam/core/config.hpp
/// for the extrinsic mapping).
std::string paramsYaml(const Scenario& scenario);
/// The calibration.yaml text.
std::string calibrationYaml(const Scenario& scenario);

/// Generates everything into `out_dir` (created if missing); logs progress every ~10 % and a
/// summary. Throws std::runtime_error naming the path on an I/O failure.
RecordingSummary simulateToDirectory(const Scenario& scenario, const std::string& out_dir);

}  // namespace liosam::sim
