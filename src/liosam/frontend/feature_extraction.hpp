#pragma once
// LOAM / LIO-SAM feature selection on a spinning lidar's range image. Each ring (a closed
// loop, see smoothness.hpp) is split into 6 equal sectors (by point count). In each, the
// reliable points of largest smoothness above edge_threshold that do not graze their
// surface and are smoothness peaks on their surface piece (smoothnessPeak) become edges
// (at most 20 per sector, sharpest first), and each picked edge suppresses its neighbours
// (up to 5 each side, stopping at a gap > 10 columns). Every other reliable point with a
// smoothness window and smoothness below surf_threshold is a planar point (grazing ones
// included: their noise lies mostly within the plane); the planar points are
// voxel-downsampled with leaf odometry_surf_leaf.
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/frontend/point_cloud.hpp"
#include "liosam/frontend/projection.hpp"
#include "liosam/frontend/smoothness.hpp"

namespace liosam::frontend {

struct SectorParams {
  int sectors = 6;
  int max_edges_per_sector = 20;
  int suppression_max_column_gap = 10;
};

struct FeatureSet {
  PointCloud edges;
  PointCloud planes;               // downsampled
  std::size_t unreliable = 0;      // points rejected (no window, occlusion, parallel beam)
  std::size_t plane_candidates = 0;  // planar points before downsampling
};

/// Which points of a ProjectedScan are features: indices into scan.points, in output order.
/// It depends only on the scan's ranges and columns, not on the motion, so it can be chosen
/// before the scan is de-skewed.
struct RingFeatureChoice {
  std::vector<int> edges;
  std::vector<int> plane_candidates;
  std::size_t unreliable = 0;
};

RingFeatureChoice chooseRingFeatures(const ProjectedScan& scan, const FeatureConfig& config,
                                     const SmoothnessParams& smoothness = {},
                                     const SectorParams& sectors = {});

/// The chosen features at `points` (coordinates for scan.points, same order, e.g.
/// de-skewed); plane candidates downsampled with config.odometry_surf_leaf.
FeatureSet gatherRingFeatures(const RingFeatureChoice& choice, const PointCloud& points,
                              const FeatureConfig& config);

/// chooseRingFeatures, then gatherRingFeatures.
FeatureSet extractRingFeatures(const ProjectedScan& scan, const PointCloud& points,
                               const FeatureConfig& config, const SmoothnessParams& smoothness = {},
                               const SectorParams& sectors = {});

}  // namespace liosam::frontend
