#include "liosam/registration/correspondence.hpp"

#include <gtest/gtest.h>

#include "liosam/registration/test_scene.hpp"

namespace liosam::registration {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void expectIdentical(const Correspondences& a, const Correspondences& b) {
  ASSERT_EQ(a.lines.size(), b.lines.size());
  ASSERT_EQ(a.planes.size(), b.planes.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    EXPECT_EQ(a.lines[i].point_lidar, b.lines[i].point_lidar);
    EXPECT_EQ(a.lines[i].line_point, b.lines[i].line_point);
    EXPECT_EQ(a.lines[i].direction, b.lines[i].direction);
    EXPECT_EQ(a.lines[i].weight, b.lines[i].weight);
  }
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    EXPECT_EQ(a.planes[i].point_lidar, b.planes[i].point_lidar);
    EXPECT_EQ(a.planes[i].normal, b.planes[i].normal);
    EXPECT_EQ(a.planes[i].offset, b.planes[i].offset);
    EXPECT_EQ(a.planes[i].weight, b.planes[i].weight);
  }
}

TEST(Associator, ReusedNeighboursGiveExactlyWhatAFreshSearchGives) {
  const test_scene::Scene scene = test_scene::street();
  const LocalMap map = test_scene::mapAlong(scene, 0.0, 25);
  const Pose truth = test_scene::poseAlong(25.4);
  const test_scene::Features f = test_scene::scan(scene, truth, 3);
  Associator associator(map, f.edges, f.planes);
  const long points = static_cast<long>(f.edges.size() + f.planes.size());
  // A Gauss-Newton-like approach to the truth: large, then ever smaller moves.
  long searches_before = 0;
  for (double scale : {1.0, 0.3, 0.05, 0.01, 0.002, 0.0}) {
    const Pose T = test_scene::perturb(truth, 0.5 * scale, 5.0 * kDeg * scale);
    expectIdentical(associator.associate(T), findCorrespondences(map, f.edges, f.planes, T));
    const long searched = associator.searches() - searches_before;
    searches_before = associator.searches();
    if (scale == 1.0) EXPECT_EQ(searched, points);
    if (scale <= 0.002) EXPECT_LT(searched, points / 4);  // most points kept their neighbours
  }
}

TEST(Associator, MatchesTheLoamRules) {
  // Edge map: a vertical line of points; plane map: a horizontal grid.
  LocalMap map;
  PointCloud line, grid;
  for (int i = -10; i <= 10; ++i) line.emplace_back(2.f, 0.f, 0.25f * i);
  for (int i = -10; i <= 10; ++i) {
    for (int j = -10; j <= 10; ++j) grid.emplace_back(0.4f * i + 0.2f, 0.4f * j + 0.2f, -1.f);
  }
  map.addKeyframe(0, line, grid);
  const PointCloud edges = {{2.1f, 0.05f, 0.3f}, {5.f, 5.f, 5.f}};
  const PointCloud planes = {{0.3f, 0.1f, -0.9f}, {0.3f, 0.1f, 3.f}};
  const Correspondences c = findCorrespondences(map, edges, planes, Pose::Identity());
  ASSERT_EQ(c.lines.size(), 1u);  // the far edge point has no neighbours within 1 m
  EXPECT_NEAR(std::abs(c.lines[0].direction.z()), 1.0, 1e-9);
  EXPECT_NEAR(c.lines[0].line_point.x(), 2.0, 1e-6);
  ASSERT_EQ(c.planes.size(), 1u);
  EXPECT_NEAR(std::abs(c.planes[0].normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(c.planes[0].normal.dot(planes[0].cast<double>()) + c.planes[0].offset,
              0.1 * c.planes[0].normal.z(), 1e-6);
  EXPECT_NEAR(c.planes[0].weight, robustWeight(0.1, AssociationParams{}.kernel_scale), 1e-6);
}

TEST(Associator, NeighboursOnALineAreNoPlane) {
  // One lidar ring on flat ground: the 5 nearest map points of a ground point are collinear,
  // so a PCA "plane" through them could be tilted any way about the ring.
  LocalMap ring_map, two_rings;
  PointCloud ring, rings;
  for (int i = -10; i <= 10; ++i) {
    ring.emplace_back(0.2f * i, 5.f, -1.f);
    rings.emplace_back(0.2f * i, 5.f, -1.f);
    rings.emplace_back(0.2f * i + 0.1f, 5.4f, -1.f);
  }
  ring_map.addKeyframe(0, {}, ring);
  two_rings.addKeyframe(0, {}, rings);
  const PointCloud planes = {{0.05f, 5.2f, -0.98f}};
  EXPECT_TRUE(findCorrespondences(ring_map, {}, planes, Pose::Identity()).planes.empty());
  const Correspondences c = findCorrespondences(two_rings, {}, planes, Pose::Identity());
  ASSERT_EQ(c.planes.size(), 1u);
  EXPECT_NEAR(std::abs(c.planes[0].normal.z()), 1.0, 1e-6);
  // Without the spread test (LOAM's rules alone) the single ring gives a match.
  AssociationParams loam;
  loam.plane_min_spread = 0.0;
  EXPECT_EQ(findCorrespondences(ring_map, {}, planes, Pose::Identity(), loam).planes.size(), 1u);
}

}  // namespace
}  // namespace liosam::registration
