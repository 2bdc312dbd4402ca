#pragma once
// What the node reads at start-up.
//   The estimator's Config: from the file `~config_file` when that private parameter is set,
//   else from the parameter server under `lio_sam/` (as LIO-SAM's nodes read it, e.g. after
//   `rosparam load config/params.yaml`), through the same parseConfig as `liosam run`.
//   Frames and map display: LIO-SAM's own keys under `lio_sam/` (which parseConfig ignores):
//     lidarFrame (lidar_link), baselinkFrame (base_link), odometryFrame (odom), mapFrame (map),
//     globalMapVisualizationSearchRadius (1000 m), globalMapVisualizationPoseDensity (10 m),
//     globalMapVisualizationLeafSize (1 m), savePCD (false), savePCDDirectory (relative to
//     $HOME, as in LIO-SAM).
//   The node's own private parameters (~): see NodeParams.
#include <string>

#include <ros/node_handle.h>

#include "liosam/core/config.hpp"

namespace liosam::node {

struct NodeParams {
  std::string lidar_frame = "lidar_link";
  std::string base_frame = "base_link";  // the IMU (body) frame of the estimator
  std::string odom_frame = "odom";
  std::string map_frame = "map";
  double global_map_radius = 1000.0;  // m
  double global_map_density = 10.0;   // m, keyframe thinning
  double global_map_leaf = 1.0;       // m
  bool save_on_exit = false;          // savePCD: save_map into save_directory at shutdown
  std::string save_directory;         // $HOME + savePCDDirectory ("" when unset)

  std::string trajectory_file;  // ~trajectory_file: TUM line per processed scan ("" = none)
  std::string summary_file;     // ~summary_file: JSON counters and lag at shutdown
  int max_queued_scans = 3;     // ~max_queued_scans: scans waiting before the oldest is dropped
  double max_imu_hold = 1.0;    // ~max_imu_hold: s an IMU sample waits for a later scan (MeasurementGate)
  double gps_reorder_window = 0.02;  // ~gps_reorder_window: s of stamp time an IMU sample waits
                                     // for fixes stamped before it (MeasurementGate)
  double local_map_period = 1.0;    // ~local_map_period: wall s between local-map messages
  double global_map_period = 5.0;   // ~global_map_period: wall s between global-map messages
};

struct NodeSetup {
  Config config;
  NodeParams params;
};

/// Throws ConfigError with a one-line message (file/key) for an unusable configuration, or
/// when neither `~config_file` nor parameters under `lio_sam/` exist.
NodeSetup readNodeSetup(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

}  // namespace liosam::node
