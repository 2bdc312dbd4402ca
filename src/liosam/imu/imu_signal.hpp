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
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "liosam/imu/nav_state.hpp"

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

/// One integration step handed to a walker callback: bias-corrected readings at the step's
/// start, middle and end, its length h, its end time, and whether the end is a sample time
/// or the end of the window (not an inner split of a long interval).
struct ImuStep {
  ImuReading u0, um, u1;
  double h = 0.0;
  double t_end = 0.0;
  bool at_sample_or_end = false;
};

/// Most steps one sample interval (or held stretch) is split into.
constexpr int kMaxSplit = 1000;

/// Walks [t0, t1] over `samples` (strictly increasing, non-empty) in steps that end at every
/// sample time inside the window and at t1; intervals longer than max_step (> 0) are split
/// evenly into at most kMaxSplit steps.
/// Calls on_step(const ImuStep&) for each and returns the time not covered by samples
/// (where the nearest sample was held).
template <class OnStep>
double walkSteps(const std::vector<ImuSample>& samples, double t0, double t1,
                 const ImuBias& bias, double max_step, OnStep&& on_step) {
  const auto n = static_cast<std::ptrdiff_t>(samples.size());
  const auto correct = [&bias](const ImuReading& r) {
    return ImuReading{r.gyro - bias.gyr, r.acc - bias.acc};
  };
  // k: index of the piece [s_k, s_k+1]; -1 before the first sample, n-1 after the last.
  std::ptrdiff_t k = std::upper_bound(samples.begin(), samples.end(), t0,
                                      [](double t, const ImuSample& x) { return t < x.t; }) -
                     samples.begin() - 1;
  double extrapolated = 0.0;
  double ta = t0;
  ImuStep step;
  step.u1 = correct(readingAt(samples, k, ta));
  while (ta < t1) {
    const double piece_end =
        k + 1 < n ? samples[k + 1].t : std::numeric_limits<double>::infinity();
    const double tb = std::min(piece_end, t1);
    if (k < 0 || k >= n - 1) extrapolated += tb - ta;
    const int m = static_cast<int>(
        std::clamp(std::ceil((tb - ta) / max_step), 1.0, static_cast<double>(kMaxSplit)));
    const double h = (tb - ta) / m;
    for (int i = 0; i < m; ++i) {
      const double a = ta + i * h;
      const double b = i + 1 == m ? tb : a + h;
      step.u0 = step.u1;
      step.um = correct(readingAt(samples, k, 0.5 * (a + b)));
      step.u1 = correct(readingAt(samples, k, b));
      step.h = b - a;
      step.t_end = b;
      step.at_sample_or_end = i + 1 == m;
      on_step(step);
    }
    ta = tb;
    ++k;
  }
  return extrapolated;
}

}  // namespace liosam::imu
