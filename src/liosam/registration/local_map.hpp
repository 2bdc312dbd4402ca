#pragma once
// LocalMap: the edge and planar feature maps that scans are registered to, built from a
// window of keyframes (LIO-SAM's sub-keyframes; paper Sec. III-C). Keyframes enter and leave
// one at a time at a cost proportional to their own size (which ones: SubKeyframeIndex); the
// whole map is rebuilt only when the keyframe poses are corrected (loop closure, GPS).
//
// The same class serves loop closure: build a LocalMap from the ±m neighbours of a candidate and register the new keyframe to it with
// registerScan (scan_matcher.hpp).
#include <deque>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/registration/point_cloud.hpp"
#include "liosam/registration/voxel_map.hpp"

namespace liosam::registration {

struct LocalMapParams {
  double edge_leaf = 0.2;      // m (FeatureConfig::mapping_corner_leaf)
  double plane_leaf = 0.4;     // m (FeatureConfig::mapping_surf_leaf)
  double search_radius = 1.0;  // m, knn is exact within it (>= max_neighbor_distance)
};

/// The leaves from the configuration, no keyframe limit (the odometry picks the keyframes
/// with SubKeyframeIndex, loop closure takes a candidate's neighbours).
LocalMapParams localMapParamsFrom(const Config& config);

/// One keyframe's features in the world frame.
struct KeyframeFeatures {
  int id = 0;
  PointCloud edges_world;
  PointCloud planes_world;
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapParams& params = {});

  /// Adds a keyframe (its id must be new; else std::invalid_argument).
  void addKeyframe(int id, const PointCloud& edges_world, const PointCloud& planes_world);
  void addKeyframe(const KeyframeFeatures& keyframe) {
    addKeyframe(keyframe.id, keyframe.edges_world, keyframe.planes_world);
  }
  /// Returns false if the keyframe is not in the map.
  bool removeKeyframe(int id);
  void clear();

  bool contains(int id) const { return edges_.contains(id); }
  /// Keyframes in the map, oldest first.
  const std::deque<int>& keyframeIds() const { return order_; }
  const VoxelMap& edges() const { return edges_; }
  const VoxelMap& planes() const { return planes_; }
  const LocalMapParams& params() const { return params_; }

 private:
  LocalMapParams params_;
  VoxelMap edges_;
  VoxelMap planes_;
  std::deque<int> order_;
};

}  // namespace liosam::registration
