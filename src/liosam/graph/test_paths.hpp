#pragma once
// Synthetic keyframe trajectories for the graph tests and benchmark (not part of the library).
#include <cstdint>
#include <random>
#include <vector>

#include "liosam/core/so3.hpp"
#include "liosam/core/types.hpp"

namespace liosam::graph::test_paths {

/// Three draws of `n` as (x, y, z), z drawn first, then y, then x: the order GCC evaluates
/// Vec3(n(rng), n(rng), n(rng)) in. Spelled out because that expression leaves the order to
/// the compiler (Clang evaluates left to right) and the tests must see the same data whichever
/// compiler built them; this is the data their thresholds were set on.
template <class Distribution, class Engine>
Vec3 draw3(Distribution& n, Engine& rng) {
  const double z = n(rng);
  const double y = n(rng);
  const double x = n(rng);
  return Vec3(x, y, z);
}

/// A closed square of side `side` metres with a node every `step` metres, turning left by
/// 90 deg at the corners, gently rising and falling; the last node is back at the start.
inline std::vector<Pose> square(double side, double step) {
  std::vector<Pose> poses;
  const int per_side = static_cast<int>(side / step);
  Vec3 p = Vec3::Zero();
  double yaw = 0.0;
  for (int s = 0; s < 4; ++s) {
    for (int i = 0; i < per_side; ++i) {
      Pose T = Pose::Identity();
      T.linear() = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) *
                    Eigen::AngleAxisd(0.02 * std::sin(0.3 * poses.size()), Vec3::UnitY()))
                       .toRotationMatrix();
      T.translation() = p + Vec3(0, 0, 0.5 * std::sin(0.05 * poses.size()));
      poses.push_back(T);
      p += step * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
    }
    yaw += M_PI / 2;
  }
  Pose end = poses.front();
  poses.push_back(end);
  return poses;
}

/// Odometry from true poses with a systematic drift (yaw rate per metre, scale error) and
/// white noise of sigma_t (m, per axis) and sigma_r (rad, yaw; roll and pitch get a tenth,
/// as gravity keeps them observable in a lidar-inertial odometry) on every step; returns
/// the relative measurements T_i_i+1.
inline std::vector<Pose> driftingOdometry(const std::vector<Pose>& truth, double yaw_per_metre,
                                          double scale_error, double sigma_t, double sigma_r,
                                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Pose> rel;
  for (std::size_t i = 0; i + 1 < truth.size(); ++i) {
    Pose d = truth[i].inverse() * truth[i + 1];
    const double dist = d.translation().norm();
    d.translation() *= 1.0 + scale_error;
    d.translation() += sigma_t * draw3(n, rng);
    const Vec3 e = draw3(n, rng);
    const Vec3 w(0.1 * sigma_r * e.x(), 0.1 * sigma_r * e.y(),
                 yaw_per_metre * dist + sigma_r * e.z());
    d.linear() = d.linear() * so3::exp(w).toRotationMatrix();
    rel.push_back(d);
  }
  return rel;
}

/// Chains relative poses from `start`.
inline std::vector<Pose> integrate(const Pose& start, const std::vector<Pose>& rel) {
  std::vector<Pose> out{start};
  for (const Pose& d : rel) out.push_back(out.back() * d);
  return out;
}

}  // namespace liosam::graph::test_paths
