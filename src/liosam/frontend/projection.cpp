#include "liosam/frontend/projection.hpp"

#include <algorithm>
#include <cmath>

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

  for (std::size_t i = 0; i < points.size(); ++i) {
    const LidarPoint& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        !usableTime(p.time, lidar.scan_period) || p.ring < 0 || p.ring >= lidar.n_scan) {
      ++counts->invalid;
      if (p.ring >= lidar.n_scan) {
        ++counts->ring_beyond_n_scan;
        counts->highest_ring = std::max(counts->highest_ring, p.ring);
      }
      continue;
    }
    const double range = rangeOf(p);
    if (range < lidar.min_range || range > lidar.max_range) {
      ++counts->out_of_range;
      continue;
    }
    if (p.ring % k != 0) {
      ++counts->skipped_ring;
      continue;
    }
    const std::size_t cell = static_cast<std::size_t>(p.ring / k) * scan.columns +
                             azimuthColumn(p.x, p.y, scan.columns);
    if (cell_point[cell] >= 0) {
      ++counts->cell_conflicts;
      if (!(range < rangeOf(points[cell_point[cell]]))) continue;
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
          {Eigen::Vector3f(p.x, p.y, p.z), static_cast<float>(rangeOf(p)), p.time, c});
    }
  }
  scan.row_begin.push_back(static_cast<int>(scan.points.size()));
  return scan;
}

}  // namespace liosam::frontend
