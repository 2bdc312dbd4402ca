#pragma once
// Everything a run writes into its output folder, written as the run goes so that a crash or
// Ctrl-C loses nothing already computed:
//   trajectory_online.tum   IMU (body) pose per processed scan at its header stamp, as
//                           estimated when the scan was processed (what the node publishes)
//   trajectory.tum          the same scans, streamed as they come and, at the end (or on
//                           Ctrl-C), replaced by the graph-corrected poses (loops, GPS)
//   trajectory_kitti.txt    trajectory.tum in KITTI format (+ trajectory_kitti.txt.times)
//   trajectory_lidar.tum    lidar-frame poses (T_world_imu * T_imu_lidar) of trajectory.tum
//   keyframes.tum           keyframe poses (graph estimate)
//   keyframe_clouds.bin     each keyframe's full cloud in its lidar frame, appended as the
//                           keyframe is made (output/keyframe_cloud_file.hpp): the run does
//                           not keep these clouds in memory
//   map_edges.pcd, map_planes.pcd, map_cloud.pcd   keyframe clouds at the graph's poses in
//                           the world frame, voxel-downsampled (at the end and on Ctrl-C)
//   graph.g2o               keyframe pose graph: odometry, loop and GPS factors
//   summary.json            counts, timings, real-time factor, peak memory
// Nothing outside the folder is touched; existing files of these names are replaced.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/output/g2o_file.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::pipeline {

class RunOutputs {
 public:
  /// Creates `dir` if needed; throws std::runtime_error naming it when it cannot be written.
  RunOutputs(const std::string& dir, const Pose& T_imu_lidar);

  void writeScan(const odometry::ScanResult& result);
  /// Appends keyframe `id`'s full cloud (lidar frame) to keyframe_clouds.bin, which
  /// writeMaps reads map_cloud.pcd from.
  void writeKeyframeCloud(int id, double t, const frontend::PointCloud& cloud);
  /// Replaces the streamed trajectory files by `corrected` (atomically, file by file).
  void writeCorrectedTrajectory(const Trajectory& corrected);
  /// Keyframe poses, maps and graph; `poses` are the keyframes' T_world_imu by id. The
  /// full-cloud map is made from keyframe_clouds.bin, the edge and plane maps from `keyframes`.
  void writeMaps(const std::vector<odometry::Keyframe>& keyframes, const std::vector<Pose>& poses,
                 const PoseGraphExport& graph, double map_leaf);
  void writeSummary(const nlohmann::json& summary);
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  Pose T_imu_lidar_;
  TrajectoryWriter online_;
  std::optional<TrajectoryWriter> tum_, kitti_, lidar_tum_;
  KeyframeCloudWriter clouds_;
};

}  // namespace liosam::pipeline
