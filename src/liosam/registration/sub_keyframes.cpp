#include "liosam/registration/sub_keyframes.hpp"

#include <algorithm>
#include <stdexcept>

namespace liosam::registration {

SubKeyframeParams subKeyframeParamsFrom(const Config& config) {
  SubKeyframeParams params;
  params.recent = config.mapping.sub_keyframes;
  params.density = config.mapping.keyframe_density;
  // With loop closure on, places visited before are the loop factors' to reconnect: they
  // correct the whole trajectory in the graph. Registered against its own old keyframes, the
  // odometry closes the loop by itself in one between factor, and the graph then has no
  // drift left to spread (full drive LIO-SAM ATE 0.165 -> 0.264 m, campus 0.045 -> 0.071 m).
  params.radius = config.loop.enable ? 0.0 : config.mapping.search_radius;
  return params;
}

SubKeyframeIndex::SubKeyframeIndex(const SubKeyframeParams& params) : params_(params) {
  if (params.recent < 1 || !(params.density > 0.0) || !(params.radius >= 0.0)) {
    throw std::invalid_argument(
        "sub-keyframes: need subKeyframeCount >= 1, surroundingKeyframeDensity > 0 and "
        "surroundingKeyframeSearchRadius >= 0");
  }
}

void SubKeyframeIndex::add(int id, const Eigen::Vector3d& position) {
  if (!ids_.empty() && id <= ids_.back()) {
    throw std::invalid_argument("SubKeyframeIndex::add: ids must increase");
  }
  ids_.push_back(id);
  const VoxelKey cell = voxelKeyOf(position.x(), position.y(), position.z(), 1.0 / params_.density);
  const auto next = static_cast<std::int32_t>(representative_ids_.size());
  if (cell_.emplace(cell, next) == next) {
    representative_ids_.push_back(id);
    representative_positions_.push_back(position);
  }
}

void SubKeyframeIndex::clear() {
  cell_.clear();
  representative_ids_.clear();
  representative_positions_.clear();
  ids_.clear();
}

std::vector<int> SubKeyframeIndex::around(const Eigen::Vector3d& position) const {
  const std::size_t recent = std::min(ids_.size(), static_cast<std::size_t>(params_.recent));
  std::vector<int> out(ids_.end() - static_cast<std::ptrdiff_t>(recent), ids_.end());
  const double r2 = params_.radius * params_.radius;
  for (std::size_t i = 0; i < representative_ids_.size(); ++i) {
    if ((representative_positions_[i] - position).squaredNorm() <= r2) {
      out.push_back(representative_ids_[i]);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace liosam::registration
