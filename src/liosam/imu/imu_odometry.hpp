#pragma once
// IMU-rate odometry: reset with the latest optimized state (catching up on the buffered
// samples after it), then fed each new sample. Causal: each interval is integrated with RK4
// on the quadratic through the last three samples (linear right after a reset).
#include <cstddef>
#include <optional>
#include <vector>

#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu {

struct ImuOdometrySample {
  double t = 0.0;
  Pose T_world_imu = Pose::Identity();
  Vec3 velocity = Vec3::Zero();          // world frame
  Vec3 angular_velocity = Vec3::Zero();  // body frame, bias corrected
};

class ImuOdometry {
 public:
  /// Restarts from `state`, integrating the buffered samples up to the newest one, with
  /// `gravity` (map frame: the estimator's, which can move with the state) from then on.
  void reset(const NavState& state, const Vec3& gravity, const ImuBuffer& imu);

  /// Integrates up to the sample's time. nullopt before the first reset, and for a sample
  /// not later than the current time or not finite (counted in rejected()).
  std::optional<ImuOdometrySample> update(const ImuSample& sample);

  bool initialized() const { return initialized_; }
  const NavState& state() const { return state_; }
  std::size_t rejected() const { return rejected_; }

 private:
  ImuOdometrySample output() const;

  Vec3 gravity_ = Vec3::Zero();
  NavState state_;
  std::vector<ImuSample> recent_;  // at most the last 3 samples, the newest at state_.t
  bool initialized_ = false;
  std::size_t rejected_ = 0;
};

}  // namespace liosam::imu
