#include "liosam/registration/voxel_downsample.hpp"

#include <cstdint>

#include "liosam/registration/voxel_hash_table.hpp"

namespace liosam::registration {

namespace {

/// Index of the voxel of each point, numbered by first appearance.
template <typename Points, typename Position>
std::vector<std::uint32_t> voxelIndices(const Points& points, double leaf, Position position,
                                        std::size_t* voxel_count) {
  const double inverse_leaf = 1.0 / leaf;
  VoxelHashTable index_of;
  // Room for half as many voxels as points without growing (a scan at the map leaf: 0.48),
  // the table growing if there are more: reserving for every point cleared twice the memory.
  index_of.reserve(points.size() / 2);
  std::vector<std::uint32_t> indices;
  indices.reserve(points.size());
  // A scan's points come ring by ring, so a point is often in its predecessor's voxel: that
  // one is checked before the table.
  VoxelKey last_key = VoxelKey::Zero();
  std::uint32_t last_index = 0;
  for (const auto& point : points) {
    const Eigen::Vector3d p = position(point);
    const VoxelKey key = voxelKeyOf(p.x(), p.y(), p.z(), inverse_leaf);
    if (indices.empty() || key != last_key) {
      const auto next = static_cast<std::int32_t>(index_of.size());
      last_index = static_cast<std::uint32_t>(index_of.emplace(key, next));
      last_key = key;
    }
    indices.push_back(last_index);
  }
  *voxel_count = index_of.size();
  return indices;
}

}  // namespace

PointCloud voxelDownsample(const PointCloud& points, double leaf) {
  if (leaf <= 0.0) return points;
  std::size_t voxel_count = 0;
  const auto indices = voxelIndices(
      points, leaf, [](const Eigen::Vector3f& p) { return p.cast<double>().eval(); },
      &voxel_count);
  std::vector<Eigen::Vector3d> sums(voxel_count, Eigen::Vector3d::Zero());
  std::vector<std::uint32_t> counts(voxel_count, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    sums[indices[i]] += points[i].cast<double>();
    ++counts[indices[i]];
  }
  PointCloud out(voxel_count);
  for (std::size_t v = 0; v < voxel_count; ++v) {
    out[v] = (sums[v] / static_cast<double>(counts[v])).cast<float>();
  }
  return out;
}

std::vector<LidarPoint> voxelDownsample(const std::vector<LidarPoint>& points, double leaf) {
  if (leaf <= 0.0) return points;
  std::size_t voxel_count = 0;
  const auto indices = voxelIndices(
      points, leaf, [](const LidarPoint& p) { return Eigen::Vector3d(p.x, p.y, p.z); },
      &voxel_count);
  std::vector<LidarPoint> out;
  out.reserve(voxel_count);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (indices[i] == out.size()) out.push_back(points[i]);
  }
  return out;
}

}  // namespace liosam::registration
