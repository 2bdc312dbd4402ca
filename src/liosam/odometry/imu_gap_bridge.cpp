#include "liosam/odometry/imu_gap_bridge.hpp"

#include "liosam/core/so3.hpp"

namespace liosam::odometry {

imu::NavState constantVelocityPrediction(const imu::NavState& state,
                                         const std::optional<frontend::ConstantVelocity>& twist,
                                         double t) {
  const double dt = t - state.t;
  imu::NavState out = state;
  out.t = t;
  out.p = state.p + dt * state.v;
  if (twist) out.q = (state.q * so3::exp<double>(dt * twist->angular_velocity)).normalized();
  return out;
}

imu::NavState stateAtPose(const imu::NavState& previous, const Pose& T_world_imu, double t) {
  imu::NavState out = previous;
  out.t = t;
  out.q = Quat(T_world_imu.linear()).normalized();
  out.p = T_world_imu.translation();
  if (t > previous.t) out.v = (out.p - previous.p) / (t - previous.t);
  return out;
}

}  // namespace liosam::odometry
