#include "liosam/frontend/feature_extraction.hpp"

#include <algorithm>
#include <cstdlib>

#include "liosam/frontend/voxel_downsample.hpp"

namespace liosam::frontend {

RingFeatureChoice chooseRingFeatures(const ProjectedScan& scan, const FeatureConfig& config,
                                     const SmoothnessParams& smoothness,
                                     const SectorParams& sectors) {
  const std::vector<float> curvature = ringCurvature(scan, smoothness);
  const std::vector<std::uint8_t> unreliable = unreliablePoints(scan, smoothness);
  const std::vector<std::uint8_t> grazing = grazingPoints(scan, smoothness);
  std::vector<std::uint8_t> picked = unreliable;
  std::vector<std::uint8_t> is_edge(scan.points.size(), 0);
  const int w = smoothness.half_window;
  RingFeatureChoice features;
  features.unreliable = static_cast<std::size_t>(std::count(unreliable.begin(), unreliable.end(), 1));

  // Marks up to w points on one side of a picked edge, stopping at a column gap.
  const auto suppress = [&](const Ring& ring, int i, int direction) {
    for (int l = 1; l <= w; ++l) {
      const int k = ring.step(i, direction * l);
      const int previous = ring.step(i, direction * (l - 1));
      const int from = direction > 0 ? previous : k;
      const int to = direction > 0 ? k : previous;
      if (columnGap(scan.points[from].column, scan.points[to].column, scan.columns) >
          sectors.suppression_max_column_gap) {
        break;
      }
      picked[k] = 1;
    }
  };

  features.plane_candidates.reserve(scan.points.size());
  std::vector<int> order;
  for (int r = 0; r < scan.rows; ++r) {
    const Ring ring{scan.row_begin[r], scan.row_begin[r + 1]};
    const int n = ring.size();
    if (n < 2 * w + 1) continue;
    for (int s = 0; s < sectors.sectors; ++s) {
      const int sp = ring.begin + n * s / sectors.sectors;
      const int ep = ring.begin + n * (s + 1) / sectors.sectors;
      order.clear();  // edge candidates, sharpest first
      for (int i = sp; i < ep; ++i) {
        if (curvature[i] > config.edge_threshold && !picked[i] && !grazing[i] &&
            smoothnessPeak(scan, ring, curvature, i, smoothness)) {
          order.push_back(i);
        }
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
        features.edges.push_back(i);
        suppress(ring, i, +1);
        suppress(ring, i, -1);
      }
      for (int i = sp; i < ep; ++i) {
        if (!is_edge[i] && !unreliable[i] && curvature[i] >= 0.f &&
            curvature[i] < config.surf_threshold) {
          features.plane_candidates.push_back(i);
        }
      }
    }
  }
  return features;
}

FeatureSet gatherRingFeatures(const RingFeatureChoice& choice, const PointCloud& points,
                              const FeatureConfig& config) {
  FeatureSet features;
  features.unreliable = choice.unreliable;
  features.edges.reserve(choice.edges.size());
  for (int i : choice.edges) features.edges.push_back(points[i]);
  PointCloud plane_candidates;
  plane_candidates.reserve(choice.plane_candidates.size());
  for (int i : choice.plane_candidates) plane_candidates.push_back(points[i]);
  features.plane_candidates = plane_candidates.size();
  features.planes = voxelDownsample(plane_candidates, config.odometry_surf_leaf);
  return features;
}

FeatureSet extractRingFeatures(const ProjectedScan& scan, const PointCloud& points,
                               const FeatureConfig& config, const SmoothnessParams& smoothness,
                               const SectorParams& sectors) {
  return gatherRingFeatures(chooseRingFeatures(scan, config, smoothness, sectors), points, config);
}

}  // namespace liosam::frontend
