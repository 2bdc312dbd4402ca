#include "liosam/frontend/voxel_downsample.hpp"

#include <algorithm>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace liosam::frontend {
namespace {

TEST(VoxelDownsample, ReplacesEachVoxelByItsCentroid) {
  const PointCloud points = {{0.1f, 0.1f, 0.1f}, {0.3f, 0.3f, 0.1f}, {1.2f, 0.1f, 0.1f},
                             {-0.1f, 0.1f, 0.1f}};
  const PointCloud out = voxelDownsample(points, 0.5);
  ASSERT_EQ(out.size(), 3u);
  // Ordered by voxel index: x = -1, then x = 0, then x = 2.
  EXPECT_NEAR(out[0].x(), -0.1f, 1e-6f);
  EXPECT_NEAR(out[1].x(), 0.2f, 1e-6f);
  EXPECT_NEAR(out[1].y(), 0.2f, 1e-6f);
  EXPECT_NEAR(out[2].x(), 1.2f, 1e-6f);
}

TEST(VoxelDownsample, ResultDoesNotDependOnInputOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  PointCloud points(2000);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  PointCloud shuffled = points;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const PointCloud a = voxelDownsample(points, 1.0);
  const PointCloud b = voxelDownsample(shuffled, 1.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].isApprox(b[i], 1e-5f)) << i;
  EXPECT_LE(a.size(), 1000u);
}

TEST(VoxelDownsample, DropsNonFinitePointsAndPassesThroughWithoutLeaf) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const PointCloud points = {{0.f, 0.f, 0.f}, {nan, 0.f, 0.f}, {0.01f, 0.f, 0.f}};
  EXPECT_EQ(voxelDownsample(points, 1.0).size(), 1u);
  EXPECT_EQ(voxelDownsample(points, 0.0).size(), 2u);
}

TEST(VoxelRepresentatives, PicksTheFirstPointOfEachVoxel) {
  const PointCloud points = {{0.4f, 0.f, 0.f}, {2.f, 0.f, 0.f}, {0.1f, 0.f, 0.f}};
  const std::vector<std::size_t> reps = voxelRepresentatives(points, 1.0);
  ASSERT_EQ(reps.size(), 2u);
  EXPECT_EQ(reps[0], 0u);
  EXPECT_EQ(reps[1], 1u);
}

}  // namespace
}  // namespace liosam::frontend
