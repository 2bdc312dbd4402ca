#pragma once
// Range-image projection of a spinning lidar's scan (LIO-SAM's projectPointCloud +
// cloudExtraction): rows = kept rings, columns = azimuth bins, one point per cell.
//
// Column convention (LIO-SAM's): column = round((atan2(y, x) + pi) / (2 pi) * horizon_scan)
// modulo horizon_scan, so column 0 is centred on the -x axis (behind the sensor), columns
// grow counter-clockwise seen from above, and +x (straight ahead) is the centre of column
// horizon_scan / 2. Cells are centred on multiples of the resolution, where spinning lidars
// (and the simulator) fire, not bounded by them.
// Rows: ring r is kept when r % downsample_rate == 0 and lands in row r / downsample_rate.
// A cell hit by several points keeps the closest one.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"

namespace liosam::frontend {

struct ProjectedPoint {
  Eigen::Vector3f xyz;     // lidar frame at the point's own time (not yet de-skewed)
  float range = 0.f;       // |xyz|, m
  float time = 0.f;        // s after the scan stamp
  std::int32_t column = 0;
};

/// The occupied cells in row-major order: row r holds points [row_begin[r], row_begin[r+1])
/// sorted by column.
struct ProjectedScan {
  int rows = 0;
  int columns = 0;
  std::vector<ProjectedPoint> points;
  std::vector<int> row_begin;  // rows + 1 entries
};

struct ProjectionCounts {
  std::size_t invalid = 0;  // non-finite coordinates, time non-finite or more than 2 scan
                            // periods from the stamp, or ring outside [0, n_scan)
  std::size_t ring_beyond_n_scan = 0;  // of those: ring >= n_scan (N_SCAN smaller than the lidar)
  int highest_ring = -1;
  std::size_t out_of_range = 0;   // outside [min_range, max_range]
  std::size_t skipped_ring = 0;   // ring dropped by downsample_rate
  std::size_t cell_conflicts = 0;  // farther points replaced in an occupied cell
};

/// Column of a point's azimuth (single-precision atan2: ~1e-7 rad, far below a column).
int azimuthColumn(float x, float y, int horizon_scan);

/// A point's time (s after the stamp) is usable when finite and within 2 scan periods.
bool usableTime(float time, double scan_period);

/// Needs lidar.n_scan, horizon_scan, downsample_rate >= 1 (checked by the caller).
ProjectedScan projectToRangeImage(const std::vector<LidarPoint>& points, const LidarConfig& lidar,
                                  ProjectionCounts* counts);

}  // namespace liosam::frontend
