#pragma once
// Keyframe selection (paper Sec. III-C): a scan becomes a keyframe when the lidar has moved
// more than `distance` metres or turned more than `angle` radians since the last keyframe.
#include <optional>

#include "liosam/core/so3.hpp"
#include "liosam/core/types.hpp"

namespace liosam::odometry {

struct KeyframeSelector {
  double distance = 1.0;  // m
  double angle = 0.2;     // rad
  std::optional<Pose> last;

  bool isKeyframe(const Pose& T_world_lidar) const {
    if (!last) return true;
    const Pose delta = last->inverse() * T_world_lidar;
    return delta.translation().norm() > distance || so3::log(Mat3(delta.linear())).norm() > angle;
  }
  void accept(const Pose& T_world_lidar) { last = T_world_lidar; }
};

}  // namespace liosam::odometry
