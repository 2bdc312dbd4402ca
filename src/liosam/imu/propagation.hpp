#pragma once
// Prediction of the state from the latest optimized one by integrating the buffered IMU
// samples with the state's bias (same RK4 integrator as the preintegration). Where the
// buffer does not reach t the newest sample is held (constant rate and specific force).
#include "liosam/imu/imu_buffer.hpp"
#include "liosam/imu/imu_signal.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu {

/// Composes a state with the increments integrated over `dt` after it.
NavState compose(const NavState& s, const ImuDelta& d, double dt, const Vec3& gravity);

/// The state at t >= state.t. Throws std::invalid_argument naming the times when t is
/// before the state or the buffer is empty.
NavState propagate(const NavState& state, const ImuBuffer& imu, double t, const Vec3& gravity);

/// T_world_imu at t0, at every buffered sample time in (t0, t1) and at t1, for the de-skew
/// of a scan spanning [t0, t1]; the state may be at any time <= t0. Same errors as
/// propagate(), and t1 < t0 throws.
Trajectory posesBetween(const NavState& state, const ImuBuffer& imu, double t0, double t1,
                        const Vec3& gravity);

}  // namespace liosam::imu
