#pragma once
// Analytic test geometry for the front-end tests: a closed box room with a vertical pole,
// scanned by an ideal spinning lidar (exact ranges) that may move during the sweep.
#include <functional>
#include <optional>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::frontend::test {

struct Room {
  Vec3 min_corner = Vec3(-10.0, -6.0, -1.5);  // floor at z = -1.5
  Vec3 max_corner = Vec3(12.0, 8.0, 3.0);
  double pole_x = 4.0, pole_y = 2.5, pole_radius = 0.15;  // floor to ceiling
};

/// Range to the first surface hit from `origin` (inside the room) along unit `dir`.
std::optional<double> raycast(const Room& room, const Vec3& origin, const Vec3& dir);
/// Distance to the nearest surface (walls, floor, ceiling, pole).
double distanceToSurface(const Room& room, const Vec3& p);
/// Distance to the nearest line feature: the 12 edges of the room or the pole's surface.
double distanceToEdge(const Room& room, const Vec3& p);

struct SpinLidar {
  std::vector<double> elevations;  // rad, ring 0 lowest
  int columns = 1800;
  double period = 0.1;
  /// Column c fires at time period * c / columns, azimuth pi - 2 pi c / columns (clockwise
  /// from behind the sensor).
  double azimuth(int column) const;
  double time(int column) const { return period * column / columns; }
};

SpinLidar vlp16Layout();

/// One sweep; points in the lidar frame at their firing time, stored column by column
/// (`ring_major` = false) or ring by ring, with ring and time set.
LidarScan spinScan(const Room& room, const SpinLidar& lidar,
                   const std::function<Pose(double)>& T_world_lidar, double stamp,
                   bool ring_major = false);

}  // namespace liosam::frontend::test
