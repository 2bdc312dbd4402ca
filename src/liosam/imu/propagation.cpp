#include "liosam/imu/propagation.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "liosam/imu/preintegration.hpp"

namespace liosam::imu {
namespace {

void checkRequest(const NavState& state, const ImuBuffer& imu, double t0, double t1) {
  if (!(t0 >= state.t) || !(t1 >= t0)) {
    throw std::invalid_argument(fmt::format(
        "IMU propagation to [{:.6f}, {:.6f}] from a state at {:.6f}: times out of order", t0,
        t1, state.t));
  }
  if (imu.empty()) {
    throw std::invalid_argument(
        fmt::format("IMU propagation to t={:.6f}: no IMU samples buffered", t1));
  }
}

}  // namespace

NavState compose(const NavState& s, const ImuDelta& d, double dt, const Vec3& gravity) {
  const Mat3 R = s.q.toRotationMatrix();
  NavState out = s;
  out.t = s.t + dt;
  out.q = (s.q * d.q).normalized();
  out.v = s.v + gravity * dt + R * d.v;
  out.p = s.p + s.v * dt + 0.5 * gravity * dt * dt + R * d.p;
  return out;
}

NavState propagate(const NavState& state, const ImuBuffer& imu, double t, const Vec3& gravity) {
  checkRequest(state, imu, t, t);
  const std::vector<ImuSample> samples = imu.samplesCovering(state.t, t);
  ImuDelta d;
  walkSteps(samples, state.t, t, state.bias, PreintegrationOptions{}.max_step,
            [&d](const ImuStep& s) { d = rk4Step(d, s.u0, s.um, s.u1, s.h); });
  NavState out = compose(state, d, t - state.t, gravity);
  out.t = t;
  return out;
}

Trajectory posesBetween(const NavState& state, const ImuBuffer& imu, double t0, double t1,
                        const Vec3& gravity) {
  checkRequest(state, imu, t0, t1);
  const NavState start = propagate(state, imu, t0, gravity);
  Trajectory out;
  out.push_back({t0, start.pose()});
  const std::vector<ImuSample> samples = imu.samplesCovering(t0, t1);
  ImuDelta d;
  walkSteps(samples, t0, t1, start.bias, PreintegrationOptions{}.max_step,
            [&](const ImuStep& s) {
              d = rk4Step(d, s.u0, s.um, s.u1, s.h);
              if (!s.at_sample_or_end) return;
              NavState x = compose(start, d, s.t_end - t0, gravity);
              out.push_back({s.t_end, x.pose()});
            });
  return out;
}

}  // namespace liosam::imu
