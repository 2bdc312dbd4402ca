#pragma once
// Smooth scalar functions of time with analytic first and second derivatives, the building
// blocks of the simulated trajectory: a uniform quintic B-spline (C4, so acceleration and jerk
// are continuous) plus windowed sinusoids (gait, vibration, hand rotations).
#include <vector>

namespace liosam::sim {

/// Value and first two time derivatives.
struct Jet {
  double v = 0.0, d1 = 0.0, d2 = 0.0;
};

/// Uniform quintic B-spline. Control point i has its peak influence at time
/// t0 + (i - 2) * dt; the spline is defined for t in [t0, t0 + (n - 5) dt] and extended
/// polynomially outside. Needs at least 6 control points.
class QuinticBSpline {
 public:
  QuinticBSpline() = default;
  QuinticBSpline(double t0, double dt, std::vector<double> control);
  Jet eval(double t) const;
  /// Time at which control point i peaks.
  double controlTime(int i) const { return t0_ + (i - 2) * dt_; }
  double startTime() const { return t0_; }
  double endTime() const;

 private:
  double t0_ = 0.0, dt_ = 1.0;
  std::vector<double> c_;
};

/// A sinusoid a * sin(2 pi f t + phase) faded in over [t_on, t_on + ramp] and out over
/// [t_off - ramp, t_off] (quintic smoothstep), so derivatives stay continuous.
struct Sinusoid {
  double amplitude = 0.0;
  double frequency = 1.0;  // Hz
  double phase = 0.0;      // rad
  double t_on = 0.0;
  double t_off = 1e300;
  double ramp = 1.0;  // s
};

Jet eval(const Sinusoid& s, double t);

/// Spline plus sinusoids.
struct Signal {
  QuinticBSpline spline;
  std::vector<Sinusoid> waves;
  Jet eval(double t) const;
};

}  // namespace liosam::sim
