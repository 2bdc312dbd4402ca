#include "liosam/registration/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liosam::registration {

namespace {

/// floor(a / b) for b > 0.
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a - 1) / b) - 1; }

/// Relative margin added to the scanned box so that a float centroid rounded across a leaf
/// border (relative error 6e-8) and the cell grid's own rounding are still covered.
constexpr double kBorderMargin = 1e-6;

/// Fixed-point unit of the leaf sums: 2^-20 m (exact scaling in binary floating point).
constexpr double kFixedPointScale = 1048576.0;

std::int64_t toFixedPoint(float coordinate) {
  return std::llround(static_cast<double>(coordinate) * kFixedPointScale);
}

}  // namespace

VoxelMap::VoxelMap(double leaf, double search_radius)
    : leaf_(leaf), search_radius_(search_radius) {
  if (!(leaf > 0.0) || !(search_radius > 0.0)) {
    throw std::invalid_argument("VoxelMap: leaf and search radius must be > 0");
  }
  leaves_per_cell_ = std::max(1, static_cast<int>(std::ceil(1.0 * search_radius / leaf - 1e-9)));
  cell_size_ = leaves_per_cell_ * leaf;
}

VoxelMap::Cell& VoxelMap::cellAt(const VoxelKey& cell_key) {
  const std::int32_t index = cell_index_.find(cell_key);
  if (index != VoxelHashTable::kAbsent) return cells_[index];
  cell_index_.set(cell_key, static_cast<std::int32_t>(cells_.size()));
  cells_.push_back({cell_key, {}, {}, {}});
  return cells_.back();
}

void VoxelMap::eraseCell(std::int32_t index) {
  cell_index_.erase(cells_[index].key);
  if (index + 1 != static_cast<std::int32_t>(cells_.size())) {
    cells_[index] = std::move(cells_.back());
    cell_index_.set(cells_[index].key, index);
  }
  cells_.pop_back();
}

VoxelKey VoxelMap::cellOf(const VoxelKey& leaf_key) const {
  return VoxelKey(floorDiv(leaf_key.x(), leaves_per_cell_), floorDiv(leaf_key.y(), leaves_per_cell_),
                  floorDiv(leaf_key.z(), leaves_per_cell_));
}

Eigen::Vector3f VoxelMap::centroid(const LeafSum& sum) {
  const double scale = 1.0 / (kFixedPointScale * sum.count);
  return Eigen::Vector3f(static_cast<float>(static_cast<double>(sum.x) * scale),
                         static_cast<float>(static_cast<double>(sum.y) * scale),
                         static_cast<float>(static_cast<double>(sum.z) * scale));
}

int VoxelMap::leafIndex(const Cell& cell, const VoxelKey& leaf_key) {
  for (std::size_t i = 0; i < cell.leaf_keys.size(); ++i) {
    if (cell.leaf_keys[i] == leaf_key) return static_cast<int>(i);
  }
  return -1;
}

void VoxelMap::add(int id, const PointCloud& points_world) {
  if (contains(id)) throw std::invalid_argument("VoxelMap::add: keyframe already in the map");
  const double inverse_leaf = 1.0 / leaf_;
  // This keyframe's points grouped by leaf, leaves in order of first appearance.
  std::unordered_map<VoxelKey, std::size_t, VoxelKeyHash> slot_of;
  std::vector<KeyframeLeaf> leaves;
  for (const Eigen::Vector3f& p : points_world) {
    const VoxelKey key = voxelKeyOf(p.x(), p.y(), p.z(), inverse_leaf);
    const auto [it, inserted] = slot_of.try_emplace(key, leaves.size());
    if (inserted) leaves.push_back({key, {}});
    LeafSum& sum = leaves[it->second].sum;
    sum.x += toFixedPoint(p.x());
    sum.y += toFixedPoint(p.y());
    sum.z += toFixedPoint(p.z());
    ++sum.count;
  }
  for (const KeyframeLeaf& leaf : leaves) {
    Cell& cell = cellAt(cellOf(leaf.key));
    int i = leafIndex(cell, leaf.key);
    if (i < 0) {
      i = static_cast<int>(cell.leaf_keys.size());
      cell.leaf_keys.push_back(leaf.key);
      cell.leaf_sums.emplace_back();
      cell.points.emplace_back();
      ++point_count_;
    }
    LeafSum& sum = cell.leaf_sums[i];
    sum.x += leaf.sum.x;
    sum.y += leaf.sum.y;
    sum.z += leaf.sum.z;
    sum.count += leaf.sum.count;
    cell.points[i] = centroid(sum);
  }
  keyframe_leaves_.emplace(id, std::move(leaves));
}

bool VoxelMap::remove(int id) {
  const auto frame_it = keyframe_leaves_.find(id);
  if (frame_it == keyframe_leaves_.end()) return false;
  for (const KeyframeLeaf& leaf : frame_it->second) {
    const std::int32_t cell_index = cell_index_.find(cellOf(leaf.key));
    Cell& cell = cells_[cell_index];
    const int i = leafIndex(cell, leaf.key);
    LeafSum& sum = cell.leaf_sums[i];
    sum.x -= leaf.sum.x;
    sum.y -= leaf.sum.y;
    sum.z -= leaf.sum.z;
    sum.count -= leaf.sum.count;
    if (sum.count > 0) {
      cell.points[i] = centroid(sum);
      continue;
    }
    cell.leaf_keys[i] = cell.leaf_keys.back();
    cell.leaf_sums[i] = cell.leaf_sums.back();
    cell.points[i] = cell.points.back();
    cell.leaf_keys.pop_back();
    cell.leaf_sums.pop_back();
    cell.points.pop_back();
    --point_count_;
    if (cell.points.empty()) eraseCell(cell_index);
  }
  keyframe_leaves_.erase(frame_it);
  return true;
}

void VoxelMap::clear() {
  cells_.clear();
  cell_index_.clear();
  keyframe_leaves_.clear();
  point_count_ = 0;
}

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
  constexpr int kMaxSpan = 4;  // cells are at least the radius wide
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
  for (int cls = 0; cls < 4; ++cls) {
    for (int c = 0; c < class_size[cls]; ++c) {
      if (best.full() && cell_d2[cls][c] > best.worst()) continue;
      const int offset = cell_offset[cls][c];
      const std::int32_t index =
          cell_index_.find(lo + VoxelKey(offset >> 4, (offset >> 2) & 3, offset & 3));
      if (index == VoxelHashTable::kAbsent) continue;
      for (const Eigen::Vector3f& pf : cells_[index].points) {
        const double d2 = squaredDistance(pf, query);
        if (d2 <= r2) best.offer({d2, &pf});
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

PointCloud VoxelMap::points() const {
  std::vector<std::pair<VoxelKey, Eigen::Vector3f>> keyed;
  keyed.reserve(point_count_);
  for (const Cell& cell : cells_) {
    for (std::size_t i = 0; i < cell.points.size(); ++i) {
      keyed.emplace_back(cell.leaf_keys[i], cell.points[i]);
    }
  }
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return voxelKeyLess(a.first, b.first); });
  PointCloud out;
  out.reserve(keyed.size());
  for (const auto& entry : keyed) out.push_back(entry.second);
  return out;
}

}  // namespace liosam::registration
