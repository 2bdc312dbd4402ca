#pragma once
// The true motion of the IMU (body) frame: smooth analytic signals for position and for the
// yaw/pitch/roll of a platform frame, followed by a fixed mounting rotation of the IMU on the
// platform. Derivatives are analytic, so the simulated IMU is the exact derivative of the
// ground truth. (Yaw/pitch/roll only parameterise the truth; no estimator sees them.)
//
// Conventions: world is ENU, z up. R_world_platform = Rz(yaw) Ry(pitch) Rx(roll);
// R_world_imu = R_world_platform * R_platform_imu; the IMU origin is the platform origin.
// Times are absolute seconds; signals are evaluated at t - epoch.
#include <array>

#include "liosam/core/types.hpp"
#include "liosam/sim/signal.hpp"

namespace liosam::sim {

/// Position, velocity and acceleration of the body origin in the world frame.
struct Kinematics {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Mat3 R_world_imu = Mat3::Identity();
  Vec3 angular_velocity = Vec3::Zero();  // body (IMU) frame, rad/s
};

class TrajectoryModel {
 public:
  TrajectoryModel() = default;
  /// signals: x, y, z (m) and yaw, pitch, roll (rad) of the platform, in local time.
  TrajectoryModel(double epoch, double start, double end, std::array<Signal, 6> signals,
                  const Mat3& R_platform_imu);

  Kinematics kinematics(double t) const;
  Pose pose(double t) const;             // T_world_imu
  Vec3 position(double t) const { return kinematics(t).position; }
  Vec3 velocity(double t) const { return kinematics(t).velocity; }          // world
  Vec3 acceleration(double t) const { return kinematics(t).acceleration; }  // world
  Vec3 angularVelocity(double t) const { return kinematics(t).angular_velocity; }  // body

  /// Time range over which the motion is defined (absolute seconds).
  double startTime() const { return start_; }
  double endTime() const { return end_; }
  const Mat3& R_platform_imu() const { return R_platform_imu_; }

 private:
  double epoch_ = 0.0, start_ = 0.0, end_ = 0.0;
  std::array<Signal, 6> signals_;
  Mat3 R_platform_imu_ = Mat3::Identity();
};

}  // namespace liosam::sim
