#include "liosam/pipeline/corrected_trajectory.hpp"

namespace liosam::pipeline {

void CorrectedTrajectory::add(double stamp, const Pose& T_world_imu,
                              const odometry::Keyframe& anchor) {
  scans_.push_back({stamp, anchor.id, anchor.T_world_imu.inverse() * T_world_imu, T_world_imu});
}

Trajectory CorrectedTrajectory::poses(const std::vector<Pose>& keyframe_poses) const {
  Trajectory out;
  out.reserve(scans_.size());
  for (const AnchoredScan& s : scans_) {
    const auto k = static_cast<std::size_t>(s.keyframe);
    out.push_back({s.stamp, k < keyframe_poses.size() ? keyframe_poses[k] * s.T_keyframe_imu
                                                      : s.T_world_imu});
  }
  return out;
}

}  // namespace liosam::pipeline
