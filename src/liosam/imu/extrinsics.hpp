#pragma once
// The lidar's pose and velocity from the IMU state and T_imu_lidar (config.hpp), with the
// lever arm: T_world_lidar = T_world_imu * T_imu_lidar and
// v_lidar = v_imu + R_world_imu (omega_body x t_imu_lidar).
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu {

inline Pose lidarPose(const Pose& T_world_imu, const Pose& T_imu_lidar) {
  return T_world_imu * T_imu_lidar;
}

/// World-frame velocity of the lidar origin; omega_body is the bias-corrected body rate.
inline Vec3 lidarVelocity(const Quat& q_world_imu, const Vec3& v_world_imu,
                          const Vec3& omega_body, const Pose& T_imu_lidar) {
  return v_world_imu + q_world_imu * omega_body.cross(T_imu_lidar.translation());
}

}  // namespace liosam::imu
