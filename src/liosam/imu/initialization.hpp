#pragma once
// The initial state of the estimator from the IMU samples before its first time t.
//
// Still start (the last `static_window` seconds before t are still: per-axis std of gyro and
// accel below max(threshold, 3 x the configured white noise per sample), |mean gyro| below
// max_static_gyro (a larger mean is taken for slow rotation, not bias), |mean accel| within
// max_gravity_error of g):
//   roll/pitch from the mean specific force, gyro bias = mean gyro, velocity 0 (tight),
//   accel bias 0 (unobservable against tilt from one static interval; its sigma widens the
//   tilt sigma).
// Moving start (otherwise; the last `moving_window` seconds before t are used):
//   each specific force is rotated into the body frame at t with the integrated gyro and
//   the average taken as gravity; this is exact up to the mean linear acceleration over the
//   window, assumed below `moving_max_mean_acc`, which sets the tilt sigma
//   (atan(moving_max_mean_acc / g)). Gyro bias 0 with `moving_gyr_bias_sigma`, velocity 0
//   with `moving_velocity_sigma` (to be solved from the lidar).
// 9-axis IMU (config.use_orientation and a valid orientation at t), with
//   q_world_imu = q_reported * R_orientation_correction: on a moving start roll/pitch come
//   from it (`orientation_tilt_sigma`); on a still start the accelerometer's tilt is kept (it
//   is the gravity the IMU's own integration sees, and a 9-axis unit's tilt output carries
//   its own filter error). Its yaw is taken when use_orientation_yaw (e.g. for GPS with
//   useImuHeadingInitialization), else the world frame's yaw is that of the start.
// Position 0; position and yaw (the gauge) get `gauge_sigma`.
#include <cstddef>

#include "liosam/core/config.hpp"
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/prior_factors.hpp"

namespace liosam::imu {

struct InitializationOptions {
  double static_window = 1.0;          // s
  double moving_window = 2.0;          // s
  double max_gyro_std = 0.03;          // rad/s per axis
  double max_acc_std = 0.15;           // m/s^2 per axis
  double max_static_gyro = 0.05;       // rad/s, |mean gyro| of a still sensor (bias)
  double max_gravity_error = 0.5;      // m/s^2
  std::size_t min_samples = 10;        // in the window used
  bool use_orientation_yaw = false;
  double static_velocity_sigma = 0.01;     // m/s
  double acc_bias_sigma = 0.05;            // m/s^2
  double min_gyr_bias_sigma = 1e-3;        // rad/s, floor of the static estimate's sigma
  double moving_velocity_sigma = 10.0;     // m/s
  double moving_gyr_bias_sigma = 0.05;     // rad/s
  double moving_max_mean_acc = 0.5;        // m/s^2
  double orientation_tilt_sigma = 0.01;    // rad, roll/pitch from a 9-axis IMU
  double orientation_yaw_sigma = 0.1;      // rad, yaw from a 9-axis IMU
  double gauge_sigma = 1e-3;               // m and rad, position and yaw of the world frame
};

struct InitialState {
  NavState state;
  Mat6 pose_covariance = Mat6::Identity();        // PoseManifold tangent [dp, dtheta]
  Mat9 speed_bias_covariance = Mat9::Identity();  // [v, ba, bg]
  bool static_start = false;
  bool used_orientation = false;
  std::size_t samples_used = 0;
};

/// Throws std::runtime_error naming t when fewer than min_samples samples precede it.
InitialState initializeState(const ImuBuffer& imu, double t, const ImuConfig& imu_config,
                             const ExtrinsicConfig& extrinsic,
                             const InitializationOptions& options = {});

/// The rotation with zero yaw (ZYX) whose inverse maps world up onto the measured specific
/// force direction f (body frame): roll = atan2(fy, fz), pitch = atan2(-fx, |(fy, fz)|).
Quat tiltFromSpecificForce(const Vec3& f);

}  // namespace liosam::imu
