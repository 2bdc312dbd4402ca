#pragma once
// Test helper: a smooth analytic motion with exact derivatives, and the IMU samples it
// produces. R(t) = Exp(theta(t)) so the body rate is exactly Jr(theta) theta'; the specific
// force is R^T (a - g).
#include <cmath>
#include <vector>

#include "liosam/core/so3.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu::test {

struct AnalyticMotion {
  double gravity = 9.80511;

  Vec3 theta(double t) const {
    return {0.3 * std::sin(1.1 * t), 0.25 * std::sin(0.7 * t + 0.4), 0.8 * t + 0.2 * std::sin(1.3 * t)};
  }
  Vec3 thetaDot(double t) const {
    return {0.33 * std::cos(1.1 * t), 0.175 * std::cos(0.7 * t + 0.4), 0.8 + 0.26 * std::cos(1.3 * t)};
  }
  Vec3 p(double t) const {
    return {2.0 * std::sin(0.9 * t), 1.5 * std::cos(0.6 * t) + 0.5 * t, 0.3 * std::sin(1.7 * t)};
  }
  Vec3 v(double t) const {
    return {1.8 * std::cos(0.9 * t), -0.9 * std::sin(0.6 * t) + 0.5, 0.51 * std::cos(1.7 * t)};
  }
  Vec3 a(double t) const {
    return {-1.62 * std::sin(0.9 * t), -0.54 * std::cos(0.6 * t), -0.867 * std::sin(1.7 * t)};
  }
  Quat q(double t) const { return so3::exp(theta(t)); }
  Vec3 omegaBody(double t) const { return so3::rightJacobian(theta(t)) * thetaDot(t); }

  ImuSample sample(double t, const ImuBias& bias = {}) const {
    ImuSample s;
    s.t = t;
    s.gyro = omegaBody(t) + bias.gyr;
    s.acc = q(t).conjugate() * (a(t) - gravityVector(gravity)) + bias.acc;
    return s;
  }
  NavState state(double t, const ImuBias& bias = {}) const {
    NavState s;
    s.t = t;
    s.q = q(t);
    s.p = p(t);
    s.v = v(t);
    s.bias = bias;
    return s;
  }
  /// Samples at rate hz from t_begin to t_end inclusive (as far as the grid reaches).
  std::vector<ImuSample> samples(double t_begin, double t_end, double hz,
                                 const ImuBias& bias = {}) const {
    std::vector<ImuSample> out;
    const int n = static_cast<int>(std::floor((t_end - t_begin) * hz + 1e-9));
    for (int i = 0; i <= n; ++i) out.push_back(sample(t_begin + i / hz, bias));
    return out;
  }
};

}  // namespace liosam::imu::test
