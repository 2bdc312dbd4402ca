#pragma once
// Solid shapes of the simulated world and their ray / distance queries. All in world
// coordinates (z up), double precision. Boxes turn about z only (buildings, walls, cars);
// cylinders are vertical (poles, trunks); crowns are spheres that scatter a ray at a random
// depth (tree foliage: sparse, noisy returns).
#include <cstdint>
#include <optional>

#include "liosam/core/types.hpp"

namespace liosam::sim {

/// What a surface is, as a front end would classify it.
enum class SurfaceKind { Ground, Plane, Edge, Pole, Vegetation };

const char* toString(SurfaceKind kind);

struct Box {
  Vec3 center = Vec3::Zero();
  double yaw = 0.0;                    // rad, about world z
  Vec3 half_size = Vec3::Ones();       // half extents along the box's own axes
  float reflectivity = 0.5f;           // 0..1, scales the intensity
};

struct Cylinder {
  double cx = 0.0, cy = 0.0;
  double z_min = 0.0, z_max = 1.0;
  double radius = 0.1;
  float reflectivity = 0.5f;
};

struct Crown {
  Vec3 center = Vec3::Zero();
  double radius = 2.0;
  double density = 0.5;  // 1/m: a ray inside the crown stops within 1/density on average
  float reflectivity = 0.3f;
};

/// A ray intersection: parameter t along a unit direction and the outward surface normal.
struct ShapeHit {
  double t = 0.0;
  Vec3 normal = Vec3::UnitZ();
};

std::optional<ShapeHit> intersect(const Box& box, const Vec3& o, const Vec3& d, double t_max);
std::optional<ShapeHit> intersect(const Cylinder& cyl, const Vec3& o, const Vec3& d,
                                  double t_max);
/// The depth where a crown stops the ray is drawn from `ray_key` (same key, same depth);
/// callers mix the crown's identity into the key.
std::optional<ShapeHit> intersect(const Crown& crown, const Vec3& o, const Vec3& d,
                                  double t_max, std::uint64_t ray_key);

/// Signed distance (negative inside).
double signedDistance(const Box& box, const Vec3& p);
double signedDistance(const Cylinder& cyl, const Vec3& p);
/// Distance to the crown volume (0 inside: foliage fills it).
double distanceToVolume(const Crown& crown, const Vec3& p);
/// Distance from p to the nearest of the box's 12 edges.
double distanceToEdges(const Box& box, const Vec3& p);

/// Point in the box frame (centre origin, axes of the box).
Vec3 toBoxFrame(const Box& box, const Vec3& p);
/// Horizontal radius of the box footprint's circumscribed circle.
double footprintRadius(const Box& box);

}  // namespace liosam::sim
