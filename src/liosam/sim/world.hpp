#pragma once
// The simulated world: a terrain heightfield plus boxes, cylinders and tree crowns, with a
// uniform 2-D grid over the primitives so a ray only tests the shapes of the cells it crosses.
// Immutable after construction; all queries are const and thread-safe.
#include <cstdint>
#include <optional>
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/sim/primitives.hpp"
#include "liosam/sim/terrain.hpp"

namespace liosam::sim {

/// First surface met by a ray.
struct Hit {
  double range = 0.0;        // m along the unit direction
  Vec3 point = Vec3::Zero();  // world
  Vec3 normal = Vec3::UnitZ();
  SurfaceKind kind = SurfaceKind::Ground;
  float reflectivity = 0.f;  // 0..1
};

/// Nearest surface to a point.
struct SurfaceQuery {
  double distance = 0.0;  // m, unsigned
  SurfaceKind kind = SurfaceKind::Ground;
};

class World {
 public:
  /// A hit or a point within this distance of a box edge is classified as Edge.
  static constexpr double kEdgeMargin = 0.05;

  World() = default;
  World(Terrain terrain, std::vector<Box> boxes, std::vector<Cylinder> cylinders,
        std::vector<Crown> crowns, double cell_size = 4.0);

  /// First hit of origin + t * dir (dir is normalised here) for t in (0, max_range].
  /// `ray_key` seeds the random depth at which foliage stops the ray.
  std::optional<Hit> raycast(const Vec3& origin, const Vec3& dir, double max_range,
                             std::uint64_t ray_key = 0) const;

  /// Unsigned distance from p to the nearest surface (terrain distance is along its normal,
  /// accurate for gentle slopes; inside a crown counts as 0).
  double distanceToSurface(const Vec3& p_world) const { return nearestSurface(p_world).distance; }
  SurfaceQuery nearestSurface(const Vec3& p_world) const;
  /// Distance to the nearest edge of any box (infinity when there are no boxes).
  double distanceToEdge(const Vec3& p_world) const;

  const Terrain& terrain() const { return terrain_; }
  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }
  const std::vector<Crown>& crowns() const { return crowns_; }

 private:
  enum Type : std::uint32_t { kBox = 0, kCylinder = 1, kCrown = 2 };
  static constexpr std::uint32_t kTypeShift = 30;

  void buildGrid();
  void insert(std::uint32_t ref, double x0, double y0, double x1, double y1,
              std::vector<std::vector<std::uint32_t>>& cells) const;
  bool cellIndex(double x, double y, int& ix, int& iy) const;
  /// Calls f(ref) for every primitive in cells overlapping the square |q - p|_inf <= r.
  template <typename F>
  void forEachNear(double x, double y, double r, F&& f) const;
  void testCell(int cell, const Vec3& o, const Vec3& d, std::uint64_t ray_key, double& best_t,
                Hit& best) const;

  Terrain terrain_;
  std::vector<Box> boxes_;
  std::vector<Cylinder> cylinders_;
  std::vector<Crown> crowns_;
  double cell_ = 4.0;
  double x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  double top_z_ = 0.0;                  // highest point of any primitive
  std::vector<std::uint32_t> cell_start_;  // CSR offsets, size nx*ny + 1
  std::vector<std::uint32_t> refs_;
};

}  // namespace liosam::sim
