#include "liosam/imu/imu_odometry.hpp"

#include "liosam/imu/preintegration.hpp"
#include "liosam/imu/propagation.hpp"

namespace liosam::imu {

void ImuOdometry::reset(const NavState& state, const Vec3& gravity, const ImuBuffer& imu) {
  state_ = state;
  gravity_ = gravity;
  recent_.clear();
  initialized_ = true;
  if (imu.empty()) return;
  if (imu.backTime() > state.t) state_ = propagate(state, imu, imu.backTime(), gravity_);
  // Seed the stencil with the signal at the current time and the samples just before it.
  for (const ImuSample& s : imu.samplesCovering(state_.t, state_.t)) {
    if (s.t < state_.t) recent_.push_back(s);
  }
  recent_.push_back(imu.sampleAt(state_.t));
  if (recent_.size() > 3) recent_.erase(recent_.begin(), recent_.end() - 3);
}

std::optional<ImuOdometrySample> ImuOdometry::update(const ImuSample& sample) {
  if (!initialized_ || !isFinite(sample) || sample.t <= state_.t) {
    ++rejected_;
    return std::nullopt;
  }
  if (recent_.empty()) {  // reset without samples: the first one starts the signal
    ImuSample first = sample;
    first.t = state_.t;
    recent_.push_back(first);
  }
  recent_.push_back(sample);
  if (recent_.size() > 3) recent_.erase(recent_.begin());
  const double t0 = state_.t;
  ImuDelta d;
  walkSteps(recent_, t0, sample.t, state_.bias, PreintegrationOptions{}.max_step,
            [&d](const ImuStep& s) { d = rk4Step(d, s.u0, s.um, s.u1, s.h); });
  state_ = compose(state_, d, sample.t - t0, gravity_);
  state_.t = sample.t;
  return output();
}

ImuOdometrySample ImuOdometry::output() const {
  ImuOdometrySample out;
  out.t = state_.t;
  out.T_world_imu = state_.pose();
  out.velocity = state_.v;
  out.angular_velocity = recent_.back().gyro - state_.bias.gyr;
  return out;
}

}  // namespace liosam::imu
