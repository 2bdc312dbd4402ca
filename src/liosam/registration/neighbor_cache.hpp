#pragma once
// NeighborCache: the n nearest map points within a radius r of a query point that moves a
// little between calls, as a scan point does over Gauss-Newton iterations. Exact: it returns
// what a fresh VoxelMap::knn search would, but usually without searching the map.
//
// A search around c keeps the K = kCached nearest points within the map's search radius
// R >= r, and a bound B: the K-th distance when K were found, else R (then every point
// within R was kept). Every point not kept is at least B - |q - c| from a later query q
// (triangle inequality). The kept points ranked by distance to q give the answer whenever
//   - B - |q - c| > r: every point within r of q is kept, or
//   - the n-th ranked point is nearer than B - |q - c|: no other point can be nearer.
// Otherwise the map is searched again around q. Faster still, a set of n found at q0 with
// n-th distance a, whose every other point is at least b from q0, is unchanged at q while
// a + |q - q0| < b - |q - q0| and a + |q - q0| < r, with no ranking at all.
#include <array>
#include <limits>

#include <Eigen/Core>

#include "liosam/registration/voxel_map.hpp"

namespace liosam::registration {

class NeighborCache {
 public:
  static constexpr int kCached = 8;
  static constexpr int kMaxNeighbors = 8;
  using Points = std::array<Eigen::Vector3d, kMaxNeighbors>;

  /// The n (<= kMaxNeighbors) nearest points of `query` in `map` within `radius` (<= the
  /// map's search radius), in lexicographic order (so they depend only on the set). Returns
  /// false when fewer than n lie within the radius. `searched` tells whether the map was
  /// searched, `changed` whether the set differs from the one returned by the previous call.
  bool nearest(const VoxelMap& map, const Eigen::Vector3d& query, int n, double radius,
               Points* out, bool* searched, bool* changed);

 private:
  void search(const VoxelMap& map, const Eigen::Vector3d& query);

  // Last search.
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  double bound_ = -1.0;  // points not kept are at least this far from center_ (-1: none yet)
  int kept_ = 0;
  std::array<Eigen::Vector3f, kCached> points_;  // kept points, nearest first
  // Last answer.
  int last_count_ = -1;
  Points last_;  // lexicographic
  Eigen::Vector3d last_query_ = Eigen::Vector3d::Zero();
  double last_nth_ = 0.0;  // distance of its n-th point (when last_count_ == n)
  double last_others_ = 0.0;  // every point not in it is at least this far from last_query_
};

}  // namespace liosam::registration
