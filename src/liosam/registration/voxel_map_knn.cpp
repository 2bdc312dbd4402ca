#include "liosam/registration/voxel_map.hpp"

#include <algorithm>
#include <stdexcept>

namespace liosam::registration {

namespace {

/// Relative margin added to the scanned box so that a float centroid rounded across a leaf
/// border (relative error 6e-8) and the cell grid's own rounding are still covered.
constexpr double kBorderMargin = 1e-6;

}  // namespace

namespace {

/// A knn candidate: squared distance and the stored point.
struct Candidate {
  double d2;
  const Eigen::Vector3f* point;
};

/// knn's total order: nearer first, then lexicographic position.
bool before(const Candidate& a, const Candidate& b) {
  if (a.d2 != b.d2) return a.d2 < b.d2;
  const Eigen::Vector3f& p = *a.point;
  const Eigen::Vector3f& q = *b.point;
  if (p.x() != q.x()) return p.x() < q.x();
  if (p.y() != q.y()) return p.y() < q.y();
  return p.z() < q.z();
}

/// The k best candidates so far, in order.
struct Best {
  std::array<Candidate, Neighbors::kCapacity> items;
  int size = 0;
  int k = 0;
  bool full() const { return size == k; }
  double worst() const { return items[size - 1].d2; }
  void offer(const Candidate& c) {
    if (full() && !before(c, items[k - 1])) return;
    int i = full() ? k - 1 : size++;
    while (i > 0 && before(c, items[i - 1])) {
      items[i] = items[i - 1];
      --i;
    }
    items[i] = c;
  }
};

}  // namespace

Neighbors VoxelMap::knn(const Eigen::Vector3d& query, int k) const {
  if (k <= 0 || k > Neighbors::kCapacity) {
    throw std::invalid_argument("VoxelMap::knn: k must be in [1, Neighbors::kCapacity]");
  }
  // Only cells overlapping the search ball and nearer than the current k-th neighbour can
  // improve the result (box distances from per-axis distances); others are not looked up.
  const double r2 = search_radius_ * search_radius_;
  // Map points are float centroids and may lie a rounding error outside their leaf.
  const double margin = kBorderMargin * (1.0 + query.cwiseAbs().maxCoeff());
  const double reach = search_radius_ + margin;
  const double inverse_cell = 1.0 / cell_size_;
  const VoxelKey lo = voxelKeyOf(query.x() - reach, query.y() - reach, query.z() - reach,
                                 inverse_cell);
  const VoxelKey hi = voxelKeyOf(query.x() + reach, query.y() + reach, query.z() + reach,
                                 inverse_cell);
  constexpr int kMaxSpan = 4;  // cells two radii wide (voxel_map.cpp): a ball spans at most 3
  double axis_d2[3][kMaxSpan];
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c <= hi(a) - lo(a) && c < kMaxSpan; ++c) {
      const double below = (lo(a) + c) * cell_size_ - margin - query(a);
      const double above = query(a) - (lo(a) + c + 1) * cell_size_ - margin;
      const double d = std::max({below, above, 0.0});
      axis_d2[a][c] = d * d;
    }
  }
  // Cells overlapping the ball, grouped by how many axes separate them from the query
  // (own cell, face, edge, corner neighbours): near cells come first without a sort, so the
  // k-th distance soon prunes the rest. Offsets from lo are packed as x * 16 + y * 4 + z.
  constexpr int kMaxCells = kMaxSpan * kMaxSpan * kMaxSpan;
  double cell_d2[4][kMaxCells];
  int cell_offset[4][kMaxCells];
  int class_size[4] = {0, 0, 0, 0};
  const VoxelKey span = (hi - lo).cwiseMin(kMaxSpan - 1);
  for (int x = 0; x <= span.x(); ++x) {
    for (int y = 0; y <= span.y(); ++y) {
      const double dxy = axis_d2[0][x] + axis_d2[1][y];
      const int nxy = (axis_d2[0][x] > 0.0) + (axis_d2[1][y] > 0.0);
      for (int z = 0; z <= span.z(); ++z) {
        const double d2 = dxy + axis_d2[2][z];
        if (d2 > r2) continue;
        const int cls = nxy + (axis_d2[2][z] > 0.0);
        cell_d2[cls][class_size[cls]] = d2;
        cell_offset[cls][class_size[cls]++] = x * 16 + y * 4 + z;
      }
    }
  }
  Best best;
  best.k = k;
  // Nothing farther than `bound` can enter: the radius, then the k-th distance once k are
  // found (a tie with it still goes to offer, which orders ties by position). Kept in a
  // local so that the loop over a cell's points compares registers only.
  double bound = r2;
  for (int cls = 0; cls < 4; ++cls) {
    for (int c = 0; c < class_size[cls]; ++c) {
      if (cell_d2[cls][c] > bound) continue;
      const int offset = cell_offset[cls][c];
      const std::int32_t index =
          cell_index_.find(lo + VoxelKey(offset >> 4, (offset >> 2) & 3, offset & 3));
      if (index == VoxelHashTable::kAbsent) continue;
      for (const Eigen::Vector3f& pf : cells_[index].points) {
        const double d2 = squaredDistance(pf, query);
        if (d2 > bound) continue;
        best.offer({d2, &pf});
        if (best.full()) bound = best.worst();
      }
    }
  }
  Neighbors result;
  result.size = best.size;
  for (int i = 0; i < best.size; ++i) {
    result.points[i] = best.items[i].point->cast<double>();
    result.squared_distances[i] = best.items[i].d2;
  }
  return result;
}

}  // namespace liosam::registration
