#include "liosam/registration/voxel_downsample.hpp"

#include <random>

#include <gtest/gtest.h>

#include "liosam/registration/voxel_key.hpp"

namespace liosam::registration {
namespace {

TEST(VoxelDownsample, CentroidPerVoxelInOrderOfFirstAppearance) {
  const PointCloud points = {{0.1f, 0.1f, 0.1f}, {-0.1f, 0.2f, 0.3f}, {0.3f, 0.3f, 0.3f},
                             {-0.3f, 0.2f, 0.1f}, {0.9f, 0.1f, 0.1f}};
  const PointCloud out = voxelDownsample(points, 0.5);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].isApprox(Eigen::Vector3f(0.2f, 0.2f, 0.2f)));
  EXPECT_TRUE(out[1].isApprox(Eigen::Vector3f(-0.2f, 0.2f, 0.2f)));  // negative side: own voxel
  EXPECT_TRUE(out[2].isApprox(Eigen::Vector3f(0.9f, 0.1f, 0.1f)));
}

TEST(VoxelDownsample, OnePointPerOccupiedVoxelAndDeterministic) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  PointCloud points(5000);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  const double leaf = 0.7;
  const PointCloud out = voxelDownsample(points, leaf);
  EXPECT_LT(out.size(), points.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t j = i + 1; j < out.size(); ++j) {
      const VoxelKey a = voxelKeyOf(out[i].x(), out[i].y(), out[i].z(), 1.0 / leaf);
      const VoxelKey b = voxelKeyOf(out[j].x(), out[j].y(), out[j].z(), 1.0 / leaf);
      ASSERT_NE(a, b);
    }
  }
  const PointCloud again = voxelDownsample(points, leaf);
  ASSERT_EQ(again.size(), out.size());
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(again[i], out[i]);
}

TEST(VoxelDownsample, LidarPointsKeepTheFirstPointWithItsAttributes) {
  std::vector<LidarPoint> points(4);
  points[0] = {0.1f, 0.1f, 0.1f, 5.f, 0.01f, 3};
  points[1] = {0.2f, 0.2f, 0.2f, 6.f, 0.02f, 4};
  points[2] = {1.2f, 0.2f, 0.2f, 7.f, 0.03f, 5};
  points[3] = {0.3f, 0.1f, 0.1f, 8.f, 0.04f, 6};
  const auto out = voxelDownsample(points, 1.0);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].ring, 3);
  EXPECT_EQ(out[0].time, 0.01f);
  EXPECT_EQ(out[1].ring, 5);
  EXPECT_EQ(out[1].intensity, 7.f);
}

TEST(VoxelDownsample, NonPositiveLeafReturnsTheInput) {
  const PointCloud points = {{0.f, 0.f, 0.f}, {0.01f, 0.f, 0.f}};
  EXPECT_EQ(voxelDownsample(points, 0.0).size(), 2u);
}

}  // namespace
}  // namespace liosam::registration
