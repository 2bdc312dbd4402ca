#include "liosam/pipeline/world_map.hpp"

#include <random>

#include <gtest/gtest.h>

#include "liosam/registration/voxel_downsample.hpp"

namespace liosam::pipeline {
namespace {

/// Clouds of a walk through a cluttered room: points on both sides of zero, across many
/// voxel borders, seen again and again from nearby poses as keyframes see them.
struct Keyframes {
  std::vector<registration::PointCloud> clouds;  // lidar frame
  std::vector<Pose> poses;                       // T_world_lidar
};

Keyframes walk(int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-6.f, 6.f);
  registration::PointCloud world;
  for (int i = 0; i < 4000; ++i) world.emplace_back(coord(rng), coord(rng), 0.5f * coord(rng));
  Keyframes k;
  for (int i = 0; i < count; ++i) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(0.37 * i - 3.0, -0.21 * i, 0.05 * i);
    T.linear() = Eigen::AngleAxisd(0.11 * i, Eigen::Vector3d(0.1, 0.2, 1.0).normalized()).toRotationMatrix();
    registration::PointCloud cloud;
    // Every other world point, a different half each time, in the keyframe's frame.
    for (std::size_t j = static_cast<std::size_t>(i % 2); j < world.size(); j += 2)
      cloud.push_back((T.inverse() * world[j].cast<double>()).cast<float>());
    k.clouds.push_back(cloud);
    k.poses.push_back(T);
  }
  return k;
}

TEST(WorldMap, IsTheVoxelDownsampleOfTheConcatenatedTransformedCloudsBitForBit) {
  const Keyframes k = walk(12);
  for (const double leaf : {0.2, 0.5, 1.3}) {
    WorldMap map(leaf);
    registration::PointCloud concatenated;
    for (std::size_t i = 0; i < k.clouds.size(); ++i) {
      map.add(k.clouds[i], k.poses[i]);
      const registration::PointCloud world = registration::transformCloud(k.clouds[i], k.poses[i]);
      concatenated.insert(concatenated.end(), world.begin(), world.end());
    }
    const registration::PointCloud expected = registration::voxelDownsample(concatenated, leaf);
    ASSERT_EQ(map.size(), expected.size()) << "leaf " << leaf;
    ASSERT_LT(expected.size(), concatenated.size() / 2) << "the walk must revisit voxels";
    const std::vector<MapPoint> points = map.takePoints();
    ASSERT_EQ(points.size(), expected.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      ASSERT_EQ(points[i].x, expected[i].x()) << "leaf " << leaf << ", voxel " << i;
      ASSERT_EQ(points[i].y, expected[i].y()) << "leaf " << leaf << ", voxel " << i;
      ASSERT_EQ(points[i].z, expected[i].z()) << "leaf " << leaf << ", voxel " << i;
    }
    EXPECT_EQ(map.size(), 0u);
    EXPECT_TRUE(map.takePoints().empty());
  }
}

TEST(WorldMap, KeepsEveryPointWithoutALeaf) {
  const Keyframes k = walk(3);
  WorldMap map(0.0);
  std::size_t total = 0;
  for (std::size_t i = 0; i < k.clouds.size(); ++i) {
    map.add(k.clouds[i], k.poses[i]);
    total += k.clouds[i].size();
  }
  const std::vector<MapPoint> points = map.takePoints();
  ASSERT_EQ(points.size(), total);
  const Eigen::Vector3f first = registration::transformCloud(k.clouds[0], k.poses[0]).front();
  EXPECT_EQ(points.front().x, first.x());
  EXPECT_EQ(points.front().z, first.z());
}

}  // namespace
}  // namespace liosam::pipeline
