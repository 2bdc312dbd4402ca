#include "liosam/pipeline/background_maps.hpp"

#include <random>

#include <gtest/gtest.h>

#include "liosam/pipeline/world_map.hpp"

namespace liosam::pipeline {
namespace {

struct Keyframe {
  Pose T_world_imu;
  registration::PointCloud cloud, edges, planes;
};

/// Keyframes along a turning path, each seeing an overlapping random patch of points.
std::vector<Keyframe> path(int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coord(-5.f, 5.f);
  std::vector<Keyframe> keyframes;
  for (int i = 0; i < count; ++i) {
    Keyframe k;
    k.T_world_imu = Pose::Identity();
    k.T_world_imu.translation() = Eigen::Vector3d(0.6 * i, 0.1 * i * i, 0.02 * i);
    k.T_world_imu.linear() = Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int j = 0; j < 3000; ++j) {
      const Eigen::Vector3f p(coord(rng), coord(rng), 0.3f * coord(rng));
      k.cloud.push_back(p);
      if (j % 7 == 0) k.edges.push_back(p);
      if (j % 3 == 0) k.planes.push_back(p);
    }
    keyframes.push_back(std::move(k));
  }
  return keyframes;
}

Pose lidarExtrinsic() {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(0.1, -0.05, 0.2);
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return T;
}

void feed(BackgroundMaps& maps, const std::vector<Keyframe>& keyframes) {
  for (std::size_t i = 0; i < keyframes.size(); ++i)
    maps.add(static_cast<int>(i), keyframes[i].T_world_imu, keyframes[i].cloud,
             keyframes[i].edges, keyframes[i].planes);
}

std::vector<Pose> posesOf(const std::vector<Keyframe>& keyframes) {
  std::vector<Pose> poses;
  for (const Keyframe& k : keyframes) poses.push_back(k.T_world_imu);
  return poses;
}

void expectSame(const std::vector<MapPoint>& got, std::vector<MapPoint> expected, const char* what) {
  ASSERT_EQ(got.size(), expected.size()) << what;
  ASSERT_FALSE(got.empty()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].x, expected[i].x) << what << ", point " << i;
    ASSERT_EQ(got[i].y, expected[i].y) << what << ", point " << i;
    ASSERT_EQ(got[i].z, expected[i].z) << what << ", point " << i;
  }
}

TEST(BackgroundMaps, AreTheMapsBuiltAtTheEndBitForBitWhenNoKeyframeMoved) {
  const std::vector<Keyframe> keyframes = path(15);
  const Pose T_il = lidarExtrinsic();
  BackgroundMaps maps(0.25, T_il);
  feed(maps, keyframes);
  const std::optional<SavedMaps> built = maps.finish(posesOf(keyframes));
  ASSERT_TRUE(built.has_value());
  WorldMap cloud(0.25), edges(0.25), planes(0.25);
  for (const Keyframe& k : keyframes) {
    cloud.add(k.cloud, k.T_world_imu * T_il);
    edges.add(k.edges, k.T_world_imu * T_il);
    planes.add(k.planes, k.T_world_imu * T_il);
  }
  expectSame(built->cloud, cloud.takePoints(), "cloud");
  expectSame(built->edges, edges.takePoints(), "edges");
  expectSame(built->planes, planes.takePoints(), "planes");
}

TEST(BackgroundMaps, GiveNothingWhenAKeyframeMovedEvenByAnUlp) {
  const std::vector<Keyframe> keyframes = path(8);
  BackgroundMaps maps(0.25, lidarExtrinsic());
  feed(maps, keyframes);
  std::vector<Pose> final_poses = posesOf(keyframes);
  final_poses[5].translation().x() = std::nextafter(final_poses[5].translation().x(), 1e9);
  EXPECT_FALSE(maps.finish(final_poses).has_value());
}

TEST(BackgroundMaps, GiveNothingOnceStopped) {
  const std::vector<Keyframe> keyframes = path(8);
  BackgroundMaps maps(0.25, lidarExtrinsic());
  feed(maps, {keyframes.begin(), keyframes.begin() + 4});
  maps.stop();
  for (int i = 4; i < 8; ++i)
    maps.add(i, keyframes[i].T_world_imu, keyframes[i].cloud, keyframes[i].edges, keyframes[i].planes);
  EXPECT_FALSE(maps.finish(posesOf(keyframes)).has_value());
}

TEST(BackgroundMaps, GiveNothingWhenAKeyframeIsMissingOrOutOfOrder) {
  const std::vector<Keyframe> keyframes = path(6);
  {
    BackgroundMaps maps(0.25, lidarExtrinsic());
    feed(maps, keyframes);
    std::vector<Pose> more = posesOf(keyframes);
    more.push_back(Pose::Identity());  // a keyframe the maps never got
    EXPECT_FALSE(maps.finish(more).has_value());
  }
  {
    BackgroundMaps maps(0.25, lidarExtrinsic());
    for (int i : {0, 1, 3, 2, 4, 5})
      maps.add(i, keyframes[i].T_world_imu, keyframes[i].cloud, keyframes[i].edges, keyframes[i].planes);
    EXPECT_FALSE(maps.finish(posesOf(keyframes)).has_value());
  }
}

TEST(BackgroundMaps, CanBeDestroyedWithoutFinishing) {
  const std::vector<Keyframe> keyframes = path(4);
  BackgroundMaps maps(0.25, lidarExtrinsic());
  feed(maps, keyframes);
  // The destructor stops and joins the thread; the test ends instead of hanging.
}

}  // namespace
}  // namespace liosam::pipeline
