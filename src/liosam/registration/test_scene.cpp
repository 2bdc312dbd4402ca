#include "liosam/registration/test_scene.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "liosam/core/so3.hpp"
#include "liosam/registration/voxel_downsample.hpp"

namespace liosam::registration::test_scene {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEdgeBand = 0.08;  // m from a vertical box edge counts as edge

struct Hit {
  double range = std::numeric_limits<double>::infinity();
  bool edge = false;
};

double groundHeight(const Scene& scene, double x, double y) {
  if (scene.ground_wave == 0.0) return scene.ground_z;
  return scene.ground_z +
         scene.ground_wave * (std::sin(0.3 * x + 0.5) + 0.7 * std::cos(0.23 * y) + 0.02 * x);
}

void hitBox(const Box& box, const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit* hit) {
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d(a)) < 1e-12) {
      if (o(a) < box.lo(a) || o(a) > box.hi(a)) return;
      continue;
    }
    double t0 = (box.lo(a) - o(a)) / d(a);
    double t1 = (box.hi(a) - o(a)) / d(a);
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      axis = a;
    }
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_near <= 0.0 || t_near >= hit->range) return;
  const Eigen::Vector3d p = o + t_near * d;
  bool edge = false;
  if (axis == 0 || axis == 1) {
    const int other = 1 - axis;
    edge = std::min(std::abs(p(other) - box.lo(other)), std::abs(p(other) - box.hi(other))) <
           kEdgeBand;
  }
  *hit = {t_near, edge};
}

void hitPole(const Scene& scene, const Pole& pole, const Eigen::Vector3d& o,
             const Eigen::Vector3d& d, Hit* hit) {
  const Eigen::Vector2d oc = o.head<2>() - pole.center;
  const double a = d.head<2>().squaredNorm();
  const double b = 2.0 * d.head<2>().dot(oc);
  const double c = oc.squaredNorm() - pole.radius * pole.radius;
  const double disc = b * b - 4.0 * a * c;
  if (a < 1e-12 || disc < 0.0) return;
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t <= 0.0 || t >= hit->range) return;
  const double z = o.z() + t * d.z();
  if (z < scene.ground_z - 1.0 || z > scene.ground_z + pole.height) return;
  *hit = {t, true};
}

void hitGround(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
               Hit* hit) {
  const auto above = [&](double s) {
    const Eigen::Vector3d p = o + s * d;
    return p.z() - groundHeight(scene, p.x(), p.y());
  };
  const double limit = std::min(hit->range, scene.max_range);
  if (scene.ground_wave == 0.0) {
    if (d.z() >= 0.0) return;
    const double s = (scene.ground_z - o.z()) / d.z();
    if (s > 0.0 && s < limit) *hit = {s, false};
    return;
  }
  constexpr double kStep = 0.25;
  double s0 = 0.0;
  for (double s1 = kStep; s1 < limit + kStep; s0 = s1, s1 += kStep) {
    if (above(s1) > 0.0) continue;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (s0 + s1);
      (above(mid) > 0.0 ? s0 : s1) = mid;
    }
    if (s1 < limit) *hit = {s1, false};
    return;
  }
}

}  // namespace

Scene street() {
  Scene scene;
  scene.ground_wave = 0.15;
  for (int side = -1; side <= 1; side += 2) {
    double x = side > 0 ? -30.0 : -27.0;
    for (int i = 0; x < 130.0; ++i) {
      const double width = 6.0 + (i * 37 + side * 5 + 7) % 7;
      const double setback = 8.0 + (i * 7 + side + 3) % 3;
      const double height = 6.0 + (i * 11 + 4) % 9;
      const double y0 = side > 0 ? setback : -setback - 10.0;
      scene.boxes.push_back({Eigen::Vector3d(x, y0, scene.ground_z - 2.0),
                             Eigen::Vector3d(x + width, y0 + 10.0, scene.ground_z + height)});
      x += width + 2.0 + (i * 13 + 2) % 3;
    }
  }
  for (int i = 0; i < 18; ++i) {
    scene.poles.push_back({Eigen::Vector2d(-20.0 + 9.0 * i, i % 2 == 0 ? 5.5 : -5.5), 0.12, 5.0});
  }
  return scene;
}

Scene corridor() {
  Scene scene;
  scene.ground_z = -1.0;
  scene.boxes.push_back({Eigen::Vector3d(-300, 2.0, -2.0), Eigen::Vector3d(300, 2.5, 3.0)});
  scene.boxes.push_back({Eigen::Vector3d(-300, -2.5, -2.0), Eigen::Vector3d(300, -2.0, 3.0)});
  return scene;
}

Features scan(const Scene& scene, const Pose& T_world_lidar, std::uint32_t seed,
              const ScanOptions& options) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, options.range_noise);
  PointCloud edges, planes;
  const Eigen::Vector3d o = T_world_lidar.translation();
  for (int ring = 0; ring < 16; ++ring) {
    const double elevation = (-15.0 + 2.0 * ring) * kPi / 180.0;
    for (int column = 0; column < 1800; ++column) {
      const double azimuth = column * 0.2 * kPi / 180.0;
      const Eigen::Vector3d dir_lidar(std::cos(elevation) * std::cos(azimuth),
                                      std::cos(elevation) * std::sin(azimuth),
                                      std::sin(elevation));
      const Eigen::Vector3d d = T_world_lidar.linear() * dir_lidar;
      Hit hit;
      hit.range = scene.max_range;
      for (const Box& box : scene.boxes) hitBox(box, o, d, &hit);
      for (const Pole& pole : scene.poles) hitPole(scene, pole, o, d, &hit);
      hitGround(scene, o, d, &hit);
      const double range = hit.range + noise(rng);
      if (hit.range >= scene.max_range || range < 1.0) continue;
      (hit.edge ? edges : planes).push_back((range * dir_lidar).cast<float>());
    }
  }
  return {voxelDownsample(edges, options.edge_leaf), voxelDownsample(planes, options.plane_leaf)};
}

Pose poseAlong(double x) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, 0.3 * std::sin(0.2 * x), 0.0);
  T.linear() = so3::exp<double>(Eigen::Vector3d(0.01, -0.01, 0.05 * std::sin(0.3 * x)))
                   .toRotationMatrix();
  return T;
}

LocalMap mapAlong(const Scene& scene, double first_x, int count, const LocalMapParams& params,
                  const ScanOptions& options) {
  LocalMap map(params);
  for (int i = 0; i < count; ++i) {
    const Pose T = poseAlong(first_x + i);
    const Features f = scan(scene, T, 1000u + static_cast<std::uint32_t>(i), options);
    map.addKeyframe(i, transformCloud(f.edges, T), transformCloud(f.planes, T));
  }
  return map;
}

Pose perturb(const Pose& T, double translation, double rotation) {
  Pose out = T;
  out.translation() += translation * Eigen::Vector3d(0.6, -0.48, 0.64);
  out.linear() = T.linear() *
                 so3::exp<double>(rotation * Eigen::Vector3d(0.48, 0.6, -0.64)).toRotationMatrix();
  return out;
}

}  // namespace liosam::registration::test_scene
