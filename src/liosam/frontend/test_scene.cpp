#include "liosam/frontend/test_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace liosam::frontend::test {
namespace {

double poleDistance(const Room& room, const Vec3& p) {
  return std::abs(std::hypot(p.x() - room.pole_x, p.y() - room.pole_y) - room.pole_radius);
}

/// Distance from p to the segment a-b.
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + s * ab - p).norm();
}

}  // namespace

std::optional<double> raycast(const Room& room, const Vec3& origin, const Vec3& dir) {
  double best = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (dir[axis] > 0.0) best = std::min(best, (room.max_corner[axis] - origin[axis]) / dir[axis]);
    if (dir[axis] < 0.0) best = std::min(best, (room.min_corner[axis] - origin[axis]) / dir[axis]);
  }
  // Vertical pole: solve |o_xy + t d_xy - c|^2 = r^2 for the smaller positive root.
  const double ox = origin.x() - room.pole_x, oy = origin.y() - room.pole_y;
  const double a = dir.x() * dir.x() + dir.y() * dir.y();
  const double b = 2.0 * (ox * dir.x() + oy * dir.y());
  const double c = ox * ox + oy * oy - room.pole_radius * room.pole_radius;
  const double disc = b * b - 4.0 * a * c;
  if (a > 0.0 && disc >= 0.0) {
    const double t = (-b - std::sqrt(disc)) / (2.0 * a);
    if (t > 0.0) best = std::min(best, t);
  }
  if (!std::isfinite(best) || best <= 0.0) return std::nullopt;
  return best;
}

double distanceToSurface(const Room& room, const Vec3& p) {
  double d = poleDistance(room, p);
  for (int axis = 0; axis < 3; ++axis) {
    d = std::min({d, std::abs(p[axis] - room.min_corner[axis]),
                  std::abs(p[axis] - room.max_corner[axis])});
  }
  return d;
}

double distanceToEdge(const Room& room, const Vec3& p) {
  double d = poleDistance(room, p);
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int cu = 0; cu < 2; ++cu) {
      for (int cv = 0; cv < 2; ++cv) {
        Vec3 a, b;
        a[axis] = room.min_corner[axis];
        b[axis] = room.max_corner[axis];
        a[u] = b[u] = cu ? room.max_corner[u] : room.min_corner[u];
        a[v] = b[v] = cv ? room.max_corner[v] : room.min_corner[v];
        d = std::min(d, segmentDistance(p, a, b));
      }
    }
  }
  return d;
}

double SpinLidar::azimuth(int column) const { return M_PI - 2.0 * M_PI * column / columns; }

SpinLidar vlp16Layout() {
  SpinLidar lidar;
  for (int r = 0; r < 16; ++r) lidar.elevations.push_back((-15.0 + 2.0 * r) * M_PI / 180.0);
  return lidar;
}

LidarScan spinScan(const Room& room, const SpinLidar& lidar,
                   const std::function<Pose(double)>& T_world_lidar, double stamp,
                   bool ring_major) {
  const int rings = static_cast<int>(lidar.elevations.size());
  LidarScan scan;
  scan.stamp = stamp;
  scan.frame_id = "lidar";
  scan.has_ring = scan.has_time = true;
  const auto fire = [&](int ring, int column) {
    const double t = lidar.time(column);
    const double az = lidar.azimuth(column), el = lidar.elevations[ring];
    const Vec3 dir_lidar(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Pose T = T_world_lidar(stamp + t);
    const Vec3 dir_world = T.rotation() * dir_lidar;
    const auto range = raycast(room, T.translation(), dir_world);
    if (!range) return;
    const Vec3 p = *range * dir_lidar;
    LidarPoint point;
    point.x = static_cast<float>(p.x());
    point.y = static_cast<float>(p.y());
    point.z = static_cast<float>(p.z());
    point.time = static_cast<float>(t);
    point.ring = ring;
    scan.points.push_back(point);
  };
  if (ring_major) {
    for (int r = 0; r < rings; ++r) {
      for (int c = 0; c < lidar.columns; ++c) fire(r, c);
    }
  } else {
    for (int c = 0; c < lidar.columns; ++c) {
      for (int r = 0; r < rings; ++r) fire(r, c);
    }
  }
  return scan;
}

}  // namespace liosam::frontend::test
