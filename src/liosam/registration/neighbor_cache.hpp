#pragma once
// NeighborCache: the n nearest map points (within the search radius) of a query point that
// moves a little between calls, as a scan point does over Gauss-Newton iterations. Exact:
// it returns what VoxelMap::knn would, but usually without searching the map.
//
// A search keeps the K nearest points found around the query q (K = kCached), and a bound
// B: the K-th distance when K were found, else the search radius (then every point within
// the radius was kept). For a later query q' at distance m from q, every point not kept is
// at least B - m from q' (triangle inequality). So if the n-th nearest kept point is nearer
// than B - m, the n nearest kept points are the n nearest of the map, and no search is
// needed; otherwise the map is searched again around q'.
#include <array>

#include <Eigen/Core>

#include "liosam/registration/voxel_map.hpp"

namespace liosam::registration {

class NeighborCache {
 public:
  static constexpr int kCached = 12;
  static constexpr int kMaxNeighbors = 8;
  using Points = std::array<Eigen::Vector3d, kMaxNeighbors>;

  /// The n (<= kMaxNeighbors) nearest points of `query` in `map`, in lexicographic order (so
  /// they depend only on the set). Returns false when fewer than n lie within the radius.
  /// `searched` tells whether the map was searched, `changed` whether the set differs from
  /// the one returned by the previous call.
  bool nearest(const VoxelMap& map, const Eigen::Vector3d& query, int n, Points* out,
               bool* searched, bool* changed);

 private:
  void search(const VoxelMap& map, const Eigen::Vector3d& query);

  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();  // query of the last search
  double bound_ = -1.0;  // points not kept are at least this far from center_
  int kept_ = 0;
  std::array<Eigen::Vector3f, kCached> points_;  // kept points, nearest first
  int last_count_ = -1;  // size of the set returned last (-1: none yet)
  Points last_;          // the set returned last, lexicographic
};

}  // namespace liosam::registration
