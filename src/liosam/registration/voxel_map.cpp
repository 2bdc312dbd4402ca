#include "liosam/registration/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liosam::registration {

namespace {

/// floor(a / b) for b > 0.
int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a - 1) / b) - 1; }

/// Order of knn results: nearer first, then lexicographic position.
bool precedes(double d2_a, const Eigen::Vector3d& a, double d2_b, const Eigen::Vector3d& b) {
  if (d2_a != d2_b) return d2_a < d2_b;
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

/// Margin added to the scanned box so a centroid rounded onto a leaf border is still found.
constexpr double kBorderMargin = 1e-6;

}  // namespace

VoxelMap::VoxelMap(double leaf, double search_radius)
    : leaf_(leaf), search_radius_(search_radius) {
  if (!(leaf > 0.0) || !(search_radius > 0.0)) {
    throw std::invalid_argument("VoxelMap: leaf and search radius must be > 0");
  }
  leaves_per_cell_ = std::max(1, static_cast<int>(std::ceil(search_radius / leaf - 1e-9)));
  cell_size_ = leaves_per_cell_ * leaf;
}

VoxelKey VoxelMap::cellOf(const VoxelKey& leaf_key) const {
  return VoxelKey(floorDiv(leaf_key.x(), leaves_per_cell_), floorDiv(leaf_key.y(), leaves_per_cell_),
                  floorDiv(leaf_key.z(), leaves_per_cell_));
}

Eigen::Vector3f VoxelMap::centroid(const Leaf& leaf) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const Contribution& c : leaf.contributions) {
    sum += c.sum;
    count += c.count;
  }
  return (sum / static_cast<double>(count)).cast<float>();
}

void VoxelMap::add(int id, const PointCloud& points_world) {
  if (contains(id)) throw std::invalid_argument("VoxelMap::add: keyframe already in the map");
  const double inverse_leaf = 1.0 / leaf_;
  // This keyframe's points grouped by leaf, leaves in order of first appearance.
  std::unordered_map<VoxelKey, std::size_t, VoxelKeyHash> slot_of;
  std::vector<VoxelKey> keys;
  std::vector<Contribution> sums;
  for (const Eigen::Vector3f& p : points_world) {
    const VoxelKey key = voxelKeyOf(p.x(), p.y(), p.z(), inverse_leaf);
    const auto [it, inserted] = slot_of.try_emplace(key, keys.size());
    if (inserted) {
      keys.push_back(key);
      sums.push_back({id, Eigen::Vector3d::Zero(), 0});
    }
    sums[it->second].sum += p.cast<double>();
    ++sums[it->second].count;
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Cell& cell = cells_[cellOf(keys[i])];
    auto leaf_it = std::find_if(cell.leaves.begin(), cell.leaves.end(),
                                [&](const Leaf& l) { return l.key == keys[i]; });
    if (leaf_it == cell.leaves.end()) {
      cell.leaves.push_back({keys[i], {}});
      cell.points.emplace_back();
      leaf_it = cell.leaves.end() - 1;
      ++point_count_;
    }
    auto& contributions = leaf_it->contributions;
    const auto at = std::upper_bound(
        contributions.begin(), contributions.end(), id,
        [](int keyframe, const Contribution& c) { return keyframe < c.keyframe; });
    contributions.insert(at, sums[i]);
    cell.points[leaf_it - cell.leaves.begin()] = centroid(*leaf_it);
  }
  keyframe_leaves_.emplace(id, std::move(keys));
}

bool VoxelMap::remove(int id) {
  const auto frame_it = keyframe_leaves_.find(id);
  if (frame_it == keyframe_leaves_.end()) return false;
  for (const VoxelKey& key : frame_it->second) {
    const auto cell_it = cells_.find(cellOf(key));
    Cell& cell = cell_it->second;
    const auto leaf_index = static_cast<std::size_t>(
        std::find_if(cell.leaves.begin(), cell.leaves.end(),
                     [&](const Leaf& l) { return l.key == key; }) -
        cell.leaves.begin());
    auto& contributions = cell.leaves[leaf_index].contributions;
    contributions.erase(std::find_if(contributions.begin(), contributions.end(),
                                     [&](const Contribution& c) { return c.keyframe == id; }));
    if (!contributions.empty()) {
      cell.points[leaf_index] = centroid(cell.leaves[leaf_index]);
      continue;
    }
    cell.leaves[leaf_index] = std::move(cell.leaves.back());
    cell.points[leaf_index] = cell.points.back();
    cell.leaves.pop_back();
    cell.points.pop_back();
    --point_count_;
    if (cell.leaves.empty()) cells_.erase(cell_it);
  }
  keyframe_leaves_.erase(frame_it);
  return true;
}

void VoxelMap::clear() {
  cells_.clear();
  keyframe_leaves_.clear();
  point_count_ = 0;
}

Neighbors VoxelMap::knn(const Eigen::Vector3d& query, int k) const {
  if (k <= 0 || k > Neighbors::kCapacity) {
    throw std::invalid_argument("VoxelMap::knn: k must be in [1, Neighbors::kCapacity]");
  }
  Neighbors result;
  const double r2 = search_radius_ * search_radius_;
  const double inverse_leaf = 1.0 / leaf_;
  const double reach = search_radius_ + kBorderMargin;
  const VoxelKey lo = cellOf(voxelKeyOf(query.x() - reach, query.y() - reach,
                                        query.z() - reach, inverse_leaf));
  const VoxelKey hi = cellOf(voxelKeyOf(query.x() + reach, query.y() + reach,
                                        query.z() + reach, inverse_leaf));
  for (int x = lo.x(); x <= hi.x(); ++x) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int z = lo.z(); z <= hi.z(); ++z) {
        const auto cell_it = cells_.find(VoxelKey(x, y, z));
        if (cell_it == cells_.end()) continue;
        for (const Eigen::Vector3f& pf : cell_it->second.points) {
          const Eigen::Vector3d p = pf.cast<double>();
          const double d2 = (p - query).squaredNorm();
          if (d2 > r2) continue;
          if (result.size == k &&
              !precedes(d2, p, result.squared_distances[k - 1], result.points[k - 1])) {
            continue;
          }
          int i = result.size < k ? result.size++ : k - 1;
          while (i > 0 && precedes(d2, p, result.squared_distances[i - 1], result.points[i - 1])) {
            result.squared_distances[i] = result.squared_distances[i - 1];
            result.points[i] = result.points[i - 1];
            --i;
          }
          result.squared_distances[i] = d2;
          result.points[i] = p;
        }
      }
    }
  }
  return result;
}

PointCloud VoxelMap::points() const {
  std::vector<std::pair<VoxelKey, Eigen::Vector3f>> keyed;
  keyed.reserve(point_count_);
  for (const auto& [cell_key, cell] : cells_) {
    for (std::size_t i = 0; i < cell.leaves.size(); ++i) {
      keyed.emplace_back(cell.leaves[i].key, cell.points[i]);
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
