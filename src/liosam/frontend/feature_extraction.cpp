#include "liosam/frontend/feature_extraction.hpp"

#include <algorithm>
#include <cstdlib>

#include "liosam/frontend/voxel_downsample.hpp"

namespace liosam::frontend {

FeatureSet extractRingFeatures(const ProjectedScan& scan, const PointCloud& points,
                               const FeatureConfig& config, const SmoothnessParams& smoothness,
                               const SectorParams& sectors) {
  const std::vector<float> curvature = ringCurvature(scan, smoothness);
  const std::vector<std::uint8_t> unreliable = unreliablePoints(scan, smoothness);
  std::vector<std::uint8_t> picked = unreliable;
  std::vector<std::uint8_t> is_edge(scan.points.size(), 0);
  const int w = smoothness.half_window;
  FeatureSet features;
  features.unreliable = static_cast<std::size_t>(std::count(unreliable.begin(), unreliable.end(), 1));

  const auto suppress = [&](int i, int step, int begin, int end) {
    for (int l = 1; l <= w; ++l) {
      const int k = i + step * l;
      if (k < begin || k >= end) break;
      if (std::abs(scan.points[k].column - scan.points[k - step].column) >
          sectors.suppression_max_column_gap) {
        break;
      }
      picked[k] = 1;
    }
  };

  PointCloud plane_candidates;
  plane_candidates.reserve(scan.points.size());
  std::vector<int> order;
  for (int r = 0; r < scan.rows; ++r) {
    const int ring_begin = scan.row_begin[r];
    const int ring_end = scan.row_begin[r + 1];
    const int begin = ring_begin + w;
    const int n = ring_end - w - begin;
    if (n <= 0) continue;
    for (int s = 0; s < sectors.sectors; ++s) {
      const int sp = begin + n * s / sectors.sectors;
      const int ep = begin + n * (s + 1) / sectors.sectors;
      if (sp >= ep) continue;
      order.clear();  // edge candidates, sharpest first
      for (int i = sp; i < ep; ++i) {
        if (curvature[i] > config.edge_threshold && !picked[i]) order.push_back(i);
      }
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return curvature[a] != curvature[b] ? curvature[a] > curvature[b] : a < b;
      });
      int edges = 0;
      for (int i : order) {
        if (edges >= sectors.max_edges_per_sector) break;
        if (picked[i]) continue;
        ++edges;
        is_edge[i] = 1;
        picked[i] = 1;
        features.edges.push_back(points[i]);
        suppress(i, +1, ring_begin, ring_end);
        suppress(i, -1, ring_begin, ring_end);
      }
      for (int i = sp; i < ep; ++i) {
        if (!is_edge[i] && !unreliable[i] && curvature[i] < config.surf_threshold) {
          plane_candidates.push_back(points[i]);
        }
      }
    }
  }
  features.plane_candidates = plane_candidates.size();
  features.planes = voxelDownsample(plane_candidates, config.odometry_surf_leaf);
  return features;
}

}  // namespace liosam::frontend
