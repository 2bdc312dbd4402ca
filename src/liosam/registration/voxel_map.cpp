#include "liosam/registration/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "liosam/core/rounding.hpp"

namespace liosam::registration {

namespace {

/// floor(a / b) for b > 0.
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a - 1) / b) - 1; }

/// Fixed-point unit of the leaf sums: 2^-20 m (exact scaling in binary floating point).
constexpr double kFixedPointScale = 1048576.0;

std::int64_t toFixedPoint(float coordinate) {
  return roundHalfAwayFromZero(static_cast<double>(coordinate) * kFixedPointScale);
}

constexpr double kMaxLeavesPerCellSide = 1024;  // 1024^3 codes fit in 32 bits
/// Cell width in search radii. A query's ball then overlaps at most 2 cells per axis (3 when
/// it starts within rounding of a border), 8 in all, where cells one radius wide gave up to
/// 27 hash lookups. Measured on the drive (LIO-odom, outputs identical, 2 interleaved runs
/// each): registration 2.90-2.95 ms per scan at 1 radius, 2.85 at 1.5, 2.79-2.81 at 2, 2.80-2.82
/// at 3; map update 0.68 -> 0.62-0.66 ms; 0.7 radius: 3.38 ms.
constexpr double kCellWidthInRadii = 2.0;

}  // namespace

VoxelMap::VoxelMap(double leaf, double search_radius)
    : leaf_(leaf), search_radius_(search_radius) {
  if (!(leaf > 0.0) || !(search_radius > 0.0)) {
    throw std::invalid_argument("VoxelMap: leaf and search radius must be > 0");
  }
  // A leaf's code in its cell (leafCode) takes n^3 values for n leaves per cell side.
  const double leaves_per_side = std::ceil(kCellWidthInRadii * search_radius / leaf - 1e-9);
  if (leaves_per_side > kMaxLeavesPerCellSide) {
    throw std::invalid_argument("VoxelMap: search radius must be at most 512 leaves");
  }
  leaves_per_cell_ = std::max(1, static_cast<int>(leaves_per_side));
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

std::uint32_t VoxelMap::leafCode(const VoxelKey& cell_key, const VoxelKey& leaf_key) const {
  const VoxelKey in_cell = leaf_key - cell_key * leaves_per_cell_;
  const auto n = static_cast<std::uint32_t>(leaves_per_cell_);
  return (static_cast<std::uint32_t>(in_cell.x()) * n + static_cast<std::uint32_t>(in_cell.y())) * n +
         static_cast<std::uint32_t>(in_cell.z());
}

VoxelKey VoxelMap::leafKey(const VoxelKey& cell_key, std::uint32_t code) const {
  const auto n = static_cast<std::uint32_t>(leaves_per_cell_);
  const VoxelKey in_cell(static_cast<int>(code / (n * n)), static_cast<int>(code / n % n),
                         static_cast<int>(code % n));
  return cell_key * leaves_per_cell_ + in_cell;
}

int VoxelMap::leafIndex(const Cell& cell, std::uint32_t code) {
  const auto it = std::find(cell.leaf_codes.begin(), cell.leaf_codes.end(), code);
  return it == cell.leaf_codes.end() ? -1 : static_cast<int>(it - cell.leaf_codes.begin());
}

void VoxelMap::add(int id, const PointCloud& points_world) {
  if (contains(id)) throw std::invalid_argument("VoxelMap::add: keyframe already in the map");
  const double inverse_leaf = 1.0 / leaf_;
  // This keyframe's points grouped by leaf, leaves in order of first appearance.
  VoxelHashTable slot_of;
  slot_of.reserve(points_world.size());
  std::vector<KeyframeLeaf> leaves;
  for (const Eigen::Vector3f& p : points_world) {
    const VoxelKey key = voxelKeyOf(p.x(), p.y(), p.z(), inverse_leaf);
    const auto next = static_cast<std::int32_t>(leaves.size());
    const auto slot = static_cast<std::size_t>(slot_of.emplace(key, next));
    if (slot == leaves.size()) leaves.push_back({key, {}});
    LeafSum& sum = leaves[slot].sum;
    sum.x += toFixedPoint(p.x());
    sum.y += toFixedPoint(p.y());
    sum.z += toFixedPoint(p.z());
    ++sum.count;
  }
  for (const KeyframeLeaf& leaf : leaves) {
    const VoxelKey cell_key = cellOf(leaf.key);
    Cell& cell = cellAt(cell_key);
    const std::uint32_t code = leafCode(cell_key, leaf.key);
    int i = leafIndex(cell, code);
    if (i < 0) {
      i = static_cast<int>(cell.leaf_codes.size());
      cell.leaf_codes.push_back(code);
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
    const VoxelKey cell_key = cellOf(leaf.key);
    const std::int32_t cell_index = cell_index_.find(cell_key);
    Cell& cell = cells_[cell_index];
    const int i = leafIndex(cell, leafCode(cell_key, leaf.key));
    LeafSum& sum = cell.leaf_sums[i];
    sum.x -= leaf.sum.x;
    sum.y -= leaf.sum.y;
    sum.z -= leaf.sum.z;
    sum.count -= leaf.sum.count;
    if (sum.count > 0) {
      cell.points[i] = centroid(sum);
      continue;
    }
    cell.leaf_codes[i] = cell.leaf_codes.back();
    cell.leaf_sums[i] = cell.leaf_sums.back();
    cell.points[i] = cell.points.back();
    cell.leaf_codes.pop_back();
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

PointCloud VoxelMap::points() const {
  std::vector<std::pair<VoxelKey, Eigen::Vector3f>> keyed;
  keyed.reserve(point_count_);
  for (const Cell& cell : cells_) {
    for (std::size_t i = 0; i < cell.points.size(); ++i) {
      keyed.emplace_back(leafKey(cell.key, cell.leaf_codes[i]), cell.points[i]);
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
