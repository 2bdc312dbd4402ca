#pragma once
// VoxelMap: one downsampled feature map (edges or planes) in the world frame, updated
// incrementally one keyframe at a time, with exact radius-bounded k-nearest-neighbour search.
//
// Why a voxel hash map and not a kd-tree: LIO-SAM rebuilds a kd-tree over the concatenated
// sub-keyframes for every scan (REFERENCE.md weakness 11). Here adding or removing a
// keyframe costs O(points of that keyframe) and a query costs O(points in the few cells
// around it), independent of the map size. The matcher only accepts neighbours within ~1 m
// (LIO-SAM's test on the 5th neighbour), so a search bounded by that radius loses nothing.
// Measured (registration_benchmark, 27k-point planar map, 2000 queries, CPU time on a
// loaded 2-core machine): this map 1.6 ms of queries and 1.4 ms to add a keyframe and drop
// the oldest; a static nanoflann kd-tree 1.1 ms of queries but 4.4 ms to rebuild per scan;
// nanoflann's dynamic kd-tree 1.2 ms to add a keyframe but 5.9 ms of queries, since it
// cannot merge keyframes into leaves (136k points) and searches log(n) sub-trees.
//
// Structure: two nested world-anchored grids. The *leaf* grid (leaf size, e.g. 0.2 m edges,
// 0.4 m planes) holds one map point per occupied leaf: the centroid of every keyframe point
// that fell in it (LIO-SAM's VoxelGrid over the merged sub-keyframes). A leaf keeps the sum
// of its points in fixed point (integer multiples of 2^-20 m, below a micrometre), so sums
// are exact: removing a keyframe subtracts exactly what it added, and the centroid does not
// depend on the order in which keyframes came and went. Each keyframe remembers its per-leaf
// sums for that. The leaves are stored in a hash table of *cells* (an integer number of
// leaves wide, at least twice the search radius), each holding its leaves' points contiguously.
//
// Determinism: integer sums and knn's total order (distance, then x, y, z) make every
// result depend only on the set of keyframes in the map, not on the order of insertions and
// removals nor on hash iteration order.
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "liosam/registration/point_cloud.hpp"
#include "liosam/registration/voxel_hash_table.hpp"
#include "liosam/registration/voxel_key.hpp"

namespace liosam::registration {

/// The metric knn orders by, evaluated in one fixed order so that every caller that must
/// agree with knn bit for bit (NeighborCache, tests) computes the same value.
inline double squaredDistance(const Eigen::Vector3f& p, const Eigen::Vector3d& q) {
  const double dx = static_cast<double>(p.x()) - q.x();
  const double dy = static_cast<double>(p.y()) - q.y();
  const double dz = static_cast<double>(p.z()) - q.z();
  return dx * dx + dy * dy + dz * dz;
}

/// The k nearest map points of a query, nearest first, all within the search radius.
struct Neighbors {
  static constexpr int kCapacity = 16;
  std::array<Eigen::Vector3d, kCapacity> points;
  std::array<double, kCapacity> squared_distances;
  int size = 0;
};

class VoxelMap {
 public:
  /// `leaf` is the downsampling leaf (m); knn finds every map point within
  /// `search_radius` (m) of the query. Throws std::invalid_argument unless both are > 0 and
  /// the radius is at most 512 leaves.
  VoxelMap(double leaf, double search_radius);

  /// Adds keyframe `id`'s world-frame points. Throws std::invalid_argument if `id` is
  /// already in the map. Cost O(points.size()).
  void add(int id, const PointCloud& points_world);
  /// Removes keyframe `id`'s points; returns false (and changes nothing) if it is absent.
  bool remove(int id);
  void clear();

  bool contains(int id) const { return keyframe_leaves_.count(id) != 0; }
  std::size_t size() const { return point_count_; }
  double leaf() const { return leaf_; }
  double searchRadius() const { return search_radius_; }

  /// The min(k, n) nearest map points among the n within searchRadius() of `query`, exact
  /// (every cell that overlaps the search ball and could hold a nearer point than the k-th
  /// found is scanned) for coordinates within 100 km of the origin; ties broken by x, y, z.
  /// Throws std::invalid_argument unless 0 < k <= Neighbors::kCapacity.
  Neighbors knn(const Eigen::Vector3d& query, int k = 5) const;

  /// Every map point, sorted by leaf, for tests and export. O(map).
  PointCloud points() const;

 private:
  /// Sum of points in fixed point (units of 2^-20 m) and their number.
  struct LeafSum {
    std::int64_t x = 0, y = 0, z = 0;
    std::int32_t count = 0;
  };
  struct KeyframeLeaf {
    VoxelKey key;
    LeafSum sum;
  };
  struct Cell {
    VoxelKey key;
    std::vector<Eigen::Vector3f> points;  // points[i] is the centroid of leaf i
    std::vector<std::uint32_t> leaf_codes;  // leaf i's place in the cell (leafCode)
    std::vector<LeafSum> leaf_sums;
  };

  VoxelKey cellOf(const VoxelKey& leaf_key) const;
  static Eigen::Vector3f centroid(const LeafSum& sum);
  /// A leaf's place in its cell, (x * n + y) * n + z for n leaves per cell side: one integer
  /// to compare where a key is three (adding and removing keyframes looks leaves up by it).
  std::uint32_t leafCode(const VoxelKey& cell_key, const VoxelKey& leaf_key) const;
  VoxelKey leafKey(const VoxelKey& cell_key, std::uint32_t code) const;
  /// Index of the leaf in the cell, or -1.
  static int leafIndex(const Cell& cell, std::uint32_t code);

  double leaf_;
  double search_radius_;
  int leaves_per_cell_;
  double cell_size_;
  Cell& cellAt(const VoxelKey& cell_key);  // creates it when absent
  void eraseCell(std::int32_t index);

  std::vector<Cell> cells_;
  VoxelHashTable cell_index_;  // cell key -> index in cells_
  std::unordered_map<int, std::vector<KeyframeLeaf>> keyframe_leaves_;
  std::size_t point_count_ = 0;
};

}  // namespace liosam::registration
