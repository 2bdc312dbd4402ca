#include "liosam/frontend/feature_extraction.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/frontend/test_scene.hpp"

namespace liosam::frontend {
namespace {

struct RoomFeatures {
  test::Room room;
  FeatureSet features;
};

RoomFeatures roomFeatures() {
  RoomFeatures out;
  const LidarScan scan = test::spinScan(out.room, test::vlp16Layout(),
                                        [](double) { return Pose::Identity(); }, 0.0);
  LidarConfig lidar;
  ProjectionCounts counts;
  const ProjectedScan projected = projectToRangeImage(scan.points, lidar, &counts);
  PointCloud points;
  for (const auto& p : projected.points) points.push_back(p.xyz);
  out.features = extractRingFeatures(projected, points, FeatureConfig{});
  return out;
}

TEST(ExtractRingFeatures, EdgesOnRoomEdgesAndThePolePlanesOnSurfaces) {
  const RoomFeatures r = roomFeatures();
  ASSERT_GE(r.features.edges.size(), 20u);
  ASSERT_GE(r.features.planes.size(), 100u);
  std::size_t on_edge = 0, on_pole = 0;
  for (const auto& p : r.features.edges) {
    on_edge += test::distanceToEdge(r.room, p.cast<double>()) < 0.1;
    on_pole += std::hypot(p.x() - r.room.pole_x, p.y() - r.room.pole_y) < r.room.pole_radius + 0.01;
  }
  EXPECT_GE(on_edge, 0.9 * r.features.edges.size());
  EXPECT_GE(on_pole, 16u);  // the pole is an edge on every ring
  std::size_t on_plane = 0;
  for (const auto& p : r.features.planes) {
    on_plane += test::distanceToSurface(r.room, p.cast<double>()) < 0.01 &&
                test::distanceToEdge(r.room, p.cast<double>()) > 0.05;
  }
  EXPECT_GE(on_plane, 0.95 * r.features.planes.size());
  EXPECT_GT(r.features.plane_candidates, r.features.planes.size());
}

TEST(ExtractRingFeatures, AtMostTwentyEdgesPerSectorAndNeighboursSuppressed) {
  // One ring of 600 points with a sharp spike every 3 points: every spike is an edge
  // candidate, but picking one suppresses its +-5 neighbours.
  ProjectedScan scan;
  scan.rows = 1;
  scan.columns = 600;
  PointCloud points;
  for (int i = 0; i < 600; ++i) {
    ProjectedPoint p;
    p.range = i % 3 == 0 ? 8.f : 10.f;
    p.column = i;
    p.xyz = Eigen::Vector3f(static_cast<float>(i), 0.f, 0.f);  // x = index, to find it back
    scan.points.push_back(p);
    points.push_back(p.xyz);
  }
  scan.row_begin = {0, 600};
  SmoothnessParams smoothness;
  smoothness.occlusion_depth = 100.f;  // isolate the selection from the occlusion rule
  smoothness.parallel_ratio = 1.f;
  const FeatureSet f = extractRingFeatures(scan, points, FeatureConfig{}, smoothness);
  EXPECT_LE(f.edges.size(), 6u * 20u);
  EXPECT_GE(f.edges.size(), 6u * 10u);  // 98 points per sector, one edge per 6 at least
  std::vector<int> picked;
  for (const auto& p : f.edges) picked.push_back(static_cast<int>(p.x()));
  std::sort(picked.begin(), picked.end());
  for (std::size_t k = 1; k < picked.size(); ++k) EXPECT_GT(picked[k] - picked[k - 1], 5);
  EXPECT_TRUE(f.planes.empty());  // every window sees spikes: nothing is smooth

  SectorParams capped;
  capped.max_edges_per_sector = 5;
  EXPECT_EQ(extractRingFeatures(scan, points, FeatureConfig{}, smoothness, capped).edges.size(),
            6u * 5u);
}

TEST(ExtractRingFeatures, TheSilhouetteInTheNextSectorIsNotReplacedByItsNeighbour) {
  // 120 points, 6 sectors of 20: an object at 10 m over points 10..20 in front of a
  // background at 30 m. Its right silhouette, 20, opens sector 1; sector 0 (picked first)
  // holds 15..19, which owe their smoothness to the same jump. Only 20 may be the edge.
  ProjectedScan scan;
  scan.rows = 1;
  scan.columns = 120;
  PointCloud points;
  for (int i = 0; i < 120; ++i) {
    ProjectedPoint p;
    p.range = i >= 10 && i <= 20 ? 10.f : 30.f;
    p.column = i;
    const float azimuth = 2.f * static_cast<float>(M_PI) * static_cast<float>(i) / 120.f;
    p.xyz = p.range * Eigen::Vector3f(std::cos(azimuth), std::sin(azimuth), 0.f);
    scan.points.push_back(p);
    points.push_back(p.xyz);
  }
  scan.row_begin = {0, 120};
  const FeatureSet f = extractRingFeatures(scan, points, FeatureConfig{});
  std::vector<int> picked;
  for (const auto& p : f.edges) {
    const double azimuth = std::atan2(p.y(), p.x());
    picked.push_back(static_cast<int>(std::lround(azimuth / (2.0 * M_PI) * 120.0) + 120) % 120);
  }
  std::sort(picked.begin(), picked.end());
  EXPECT_EQ(picked, (std::vector<int>{10, 20}));  // both silhouettes, nothing beside them
}

}  // namespace
}  // namespace liosam::frontend
