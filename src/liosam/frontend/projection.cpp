#include "liosam/frontend/projection.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace liosam::frontend {

int azimuthColumn(float x, float y, int horizon_scan) {
  const double fraction = (static_cast<double>(std::atan2(y, x)) + M_PI) / (2.0 * M_PI);
  const int column = static_cast<int>(std::lround(fraction * horizon_scan));
  return column >= horizon_scan ? column - horizon_scan : std::max(column, 0);
}

bool usableTime(float time, double scan_period) {
  return std::isfinite(time) && std::abs(static_cast<double>(time)) <= 2.0 * scan_period;
}

ProjectedScan projectToRangeImage(const std::vector<LidarPoint>& points, const LidarConfig& lidar,
                                  ProjectionCounts* counts) {
  ProjectedScan scan;
  const int k = lidar.downsample_rate;
  scan.rows = (lidar.n_scan + k - 1) / k;
  scan.columns = lidar.horizon_scan;
  const std::size_t n_cells = static_cast<std::size_t>(scan.rows) * scan.columns;
  std::vector<int> cell_point(n_cells, -1);
  const auto rangeOf = [&](const LidarPoint& p) {
    return std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
  };

  // The cell of each point (or why it has none) in parallel, the part that costs (atan2);
  // then the counts and the nearest point per cell in sequence, as before.
  enum : int { kInvalid = -1, kOutOfRange = -2, kSkippedRing = -3 };
  std::vector<int> point_cell(points.size());
  std::vector<double> point_range(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 2048),
                    [&](const tbb::blocked_range<std::size_t>& block) {
    for (std::size_t i = block.begin(); i < block.end(); ++i) {
      const LidarPoint& p = points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
          !usableTime(p.time, lidar.scan_period) || p.ring < 0 || p.ring >= lidar.n_scan) {
        point_cell[i] = kInvalid;
        continue;
      }
      point_range[i] = rangeOf(p);
      if (point_range[i] < lidar.min_range || point_range[i] > lidar.max_range) {
        point_cell[i] = kOutOfRange;
      } else if (p.ring % k != 0) {
        point_cell[i] = kSkippedRing;
      } else {
        point_cell[i] = (p.ring / k) * scan.columns + azimuthColumn(p.x, p.y, scan.columns);
      }
    }
  });
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int cell = point_cell[i];
    if (cell == kInvalid) {
      ++counts->invalid;
      if (points[i].ring >= lidar.n_scan) {
        ++counts->ring_beyond_n_scan;
        counts->highest_ring = std::max(counts->highest_ring, points[i].ring);
      }
      continue;
    }
    if (cell == kOutOfRange) {
      ++counts->out_of_range;
      continue;
    }
    if (cell == kSkippedRing) {
      ++counts->skipped_ring;
      continue;
    }
    if (cell_point[cell] >= 0) {
      ++counts->cell_conflicts;
      if (!(point_range[i] < point_range[cell_point[cell]])) continue;
    }
    cell_point[cell] = static_cast<int>(i);
  }

  scan.points.reserve(n_cells - static_cast<std::size_t>(
                                     std::count(cell_point.begin(), cell_point.end(), -1)));
  scan.row_begin.reserve(scan.rows + 1);
  for (int r = 0; r < scan.rows; ++r) {
    scan.row_begin.push_back(static_cast<int>(scan.points.size()));
    for (int c = 0; c < scan.columns; ++c) {
      const std::size_t cell = static_cast<std::size_t>(r) * scan.columns + c;
      const int i = cell_point[cell];
      if (i < 0) continue;
      const LidarPoint& p = points[i];
      scan.points.push_back(
          {Eigen::Vector3f(p.x, p.y, p.z), static_cast<float>(point_range[i]), p.time, c});
    }
  }
  scan.row_begin.push_back(static_cast<int>(scan.points.size()));
  return scan;
}

}  // namespace liosam::frontend
