#include "liosam/node/keyframe_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace liosam::node {

bool KeyframeStore::update(const std::vector<odometry::Keyframe>& keyframes,
                           const std::vector<Pose>& poses) {
  if (poses.size() != keyframes.size()) {
    throw std::invalid_argument("KeyframeStore: " + std::to_string(poses.size()) + " poses for " +
                                std::to_string(keyframes.size()) + " keyframes");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  bool changed = false;
  // Poses of stored keyframes may have been corrected.
  const std::size_t known = std::min(keyframes_.size(), keyframes.size());
  for (std::size_t i = 0; i < known; ++i) {
    StoredKeyframe& stored = keyframes_[i];
    const Pose& T_world_imu = poses[i];
    if (stored.T_world_imu.matrix() != T_world_imu.matrix()) {
      stored.T_world_imu = T_world_imu;
      stored.T_world_lidar = T_world_imu * keyframes[i].T_world_imu.inverse() * keyframes[i].T_world_lidar;
      changed = true;
    }
  }
  for (std::size_t i = keyframes_.size(); i < keyframes.size(); ++i) {
    const odometry::Keyframe& kf = keyframes[i];
    auto clouds = std::make_shared<KeyframeClouds>(KeyframeClouds{kf.edges, kf.planes, kf.cloud});
    const Pose& T_world_imu = poses[i];
    keyframes_.push_back({kf.t, T_world_imu, T_world_imu * kf.T_world_imu.inverse() * kf.T_world_lidar,
                          std::move(clouds)});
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
