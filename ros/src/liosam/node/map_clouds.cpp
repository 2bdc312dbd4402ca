#include "liosam/node/map_clouds.hpp"

#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

#include "liosam/registration/voxel_downsample.hpp"

namespace liosam::node {

registration::PointCloud worldCloud(const KeyframeSnapshot& keyframes,
                                    const std::vector<std::size_t>& indices, CloudMember member,
                                    double leaf) {
  registration::PointCloud world;
  for (const std::size_t i : indices) {
    const StoredKeyframe& kf = keyframes.at(i);
    const registration::PointCloud part = registration::transformCloud((*kf.clouds).*member, kf.T_world_lidar);
    world.insert(world.end(), part.begin(), part.end());
  }
  return registration::voxelDownsample(world, leaf);
}

std::vector<std::size_t> allKeyframes(const KeyframeSnapshot& keyframes) {
  std::vector<std::size_t> indices(keyframes.size());
  std::iota(indices.begin(), indices.end(), std::size_t{0});
  return indices;
}

std::vector<std::size_t> lastKeyframes(const KeyframeSnapshot& keyframes, std::size_t n) {
  std::vector<std::size_t> indices;
  for (std::size_t i = keyframes.size() > n ? keyframes.size() - n : 0; i < keyframes.size(); ++i)
    indices.push_back(i);
  return indices;
}

std::vector<std::size_t> keyframesNear(const KeyframeSnapshot& keyframes, double radius,
                                       double density) {
  std::vector<std::size_t> indices;
  if (keyframes.empty()) return indices;
  const Vec3 centre = keyframes.back().T_world_imu.translation();
  std::set<std::tuple<long, long, long>> occupied;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const Vec3 p = keyframes[i].T_world_imu.translation();
    if ((p - centre).norm() > radius) continue;
    if (density > 0.0) {
      const auto cell = std::make_tuple(std::lround(std::floor(p.x() / density)),
                                        std::lround(std::floor(p.y() / density)),
                                        std::lround(std::floor(p.z() / density)));
      if (!occupied.insert(cell).second) continue;
    }
    indices.push_back(i);
  }
  return indices;
}

}  // namespace liosam::node
