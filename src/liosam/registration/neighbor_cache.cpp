#include "liosam/registration/neighbor_cache.hpp"

#include <algorithm>
#include <cmath>

namespace liosam::registration {

namespace {

/// Margin against rounding in the proofs (m).
constexpr double kMargin = 1e-9;

bool lexicographicLess(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
}

struct Ranked {
  double d2;
  Eigen::Vector3d point;
};

/// knn's order: nearer first, then lexicographic.
inline bool before(const Ranked& a, const Ranked& b) {
  if (a.d2 != b.d2) return a.d2 < b.d2;
  return lexicographicLess(a.point, b.point);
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
                            double radius, Points* out, bool* searched, bool* changed) {
  *searched = false;
  *changed = false;
  if (last_count_ == n) {
    const double moved = (query - last_query_).norm();
    if (last_nth_ + moved < last_others_ - moved - kMargin &&
        last_nth_ + moved < radius - kMargin) {
      std::copy_n(last_.begin(), n, out->begin());
      return true;
    }
  }
  if (!(bound_ >= 0.0)) {
    search(map, query);
    *searched = true;
  }
  const double r2 = radius * radius;
  for (;;) {
    // The n + 1 nearest kept points in knn order (partial insertion ranking).
    std::array<Ranked, kMaxNeighbors + 1> ranked;
    const int wanted = std::min(n + 1, kept_);
    int size = 0;
    for (int i = 0; i < kept_; ++i) {
      const Ranked candidate{squaredDistance(points_[i], query), points_[i].cast<double>()};
      if (size == wanted && !before(candidate, ranked[wanted - 1])) continue;
      int j = size < wanted ? size++ : wanted - 1;
      while (j > 0 && before(candidate, ranked[j - 1])) {
        ranked[j] = ranked[j - 1];
        --j;
      }
      ranked[j] = candidate;
    }
    const double unseen = bound_ - (query - center_).norm() - kMargin;  // nearest not kept
    int count = 0;
    while (count < n && count < size && ranked[count].d2 <= r2) ++count;
    const bool complete = unseen > radius;
    const bool proven = *searched || complete ||
                        (count == n && std::sqrt(ranked[n - 1].d2) < unseen);
    if (proven) {
      for (int i = 0; i < count; ++i) (*out)[i] = ranked[i].point;
      std::sort(out->begin(), out->begin() + count, lexicographicLess);
      *changed = count != last_count_ || !std::equal(out->begin(), out->begin() + count, last_.begin());
      last_count_ = count;
      std::copy_n(out->begin(), count, last_.begin());
      last_query_ = query;
      last_nth_ = count > 0 ? std::sqrt(ranked[count - 1].d2) : 0.0;
      last_others_ = size > count ? std::min(std::sqrt(ranked[count].d2), unseen) : unseen;
      return count == n;
    }
    search(map, query);
    *searched = true;
  }
}

}  // namespace liosam::registration
