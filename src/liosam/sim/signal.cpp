#include "liosam/sim/signal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace liosam::sim {
namespace {

// Coefficients of the six blending polynomials b_j(u) = sum_p C[j][p] u^p of the uniform
// quintic B-spline, from the truncated-power form of the cardinal B-spline:
// b_j(u) = 1/120 sum_{k=0}^{5-j} (-1)^k C(6,k) (u + 5 - j - k)^5.
using Coefficients = std::array<std::array<double, 6>, 6>;

Coefficients blendingCoefficients() {
  const double binom6[7] = {1, 6, 15, 20, 15, 6, 1};
  const double binom5[6] = {1, 5, 10, 10, 5, 1};
  Coefficients C{};
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k <= 5 - j; ++k) {
      const double a = 5 - j - k;
      const double sign = (k % 2 == 0) ? 1.0 : -1.0;
      for (int p = 0; p <= 5; ++p)
        C[j][p] += sign * binom6[k] * binom5[p] * std::pow(a, 5 - p) / 120.0;
    }
  return C;
}

const Coefficients& coefficients() {
  static const Coefficients C = blendingCoefficients();
  return C;
}

// Quintic smoothstep and its derivatives, clamped outside [0, 1].
Jet smoothstep(double x, double scale) {
  if (x <= 0.0) return {0.0, 0.0, 0.0};
  if (x >= 1.0) return {1.0, 0.0, 0.0};
  const double x2 = x * x, x3 = x2 * x;
  return {x3 * (x * (6.0 * x - 15.0) + 10.0), 30.0 * x2 * (x - 1.0) * (x - 1.0) * scale,
          60.0 * x * (2.0 * x2 - 3.0 * x + 1.0) * scale * scale};
}

Jet product(const Jet& a, const Jet& b) {
  return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * a.d1 * b.d1 + a.v * b.d2};
}

}  // namespace

QuinticBSpline::QuinticBSpline(double t0, double dt, std::vector<double> control)
    : t0_(t0), dt_(dt), c_(std::move(control)) {
  if (c_.size() < 6) throw std::invalid_argument("QuinticBSpline: needs at least 6 control points");
  if (!(dt > 0.0)) throw std::invalid_argument("QuinticBSpline: dt must be positive");
}

double QuinticBSpline::endTime() const { return t0_ + static_cast<double>(c_.size() - 5) * dt_; }

Jet QuinticBSpline::eval(double t) const {
  if (c_.empty()) return {};
  const double tau = (t - t0_) / dt_;
  const int last = static_cast<int>(c_.size()) - 6;
  const int seg = std::clamp(static_cast<int>(std::floor(tau)), 0, last);
  const double u = tau - seg;
  const Coefficients& C = coefficients();
  // Polynomial coefficients of this segment, then Horner for value and derivatives.
  double poly[6] = {0, 0, 0, 0, 0, 0};
  for (int j = 0; j < 6; ++j) {
    const double cj = c_[seg + j];
    for (int p = 0; p < 6; ++p) poly[p] += C[j][p] * cj;
  }
  double v = poly[5], d1 = 5.0 * poly[5], d2 = 20.0 * poly[5];
  for (int p = 4; p >= 0; --p) v = v * u + poly[p];
  for (int p = 4; p >= 1; --p) d1 = d1 * u + p * poly[p];
  for (int p = 4; p >= 2; --p) d2 = d2 * u + p * (p - 1) * poly[p];
  return {v, d1 / dt_, d2 / (dt_ * dt_)};
}

Jet eval(const Sinusoid& s, double t) {
  const double w = 6.283185307179586 * s.frequency;
  const double arg = w * t + s.phase;
  const Jet wave{s.amplitude * std::sin(arg), s.amplitude * w * std::cos(arg),
                 -s.amplitude * w * w * std::sin(arg)};
  const double inv = 1.0 / s.ramp;
  const Jet on = smoothstep((t - s.t_on) * inv, inv);
  Jet off = smoothstep((s.t_off - t) * inv, inv);
  off.d1 = -off.d1;  // d/dt of a function of (t_off - t)
  return product(product(on, off), wave);
}

Jet Signal::eval(double t) const {
  Jet j = spline.eval(t);
  for (const Sinusoid& s : waves) {
    const Jet w = sim::eval(s, t);
    j.v += w.v;
    j.d1 += w.d1;
    j.d2 += w.d2;
  }
  return j;
}

}  // namespace liosam::sim
