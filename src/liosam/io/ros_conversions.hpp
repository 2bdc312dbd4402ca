#pragma once
// ROS1 sensor messages -> our measurement types. A message that cannot be used (non-finite
// values) gives std::nullopt; the caller counts it.
#include <optional>

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/NavSatFix.h>

#include "liosam/core/types.hpp"

namespace liosam::io {

/// Orientation is taken when orientation_covariance[0] != -1 and the quaternion is finite with
/// a norm within 0.1 of 1 (then normalized); a 6-axis IMU's all-zero quaternion is "absent".
std::optional<ImuSample> toImuSample(const sensor_msgs::Imu& msg);

/// Kind::Geodetic; status -1..2 maps onto GpsFix::Status (other values: NoFix). Covariance:
/// KNOWN -> full matrix, APPROXIMATED / DIAGONAL_KNOWN -> diagonal, UNKNOWN or unusable
/// (non-finite, diagonal <= 0) -> `unknown_variance` on the diagonal.
std::optional<GpsFix> toGpsFix(const sensor_msgs::NavSatFix& msg, double unknown_variance);

/// Kind::Local, Status::Fix: position from pose.pose.position, covariance from the xyz block
/// of pose.covariance (`unknown_variance` on the diagonal when it is unusable).
std::optional<GpsFix> toGpsFix(const nav_msgs::Odometry& msg, double unknown_variance);

}  // namespace liosam::io
