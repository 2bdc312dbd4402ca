#include "liosam/frontend/voxel_downsample.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "liosam/core/rounding.hpp"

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
    const double v = static_cast<double>(p[axis]) * inv_leaf;
    if (!(v >= -kKeyOffset && v < kKeyOffset)) return kEmpty;
    key = (key << kKeyBits) | static_cast<std::uint64_t>(floorToInt64(v) + kKeyOffset);
  }
  return key;
}

/// An occupied voxel's points so far: their sum, number and lowest input index.
struct VoxelSum {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::uint32_t count = 0;
  std::uint32_t first = 0;
};

/// A voxel's key and its number in order of first appearance: sorting these 16-byte pairs,
/// not the sums, orders the voxels (BM_GatherRingFeaturesSimulatedWalk: 93 -> 88 us; the
/// keys by floorToInt64 instead of std::floor: 70 us).
struct KeyedVoxel {
  std::uint64_t key;
  std::uint32_t number;
};

struct OccupiedVoxels {
  std::vector<VoxelSum> sums;      // by number (first appearance)
  std::vector<KeyedVoxel> sorted;  // by key
};

/// The occupied voxels (found through an open-addressing hash table of voxel numbers), with
/// their order by key.
OccupiedVoxels occupiedVoxels(const PointCloud& points, double leaf) {
  constexpr std::uint32_t kFree = std::numeric_limits<std::uint32_t>::max();
  std::size_t capacity = 16;
  while (capacity < points.size() + points.size() / 2) capacity *= 2;
  std::vector<std::uint32_t> table(capacity, kFree);
  OccupiedVoxels out;
  out.sums.reserve(points.size() / 2);
  out.sorted.reserve(points.size() / 2);
  const double inv_leaf = 1.0 / leaf;
  // Points come ring by ring, so a point is often in its predecessor's voxel: that one is
  // checked before the table.
  std::uint32_t last = kFree;
  std::uint64_t last_key = kEmpty;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint64_t key = voxelKey(points[i], inv_leaf);
    if (key == kEmpty) continue;
    if (last == kFree || last_key != key) {
      std::size_t slot = ((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);
      while (table[slot] != kFree && out.sorted[table[slot]].key != key) {
        slot = (slot + 1) & (capacity - 1);
      }
      if (table[slot] == kFree) {
        table[slot] = static_cast<std::uint32_t>(out.sums.size());
        out.sorted.push_back({key, table[slot]});
        out.sums.push_back({Eigen::Vector3d::Zero(), 0, static_cast<std::uint32_t>(i)});
      }
      last = table[slot];
      last_key = key;
    }
    VoxelSum& v = out.sums[last];
    v.sum += points[i].cast<double>();
    ++v.count;
  }
  std::sort(out.sorted.begin(), out.sorted.end(),
            [](const KeyedVoxel& a, const KeyedVoxel& b) { return a.key < b.key; });
  return out;
}

}  // namespace

PointCloud voxelDownsample(const PointCloud& points, double leaf) {
  PointCloud out;
  if (!(leaf > 0.0)) {
    std::copy_if(points.begin(), points.end(), std::back_inserter(out),
                 [](const Eigen::Vector3f& p) { return p.allFinite(); });
    return out;
  }
  const OccupiedVoxels voxels = occupiedVoxels(points, leaf);
  out.reserve(voxels.sorted.size());
  for (const KeyedVoxel& k : voxels.sorted) {
    const VoxelSum& v = voxels.sums[k.number];
    out.push_back((v.sum / static_cast<double>(v.count)).cast<float>());
  }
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
  const OccupiedVoxels voxels = occupiedVoxels(points, leaf);
  out.reserve(voxels.sorted.size());
  for (const KeyedVoxel& k : voxels.sorted) out.push_back(voxels.sums[k.number].first);
  return out;
}

}  // namespace liosam::frontend
