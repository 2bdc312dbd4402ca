#pragma once
// Deterministic voxel-grid downsampling on a world-anchored grid (see voxel_key.hpp).
// The output holds one point per occupied voxel, in the order in which the voxels are first
// met in the input: the same input always gives the same output, bit for bit, whatever the
// hash table's iteration order.
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::registration {

/// Centroid of the points of each voxel (as PCL's VoxelGrid, which LIO-SAM uses). The sum is
/// accumulated in double in input order. `leaf` > 0 in metres; `leaf` <= 0 returns the input.
PointCloud voxelDownsample(const PointCloud& points, double leaf);

/// First point of each voxel, unchanged, so per-point time, ring and intensity stay valid
/// (a centroid of times or rings would be meaningless). `leaf` <= 0 returns the input.
std::vector<LidarPoint> voxelDownsample(const std::vector<LidarPoint>& points, double leaf);

}  // namespace liosam::registration
