#include "liosam/sim/trajectory_model.hpp"

#include <cmath>

namespace liosam::sim {

TrajectoryModel::TrajectoryModel(double epoch, double start, double end,
                                 std::array<Signal, 6> signals, const Mat3& R_platform_imu)
    : epoch_(epoch), start_(start), end_(end), signals_(std::move(signals)),
      R_platform_imu_(R_platform_imu) {}

Kinematics TrajectoryModel::kinematics(double t) const {
  const double tl = t - epoch_;
  Jet j[6];
  for (int i = 0; i < 6; ++i) j[i] = signals_[i].eval(tl);
  Kinematics k;
  k.position = Vec3(j[0].v, j[1].v, j[2].v);
  k.velocity = Vec3(j[0].d1, j[1].d1, j[2].d1);
  k.acceleration = Vec3(j[0].d2, j[1].d2, j[2].d2);
  const double cy = std::cos(j[3].v), sy = std::sin(j[3].v);
  const double cp = std::cos(j[4].v), sp = std::sin(j[4].v);
  const double cr = std::cos(j[5].v), sr = std::sin(j[5].v);
  Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp, cp * sr, cp * cr;
  // Body rate of Rz(yaw) Ry(pitch) Rx(roll) in the platform frame.
  const double dy = j[3].d1, dp = j[4].d1, dr = j[5].d1;
  const Vec3 w_platform(dr - dy * sp, dp * cr + dy * cp * sr, -dp * sr + dy * cp * cr);
  k.R_world_imu = R * R_platform_imu_;
  k.angular_velocity = R_platform_imu_.transpose() * w_platform;
  return k;
}

Pose TrajectoryModel::pose(double t) const {
  const Kinematics k = kinematics(t);
  Pose T = Pose::Identity();
  T.linear() = k.R_world_imu;
  T.translation() = k.position;
  return T;
}

}  // namespace liosam::sim
