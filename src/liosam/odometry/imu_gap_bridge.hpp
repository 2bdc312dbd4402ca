#pragma once
// Crossing an IMU gap. Short gaps are bridged by the IMU buffer's interpolated samples; over a
// long one (a driver hiccup, a USB reset) the interpolation invents the motion, and its
// preintegration factor, trusted as a measurement, drags the window off the lidar. A scan whose
// interval holds a gap longer than kMaxInterpolatedImuGap is therefore de-skewed and predicted
// at constant velocity, registered as usual, and the window restarts at the registered pose
// with the velocity the lidar poses give, keeping the biases.
#include <optional>

#include "liosam/core/types.hpp"
#include "liosam/frontend/deskew.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::odometry {

/// s; the 0.3 s gaps of the robustness suite are bridged by interpolation without loss.
constexpr double kMaxInterpolatedImuGap = 0.5;

/// `state` carried to time t (earlier or later) at its own velocity, turning at the lidar's recent angular
/// velocity (body frame) when known; biases kept.
imu::NavState constantVelocityPrediction(const imu::NavState& state,
                                         const std::optional<frontend::ConstantVelocity>& twist,
                                         double t);

/// The state at time t with the pose T_world_imu, the velocity that moves `previous` there,
/// and `previous`'s biases.
imu::NavState stateAtPose(const imu::NavState& previous, const Pose& T_world_imu, double t);

}  // namespace liosam::odometry
