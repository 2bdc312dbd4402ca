#include "liosam/pipeline/world_map.hpp"

namespace liosam::pipeline {

WorldMap::WorldMap(double leaf) : leaf_(leaf), inverse_leaf_(leaf > 0.0 ? 1.0 / leaf : 0.0) {}

void WorldMap::add(const registration::PointCloud& cloud_lidar, const Pose& T_world_lidar) {
  // The transform is transformCloud's: the same expression written out in the loop below
  // gave 1-ulp differences on some drive points.
  const registration::PointCloud points = registration::transformCloud(cloud_lidar, T_world_lidar);
  if (leaf_ <= 0.0) {
    for (const Eigen::Vector3f& p : points) kept_.push_back({p.x(), p.y(), p.z(), 0.f});
    return;
  }
  const std::size_t n = points.size();
  keys_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = points[i].cast<double>();
    keys_[i] = registration::voxelKeyOf(q.x(), q.y(), q.z(), inverse_leaf_);
  }
  // The slot of point i + kAhead is requested while point i is numbered, and a voxel's sum
  // as soon as its number is known, kAhead points before it is added to: several misses are
  // in flight at once. Voxels are numbered and summed in input order, as without.
  constexpr std::size_t kAhead = 16;
  voxel_of_.resize(n);
  for (std::size_t i = 0; i < n + kAhead; ++i) {
    if (i + kAhead < n) index_of_.prefetch(keys_[i + kAhead]);
    if (i < n) {
      const auto next = static_cast<std::int32_t>(sums_.size());
      const auto voxel = static_cast<std::uint32_t>(index_of_.emplace(keys_[i], next));
      if (voxel == sums_.size()) sums_.emplace_back();
      __builtin_prefetch(&sums_[voxel]);
      voxel_of_[i] = voxel;
    }
    if (i >= kAhead) {
      const std::size_t j = i - kAhead;
      VoxelSum& v = sums_[voxel_of_[j]];
      v.sum += points[j].cast<double>();
      ++v.count;
    }
  }
}

std::vector<MapPoint> WorldMap::takePoints() {
  if (leaf_ <= 0.0) return std::move(kept_);
  std::vector<MapPoint> points;
  points.reserve(sums_.size());
  for (std::size_t v = 0; v < sums_.size(); ++v) {
    const Eigen::Vector3f p = (sums_[v].sum / static_cast<double>(sums_[v].count)).cast<float>();
    points.push_back({p.x(), p.y(), p.z(), 0.f});
  }
  index_of_.clear();
  sums_ = {};
  return points;
}

}  // namespace liosam::pipeline
