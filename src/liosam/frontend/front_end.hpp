#pragma once
// The lidar front end: one raw LidarScan -> de-skewed edge and planar features.
//
//   1. infer `ring` / `time` when the cloud lacks them (ring_time_inference.hpp); a time
//      field without a single usable value counts as missing;
//   2. project to the N_SCAN x Horizon_SCAN range image (projection.hpp) — spinning lidars;
//      Livox clouds keep every point inside [min_range, max_range]. Points with non-finite
//      coordinates, a time that is non-finite or more than 2 scan periods from the stamp,
//      or a ring outside [0, N_SCAN) are dropped and counted;
//   3. de-skew every kept point into the lidar frame at the scan END (deskew.hpp), with
//      the IMU-propagated trajectory, else the constant-velocity fallback, else not at all;
//   4. features: LOAM smoothness on the rings (feature_extraction.hpp), or k-nearest-
//      neighbour shape for Livox clouds and for clouds without beam structure
//      (neighbourhood_features.hpp).
// Steps 1, 2 and the choice of ring features need no motion (prepareScan), steps 3 and 4
// do (completeScan); processScan does both.
// Everything is deterministic: the same input gives bit-identical output.
#include <optional>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"
#include "liosam/frontend/deskew.hpp"
#include "liosam/frontend/feature_extraction.hpp"
#include "liosam/frontend/point_cloud.hpp"
#include "liosam/frontend/projection.hpp"

namespace liosam::frontend {

/// All clouds in the lidar frame at the scan-end time.
struct Features {
  PointCloud edges;
  PointCloud planes;  // voxel-downsampled (FeatureConfig::odometry_surf_leaf)
  PointCloud cloud;   // every de-skewed point kept (one per range-image cell), for the map
};

enum class DeskewSource { ImuTrajectory, ConstantVelocity, None };

struct FrontEndStats {
  std::size_t input_points = 0;
  std::size_t invalid_points = 0;   // non-finite coordinates/time, time far off, bad ring
  std::size_t out_of_range = 0;
  std::size_t skipped_ring = 0;     // dropped by downsample_rate
  std::size_t cell_conflicts = 0;   // points that lost their range-image cell to a closer one
  std::size_t kept_points = 0;
  bool rings_inferred = false;
  bool times_inferred = false;
  bool firing_order = false;        // times inferred from the point order
  bool ring_free_features = false;  // neighbourhood features instead of ring smoothness
  DeskewSource deskew = DeskewSource::None;
  std::size_t unreliable_points = 0;
  std::size_t plane_candidates = 0;
  std::size_t edges = 0;
  std::size_t planes = 0;
  double inference_ms = 0.0;   // ring/time inference
  double projection_ms = 0.0;
  double deskew_ms = 0.0;
  double features_ms = 0.0;
};

struct FrontEndResult {
  Features features;
  FrontEndStats stats;
  double scan_start_time = 0.0;  // absolute s, time of the earliest kept point
  double scan_end_time = 0.0;    // absolute s, time of the latest kept point: frame of the clouds
};

/// How far (s) the IMU trajectory may fall short of the scan at either end and still be
/// used (extended at the end segments' rate); beyond it the fallback takes over.
inline constexpr double kMaxTrajectoryExtrapolation = 0.005;

/// The front end's part that needs no motion estimate: steps 1 and 2 and, for ring
/// features, the choice of edge and plane points (step 4 without coordinates). A pure
/// function of the scan and the configuration, so an offline run prepares the next scans on
/// another thread while the estimator works on the current one, with the same result.
struct PreparedScan {
  double stamp = 0.0;
  /// When the IMU must reach before the scan can be processed: the stamp plus the latest
  /// usable point time of a cloud with times, else the stamp plus the scan period.
  double sweep_end = 0.0;
  ProjectedScan projected;
  std::optional<RingFeatureChoice> ring_features;  // absent: neighbourhood features
  FrontEndStats stats;  // counts and times of the steps done so far
  double prepare_ms = 0.0;  // wall time of prepareScan
};

/// Throws std::invalid_argument, naming the scan time, for an unusable LidarConfig (N_SCAN
/// outside [1, 1024], Horizon_SCAN outside [1, 65536], downsampleRate < 1, scan period <= 0,
/// bad range limits) or rings beyond N_SCAN on more than 1 % of the points.
PreparedScan prepareScan(const LidarScan& scan, const Config& config);

/// Steps 3 and 4 on a prepared scan. `imu_poses` are T_world_imu covering the scan (may be
/// empty); `fallback` as for processScan. Throws std::invalid_argument for a non-finite
/// extrinsic.
FrontEndResult completeScan(const PreparedScan& prepared, const Trajectory& imu_poses,
                            const Pose& T_imu_lidar, const Config& config,
                            const std::optional<ConstantVelocity>& fallback);

/// prepareScan, then completeScan.
/// `imu_poses` are T_world_imu covering the scan (may be empty); `fallback` is the body
/// twist from the previous two scan poses (see constantVelocityFromPoses). Throws
/// std::invalid_argument, naming the scan time, for an unusable LidarConfig (N_SCAN outside
/// [1, 1024], Horizon_SCAN outside [1, 65536], downsampleRate < 1, scan period <= 0, bad
/// range limits) or a non-finite extrinsic. Bad points are dropped and counted.
FrontEndResult processScan(const LidarScan& scan, const Trajectory& imu_poses,
                           const Pose& T_imu_lidar, const Config& config,
                           const std::optional<ConstantVelocity>& fallback);

}  // namespace liosam::frontend
