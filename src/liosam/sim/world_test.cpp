#include "liosam/sim/world.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace liosam::sim {
namespace {

Terrain flatTerrain(double z) {
  TerrainParams p;
  p.hill_amplitude = 0.0;
  p.bump_amplitude = 0.0;
  p.base_height = z;
  return Terrain(p, 1);
}

TEST(Terrain, FlatGroundHitAtExpectedRange) {
  const World w(flatTerrain(-1.0), {}, {}, {});
  const Vec3 dir = Vec3(1.0, 0.0, -1.0).normalized();
  const auto hit = w.raycast(Vec3(0, 0, 1), dir, 100.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range, 2.0 * std::sqrt(2.0), 1e-4);
  EXPECT_EQ(hit->kind, SurfaceKind::Ground);
  EXPECT_NEAR(hit->normal.z(), 1.0, 1e-9);
  EXPECT_FALSE(w.raycast(Vec3(0, 0, 1), Vec3(1, 0, 0.01).normalized(), 100.0));
}

TEST(Terrain, UndulatingGroundHitLiesOnSurface) {
  TerrainParams p;
  p.hill_amplitude = 3.0;
  p.hill_wavelength = 50.0;
  const Terrain t(p, 7);
  const World w(t, {}, {}, {});
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const double az = 0.031 * i, el = -0.02 - 0.002 * i;
    const Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const Vec3 o(0.0, 0.0, t.height(0, 0) + 1.5);
    const auto hit = w.raycast(o, dir, 200.0);
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(hit->point.z(), t.height(hit->point.x(), hit->point.y()), 2e-4);
    // No earlier crossing: the ray stays above ground before the hit.
    for (double s = 0.1; s < hit->range - 0.05; s += 0.1) {
      const Vec3 q = o + s * dir;
      EXPECT_GT(q.z(), t.height(q.x(), q.y()) - 1e-6);
    }
  }
  EXPECT_GT(hits, 150);
}

TEST(World, BoxHitNormalAndEdge) {
  Box b;
  b.center = Vec3(10, 0, 2);
  b.yaw = 0.3;
  b.half_size = Vec3(2, 3, 2);
  const World w(flatTerrain(0.0), {b}, {}, {});
  // Straight at the face centre along the face normal.
  const Vec3 n(std::cos(0.3), std::sin(0.3), 0.0);
  const Vec3 face = b.center - 2.0 * n;
  const Vec3 o = face - 5.0 * n;
  const auto hit = w.raycast(o, n, 50.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range, 5.0, 1e-9);
  EXPECT_NEAR(hit->normal.dot(-n), 1.0, 1e-9);
  EXPECT_EQ(hit->kind, SurfaceKind::Plane);
  EXPECT_NEAR(w.distanceToSurface(face - 0.7 * n), 0.7, 1e-9);
  // A point 1 cm off the box's vertical edge is an edge point.
  const Vec3 side(-std::sin(0.3), std::cos(0.3), 0.0);
  const Vec3 corner = b.center - 2.0 * n + 3.0 * side;
  EXPECT_EQ(w.nearestSurface(corner - 0.01 * n).kind, SurfaceKind::Edge);
  EXPECT_NEAR(w.distanceToEdge(corner - 0.01 * n), 0.01, 1e-9);
  EXPECT_EQ(w.nearestSurface(face - 0.01 * n).kind, SurfaceKind::Plane);
}

TEST(World, PoleAndCrown) {
  const Cylinder pole{5.0, 0.0, -0.5, 6.0, 0.1, 0.7f};
  const Crown crown{Vec3(0.0, 8.0, 4.0), 2.0, 1.0, 0.3f};
  const World w(flatTerrain(0.0), {}, {pole}, {crown});
  const auto hit = w.raycast(Vec3(0, 0, 1), Vec3::UnitX(), 50.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range, 4.9, 1e-9);
  EXPECT_EQ(hit->kind, SurfaceKind::Pole);
  EXPECT_NEAR(w.distanceToSurface(Vec3(5.0, 0.5, 2.0)), 0.4, 1e-9);
  // Foliage: the same key gives the same depth; over many keys some rays pass through.
  const Vec3 o(0.0, 0.0, 4.0);
  int hits = 0, passes = 0;
  for (std::uint64_t k = 0; k < 400; ++k) {
    const auto a = w.raycast(o, Vec3::UnitY(), 50.0, k);
    const auto b = w.raycast(o, Vec3::UnitY(), 50.0, k);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a) { ++passes; continue; }
    ++hits;
    EXPECT_EQ(a->range, b->range);
    EXPECT_EQ(a->kind, SurfaceKind::Vegetation);
    EXPECT_GE(a->range, 6.0 - 1e-9);
    EXPECT_LE(a->range, 10.0 + 1e-9);
    EXPECT_EQ(w.distanceToSurface(a->point), 0.0);
  }
  // Chord 4 m at density 1/m: P(pass) = exp(-4) ~ 2 %.
  EXPECT_GT(hits, 360);
  EXPECT_GT(passes, 0);
}

TEST(World, GridTraversalFindsNearestOfManyBoxes) {
  std::vector<Box> boxes;
  for (int i = 0; i < 20; ++i) {
    Box b;
    b.center = Vec3(10.0 + 7.0 * i, 0.5 * (i % 3), 1.0);
    b.half_size = Vec3(1.0, 1.0, 3.0);
    boxes.push_back(b);
  }
  const World w(flatTerrain(-2.0), boxes, {}, {}, 2.0);
  for (int i = 0; i < 20; ++i) {
    // From far along -x looking +x at height 1: hits the first box; from between boxes too.
    const Vec3 o(10.0 + 7.0 * i - 3.0, 0.0, 1.0);
    const auto hit = w.raycast(o, Vec3::UnitX(), 200.0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->range, 2.0, 1e-9);
  }
  const auto back = w.raycast(Vec3(200, 0, 1), -Vec3::UnitX(), 500.0);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->point.x(), 10.0 + 7.0 * 19 + 1.0, 1e-9);
}

}  // namespace
}  // namespace liosam::sim
