#include "liosam/frontend/voxel_downsample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace liosam::frontend {
namespace {

constexpr int kKeyBits = 21;
constexpr std::int64_t kKeyOffset = std::int64_t{1} << (kKeyBits - 1);
constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();

/// x, y, z voxel indices offset by 2^20, 21 bits each, x highest: ordering the keys orders
/// the voxels by (x, y, z). kEmpty for a point outside the key range or non-finite.
std::uint64_t voxelKey(const Eigen::Vector3f& p, double inv_leaf) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double v = std::floor(static_cast<double>(p[axis]) * inv_leaf);
    if (!(v >= -kKeyOffset && v < kKeyOffset)) return kEmpty;
    key = (key << kKeyBits) | static_cast<std::uint64_t>(static_cast<std::int64_t>(v) + kKeyOffset);
  }
  return key;
}

struct Voxel {
  std::uint64_t key = kEmpty;
  std::size_t first = 0;  // lowest input index in the voxel
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
};

/// The occupied voxels sorted by key (found through an open-addressing hash table of
/// indices into the voxel list, then sorted).
std::vector<Voxel> occupiedVoxels(const PointCloud& points, double leaf) {
  constexpr std::uint32_t kFree = std::numeric_limits<std::uint32_t>::max();
  std::size_t capacity = 16;
  while (capacity < points.size() + points.size() / 2) capacity *= 2;
  std::vector<std::uint32_t> table(capacity, kFree);
  std::vector<Voxel> voxels;
  voxels.reserve(points.size());
  const double inv_leaf = 1.0 / leaf;
  // Points come ring by ring, so a point is often in its predecessor's voxel: that one is
  // checked before the table.
  std::uint32_t last = kFree;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint64_t key = voxelKey(points[i], inv_leaf);
    if (key == kEmpty) continue;
    if (last == kFree || voxels[last].key != key) {
      std::size_t slot = ((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);
      while (table[slot] != kFree && voxels[table[slot]].key != key) {
        slot = (slot + 1) & (capacity - 1);
      }
      if (table[slot] == kFree) {
        table[slot] = static_cast<std::uint32_t>(voxels.size());
        voxels.push_back({key, i, Eigen::Vector3d::Zero(), 0});
      }
      last = table[slot];
    }
    Voxel& v = voxels[last];
    v.sum += points[i].cast<double>();
    ++v.count;
  }
  std::sort(voxels.begin(), voxels.end(),
            [](const Voxel& a, const Voxel& b) { return a.key < b.key; });
  return voxels;
}

}  // namespace

PointCloud voxelDownsample(const PointCloud& points, double leaf) {
  PointCloud out;
  if (!(leaf > 0.0)) {
    std::copy_if(points.begin(), points.end(), std::back_inserter(out),
                 [](const Eigen::Vector3f& p) { return p.allFinite(); });
    return out;
  }
  const std::vector<Voxel> voxels = occupiedVoxels(points, leaf);
  out.reserve(voxels.size());
  for (const Voxel& v : voxels) out.push_back((v.sum / static_cast<double>(v.count)).cast<float>());
  return out;
}

std::vector<std::size_t> voxelRepresentatives(const PointCloud& points, double leaf) {
  std::vector<std::size_t> out;
  if (!(leaf > 0.0)) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (points[i].allFinite()) out.push_back(i);
    }
    return out;
  }
  const std::vector<Voxel> voxels = occupiedVoxels(points, leaf);
  out.reserve(voxels.size());
  for (const Voxel& v : voxels) out.push_back(v.first);
  return out;
}

}  // namespace liosam::frontend
