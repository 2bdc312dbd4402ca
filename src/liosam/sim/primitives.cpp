#include "liosam/sim/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "liosam/sim/random.hpp"

namespace liosam::sim {

const char* toString(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::Ground: return "ground";
    case SurfaceKind::Plane: return "plane";
    case SurfaceKind::Edge: return "edge";
    case SurfaceKind::Pole: return "pole";
    case SurfaceKind::Vegetation: return "vegetation";
  }
  return "unknown";
}

namespace {
Vec3 rotateZ(const Vec3& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z());
}
}  // namespace

Vec3 toBoxFrame(const Box& box, const Vec3& p) { return rotateZ(p - box.center, -box.yaw); }

double footprintRadius(const Box& box) { return std::hypot(box.half_size.x(), box.half_size.y()); }

std::optional<ShapeHit> intersect(const Box& box, const Vec3& o, const Vec3& d, double t_max) {
  const Vec3 lo = toBoxFrame(box, o);
  const Vec3 ld = rotateZ(d, -box.yaw);
  double t_near = 0.0, t_far = t_max;
  int axis_near = -1;
  double sign_near = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double h = box.half_size[a];
    if (std::abs(ld[a]) < 1e-12) {
      if (std::abs(lo[a]) > h) return std::nullopt;
      continue;
    }
    const double inv = 1.0 / ld[a];
    double t0 = (-h - lo[a]) * inv, t1 = (h - lo[a]) * inv;
    double sign = -1.0;  // entering through the face at -h
    if (t0 > t1) {
      std::swap(t0, t1);
      sign = 1.0;
    }
    if (t0 > t_near) {
      t_near = t0;
      axis_near = a;
      sign_near = sign;
    }
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::nullopt;
  }
  if (axis_near < 0) return std::nullopt;  // origin inside the box
  Vec3 n = Vec3::Zero();
  n[axis_near] = sign_near;
  return ShapeHit{t_near, rotateZ(n, box.yaw)};
}

std::optional<ShapeHit> intersect(const Cylinder& cyl, const Vec3& o, const Vec3& d,
                                  double t_max) {
  const double ox = o.x() - cyl.cx, oy = o.y() - cyl.cy;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double r2 = cyl.radius * cyl.radius;
  // Side surface.
  if (a > 1e-14) {
    const double b = ox * d.x() + oy * d.y();
    const double c = ox * ox + oy * oy - r2;
    const double disc = b * b - a * c;
    if (disc >= 0.0 && c > 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > 0.0 && t <= t_max) {
        const double z = o.z() + t * d.z();
        if (z >= cyl.z_min && z <= cyl.z_max) {
          const Vec3 n(ox + t * d.x(), oy + t * d.y(), 0.0);
          return ShapeHit{t, n.normalized()};
        }
      }
    }
  }
  // Top cap (the bottom is buried in the ground).
  if (d.z() < 0.0 && o.z() > cyl.z_max) {
    const double t = (cyl.z_max - o.z()) / d.z();
    const double x = ox + t * d.x(), y = oy + t * d.y();
    if (t <= t_max && x * x + y * y <= r2) return ShapeHit{t, Vec3::UnitZ()};
  }
  return std::nullopt;
}

std::optional<ShapeHit> intersect(const Crown& crown, const Vec3& o, const Vec3& d,
                                  double t_max, std::uint64_t ray_key) {
  const Vec3 q = o - crown.center;
  const double b = q.dot(d);
  const double c = q.squaredNorm() - crown.radius * crown.radius;
  const double disc = b * b - c;
  if (disc <= 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double t_in = std::max(-b - s, 0.0), t_out = std::min(-b + s, t_max);
  if (t_in >= t_out) return std::nullopt;
  // Exponential free path through the foliage, from this ray's own key.
  const double u = toUnit(hashKey(ray_key, 0xc4f0ull));
  const double t = t_in - std::log(u) / crown.density;
  if (t >= t_out) return std::nullopt;
  // Leaves face every way: a normal mixed from the ray and the crown's radial direction.
  const Vec3 radial = (q + t * d).normalized();
  return ShapeHit{t, (radial - d).normalized()};
}

double signedDistance(const Box& box, const Vec3& p) {
  const Vec3 q = toBoxFrame(box, p).cwiseAbs() - box.half_size;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

double signedDistance(const Cylinder& cyl, const Vec3& p) {
  const double dr = std::hypot(p.x() - cyl.cx, p.y() - cyl.cy) - cyl.radius;
  const double dz = std::max(cyl.z_min - p.z(), p.z() - cyl.z_max);
  const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  return outside + std::min(std::max(dr, dz), 0.0);
}

double distanceToVolume(const Crown& crown, const Vec3& p) {
  return std::max((p - crown.center).norm() - crown.radius, 0.0);
}

double distanceToEdges(const Box& box, const Vec3& p) {
  const Vec3 q = toBoxFrame(box, p).cwiseAbs();  // symmetric: one octant suffices
  const Vec3& h = box.half_size;
  double best = std::numeric_limits<double>::infinity();
  // An edge along axis a sits at the corner (h[b], h[c]) of the other two axes.
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double along = std::max(q[a] - h[a], 0.0);
    const double db = q[b] - h[b], dc = q[c] - h[c];
    best = std::min(best, std::sqrt(along * along + db * db + dc * dc));
  }
  return best;
}

}  // namespace liosam::sim
