#pragma once
// The trajectory of every scan after the graph's corrections: each scan is kept relative to
// the newest keyframe at the time it was processed (both in the odometry's frame of that
// moment), and is moved with that keyframe's current graph pose.
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"

namespace liosam::pipeline {

class CorrectedTrajectory {
 public:
  void add(double stamp, const Pose& T_world_imu, const odometry::Keyframe& anchor);
  /// The scans moved with `keyframe_poses` (T_world_imu by keyframe id). A scan whose anchor
  /// is not in the list keeps its pose as estimated.
  Trajectory poses(const std::vector<Pose>& keyframe_poses) const;
  std::size_t size() const { return scans_.size(); }

 private:
  struct AnchoredScan {
    double stamp = 0.0;
    int keyframe = 0;
    Pose T_keyframe_imu = Pose::Identity();  // the scan's pose in its keyframe's frame
    Pose T_world_imu = Pose::Identity();     // as estimated
  };
  std::vector<AnchoredScan> scans_;
};

}  // namespace liosam::pipeline
