#pragma once
// Keyframes of a short simulated `campus` loop for the scan-context and loop-closure tests
// (not part of the library): simulated VLP-16 sweeps at the true poses, de-skewed with the
// true motion and turned into features by frontend::processScan, one keyframe per metre
// or 0.2 rad as the odometry selects them. Poses are the ground truth; tests corrupt them.
#include <vector>

#include "liosam/odometry/lidar_inertial_odometry.hpp"

namespace liosam::graph::test_sim {

struct SimKeyframes {
  std::vector<odometry::Keyframe> keyframes;  // true T_world_imu / T_world_lidar
  Pose T_imu_lidar = Pose::Identity();
};

/// Built once per process (campus at scale 0.1, ~140 m, returning to its start).
const SimKeyframes& campusLoop();

}  // namespace liosam::graph::test_sim
