#include "liosam/registration/voxel_map.hpp"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "liosam/registration/local_map.hpp"

namespace liosam::registration {
namespace {

PointCloud randomCloud(std::uint32_t seed, int n, float extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  PointCloud points(n);
  for (auto& p : points) p = {u(rng), u(rng), 0.3f * u(rng)};
  return points;
}

/// Brute-force reference: all points within the radius with their squared distances, in
/// VoxelMap's order (distance, then x, y, z).
std::vector<std::pair<double, Eigen::Vector3d>> bruteForceKnn(const PointCloud& points, const Eigen::Vector3d& q,
                                                           double radius) {
  std::vector<std::pair<double, Eigen::Vector3d>> within;
  for (const auto& pf : points) {
    const double d2 = squaredDistance(pf, q);
    if (d2 <= radius * radius) within.emplace_back(d2, pf.cast<double>());
  }
  std::sort(within.begin(), within.end(), [](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    return std::lexicographical_compare(a.second.data(), a.second.data() + 3, b.second.data(),
                                        b.second.data() + 3);
  });
  return within;
}

void expectSameMap(const VoxelMap& a, const VoxelMap& b) {
  const PointCloud pa = a.points();
  const PointCloud pb = b.points();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_EQ(pa[i], pb[i]) << i;
}

TEST(VoxelMap, KnnEqualsBruteForceWithinTheRadius) {
  VoxelMap map(0.4, 1.0);
  for (int id = 0; id < 5; ++id) map.add(id, randomCloud(10 + id, 3000, 8.f));
  const PointCloud points = map.points();
  EXPECT_EQ(points.size(), map.size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-9.0, 9.0);
  int with_neighbours = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // z drawn first, then y, then x: the order GCC evaluates q(u(rng), u(rng), 0.3 * u(rng))
    // in, spelled out so a Clang build (left to right) queries the same points.
    const double qz = 0.3 * u(rng);
    const double qy = u(rng);
    const double qx = u(rng);
    const Eigen::Vector3d q(qx, qy, qz);
    for (int k : {1, 5, 16}) {
      const Neighbors got = map.knn(q, k);
      const auto expected = bruteForceKnn(points, q, 1.0);
      ASSERT_EQ(got.size, std::min<int>(k, expected.size()));
      for (int i = 0; i < got.size; ++i) {
        ASSERT_EQ(got.points[i], expected[i].second);
        ASSERT_EQ(got.squared_distances[i], expected[i].first);
      }
      if (got.size == k) ++with_neighbours;
    }
  }
  EXPECT_GT(with_neighbours, 3000);  // the test exercises full neighbour sets
}

TEST(VoxelMap, PointsAreLeafCentroidsOfAllKeyframes) {
  VoxelMap map(1.0, 1.0);
  map.add(0, {{0.2f, 0.2f, 0.2f}, {0.4f, 0.2f, 0.2f}});
  map.add(1, {{0.6f, 0.8f, 0.2f}, {-0.5f, 0.5f, 0.5f}});
  const PointCloud points = map.points();
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].isApprox(Eigen::Vector3f(-0.5f, 0.5f, 0.5f)));
  EXPECT_TRUE(points[1].isApprox(Eigen::Vector3f(0.4f, 0.4f, 0.2f)));
}

TEST(VoxelMap, RemoveRestoresTheMapWithoutTheKeyframe) {
  VoxelMap all(0.2, 1.0);
  VoxelMap without(0.2, 1.0);
  for (int id = 0; id < 4; ++id) {
    const PointCloud cloud = randomCloud(100 + id, 4000, 5.f);
    all.add(id, cloud);
    if (id != 1) without.add(id, cloud);
  }
  EXPECT_TRUE(all.remove(1));
  EXPECT_FALSE(all.remove(1));
  EXPECT_FALSE(all.contains(1));
  EXPECT_EQ(all.size(), without.size());
  expectSameMap(all, without);
  const Eigen::Vector3d q(0.3, -0.2, 0.1);
  const Neighbors a = all.knn(q, 5);
  const Neighbors b = without.knn(q, 5);
  ASSERT_EQ(a.size, b.size);
  for (int i = 0; i < a.size; ++i) EXPECT_EQ(a.points[i], b.points[i]);
  for (int id : {0, 2, 3}) all.remove(id);
  EXPECT_EQ(all.size(), 0u);
  EXPECT_EQ(all.knn(q, 5).size, 0);
}

TEST(VoxelMap, ContentDoesNotDependOnInsertionOrder) {
  VoxelMap forward(0.4, 1.0);
  VoxelMap backward(0.4, 1.0);
  for (int id = 0; id < 4; ++id) forward.add(id, randomCloud(200 + id, 2000, 4.f));
  for (int id = 3; id >= 0; --id) backward.add(id, randomCloud(200 + id, 2000, 4.f));
  expectSameMap(forward, backward);
}

TEST(VoxelMap, RejectsDuplicateIdsAndBadArguments) {
  VoxelMap map(0.4, 1.0);
  map.add(7, {{0.f, 0.f, 0.f}});
  EXPECT_THROW(map.add(7, {}), std::invalid_argument);
  EXPECT_THROW(map.knn(Eigen::Vector3d::Zero(), 0), std::invalid_argument);
  EXPECT_THROW(map.knn(Eigen::Vector3d::Zero(), Neighbors::kCapacity + 1), std::invalid_argument);
  EXPECT_THROW(VoxelMap(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(VoxelMap(0.001, 0.6), std::invalid_argument);  // 1200 leaves per cell side
  EXPECT_NO_THROW(VoxelMap(0.001, 0.5));
}

TEST(LocalMap, RemovingKeyframesLeavesTheMapOfTheOthers) {
  LocalMap map;
  LocalMap reference;
  for (int id = 0; id < 6; ++id) {
    map.addKeyframe(id, randomCloud(300 + id, 300, 3.f), randomCloud(400 + id, 1000, 3.f));
  }
  for (int id = 0; id < 3; ++id) EXPECT_TRUE(map.removeKeyframe(id));
  EXPECT_EQ(map.keyframeIds(), (std::deque<int>{3, 4, 5}));
  EXPECT_FALSE(map.contains(2));
  for (int id = 3; id < 6; ++id) {
    reference.addKeyframe(id, randomCloud(300 + id, 300, 3.f), randomCloud(400 + id, 1000, 3.f));
  }
  expectSameMap(map.edges(), reference.edges());
  expectSameMap(map.planes(), reference.planes());
  EXPECT_TRUE(map.removeKeyframe(4));
  EXPECT_FALSE(map.removeKeyframe(4));
  EXPECT_EQ(map.keyframeIds(), (std::deque<int>{3, 5}));
}

}  // namespace
}  // namespace liosam::registration
