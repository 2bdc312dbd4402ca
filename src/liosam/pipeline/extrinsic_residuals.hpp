#pragma once
// What the extrinsic check compares (extrinsic_check.hpp), as free functions: the IMU's
// up against the ground plane, the gyro's rotation against the registration's.
#include "liosam/core/types.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/pipeline/ground_plane.hpp"

namespace liosam::pipeline {

/// Angle (deg) between `ground`'s normal and the up direction (world +z) seen from the
/// lidar of an IMU at orientation q_world_imu.
double groundAngleDeg(const Plane& ground, const Quat& q_world_imu, const Mat3& R_imu_lidar);

/// The gyro's rotation (IMU frame) over [t0, t1], integrated without a bias.
Quat gyroRotation(const imu::ImuBuffer& imu, double t0, double t1);

/// Angle (rad) between the lidar's rotation and the gyro's carried into the lidar frame.
double rotationResidual(const Quat& lidar_delta, const Quat& imu_delta, const Mat3& R_imu_lidar);

}  // namespace liosam::pipeline
