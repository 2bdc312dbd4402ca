#include "liosam/node/keyframe_store.hpp"

#include <algorithm>

namespace liosam::node {

bool KeyframeStore::update(const std::vector<odometry::Keyframe>& keyframes) {
  std::lock_guard<std::mutex> lock(mutex_);
  bool changed = false;
  // Poses of stored keyframes may have been corrected.
  const std::size_t known = std::min(keyframes_.size(), keyframes.size());
  for (std::size_t i = 0; i < known; ++i) {
    StoredKeyframe& stored = keyframes_[i];
    if (stored.T_world_imu.matrix() != keyframes[i].T_world_imu.matrix()) {
      stored.T_world_imu = keyframes[i].T_world_imu;
      stored.T_world_lidar = keyframes[i].T_world_lidar;
      changed = true;
    }
  }
  for (std::size_t i = keyframes_.size(); i < keyframes.size(); ++i) {
    const odometry::Keyframe& kf = keyframes[i];
    auto clouds = std::make_shared<KeyframeClouds>(KeyframeClouds{kf.edges, kf.planes, kf.cloud});
    keyframes_.push_back({kf.t, kf.T_world_imu, kf.T_world_lidar, std::move(clouds)});
    changed = true;
  }
  if (changed) ++version_;
  return changed;
}

KeyframeSnapshot KeyframeStore::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return keyframes_;
}

std::uint64_t KeyframeStore::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

}  // namespace liosam::node
