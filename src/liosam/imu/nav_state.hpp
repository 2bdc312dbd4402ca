#pragma once
// The estimated navigation state of the IMU (body) frame and its conversion to the
// parameter blocks the Ceres estimator optimizes.
//
// Parameter blocks per state (fixed layout, see pose_manifold.hpp):
//   pose[7]        = {px, py, pz, qx, qy, qz, qw}  T_world_imu, Eigen quaternion coeff order
//   speed_bias[9]  = {vx, vy, vz, bax, bay, baz, bgx, bgy, bgz}
// Velocity is the IMU origin's velocity in the world frame; biases are in the IMU frame.
// The world frame is gravity aligned with z up: gravity = (0, 0, -g).
#include "liosam/core/types.hpp"

namespace liosam::imu {

/// Additive IMU biases: measured = true + bias.
struct ImuBias {
  Vec3 acc = Vec3::Zero();  // m/s^2
  Vec3 gyr = Vec3::Zero();  // rad/s
};

struct NavState {
  double t = 0.0;
  Quat q = Quat::Identity();  // R_world_imu
  Vec3 p = Vec3::Zero();      // position of the IMU in the world frame
  Vec3 v = Vec3::Zero();      // velocity of the IMU in the world frame
  ImuBias bias;

  Pose pose() const {
    Pose T = Pose::Identity();
    T.linear() = q.toRotationMatrix();
    T.translation() = p;
    return T;
  }
};

constexpr int kPoseSize = 7;
constexpr int kSpeedBiasSize = 9;

/// Gravity in the world frame (z up) for a magnitude g > 0.
inline Vec3 gravityVector(double g) { return Vec3(0.0, 0.0, -g); }

inline void toPoseArray(const Quat& q, const Vec3& p, double* pose) {
  const Quat qn = q.normalized();
  pose[0] = p.x();
  pose[1] = p.y();
  pose[2] = p.z();
  pose[3] = qn.x();
  pose[4] = qn.y();
  pose[5] = qn.z();
  pose[6] = qn.w();
}

inline void toSpeedBiasArray(const Vec3& v, const ImuBias& b, double* speed_bias) {
  for (int i = 0; i < 3; ++i) {
    speed_bias[i] = v[i];
    speed_bias[3 + i] = b.acc[i];
    speed_bias[6 + i] = b.gyr[i];
  }
}

inline void toArrays(const NavState& s, double* pose, double* speed_bias) {
  toPoseArray(s.q, s.p, pose);
  toSpeedBiasArray(s.v, s.bias, speed_bias);
}

inline NavState fromArrays(double t, const double* pose, const double* speed_bias) {
  NavState s;
  s.t = t;
  s.p = Vec3(pose[0], pose[1], pose[2]);
  s.q = Quat(pose[6], pose[3], pose[4], pose[5]).normalized();
  s.v = Vec3(speed_bias[0], speed_bias[1], speed_bias[2]);
  s.bias.acc = Vec3(speed_bias[3], speed_bias[4], speed_bias[5]);
  s.bias.gyr = Vec3(speed_bias[6], speed_bias[7], speed_bias[8]);
  return s;
}

}  // namespace liosam::imu
