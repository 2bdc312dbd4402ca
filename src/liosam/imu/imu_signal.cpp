#include "liosam/imu/imu_signal.hpp"

#include <cmath>

namespace liosam::imu {
namespace {

ImuReading readingOf(const ImuSample& s) { return {s.gyro, s.acc}; }

/// True when a neighbour at distance `spacing` keeps the Lagrange weights well conditioned
/// for an interval of length h.
bool usableSpacing(double spacing, double h) { return spacing >= 0.5 * h && spacing <= 2.0 * h; }

struct Derivative {
  Eigen::Vector4d q;
  Vec3 v, p;
};

Derivative derivative(const Eigen::Vector4d& q, const Vec3& v, const ImuReading& u) {
  const Quat qq(q[3], q[0], q[1], q[2]);
  const Quat w(0.0, u.gyro.x(), u.gyro.y(), u.gyro.z());
  Derivative d;
  d.q = 0.5 * (qq * w).coeffs();
  // Stage quaternions are off the unit sphere by O(h^2); rotating with the normalized one
  // keeps the system smooth and identical to the true one on the sphere, so RK4 stays 4th
  // order.
  d.v = qq.normalized() * u.acc;
  d.p = v;
  return d;
}

}  // namespace

bool isFinite(const ImuSample& s) {
  return std::isfinite(s.t) && s.gyro.allFinite() && s.acc.allFinite() &&
         (!s.orientation || s.orientation->coeffs().allFinite());
}

ImuReading readingAt(const std::vector<ImuSample>& samples, std::ptrdiff_t k, double t) {
  const auto n = static_cast<std::ptrdiff_t>(samples.size());
  if (k < 0) return readingOf(samples.front());
  if (k >= n - 1) return readingOf(samples.back());
  const double h = samples[k + 1].t - samples[k].t;
  std::ptrdiff_t idx[4];
  int m = 0;
  if (k >= 1 && usableSpacing(samples[k].t - samples[k - 1].t, h)) idx[m++] = k - 1;
  idx[m++] = k;
  idx[m++] = k + 1;
  if (k + 2 < n && usableSpacing(samples[k + 2].t - samples[k + 1].t, h)) idx[m++] = k + 2;
  ImuReading r;
  r.gyro.setZero();
  r.acc.setZero();
  for (int i = 0; i < m; ++i) {
    double w = 1.0;
    const double ti = samples[idx[i]].t;
    for (int j = 0; j < m; ++j) {
      if (j == i) continue;
      const double tj = samples[idx[j]].t;
      w *= (t - tj) / (ti - tj);
    }
    r.gyro += w * samples[idx[i]].gyro;
    r.acc += w * samples[idx[i]].acc;
  }
  return r;
}

ImuDelta rk4Step(const ImuDelta& d, const ImuReading& u0, const ImuReading& um,
                 const ImuReading& u1, double h) {
  const Eigen::Vector4d q0 = d.q.coeffs();
  const Derivative k1 = derivative(q0, d.v, u0);
  const Derivative k2 = derivative(q0 + 0.5 * h * k1.q, d.v + 0.5 * h * k1.v, um);
  const Derivative k3 = derivative(q0 + 0.5 * h * k2.q, d.v + 0.5 * h * k2.v, um);
  const Derivative k4 = derivative(q0 + h * k3.q, d.v + h * k3.v, u1);
  ImuDelta out;
  const Eigen::Vector4d q = q0 + h / 6.0 * (k1.q + 2.0 * k2.q + 2.0 * k3.q + k4.q);
  out.q = Quat(q[3], q[0], q[1], q[2]).normalized();
  out.v = d.v + h / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
  out.p = d.p + h / 6.0 * (k1.p + 2.0 * k2.p + 2.0 * k3.p + k4.p);
  return out;
}

ImuSample interpolateSample(const ImuSample& a, const ImuSample& b, double t) {
  const double span = b.t - a.t;
  const double s = span > 0.0 ? (t - a.t) / span : 0.0;
  ImuSample out;
  out.t = t;
  out.gyro = (1.0 - s) * a.gyro + s * b.gyro;
  out.acc = (1.0 - s) * a.acc + s * b.acc;
  if (a.orientation && b.orientation) {
    out.orientation = a.orientation->slerp(s, *b.orientation);
  } else if (a.orientation || b.orientation) {
    out.orientation = s < 0.5 ? a.orientation : b.orientation;
  }
  return out;
}

std::size_t keepIncreasing(std::vector<ImuSample>& samples) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!isFinite(samples[i])) continue;
    if (kept > 0 && samples[i].t <= samples[kept - 1].t) continue;
    if (kept != i) samples[kept] = samples[i];
    ++kept;
  }
  const std::size_t dropped = samples.size() - kept;
  samples.resize(kept);
  return dropped;
}

}  // namespace liosam::imu
