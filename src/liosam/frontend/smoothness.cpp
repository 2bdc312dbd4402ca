#include "liosam/frontend/smoothness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace liosam::frontend {

std::vector<float> ringCurvature(const ProjectedScan& scan, const SmoothnessParams& params) {
  const int w = params.half_window;
  std::vector<float> curvature(scan.points.size(), -1.f);
  for (int r = 0; r < scan.rows; ++r) {
    const int begin = scan.row_begin[r];
    const int end = scan.row_begin[r + 1];
    for (int i = begin + w; i < end - w; ++i) {
      double sum = -2.0 * w * scan.points[i].range;
      for (int j = 1; j <= w; ++j) {
        sum += static_cast<double>(scan.points[i - j].range) + scan.points[i + j].range;
      }
      curvature[i] = static_cast<float>(sum * sum);
    }
  }
  return curvature;
}

std::vector<std::uint8_t> unreliablePoints(const ProjectedScan& scan,
                                           const SmoothnessParams& params) {
  const int w = params.half_window;
  std::vector<std::uint8_t> bad(scan.points.size(), 0);
  const auto& pts = scan.points;
  const auto mark = [&](int from, int to, int begin, int end) {  // inclusive, clipped to ring
    for (int k = std::max(from, begin); k <= std::min(to, end - 1); ++k) bad[k] = 1;
  };
  for (int r = 0; r < scan.rows; ++r) {
    const int begin = scan.row_begin[r];
    const int end = scan.row_begin[r + 1];
    mark(begin, begin + w - 1, begin, end);
    mark(end - w, end - 1, begin, end);
    for (int i = begin; i + 1 < end; ++i) {
      if (std::abs(pts[i + 1].column - pts[i].column) >= params.occlusion_max_column_gap) continue;
      const float near_to_far = pts[i].range - pts[i + 1].range;
      if (near_to_far > params.occlusion_depth) {
        mark(i - w, i, begin, end);
      } else if (-near_to_far > params.occlusion_depth) {
        mark(i + 1, i + 1 + w, begin, end);
      }
    }
    for (int i = begin + 1; i + 1 < end; ++i) {
      const float limit = params.parallel_ratio * pts[i].range;
      if (std::abs(pts[i - 1].range - pts[i].range) > limit &&
          std::abs(pts[i + 1].range - pts[i].range) > limit) {
        bad[i] = 1;
      }
    }
  }
  return bad;
}

}  // namespace liosam::frontend
