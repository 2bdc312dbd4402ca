#include "liosam/registration/neighbor_cache.hpp"

#include <algorithm>
#include <cmath>

namespace liosam::registration {

namespace {

/// Margin against rounding in the reuse test (m).
constexpr double kMargin = 1e-9;

bool lexicographicLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

/// knn's order: nearer first, then lexicographic.
bool precedes(double d2_a, const Eigen::Vector3d& a, double d2_b, const Eigen::Vector3d& b) {
  if (d2_a != d2_b) return d2_a < d2_b;
  return lexicographicLess(a, b);
}

}  // namespace

void NeighborCache::search(const VoxelMap& map, const Eigen::Vector3d& query) {
  const Neighbors found = map.knn(query, kCached);
  center_ = query;
  kept_ = found.size;
  for (int i = 0; i < kept_; ++i) points_[i] = found.points[i].cast<float>();
  bound_ = kept_ == kCached ? std::sqrt(found.squared_distances[kCached - 1]) : map.searchRadius();
}

bool NeighborCache::nearest(const VoxelMap& map, const Eigen::Vector3d& query, int n,
                            Points* out, bool* searched, bool* changed) {
  const double moved = (query - center_).norm();
  *searched = !(bound_ >= 0.0);
  if (*searched) search(map, query);
  for (;;) {
    // The n nearest kept points of `query`, in knn order.
    std::array<double, kMaxNeighbors> d2;
    int count = 0;
    const double r2 = map.searchRadius() * map.searchRadius();
    for (int i = 0; i < kept_; ++i) {
      const Eigen::Vector3d p = points_[i].cast<double>();
      const double d = squaredDistance(points_[i], query);
      if (d > r2) continue;
      if (count == n && !precedes(d, p, d2[n - 1], (*out)[n - 1])) continue;
      int j = count < n ? count++ : n - 1;
      while (j > 0 && precedes(d, p, d2[j - 1], (*out)[j - 1])) {
        d2[j] = d2[j - 1];
        (*out)[j] = (*out)[j - 1];
        --j;
      }
      d2[j] = d;
      (*out)[j] = p;
    }
    const double bound = bound_ - (*searched ? 0.0 : moved) - kMargin;
    const bool proven = *searched || (count == n && std::sqrt(d2[n - 1]) < bound) ||
                        (kept_ < kCached && moved == 0.0);
    if (proven) {
      std::sort(out->begin(), out->begin() + count, lexicographicLess);
      *changed = count != last_count_ ||
                 !std::equal(out->begin(), out->begin() + count, last_.begin());
      last_count_ = count;
      std::copy_n(out->begin(), count, last_.begin());
      return count == n;
    }
    search(map, query);
    *searched = true;
  }
}

}  // namespace liosam::registration
