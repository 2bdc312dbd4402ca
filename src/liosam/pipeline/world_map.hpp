#pragma once
// WorldMap: keyframe clouds placed at their world poses and merged into one voxel-downsampled
// map, the global map a run saves (map_cloud.pcd, map_edges.pcd, map_planes.pcd).
//
// Keyframes are added one at a time, so only the voxels and one transformed keyframe are
// held, never all the keyframes' points at once. The result is, bit for bit, the points of
// registration::voxelDownsample(concatenation of the transformed clouds, leaf): voxels in
// order of first appearance, each the mean of its points summed in double in input order.
//
// Speed: the map of a long run is far larger than the cache (the 3-minute drive: 12.7
// million points into 3.8 million voxels), so each point's hash slot and voxel sum are cache
// misses. They are prefetched some points ahead, and the big arrays live on huge pages
// (HugePageAllocator). world_map_benchmark on the drive's clouds: 1.97 s with neither, 1.66 s
// with prefetching, 0.91-1.01 s with both.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "liosam/core/huge_page_allocator.hpp"
#include "liosam/core/types.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/registration/point_cloud.hpp"
#include "liosam/registration/voxel_hash_table.hpp"

namespace liosam::pipeline {

class WorldMap {
 public:
  /// `leaf` (m) is the voxel size; `leaf` <= 0 keeps every point.
  explicit WorldMap(double leaf);

  /// Adds a cloud given in its own (lidar) frame at pose T_world_lidar.
  void add(const registration::PointCloud& cloud_lidar, const Pose& T_world_lidar);

  /// Number of voxels (or of points when nothing is downsampled) so far.
  std::size_t size() const { return leaf_ > 0.0 ? sums_.size() : kept_.size(); }

  /// The map's points; the map is left empty.
  std::vector<MapPoint> takePoints();

 private:
  double leaf_, inverse_leaf_;
  registration::VoxelHashTable index_of_;  // voxel key -> voxel number (first appearance)
  /// A voxel's sum and number of points, side by side: one cache miss per point where two
  /// arrays took two (world_map_benchmark on the drive: 620-647 -> 597-615 ms).
  struct VoxelSum {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::uint64_t count = 0;
  };
  std::vector<VoxelSum, HugePageAllocator<VoxelSum>> sums_;  // by voxel number
  std::vector<MapPoint> kept_;                // leaf <= 0
  std::vector<registration::VoxelKey> keys_;  // scratch: the voxel of each point being added
  std::vector<std::uint32_t> voxel_of_;       // scratch: the number of that voxel
};

}  // namespace liosam::pipeline
