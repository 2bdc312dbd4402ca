#include "liosam/sim/imu_simulator.hpp"

#include <cmath>

namespace liosam::sim {

ImuSample idealImu(const TrajectoryModel& trajectory, double t, double gravity) {
  const Kinematics k = trajectory.kinematics(t);
  ImuSample s;
  s.t = t;
  s.gyro = k.angular_velocity;
  s.acc = k.R_world_imu.transpose() * (k.acceleration + Vec3(0.0, 0.0, gravity));
  s.orientation = Quat(k.R_world_imu);
  return s;
}

ImuSimulator::ImuSimulator(const TrajectoryModel& trajectory, const ImuParams& params, double t0,
                           std::uint64_t seed)
    : trajectory_(&trajectory),
      params_(params),
      t0_(t0),
      rng_(hashKey(seed, 0x1a1a)),
      gyro_bias_(params.noisy ? params.gyro_bias : Vec3::Zero()),
      acc_bias_(params.noisy ? params.acc_bias : Vec3::Zero()),
      yaw_error_(params.noisy ? params.yaw_offset : 0.0) {}

ImuSample ImuSimulator::next() {
  const double t = nextTime();
  ++index_;
  ImuSample s = idealImu(*trajectory_, t, params_.noise.gravity);
  if (!params_.orientation) s.orientation.reset();
  if (!params_.noisy) return s;
  const double dt = 1.0 / params_.rate;
  const double sq = std::sqrt(dt);
  auto gauss3 = [&] { return rng_.gaussian3(); };
  s.gyro += gyro_bias_ + params_.noise.gyr_noise / sq * gauss3();
  s.acc += acc_bias_ + params_.noise.acc_noise / sq * gauss3();
  gyro_bias_ += params_.noise.gyr_bias_noise * sq * gauss3();
  acc_bias_ += params_.noise.acc_bias_noise * sq * gauss3();
  // Orientation output: world-frame heading error (random walk) and tilt error (Gauss-Markov).
  yaw_error_ += params_.yaw_drift * sq * rng_.gaussian();
  const double a = std::exp(-dt / params_.tilt_correlation_time);
  tilt_error_ = a * tilt_error_ + params_.tilt_error * std::sqrt(1.0 - a * a) * gauss3();
  if (s.orientation) {
    const Quat err = Quat(Eigen::AngleAxisd(yaw_error_, Vec3::UnitZ())) *
                     Quat(Eigen::AngleAxisd(tilt_error_.x(), Vec3::UnitX())) *
                     Quat(Eigen::AngleAxisd(tilt_error_.y(), Vec3::UnitY()));
    s.orientation = (err * *s.orientation).normalized();
  }
  s.t = t + params_.stamp_jitter * (2.0 * rng_.uniform() - 1.0);
  return s;
}

}  // namespace liosam::sim
