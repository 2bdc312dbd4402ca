#pragma once
// Everything a run writes into its output folder, written as the run goes so that a crash or
// Ctrl-C loses nothing already computed:
//   trajectory.tum          IMU (body) pose per processed scan, at the scan's header stamp
//   trajectory_kitti.txt    the same in KITTI format (+ trajectory_kitti.txt.times)
//   trajectory_lidar.tum    lidar-frame poses (T_world_imu * T_imu_lidar)
//   keyframes.tum           keyframe poses (re-written when poses are corrected)
//   map_edges.pcd, map_planes.pcd, map_cloud.pcd   keyframe clouds in the world frame,
//                           voxel-downsampled (written at the end and on interruption)
//   graph.g2o               keyframe pose graph
//   summary.json            counts, timings, real-time factor, peak memory
// Nothing outside the folder is touched; existing files of these names are replaced.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::pipeline {

class RunOutputs {
 public:
  /// Creates `dir` if needed; throws std::runtime_error naming it when it cannot be written.
  RunOutputs(const std::string& dir, const Pose& T_imu_lidar);

  void writeScan(const odometry::ScanResult& result);
  /// Keyframe poses, maps and graph from the current keyframes.
  void writeMaps(const std::vector<odometry::Keyframe>& keyframes, double map_leaf);
  void writeSummary(const nlohmann::json& summary);
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  Pose T_imu_lidar_;
  TrajectoryWriter tum_;
  TrajectoryWriter kitti_;
  TrajectoryWriter lidar_tum_;
};

}  // namespace liosam::pipeline
