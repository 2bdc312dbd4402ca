#pragma once
// The continuous IMU signal between raw samples, and one integration step of the
// bias-corrected increments (Delta R, Delta v, Delta p) over it.
//
// Integration scheme (documented per issue #4): plain midpoint integration of raw samples
// has a global error O(dt^2) (~1e-4 relative on a 1 Hz motion at 200 Hz), which misses the
// 1e-6 target. We therefore integrate the increments with classical RK4 over each interval
// between consecutive samples, evaluating the signal at the interval's start, middle and end
// from a Lagrange polynomial through the raw samples around it (cubic through k-1..k+2 when
// both neighbours exist and are spaced within a factor 2 of the interval, else quadratic or
// linear). Where the samples do not reach an end of the integration window the nearest
// sample is held constant (and the caller counts it as extrapolation).
// Covariance and bias Jacobians use the first-order midpoint model (see preintegration.hpp).
#include <cstddef>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::imu {

/// Angular rate and specific force at one time.
struct ImuReading {
  Vec3 gyro = Vec3::Zero();
  Vec3 acc = Vec3::Zero();
};

/// Relative motion since the start of integration, in the start frame (gravity excluded).
struct ImuDelta {
  Quat q = Quat::Identity();
  Vec3 v = Vec3::Zero();
  Vec3 p = Vec3::Zero();
};

/// The signal of `samples` (strictly increasing in time) at t, using the piece between
/// samples[k] and samples[k+1]. k == -1 (before the first sample) or k == size-1 (after the
/// last) hold that end sample constant.
ImuReading readingAt(const std::vector<ImuSample>& samples, std::ptrdiff_t k, double t);

/// One RK4 step of length h with bias-corrected readings at the step's start, middle, end.
ImuDelta rk4Step(const ImuDelta& d, const ImuReading& u0, const ImuReading& um,
                 const ImuReading& u1, double h);

/// Linear interpolation of two samples at t (orientation slerped when both have one).
ImuSample interpolateSample(const ImuSample& a, const ImuSample& b, double t);

/// Removes duplicate (equal time), out-of-order and non-finite samples, keeping the first of
/// each time; returns how many were dropped.
std::size_t keepIncreasing(std::vector<ImuSample>& samples);

bool isFinite(const ImuSample& s);

}  // namespace liosam::imu
