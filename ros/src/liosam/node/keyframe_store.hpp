#pragma once
// A thread-safe copy of the estimator's keyframes for the threads that publish maps and save
// them, so they never touch the estimator's own data. Clouds are copied once per keyframe and
// shared (immutable) between snapshots; poses are refreshed on every update, so a correction
// of earlier keyframes (loop closure, GPS) reaches the path and the maps.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "liosam/odometry/lidar_inertial_odometry.hpp"

namespace liosam::node {

/// A keyframe's clouds in its own (scan-end lidar) frame, as odometry::Keyframe holds them.
struct KeyframeClouds {
  frontend::PointCloud edges, planes, cloud;
};

struct StoredKeyframe {
  double t = 0.0;
  Pose T_world_imu = Pose::Identity();
  Pose T_world_lidar = Pose::Identity();
  std::shared_ptr<const KeyframeClouds> clouds;
};

using KeyframeSnapshot = std::vector<StoredKeyframe>;

class KeyframeStore {
 public:
  /// Stores keyframes not seen yet and refreshes all poses; true when anything changed.
  /// Keyframe i is placed at `poses[i]` (T_world_imu, the global graph's estimate, as the
  /// offline run saves its maps). Throws std::invalid_argument when the sizes differ.
  bool update(const std::vector<odometry::Keyframe>& keyframes, const std::vector<Pose>& poses);
  KeyframeSnapshot snapshot() const;
  /// Incremented by every update that changed something.
  std::uint64_t version() const;

 private:
  mutable std::mutex mutex_;
  KeyframeSnapshot keyframes_;
  std::uint64_t version_ = 0;
};

}  // namespace liosam::node
