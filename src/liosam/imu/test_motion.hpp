#pragma once
// Test helper: a smooth analytic motion with exact derivatives, and the IMU samples it
// produces. Each axis of theta(t) and p(t) is amp * sin(freq t + phase) + rate * t;
// R(t) = Exp(theta(t)), so the body rate is exactly Jr(theta) theta' and the specific
// force is R^T (a - g).
#include <cmath>
#include <random>
#include <vector>

#include "liosam/core/so3.hpp"
#include "liosam/imu/imu_noise.hpp"
#include "liosam/imu/nav_state.hpp"

namespace liosam::imu::test {

struct Wave {
  Vec3 amp, freq, phase, rate;
  Vec3 at(double t) const {
    Vec3 x;
    for (int i = 0; i < 3; ++i) x[i] = amp[i] * std::sin(freq[i] * t + phase[i]) + rate[i] * t;
    return x;
  }
  Vec3 dot(double t) const {
    Vec3 x;
    for (int i = 0; i < 3; ++i) x[i] = amp[i] * freq[i] * std::cos(freq[i] * t + phase[i]) + rate[i];
    return x;
  }
  Vec3 ddot(double t) const {
    Vec3 x;
    for (int i = 0; i < 3; ++i) x[i] = -amp[i] * freq[i] * freq[i] * std::sin(freq[i] * t + phase[i]);
    return x;
  }
};

struct AnalyticMotion {
  double gravity = 9.80511;
  Wave rotation{Vec3(0.3, 0.25, 0.2), Vec3(1.1, 0.7, 1.3), Vec3(0.0, 0.4, 0.0),
                Vec3(0.0, 0.0, 0.8)};
  Wave position{Vec3(2.0, 1.5, 0.3), Vec3(0.9, 0.6, 1.7), Vec3(0.0, M_PI / 2, 0.0),
                Vec3(0.0, 0.5, 0.0)};

  Quat q(double t) const { return so3::exp(rotation.at(t)); }
  Vec3 p(double t) const { return position.at(t); }
  Vec3 v(double t) const { return position.dot(t); }
  Vec3 a(double t) const { return position.ddot(t); }
  Vec3 omegaBody(double t) const { return so3::rightJacobian(rotation.at(t)) * rotation.dot(t); }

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

/// A motion standing still at a tilt (roll, pitch, yaw).
inline AnalyticMotion stillMotion(double roll, double pitch, double yaw) {
  AnalyticMotion m;
  const Quat q = Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                 Eigen::AngleAxisd(roll, Vec3::UnitX());
  const Eigen::AngleAxisd aa(q);
  // Constant theta: amp * sin(0 * t + pi/2) = amp.
  m.rotation = Wave{aa.angle() * aa.axis(), Vec3::Zero(), Vec3::Constant(M_PI / 2), Vec3::Zero()};
  m.position = Wave{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  return m;
}

/// Adds white noise of the given densities (per-sample std = density * sqrt(rate)).
inline void addNoise(std::vector<ImuSample>& samples, const ImuNoise& noise, double rate,
                     std::mt19937& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sa = noise.acc * std::sqrt(rate), sg = noise.gyr * std::sqrt(rate);
  for (ImuSample& s : samples) {
    for (int i = 0; i < 3; ++i) {
      s.acc[i] += sa * n01(rng);
      s.gyro[i] += sg * n01(rng);
    }
  }
}

}  // namespace liosam::imu::test
