#include "liosam/frontend/neighbourhood_features.hpp"

#include <random>

#include <gtest/gtest.h>

#include "liosam/frontend/test_scene.hpp"

namespace liosam::frontend {
namespace {

/// A Livox-like non-repetitive scan of the room: a rose curve inside a 70 deg cone looking
/// along +x, densely sampled, from a sensor at the origin.
PointCloud roseScan(const test::Room& room, int n) {
  PointCloud cloud;
  const double half_fov = 35.0 * M_PI / 180.0;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n * 40.0 * M_PI;
    const double rho = half_fov * std::cos(7.07 * s);  // petals that drift over the field
    const double az = rho * std::cos(s), el = rho * std::sin(s);
    const Vec3 dir = Vec3(1.0, std::tan(az), std::tan(el)).normalized();
    if (const auto range = test::raycast(room, Vec3::Zero(), dir)) {
      cloud.push_back((*range * dir).cast<float>());
    }
  }
  return cloud;
}

TEST(Shape, LinesAndPlanes) {
  PointCloud line, plane;
  for (int i = 0; i < 10; ++i) line.emplace_back(0.1f * i, 0.f, 0.f);
  for (int i = 0; i < 9; ++i) plane.emplace_back(0.1f * (i % 3), 0.1f * (i / 3), 0.f);
  std::vector<std::uint32_t> all_line(10), all_plane(9);
  for (std::uint32_t i = 0; i < 10; ++i) all_line[i] = i;
  for (std::uint32_t i = 0; i < 9; ++i) all_plane[i] = i;
  EXPECT_NEAR(shapeOf(line, all_line).linearity, 1.0, 1e-6);
  const Shape s = shapeOf(plane, all_plane);
  EXPECT_NEAR(s.planarity, 1.0, 1e-6);
  EXPECT_NEAR(s.variation, 0.0, 1e-9);
  PointCloud corner = plane;  // fold half of the patch up: a crease
  for (auto& p : corner) {
    if (p.x() > 0.15f) p = Eigen::Vector3f(0.1f, p.y(), p.x() - 0.1f);
  }
  EXPECT_GT(shapeOf(corner, all_plane).variation, 0.04);
}

TEST(NeighbourhoodFeatures, PlanesOnWallsAndEdgesOnCreasesAndThePoleInANonRepetitiveScan) {
  test::Room room;
  room.pole_x = 5.0;
  room.pole_y = 0.5;
  const PointCloud cloud = roseScan(room, 60000);
  const FeatureSet f = extractNeighbourhoodFeatures(cloud, FeatureConfig{});
  ASSERT_GE(f.planes.size(), 100u);
  std::size_t on_plane = 0;
  for (const auto& p : f.planes) on_plane += test::distanceToSurface(room, p.cast<double>()) < 0.02;
  EXPECT_GE(on_plane, 0.95 * f.planes.size());
  ASSERT_GE(f.edges.size(), 5u);
  std::size_t on_edge = 0;
  std::size_t on_pole = 0;
  for (const auto& p : f.edges) {
    // Within a neighbourhood's reach (~2 samples) of a room edge or the pole.
    on_edge += test::distanceToEdge(room, p.cast<double>()) < 0.4;
    on_pole += std::hypot(p.x() - room.pole_x, p.y() - room.pole_y) < room.pole_radius + 0.01;
  }
  EXPECT_GE(on_edge, 0.9 * f.edges.size());
  EXPECT_GE(on_pole, 10u);
}

TEST(NeighbourhoodFeatures, TooFewPointsGiveNoFeatures) {
  const PointCloud cloud = {{1.f, 0.f, 0.f}, {2.f, 0.f, 0.f}};
  const FeatureSet f = extractNeighbourhoodFeatures(cloud, FeatureConfig{});
  EXPECT_TRUE(f.edges.empty());
  EXPECT_TRUE(f.planes.empty());
}

}  // namespace
}  // namespace liosam::frontend
