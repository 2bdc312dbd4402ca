#pragma once
// Run configuration. Read from a YAML file in LIO-SAM's own format (top-level key `lio_sam:`
// with the original key names), so an existing params.yaml works unchanged; keys of ours
// extend it under the same map. See config/params.yaml for every key and its meaning.
//
// Extrinsic convention: one transform, T_imu_lidar, maps points from the lidar frame into
// the IMU (body) frame: p_imu = R_imu_lidar * p_lidar + t_imu_lidar. LIO-SAM's keys map onto
// it as the original code uses them (see docs/extrinsics.md):
//   extrinsicRot   = R_lidar_imu (rotates IMU measurements into the lidar frame)
//   extrinsicTrans = position of the IMU origin in lidar-aligned axes
//   extrinsicRPY   = R_lidar_imu as seen by the IMU's orientation output
// so R_imu_lidar = extrinsicRot^T and t_imu_lidar = -extrinsicRot^T * extrinsicTrans.
#include <stdexcept>
#include <string>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam {

/// Thrown for a configuration that cannot be used; the message names the file and key.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class LidarType { Velodyne, Ouster, Livox, Hesai };

struct TopicConfig {
  std::string point_cloud = "points_raw";
  std::string imu = "imu_raw";
  std::string gps = "odometry/gps";
};

struct LidarConfig {
  LidarType type = LidarType::Velodyne;
  int n_scan = 16;
  int horizon_scan = 1800;
  int downsample_rate = 1;
  double min_range = 1.0;
  double max_range = 1000.0;
  double scan_period = 0.1;  // s; used when the cloud has no per-point time
};

/// Continuous-time noise densities of the IMU (3DM-GX5-25 defaults).
struct ImuConfig {
  double acc_noise = 3.9939570888238808e-03;     // m/s^2/sqrt(Hz)
  double gyr_noise = 1.5636343949698187e-03;     // rad/s/sqrt(Hz)
  double acc_bias_noise = 6.4356659353532566e-05;  // m/s^3/sqrt(Hz)
  double gyr_bias_noise = 3.5640318696367613e-05;  // rad/s^2/sqrt(Hz)
  double gravity = 9.80511;
  double rate = 200.0;             // Hz, nominal; only used to detect gaps
  bool use_orientation = true;     // use a 9-axis IMU's roll/pitch at start-up when present
  double rpy_weight = 0.01;
  /// Floor applied to a zero noise density (with a warning) so no covariance is singular.
  static constexpr double kNoiseFloor = 1e-6;
};

struct ExtrinsicConfig {
  Pose T_imu_lidar = Pose::Identity();
  /// Right-multiplied onto a 9-axis IMU's reported orientation to express it for the IMU
  /// measurement frame (identity unless LIO-SAM's extrinsicRPY differs from extrinsicRot).
  Mat3 R_orientation_correction = Mat3::Identity();
};

struct FeatureConfig {
  double edge_threshold = 1.0;
  double surf_threshold = 0.1;
  int edge_min_valid = 10;
  int surf_min_valid = 100;
  double odometry_surf_leaf = 0.4;
  double mapping_corner_leaf = 0.2;
  double mapping_surf_leaf = 0.4;
};

struct MappingConfig {
  double keyframe_dist = 1.0;     // m   (surroundingkeyframeAddingDistThreshold)
  double keyframe_angle = 0.2;    // rad (surroundingkeyframeAddingAngleThreshold)
  double keyframe_density = 2.0;  // m   (surroundingKeyframeDensity)
  double search_radius = 50.0;    // m   (surroundingKeyframeSearchRadius)
  int sub_keyframes = 25;         // n most recent keyframes in the local map
  double process_interval = 0.0;  // s   (mappingProcessInterval); 0 = match every scan
  int max_iterations = 30;
  double z_tolerance = 1000.0;
  double rotation_tolerance = 1000.0;
  int window_size = 10;           // states in the tightly-coupled sliding window
  bool estimate_gravity = false;  // gravity's tilt estimated in the window (odometry/sliding_window.hpp)
};

struct LoopConfig {
  bool enable = true;
  bool scan_context = true;
  double frequency = 1.0;
  double search_radius = 15.0;   // m  (historyKeyframeSearchRadius)
  double time_diff = 30.0;       // s  (historyKeyframeSearchTimeDiff)
  int search_num = 12;           // ±m neighbours of the candidate (historyKeyframeSearchNum)
  double fitness_score = 0.3;    // (historyKeyframeFitnessScore)
};

struct GpsConfig {
  bool enable = true;
  bool use_elevation = false;
  double cov_threshold = 2.0;    // m^2, largest usable fix covariance
  double pose_cov_threshold = 25.0;  // m^2, add a fix only when the estimate is less sure
  bool use_imu_heading_initialization = false;
};

struct OutputConfig {
  double map_leaf = 0.2;  // m, leaf of the saved global map
  bool save_keyframe_clouds = true;
};

struct Config {
  std::string source;  // file it was read from, for messages
  TopicConfig topics;
  LidarConfig lidar;
  ImuConfig imu;
  ExtrinsicConfig extrinsic;
  FeatureConfig features;
  MappingConfig mapping;
  LoopConfig loop;
  GpsConfig gps;
  OutputConfig output;
};

/// Reads a config file. Unknown keys produce a warning naming them (returned in `warnings`
/// and logged); wrong types or impossible values throw ConfigError naming file and key.
Config loadConfig(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// The same from YAML text; `source` names it in messages.
Config parseConfig(const std::string& yaml_text, const std::string& source,
                   std::vector<std::string>* warnings = nullptr);

std::string toString(LidarType type);

}  // namespace liosam
