#pragma once
// Casts one lidar sweep into the world. Every ray leaves from the lidar pose at its own firing
// time, so the cloud carries the real motion distortion; each ray's noise comes from a key
// (seed, scan, ring, column), so the result does not depend on threading.
#include <cstdint>

#include "liosam/core/types.hpp"
#include "liosam/sim/lidar_model.hpp"
#include "liosam/sim/trajectory_model.hpp"
#include "liosam/sim/world.hpp"

namespace liosam::sim {

struct ScanOptions {
  std::uint64_t seed = 1;
  bool with_ring_time = true;  // false: points carry no ring/time (XYZI clouds)
  bool noise = true;           // false: exact ranges, no spurious returns
  bool parallel = true;        // TBB over columns (same output either way)
};

/// The sweep that starts at `t_start` (its stamp); points in the lidar frame at their own
/// firing times, time relative to the stamp, ring = beam index. Misses and ranges outside
/// [min_range, max_range] are dropped. Velodyne-style models store points column by column,
/// Ouster-style ones ring by ring.
LidarScan simulateScan(const World& world, const TrajectoryModel& trajectory,
                       const Pose& T_imu_lidar, const LidarModel& model, double t_start,
                       std::uint64_t scan_index, const ScanOptions& options = {});

}  // namespace liosam::sim
