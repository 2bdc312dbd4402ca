#pragma once
// Integer voxel coordinates of a world-anchored grid: voxel (i, j, k) of size s covers
// [i s, (i+1) s) x [j s, (j+1) s) x [k s, (k+1) s). Anchoring the grid at the world origin
// (not at a cloud's bounding box as PCL's VoxelGrid does) makes voxels of different clouds
// line up, which the incremental map relies on.
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "liosam/core/rounding.hpp"

namespace liosam::registration {

using VoxelKey = Eigen::Vector3i;

/// Voxel holding the point (x, y, z) for a grid of size `inverse_size`^-1 (coordinates
/// within 2^31 voxels of the origin).
inline VoxelKey voxelKeyOf(double x, double y, double z, double inverse_size) {
  return VoxelKey(static_cast<int>(floorToInt64(x * inverse_size)),
                  static_cast<int>(floorToInt64(y * inverse_size)),
                  static_cast<int>(floorToInt64(z * inverse_size)));
}

/// Spatial hash of Teschner et al. (2003), as KISS-ICP uses it.
struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& key) const {
    const auto x = static_cast<std::uint32_t>(key.x());
    const auto y = static_cast<std::uint32_t>(key.y());
    const auto z = static_cast<std::uint32_t>(key.z());
    return static_cast<std::size_t>((x * 73856093u) ^ (y * 19349669u) ^ (z * 83492791u));
  }
};

/// Strict weak order on keys (lexicographic x, y, z), for deterministic sorting.
inline bool voxelKeyLess(const VoxelKey& a, const VoxelKey& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

}  // namespace liosam::registration
