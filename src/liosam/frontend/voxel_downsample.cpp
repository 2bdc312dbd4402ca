#include "liosam/frontend/voxel_downsample.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace liosam::frontend {
namespace {

struct VoxelEntry {
  std::array<std::int32_t, 3> key;
  std::uint32_t index;
  bool operator<(const VoxelEntry& o) const {
    return std::tie(key, index) < std::tie(o.key, o.index);
  }
};

/// Finite points with their voxel keys (leaf > 0), sorted by key then index.
std::vector<VoxelEntry> sortedEntries(const PointCloud& points, double leaf) {
  constexpr double kMaxIndex = 1e9;
  std::vector<VoxelEntry> entries;
  entries.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const Eigen::Vector3d scaled = points[i].cast<double>() / leaf;
    if (scaled.cwiseAbs().maxCoeff() > kMaxIndex) continue;
    entries.push_back({{static_cast<std::int32_t>(std::floor(scaled.x())),
                        static_cast<std::int32_t>(std::floor(scaled.y())),
                        static_cast<std::int32_t>(std::floor(scaled.z()))},
                       static_cast<std::uint32_t>(i)});
  }
  std::sort(entries.begin(), entries.end());
  return entries;
}

/// Calls f(begin, end) for each run of equal keys.
template <typename F>
void forEachVoxel(const std::vector<VoxelEntry>& entries, F&& f) {
  std::size_t begin = 0;
  while (begin < entries.size()) {
    std::size_t end = begin + 1;
    while (end < entries.size() && entries[end].key == entries[begin].key) ++end;
    f(begin, end);
    begin = end;
  }
}

}  // namespace

PointCloud voxelDownsample(const PointCloud& points, double leaf) {
  PointCloud out;
  if (!(leaf > 0.0)) {
    std::copy_if(points.begin(), points.end(), std::back_inserter(out),
                 [](const Eigen::Vector3f& p) { return p.allFinite(); });
    return out;
  }
  const std::vector<VoxelEntry> entries = sortedEntries(points, leaf);
  forEachVoxel(entries, [&](std::size_t begin, std::size_t end) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t k = begin; k < end; ++k) sum += points[entries[k].index].cast<double>();
    out.push_back((sum / static_cast<double>(end - begin)).cast<float>());
  });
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
  const std::vector<VoxelEntry> entries = sortedEntries(points, leaf);
  forEachVoxel(entries, [&](std::size_t begin, std::size_t) { out.push_back(entries[begin].index); });
  return out;
}

}  // namespace liosam::frontend
